# The sixth human-gait search (`make calibrate CALIBRATION=` this file,
# pipeline/taga/calibration/calibrate.py) on params/archive/models/taga1995-human-4-base.yaml: Taga 1991's
# oscillators and muscles on the 8-segment body with the impedance controller phased by the
# global states (stance, pre-swing, early and late swing of each leg), the two-joint muscles
# with one gain per phase. Left and right share every value. Paths with list indices refer to
# the rows of taga1995-human-4-base.yaml (impedance) and taga1995-uncalibrated.yaml (feedback).
#
# The start (taga1995-human-4-base.yaml) already walks (a survival search, params/HISTORY.md,
# Search 6); stage `human` scores the gait card (pipeline/taga/calibration/gaitobjective.py: every check of
# sources/gait-checks.yaml, the tracking term on NORMS.md's key points, survival first); stage
# `robust` adds what the walker must keep (the filter off, dt 0.10 and 0.16 ms,
# u0 +-10 % with a speed that follows it, the backward push at three phases, the added weight)
# over 20 s.
source: 'choice: the sixth human-gait search'
model: ../models/taga1995-human-4-base.yaml
seed: 1
population: 14
stages:
  - name: human
    duration: 10.0
    generations: 90
    sigma0: 0.05
    objective: {kind: gait, weights: {failed: 0.5, track: 2.0},
                scales: {heel_loaded: 10.0, knee_extension_stop: 8.0, knee_swing_peak: 8.0, penetration: 0.005, vertical_force: 0.3}}
    conditions: [{name: nominal}]
  - name: robust
    duration: 20.0
    generations: 12
    sigma0: 0.02
    objective: {kind: gait, weights: {failed: 0.5, track: 2.0},
                scales: {heel_loaded: 10.0, knee_extension_stop: 8.0, knee_swing_peak: 8.0, penetration: 0.005, vertical_force: 0.3}}
    # speed follows u0 (thesis 2.4: it rises with u0): the u0 -10 % and +10 % conditions ask for
    # 1.05 and 1.35 m/s where the nominal asks for 1.2; the backward push (the harder one) at three
    # phases of a stride after t = 10 s; the thesis's added weight
    conditions:
      - {name: nominal}
      - {name: filter-off, set: {numerics.angular_velocity_filter.mode: 'off'}}
      - {name: u0-10%-dt0.16ms, scale: {neurons.u0: 0.9}, set: {numerics.dt: 1.6e-4}, target_speed: 1.05}
      - {name: u0+10%-dt0.10ms, scale: {neurons.u0: 1.1}, set: {numerics.dt: 1.0e-4}, target_speed: 1.35}
      - {name: push-backward-10.0s, files: [../scenarios/push-backward.yaml], set: {schedule.0.at.time: 10.0}}
      - {name: push-backward-10.43s, files: [../scenarios/push-backward.yaml], set: {schedule.0.at.time: 10.43}}
      - {name: push-backward-10.86s, files: [../scenarios/push-backward.yaml], set: {schedule.0.at.time: 10.86}}
      - {name: added-weight, files: [../scenarios/added-weight.yaml]}
parameters:
  - {name: trunk_k, path: impedance.0.k, lower: 100.0, upper: 10000.0, log: true}
  - {name: trunk_b, path: impedance.0.b, lower: 3.0, upper: 500.0, log: true}
  - {name: stance_hip_k, paths: [impedance.1.k, impedance.2.k], lower: 300.0, upper: 20000.0, log: true}
  - {name: stance_hip_b, paths: [impedance.1.b, impedance.2.b], lower: 5.0, upper: 1000.0, log: true}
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
