# The human-gait search (`make calibrate CALIBRATION=` this file; searches 1-4
# ran in pipeline/taga/gaitsearch.py, since folded into pipeline/taga/calibration/calibrate.py as stages of
# objective `kind: gait`): CMA-ES over the free coefficients of the 1995 walker on the structure of
# params/archive/models/taga1995-human-base.yaml, scored by the gait card's checks
# (pipeline/taga/calibration/gaitobjective.py: survival first, then every check of
# params/sources/gait-checks.yaml as its distance outside the band over a scale, the number of
# failed checks, |speed - 1.2 m/s|, the mechanical cost of transport and the passive-limit
# torque share). The search starts at the then shipped values (taga1995-first.yaml), with the shipped
# soft ground (k 10 kN/m, b 1 kN s/m) and a weak swing-ankle row (k 1): from there it walks,
# and the penetration check pulls the ground stiffer while the gait adapts (a continuation:
# started at the base file's 100 kN/m every candidate fell within 2-7 s, search 1-2). Parameters use the format of taga1995.free.yaml; the right leg's states are
# sg1-sg3 (stance), sg4 (pre-swing: both feet down, left in front), sg5-sg6 (swing); the
# left's mirror them (sg4-sg6, sg1, sg2-sg3). gain_per_state index 0 is sg1.
source: "choice: the human-gait search"
model: ../models/taga1995-human-base.yaml
seed: 1
population: 16
# search 4 (from search 3's best, generation 73): the knee and ground checks count more
objective: {kind: gait, weights: {failed: 0.5},
            scales: {knee_swing_peak: 8.0, knee_extension_stop: 8.0, heel_loaded: 10.0, penetration: 0.005, vertical_force: 0.3}}
stages:
  - {name: short, duration: 10.0, generations: 400, sigma0: 0.05, conditions: [{name: nominal}]}
  - name: long
    duration: 20.0
    generations: 200
    sigma0: 0.06
    conditions:
      - {name: nominal}
      - {name: filter-off, set: {numerics.angular_velocity_filter.mode: "off"}}
parameters:
  - {name: u0, path: neurons.u0, lower: 0.5, upper: 10.0}
  - {name: hip_flexor_gain, paths: [muscles.m03_r_hip_flexor.terms.0.gain, muscles.m05_l_hip_flexor.terms.0.gain], lower: 0.5, upper: 300.0, log: true}
  - {name: hip_extensor_gain, paths: [muscles.m04_r_hip_extensor.terms.0.gain, muscles.m06_l_hip_extensor.terms.0.gain], lower: 1.0, upper: 400.0, log: true}
  - {name: knee_flexor_gain, paths: [muscles.m07_r_knee_flexor.terms.0.gain, muscles.m09_l_knee_flexor.terms.0.gain], lower: 0.2, upper: 200.0, log: true}
  - {name: knee_extensor_gain, paths: [muscles.m08_r_knee_extensor.terms.0.gain, muscles.m10_l_knee_extensor.terms.0.gain], lower: 1.0, upper: 300.0, log: true}
  - {name: ankle_flexor_gain, paths: [muscles.m11_r_ankle_flexor.terms.0.gain, muscles.m13_l_ankle_flexor.terms.0.gain], lower: 1.0, upper: 500.0, log: true}
  - {name: ankle_extensor_gain, paths: [muscles.m12_r_ankle_extensor.terms.0.gain, muscles.m14_l_ankle_extensor.terms.0.gain], lower: 1.0, upper: 600.0, log: true}
  - {name: abdomen_flexor_gain, path: muscles.m01_rectus_abdominis.terms.0.gain, lower: 0.3, upper: 300.0, log: true}
  - {name: abdomen_extensor_gain, path: muscles.m02_erector_spinae.terms.0.gain, lower: 0.3, upper: 300.0, log: true}
  - {name: trunk_k, path: impedance.0.k, lower: 20.0, upper: 5000.0, log: true}
  - {name: trunk_b, path: impedance.0.b, lower: 2.0, upper: 500.0, log: true}
  - {name: stance_hip_k, paths: [impedance.1.k, impedance.2.k], lower: 10.0, upper: 10000.0, log: true}
  - {name: stance_hip_b, paths: [impedance.1.b, impedance.2.b], lower: 1.0, upper: 500.0, log: true}
  - {name: stance_knee_k, paths: [impedance.3.k, impedance.4.k], lower: 1.0, upper: 2000.0, log: true}
  - {name: stance_knee_b, paths: [impedance.3.b, impedance.4.b], lower: 0.5, upper: 200.0, log: true}
  - {name: stance_knee_set, paths: [impedance.3.set, impedance.4.set], lower: -0.6, upper: 0.0}
  - {name: stance_ankle_k, paths: [impedance.5.k, impedance.6.k], lower: 1.0, upper: 3000.0, log: true}
  - {name: swing_knee_b, paths: [impedance.7.b, impedance.8.b], lower: 0.2, upper: 100.0, log: true}
  - {name: swing_ankle_k, paths: [impedance.9.k, impedance.10.k], lower: 0.1, upper: 1000.0, log: true, start: 1.0}
  - {name: swing_ankle_set, paths: [impedance.9.set, impedance.10.set], lower: 0.35, upper: 0.95}
  - {name: phi_gain, paths: [feedback.18.gain, {path: feedback.19.gain, factor: -1}, feedback.20.gain, {path: feedback.21.gain, factor: -1}], lower: -3.0, upper: 3.0}
  - {name: dphi_gain, paths: [feedback.22.gain, feedback.23.gain], lower: -3.0, upper: 3.0}
  - {name: trunk_reflex_gain, paths: [{path: feedback.0.gain, factor: -1}, feedback.1.gain], lower: 0.0, upper: 10.0}
  - {name: swing_knee_coupling, paths: [neurons.wk.sg2.entries.0.2, neurons.wk.sg3.entries.0.2, neurons.wk.sg5.entries.0.2, neurons.wk.sg6.entries.0.2], lower: -4.0, upper: 4.0}
  - {name: hip_to_abdomen, paths: [neurons.w0.entries.26.2, neurons.w0.entries.27.2], lower: -2.0, upper: 2.0}
  - {name: start_speed, path: initial.root.velocity.0, lower: 0.0, upper: 1.8}
  - {name: stance_hold, path: corrections.stance_hold.force.1, lower: -1000.0, upper: 0.0}
  - {name: swing_phi_gain, paths: [feedback.40.gain, feedback.42.gain], lower: -3.0, upper: 3.0}
  - {name: swing_dphi_gain, paths: [feedback.41.gain, feedback.43.gain], lower: -3.0, upper: 3.0}
  - name: time_scale
    lower: 0.5
    upper: 1.6
    start: 0.8232894549
    paths: [{path: neurons.tau.0, factor: 0.025}, {path: neurons.tau.1, factor: 0.025}, {path: neurons.tau.2, factor: 0.05},
            {path: neurons.tau.3, factor: 0.05}, {path: neurons.tau.4, factor: 0.05}, {path: neurons.tau.5, factor: 0.05},
            {path: neurons.tau.6, factor: 0.025}, {path: neurons.tau.7, factor: 0.025}, {path: neurons.tau.8, factor: 0.025},
            {path: neurons.tau.9, factor: 0.025}, {path: neurons.tau.10, factor: 0.025}, {path: neurons.tau.11, factor: 0.025},
            {path: neurons.tau.12, factor: 0.025}, {path: neurons.tau.13, factor: 0.025},
            {path: neurons.tau_prime.0, factor: 0.3}, {path: neurons.tau_prime.1, factor: 0.3}, {path: neurons.tau_prime.2, factor: 0.6},
            {path: neurons.tau_prime.3, factor: 0.6}, {path: neurons.tau_prime.4, factor: 0.6}, {path: neurons.tau_prime.5, factor: 0.6},
            {path: neurons.tau_prime.6, factor: 0.3}, {path: neurons.tau_prime.7, factor: 0.3}, {path: neurons.tau_prime.8, factor: 0.3},
            {path: neurons.tau_prime.9, factor: 0.3}, {path: neurons.tau_prime.10, factor: 0.3}, {path: neurons.tau_prime.11, factor: 0.3},
            {path: neurons.tau_prime.12, factor: 0.3}, {path: neurons.tau_prime.13, factor: 0.3}]
  - {name: ground_k, path: world.ground.k, lower: 5000.0, upper: 400000.0, log: true, start: 10000.0}
  - {name: ground_b, path: world.ground.b, lower: 200.0, upper: 20000.0, log: true, start: 1000.0}
  # the two-joint muscles (MODEL.md: gated by the global states), one gain per phase of their leg
  - {name: rf_stance, paths: [muscles.m15_r_rectus_femoris.terms.0.gain_per_state.0, muscles.m15_r_rectus_femoris.terms.0.gain_per_state.1, muscles.m15_r_rectus_femoris.terms.0.gain_per_state.2,
                              muscles.m16_l_rectus_femoris.terms.0.gain_per_state.3, muscles.m16_l_rectus_femoris.terms.0.gain_per_state.4, muscles.m16_l_rectus_femoris.terms.0.gain_per_state.5], lower: 0.0, upper: 150.0, start: 2.0}
  - {name: rf_preswing, paths: [muscles.m15_r_rectus_femoris.terms.0.gain_per_state.3, muscles.m16_l_rectus_femoris.terms.0.gain_per_state.0], lower: 0.0, upper: 150.0, start: 5.0}
  - {name: rf_swing, paths: [muscles.m15_r_rectus_femoris.terms.0.gain_per_state.4, muscles.m15_r_rectus_femoris.terms.0.gain_per_state.5,
                             muscles.m16_l_rectus_femoris.terms.0.gain_per_state.1, muscles.m16_l_rectus_femoris.terms.0.gain_per_state.2], lower: 0.0, upper: 150.0, start: 5.0}
  - {name: ham_stance, paths: [muscles.m17_r_hamstrings.terms.0.gain_per_state.0, muscles.m17_r_hamstrings.terms.0.gain_per_state.1, muscles.m17_r_hamstrings.terms.0.gain_per_state.2,
                               muscles.m18_l_hamstrings.terms.0.gain_per_state.3, muscles.m18_l_hamstrings.terms.0.gain_per_state.4, muscles.m18_l_hamstrings.terms.0.gain_per_state.5], lower: 0.0, upper: 150.0, start: 2.0}
  - {name: ham_preswing, paths: [muscles.m17_r_hamstrings.terms.0.gain_per_state.3, muscles.m18_l_hamstrings.terms.0.gain_per_state.0], lower: 0.0, upper: 150.0, start: 2.0}
  - {name: ham_swing, paths: [muscles.m17_r_hamstrings.terms.0.gain_per_state.4, muscles.m17_r_hamstrings.terms.0.gain_per_state.5,
                              muscles.m18_l_hamstrings.terms.0.gain_per_state.1, muscles.m18_l_hamstrings.terms.0.gain_per_state.2], lower: 0.0, upper: 150.0, start: 5.0}
  - {name: gas_stance, paths: [muscles.m19_r_gastrocnemius.terms.0.gain_per_state.0, muscles.m19_r_gastrocnemius.terms.0.gain_per_state.1, muscles.m19_r_gastrocnemius.terms.0.gain_per_state.2,
                               muscles.m20_l_gastrocnemius.terms.0.gain_per_state.3, muscles.m20_l_gastrocnemius.terms.0.gain_per_state.4, muscles.m20_l_gastrocnemius.terms.0.gain_per_state.5], lower: 0.0, upper: 300.0, start: 5.0}
  - {name: gas_preswing, paths: [muscles.m19_r_gastrocnemius.terms.0.gain_per_state.3, muscles.m20_l_gastrocnemius.terms.0.gain_per_state.0], lower: 0.0, upper: 300.0, start: 5.0}
