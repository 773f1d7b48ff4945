# The seventh human-gait search (to mend the last two failures of the shipped walker,
# params/HISTORY.md "Search 7"; `.venv/bin/python -m pipeline.taga.calibration.calibrate` this file) on
# params/archive/models/taga1995-human-5-base.yaml: generation 100 of taga1995-human-4.free.yaml (the
# walker shipped on 2026-12-15) with the stance hip holding the pelvis at an anterior tilt. The
# free values are search 6's 53 (the same bounds; left and right share each) plus that tilt.
#
# Stage `card` (20 s, the nominal walk) scores the gait card with the passive-limit share and the
# cost of transport weighted far more than in search 6 (scales 0.01: 0.01 above the band costs
# one unit, where search 6's 0.2 and 0.25 let generation 100 keep 0.26); stage `robust` adds
# what the walker must keep, over 40 s: the 15 kg on the pelvis from t = 5 s (the
# shipped walker falls with it at 31 s, which search 6's 20 s runs could not see), the filter off,
# u0 -10 % at dt 0.16 ms asking 1.05 m/s and u0 +10 % at dt 0.10 ms asking 1.35 m/s (speed
# follows u0, thesis 2.4). The pushes are left to the 60 s check (params/HISTORY.md, Search 7):
# generation 100 survives all 16.
source: 'choice: the seventh human-gait search'
model: ../models/taga1995-human-5-base.yaml
seed: 1
population: 14
stages:
  - name: card
    duration: 20.0
    generations: 12
    sigma0: 0.015
    objective: {kind: gait, weights: {failed: 0.5, track: 2.0},
                scales: {heel_loaded: 10.0, knee_extension_stop: 8.0, knee_swing_peak: 8.0, penetration: 0.005, vertical_force: 0.3,
                         passive_limit_share: 0.01, cost_of_transport: 0.01}}
    conditions: [{name: nominal}]
  - name: robust
    duration: 40.0
    # planned 8; ended after 4 (global generations 13-16, 27 min of evaluation on 2 shared cores
    # at load 5-8): generation 15's best met every check of the 60 s verification (params/HISTORY.md,
    # Search 7); a stage's own budget may change, so this file reproduces that run
    generations: 4
    sigma0: 0.01
    objective: {kind: gait, weights: {failed: 0.5, track: 2.0},
                scales: {heel_loaded: 10.0, knee_extension_stop: 8.0, knee_swing_peak: 8.0, penetration: 0.005, vertical_force: 0.3,
                         passive_limit_share: 0.01, cost_of_transport: 0.01}}
    conditions:
      - {name: nominal}
      - {name: added-weight, files: [../scenarios/added-weight.yaml]}
      - {name: filter-off, set: {numerics.angular_velocity_filter.mode: 'off'}}
      - {name: u0-10%-dt0.16ms, scale: {neurons.u0: 0.9}, set: {numerics.dt: 1.6e-4}, target_speed: 1.05}
      - {name: u0+10%-dt0.10ms, scale: {neurons.u0: 1.1}, set: {numerics.dt: 1.0e-4}, target_speed: 1.35}
parameters:
  - {name: trunk_k, path: impedance.0.k, lower: 100.0, upper: 10000.0, log: true}
  - {name: trunk_b, path: impedance.0.b, lower: 3.0, upper: 500.0, log: true}
  - {name: stance_hip_k, paths: [impedance.1.k, impedance.2.k], lower: 300.0, upper: 20000.0, log: true}
  - {name: stance_hip_b, paths: [impedance.1.b, impedance.2.b], lower: 5.0, upper: 1000.0, log: true}
  # new in search 7: the pelvis's anterior tilt the stance hip holds (pi/2 upright to 16 deg forward)
  - {name: stance_pelvis_tilt, paths: [impedance.1.set, impedance.2.set], lower: 1.5707963267948966, upper: 1.85}
  - {name: stance_knee_k, paths: [impedance.3.k, impedance.4.k], lower: 20.0, upper: 5000.0, log: true}
  - {name: stance_knee_b, paths: [impedance.3.b, impedance.4.b], lower: 1.0, upper: 300.0, log: true}
  - {name: stance_knee_set, paths: [impedance.3.set, impedance.4.set], lower: -0.5, upper: 0.0}
  - {name: stance_ankle_k, paths: [impedance.5.k, impedance.6.k], lower: 30.0, upper: 5000.0, log: true}
  - {name: stance_ankle_b, paths: [impedance.5.b, impedance.6.b], lower: 0.5, upper: 200.0, log: true}
  - {name: preswing_knee_b, paths: [impedance.7.b, impedance.8.b], lower: 0.2, upper: 100.0, log: true}
  - {name: preswing_ankle_k, paths: [impedance.9.k, impedance.10.k], lower: 5.0, upper: 3000.0, log: true}
  - {name: preswing_ankle_b, paths: [impedance.9.b, impedance.10.b], lower: 0.5, upper: 100.0, log: true}
  - {name: preswing_ankle_set, paths: [impedance.9.set, impedance.10.set], lower: 0.35, upper: 1.1}
  - {name: preswing_hip_k, paths: [impedance.11.k, impedance.12.k], lower: 10.0, upper: 5000.0, log: true}
  - {name: preswing_hip_b, paths: [impedance.11.b, impedance.12.b], lower: 1.0, upper: 500.0, log: true}
  - {name: early_swing_hip_set, paths: [impedance.11.set, impedance.12.set, impedance.13.set, impedance.14.set], lower: 0.55, upper: 1.4}
  - {name: swing_hip_k, paths: [impedance.13.k, impedance.14.k, impedance.19.k, impedance.20.k], lower: 10.0, upper: 5000.0, log: true}
  - {name: swing_hip_b, paths: [impedance.13.b, impedance.14.b, impedance.19.b, impedance.20.b], lower: 1.0, upper: 500.0, log: true}
  - {name: late_swing_hip_set, paths: [impedance.19.set, impedance.20.set], lower: 0.85, upper: 1.7}
  - {name: swing_knee_k, paths: [impedance.15.k, impedance.16.k, impedance.21.k, impedance.22.k], lower: 5.0, upper: 2000.0, log: true}
  - {name: swing_knee_b, paths: [impedance.15.b, impedance.16.b, impedance.21.b, impedance.22.b], lower: 0.5, upper: 200.0, log: true}
  - {name: early_swing_knee_set, paths: [impedance.15.set, impedance.16.set], lower: -1.8, upper: -0.2}
  - {name: late_swing_knee_set, paths: [impedance.21.set, impedance.22.set], lower: -0.7, upper: 0.0}
  - {name: swing_ankle_k, paths: [impedance.17.k, impedance.18.k, impedance.23.k, impedance.24.k], lower: 5.0, upper: 2000.0, log: true}
  - {name: swing_ankle_b, paths: [impedance.17.b, impedance.18.b, impedance.23.b, impedance.24.b], lower: 0.2, upper: 100.0, log: true}
  - {name: early_swing_ankle_set, paths: [impedance.17.set, impedance.18.set], lower: 0.1, upper: 0.8}
  - {name: late_swing_ankle_set, paths: [impedance.23.set, impedance.24.set], lower: 0.32, upper: 0.8}
  - {name: hip_flexor_gain, paths: [muscles.m03_r_hip_flexor.terms.0.gain, muscles.m05_l_hip_flexor.terms.0.gain], lower: 0.3, upper: 300.0, log: true}
  - {name: hip_extensor_gain, paths: [muscles.m04_r_hip_extensor.terms.0.gain, muscles.m06_l_hip_extensor.terms.0.gain], lower: 1.0, upper: 400.0, log: true}
  - {name: knee_flexor_gain, paths: [muscles.m07_r_knee_flexor.terms.0.gain, muscles.m09_l_knee_flexor.terms.0.gain], lower: 0.3, upper: 200.0, log: true}
  - {name: knee_extensor_gain, paths: [muscles.m08_r_knee_extensor.terms.0.gain, muscles.m10_l_knee_extensor.terms.0.gain], lower: 0.3, upper: 200.0, log: true}
  - {name: ankle_flexor_gain, paths: [muscles.m11_r_ankle_flexor.terms.0.gain, muscles.m13_l_ankle_flexor.terms.0.gain], lower: 0.3, upper: 300.0, log: true}
  - {name: ankle_extensor_gain, paths: [muscles.m12_r_ankle_extensor.terms.0.gain, muscles.m14_l_ankle_extensor.terms.0.gain], lower: 1.0, upper: 600.0, log: true}
  - {name: abdomen_flexor_gain, path: muscles.m01_rectus_abdominis.terms.0.gain, lower: 0.3, upper: 300.0, log: true}
  - {name: abdomen_extensor_gain, path: muscles.m02_erector_spinae.terms.0.gain, lower: 0.3, upper: 300.0, log: true}
  - {name: rf_stance, paths: [muscles.m15_r_rectus_femoris.terms.0.gain_per_state.0, muscles.m15_r_rectus_femoris.terms.0.gain_per_state.1, muscles.m15_r_rectus_femoris.terms.0.gain_per_state.2, muscles.m16_l_rectus_femoris.terms.0.gain_per_state.3, muscles.m16_l_rectus_femoris.terms.0.gain_per_state.4, muscles.m16_l_rectus_femoris.terms.0.gain_per_state.5], lower: 0.0, upper: 100.0}
  - {name: rf_preswing, paths: [muscles.m15_r_rectus_femoris.terms.0.gain_per_state.3, muscles.m16_l_rectus_femoris.terms.0.gain_per_state.0], lower: 0.0, upper: 100.0}
  - {name: rf_swing, paths: [muscles.m15_r_rectus_femoris.terms.0.gain_per_state.4, muscles.m15_r_rectus_femoris.terms.0.gain_per_state.5, muscles.m16_l_rectus_femoris.terms.0.gain_per_state.1, muscles.m16_l_rectus_femoris.terms.0.gain_per_state.2], lower: 0.0, upper: 100.0}
  - {name: ham_stance, paths: [muscles.m17_r_hamstrings.terms.0.gain_per_state.0, muscles.m17_r_hamstrings.terms.0.gain_per_state.1, muscles.m17_r_hamstrings.terms.0.gain_per_state.2, muscles.m18_l_hamstrings.terms.0.gain_per_state.3, muscles.m18_l_hamstrings.terms.0.gain_per_state.4, muscles.m18_l_hamstrings.terms.0.gain_per_state.5], lower: 0.0, upper: 100.0}
  - {name: ham_preswing, paths: [muscles.m17_r_hamstrings.terms.0.gain_per_state.3, muscles.m18_l_hamstrings.terms.0.gain_per_state.0], lower: 0.0, upper: 100.0}
  - {name: ham_swing, paths: [muscles.m17_r_hamstrings.terms.0.gain_per_state.4, muscles.m17_r_hamstrings.terms.0.gain_per_state.5, muscles.m18_l_hamstrings.terms.0.gain_per_state.1, muscles.m18_l_hamstrings.terms.0.gain_per_state.2], lower: 0.0, upper: 100.0}
  - {name: gas_stance, paths: [muscles.m19_r_gastrocnemius.terms.0.gain_per_state.0, muscles.m19_r_gastrocnemius.terms.0.gain_per_state.1, muscles.m19_r_gastrocnemius.terms.0.gain_per_state.2, muscles.m20_l_gastrocnemius.terms.0.gain_per_state.3, muscles.m20_l_gastrocnemius.terms.0.gain_per_state.4, muscles.m20_l_gastrocnemius.terms.0.gain_per_state.5], lower: 0.0, upper: 200.0}
  - {name: gas_preswing, paths: [muscles.m19_r_gastrocnemius.terms.0.gain_per_state.3, muscles.m20_l_gastrocnemius.terms.0.gain_per_state.0], lower: 0.0, upper: 200.0}
  - {name: gas_swing, paths: [muscles.m19_r_gastrocnemius.terms.0.gain_per_state.4, muscles.m19_r_gastrocnemius.terms.0.gain_per_state.5, muscles.m20_l_gastrocnemius.terms.0.gain_per_state.1, muscles.m20_l_gastrocnemius.terms.0.gain_per_state.2], lower: 0.0, upper: 200.0}
  - {name: u0, path: neurons.u0, lower: 1.0, upper: 10.0}
  - {name: phi_gain, paths: [feedback.18.gain, {factor: -1, path: feedback.19.gain}, feedback.20.gain, {factor: -1, path: feedback.21.gain}], lower: -3.0, upper: 3.0}
  - {name: dphi_gain, paths: [feedback.22.gain, feedback.23.gain], lower: -3.0, upper: 3.0}
  - {name: swing_phi_gain, paths: [feedback.40.gain, feedback.42.gain], lower: -3.0, upper: 3.0}
  - {name: swing_dphi_gain, paths: [feedback.41.gain, feedback.43.gain], lower: -3.0, upper: 3.0}
  - {name: start_speed, path: initial.root.velocity.0, lower: 0.3, upper: 1.8}
  - {name: start_push, path: corrections.forces.0.force.0, lower: -1118.0, upper: 1118.0}
  - {name: ground_k, path: world.ground.k, lower: 30000.0, upper: 400000.0, log: true}
  - {name: ground_b, path: world.ground.b, lower: 300.0, upper: 20000.0, log: true}
