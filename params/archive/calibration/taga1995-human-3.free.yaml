# The third human-gait search (`make calibrate CALIBRATION=` this file, pipeline/taga/calibration/calibrate.py): the free values of
# taga1995-human.free.yaml, started at taga1995-human-2.yaml's, on the structure of
# params/archive/models/taga1995-human-3-base.yaml, which gives each knee muscle a term per phase of its
# leg (gated by the global states) beside human-2's fixed gain (ke_*: knee extensor, kf_*: knee flexor, kh_*: the knee flexor driven by the
# hip flexor neuron; phases of the right leg: stance sg1-sg3, pre-swing sg4, early swing sg5, late
# swing sg6; the left's mirrored) and frees the knee feedback gain (Taga 1991's a_k = 3, Feed5-8).
# Objective: the gait card's checks plus a tracking term on the human key points of the joint
# curves (gaitobjective.py `track`), survival first. The knee extensor's and flexor's fixed
# gains (human-2's) are not searched, so that the per-state deltas keep every net gain >= 0.
source: 'choice: the third human-gait search'
model: ../models/taga1995-human-3-base.yaml
seed: 1
population: 16
objective: {kind: gait, weights: {failed: 0.5, track: 2.0},
            scales: {heel_loaded: 10.0, knee_extension_stop: 8.0, knee_swing_peak: 8.0, penetration: 0.005, vertical_force: 0.3}}
stages:
  - {conditions: [{name: nominal}], duration: 10.0, generations: 400, name: short, sigma0: 0.06}
  - {conditions: [{name: nominal}, {name: filter-off, set: {numerics.angular_velocity_filter.mode: 'off'}}], duration: 20.0, generations: 200, name: long, sigma0: 0.05}
parameters:
  - {lower: 0.2, name: u0, path: neurons.u0, upper: 10.0}
  - {log: true, lower: 0.5, name: hip_flexor_gain, paths: [muscles.m03_r_hip_flexor.terms.0.gain, muscles.m05_l_hip_flexor.terms.0.gain], upper: 300.0}
  - {log: true, lower: 1.0, name: hip_extensor_gain, paths: [muscles.m04_r_hip_extensor.terms.0.gain, muscles.m06_l_hip_extensor.terms.0.gain], upper: 400.0}
  - {log: true, lower: 1.0, name: ankle_flexor_gain, paths: [muscles.m11_r_ankle_flexor.terms.0.gain, muscles.m13_l_ankle_flexor.terms.0.gain], upper: 500.0}
  - {log: true, lower: 1.0, name: ankle_extensor_gain, paths: [muscles.m12_r_ankle_extensor.terms.0.gain, muscles.m14_l_ankle_extensor.terms.0.gain], upper: 600.0}
  - {log: true, lower: 0.3, name: abdomen_flexor_gain, path: muscles.m01_rectus_abdominis.terms.0.gain, upper: 300.0}
  - {log: true, lower: 0.3, name: abdomen_extensor_gain, path: muscles.m02_erector_spinae.terms.0.gain, upper: 300.0}
  - {log: true, lower: 20.0, name: trunk_k, path: impedance.0.k, upper: 5000.0}
  - {log: true, lower: 2.0, name: trunk_b, path: impedance.0.b, upper: 500.0}
  - {log: true, lower: 10.0, name: stance_hip_k, paths: [impedance.1.k, impedance.2.k], upper: 10000.0}
  - {log: true, lower: 1.0, name: stance_hip_b, paths: [impedance.1.b, impedance.2.b], upper: 500.0}
  - {log: true, lower: 1.0, name: stance_knee_k, paths: [impedance.3.k, impedance.4.k], upper: 2000.0}
  - {log: true, lower: 0.5, name: stance_knee_b, paths: [impedance.3.b, impedance.4.b], upper: 200.0}
  - {lower: -0.6, name: stance_knee_set, paths: [impedance.3.set, impedance.4.set], upper: 0.0}
  - {log: true, lower: 1.0, name: stance_ankle_k, paths: [impedance.5.k, impedance.6.k], upper: 3000.0}
  - {log: true, lower: 0.2, name: swing_knee_b, paths: [impedance.7.b, impedance.8.b], upper: 100.0}
  - {log: true, lower: 0.1, name: swing_ankle_k, paths: [impedance.9.k, impedance.10.k], upper: 1000.0}
  - {lower: 0.35, name: swing_ankle_set, paths: [impedance.9.set, impedance.10.set], upper: 0.95}
  - {lower: -3.0, name: phi_gain, paths: [feedback.18.gain, {factor: -1, path: feedback.19.gain}, feedback.20.gain, {factor: -1, path: feedback.21.gain}], upper: 3.0}
  - {lower: -3.0, name: dphi_gain, paths: [feedback.22.gain, feedback.23.gain], upper: 3.0}
  - {lower: 0.0, name: trunk_reflex_gain, paths: [{factor: -1, path: feedback.0.gain}, feedback.1.gain], upper: 10.0}
  - {lower: -4.0, name: swing_knee_coupling, paths: [neurons.wk.sg2.entries.0.2, neurons.wk.sg3.entries.0.2, neurons.wk.sg5.entries.0.2, neurons.wk.sg6.entries.0.2], upper: 4.0}
  - {lower: -2.0, name: hip_to_abdomen, paths: [neurons.w0.entries.26.2, neurons.w0.entries.27.2], upper: 2.0}
  - {lower: 0.0, name: start_speed, path: initial.root.velocity.0, upper: 1.8}
  - {lower: -1000.0, name: stance_hold, path: corrections.stance_hold.force.1, upper: 0.0}
  - {lower: -3.0, name: swing_phi_gain, paths: [feedback.40.gain, feedback.42.gain], upper: 3.0}
  - {lower: -3.0, name: swing_dphi_gain, paths: [feedback.41.gain, feedback.43.gain], upper: 3.0}
  - {lower: 0.5, name: time_scale, paths: [{factor: 0.025, path: neurons.tau.0}, {factor: 0.025, path: neurons.tau.1}, {factor: 0.05, path: neurons.tau.2}, {factor: 0.05, path: neurons.tau.3}, {factor: 0.05, path: neurons.tau.4}, {factor: 0.05, path: neurons.tau.5}, {factor: 0.025, path: neurons.tau.6}, {factor: 0.025, path: neurons.tau.7}, {factor: 0.025, path: neurons.tau.8}, {factor: 0.025, path: neurons.tau.9}, {factor: 0.025, path: neurons.tau.10}, {factor: 0.025, path: neurons.tau.11}, {factor: 0.025, path: neurons.tau.12}, {factor: 0.025, path: neurons.tau.13}, {factor: 0.3, path: neurons.tau_prime.0},
    {factor: 0.3, path: neurons.tau_prime.1}, {factor: 0.6, path: neurons.tau_prime.2}, {factor: 0.6, path: neurons.tau_prime.3}, {factor: 0.6, path: neurons.tau_prime.4}, {factor: 0.6, path: neurons.tau_prime.5}, {factor: 0.3, path: neurons.tau_prime.6}, {factor: 0.3, path: neurons.tau_prime.7}, {factor: 0.3, path: neurons.tau_prime.8}, {factor: 0.3, path: neurons.tau_prime.9}, {factor: 0.3, path: neurons.tau_prime.10}, {factor: 0.3, path: neurons.tau_prime.11}, {factor: 0.3, path: neurons.tau_prime.12}, {factor: 0.3, path: neurons.tau_prime.13}], upper: 1.6}
  - {log: true, lower: 5000.0, name: ground_k, path: world.ground.k, upper: 400000.0}
  - {log: true, lower: 200.0, name: ground_b, path: world.ground.b, upper: 20000.0}
  - {lower: 0.0, name: rf_stance, paths: [muscles.m15_r_rectus_femoris.terms.0.gain_per_state.0, muscles.m15_r_rectus_femoris.terms.0.gain_per_state.1, muscles.m15_r_rectus_femoris.terms.0.gain_per_state.2, muscles.m16_l_rectus_femoris.terms.0.gain_per_state.3, muscles.m16_l_rectus_femoris.terms.0.gain_per_state.4, muscles.m16_l_rectus_femoris.terms.0.gain_per_state.5], upper: 150.0}
  - {lower: 0.0, name: rf_preswing, paths: [muscles.m15_r_rectus_femoris.terms.0.gain_per_state.3, muscles.m16_l_rectus_femoris.terms.0.gain_per_state.0], upper: 150.0}
  - {lower: 0.0, name: rf_swing, paths: [muscles.m15_r_rectus_femoris.terms.0.gain_per_state.4, muscles.m15_r_rectus_femoris.terms.0.gain_per_state.5, muscles.m16_l_rectus_femoris.terms.0.gain_per_state.1, muscles.m16_l_rectus_femoris.terms.0.gain_per_state.2], upper: 150.0}
  - {lower: 0.0, name: ham_stance, paths: [muscles.m17_r_hamstrings.terms.0.gain_per_state.0, muscles.m17_r_hamstrings.terms.0.gain_per_state.1, muscles.m17_r_hamstrings.terms.0.gain_per_state.2, muscles.m18_l_hamstrings.terms.0.gain_per_state.3, muscles.m18_l_hamstrings.terms.0.gain_per_state.4, muscles.m18_l_hamstrings.terms.0.gain_per_state.5], upper: 150.0}
  - {lower: 0.0, name: ham_preswing, paths: [muscles.m17_r_hamstrings.terms.0.gain_per_state.3, muscles.m18_l_hamstrings.terms.0.gain_per_state.0], upper: 150.0}
  - {lower: 0.0, name: ham_swing, paths: [muscles.m17_r_hamstrings.terms.0.gain_per_state.4, muscles.m17_r_hamstrings.terms.0.gain_per_state.5, muscles.m18_l_hamstrings.terms.0.gain_per_state.1, muscles.m18_l_hamstrings.terms.0.gain_per_state.2], upper: 150.0}
  - {lower: 0.0, name: gas_stance, paths: [muscles.m19_r_gastrocnemius.terms.0.gain_per_state.0, muscles.m19_r_gastrocnemius.terms.0.gain_per_state.1, muscles.m19_r_gastrocnemius.terms.0.gain_per_state.2, muscles.m20_l_gastrocnemius.terms.0.gain_per_state.3, muscles.m20_l_gastrocnemius.terms.0.gain_per_state.4, muscles.m20_l_gastrocnemius.terms.0.gain_per_state.5], upper: 300.0}
  - {lower: 0.0, name: gas_preswing, paths: [muscles.m19_r_gastrocnemius.terms.0.gain_per_state.3, muscles.m20_l_gastrocnemius.terms.0.gain_per_state.0], upper: 300.0}
  - {lower: -299.5910986861107, name: ke_stance, paths: [muscles.m08_r_knee_extensor.terms.1.gain, muscles.m10_l_knee_extensor.terms.1.gain], start: 0.0, upper: 100.0}
  - {lower: -299.5910986861107, name: ke_pre, paths: [muscles.m08_r_knee_extensor.terms.2.gain, muscles.m10_l_knee_extensor.terms.2.gain], start: 0.0, upper: 100.0}
  - {lower: -299.5910986861107, name: ke_esw, paths: [muscles.m08_r_knee_extensor.terms.3.gain, muscles.m10_l_knee_extensor.terms.3.gain], start: 0.0, upper: 100.0}
  - {lower: -299.5910986861107, name: ke_lsw, paths: [muscles.m08_r_knee_extensor.terms.4.gain, muscles.m10_l_knee_extensor.terms.4.gain], start: 0.0, upper: 100.0}
  - {lower: 0.0, name: kf_stance, paths: [muscles.m07_r_knee_flexor.terms.1.gain, muscles.m09_l_knee_flexor.terms.1.gain], start: 0.0, upper: 200.0}
  - {lower: 0.0, name: kf_pre, paths: [muscles.m07_r_knee_flexor.terms.2.gain, muscles.m09_l_knee_flexor.terms.2.gain], start: 0.0, upper: 200.0}
  - {lower: 0.0, name: kf_esw, paths: [muscles.m07_r_knee_flexor.terms.3.gain, muscles.m09_l_knee_flexor.terms.3.gain], start: 0.0, upper: 200.0}
  - {lower: 0.0, name: kf_lsw, paths: [muscles.m07_r_knee_flexor.terms.4.gain, muscles.m09_l_knee_flexor.terms.4.gain], start: 0.0, upper: 200.0}
  - {lower: 0.0, name: kh_pre, paths: [muscles.m07_r_knee_flexor.terms.5.gain, muscles.m09_l_knee_flexor.terms.5.gain], start: 0.0, upper: 200.0}
  - {lower: 0.0, name: kh_esw, paths: [muscles.m07_r_knee_flexor.terms.6.gain, muscles.m09_l_knee_flexor.terms.6.gain], start: 0.0, upper: 200.0}
  - {lower: -6.0, name: knee_fb_gain, paths: [{factor: -1.0, path: feedback.24.gain}, feedback.25.gain, {factor: -1.0, path: feedback.26.gain}, feedback.27.gain], upper: 6.0}
