# Calibrated by `make calibrate` (params/archive/calibration/taga1995.free.yaml, seed 1, generation 256,
# objective 34.1820). Regenerate with: make calibrate CALIBRATION=params/archive/calibration/taga1995.free.yaml
# CAL_APPLY=params/archive/models/taga1995-first.yaml; every value below is calibrated. This was the shipped
# walker until 2026-12-15 (a stiff-legged gait, 1 of 19 checks of its gait card; params/HISTORY.md).
# Then the finish steps: start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded) (objective 34.2639).
extends: taga1995-uncalibrated.yaml
set:
  source: "calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded)"
  neurons.u0: 2.000001423964987
  muscles.m03_r_hip_flexor.terms.0.gain: 3.452057787143405
  muscles.m05_l_hip_flexor.terms.0.gain: 3.452057787143405
  muscles.m04_r_hip_extensor.terms.0.gain: 6.591290264607663
  muscles.m06_l_hip_extensor.terms.0.gain: 6.591290264607663
  muscles.m07_r_knee_flexor.terms.0.gain: 1.1856800067699265
  muscles.m09_l_knee_flexor.terms.0.gain: 1.1856800067699265
  muscles.m08_r_knee_extensor.terms.0.gain: 139.97715945877044
  muscles.m10_l_knee_extensor.terms.0.gain: 139.97715945877044
  muscles.m11_r_ankle_flexor.terms.0.gain: 201.6268195315334
  muscles.m13_l_ankle_flexor.terms.0.gain: 201.6268195315334
  muscles.m12_r_ankle_extensor.terms.0.gain: 288.1052505141435
  muscles.m14_l_ankle_extensor.terms.0.gain: 288.1052505141435
  muscles.m01_rectus_abdominis.terms.0.gain: 3.591013305389744
  muscles.m02_erector_spinae.terms.0.gain: 1.1793360926197738
  impedance.0.k: 1011.9752185074917
  impedance.0.b: 33.43290799881571
  impedance.1.k: 3288.4984472256037
  impedance.2.k: 3288.4984472256037
  impedance.1.b: 32.140933230935545
  impedance.2.b: 32.140933230935545
  impedance.3.k: 7.875812923663498
  impedance.4.k: 7.875812923663498
  impedance.3.set: -0.06795772797021526
  impedance.4.set: -0.06795772797021526
  impedance.5.k: 575.0145708655077
  impedance.6.k: 575.0145708655077
  impedance.7.b: 1.6436113403902783
  impedance.8.b: 1.6436113403902783
  feedback.18.gain: -0.4112283346928365
  feedback.19.gain: 0.4112283346928365
  feedback.20.gain: -0.4112283346928365
  feedback.21.gain: 0.4112283346928365
  feedback.22.gain: 0.6661982598958796
  feedback.23.gain: 0.6661982598958796
  feedback.0.gain: -1.9940033146121559
  feedback.1.gain: 1.9940033146121559
  neurons.wk.sg2.entries.0.2: -2.747522970029395
  neurons.wk.sg3.entries.0.2: -2.747522970029395
  neurons.wk.sg5.entries.0.2: -2.747522970029395
  neurons.wk.sg6.entries.0.2: -2.747522970029395
  neurons.w0.entries.26.2: 1.7380664097240262
  neurons.w0.entries.27.2: 1.7380664097240262
  initial.root.velocity.0: 1.5384828619394133
  corrections.stance_hold.force.1: -26.458557352988464
  feedback.40.gain: 1.9852217296559136
  feedback.42.gain: 1.9852217296559136
  feedback.41.gain: -1.548973752209754
  feedback.43.gain: -1.548973752209754
  neurons.tau.0: 0.02058223637069925
  neurons.tau.1: 0.02058223637069925
  neurons.tau.2: 0.0411644727413985
  neurons.tau.3: 0.0411644727413985
  neurons.tau.4: 0.0411644727413985
  neurons.tau.5: 0.0411644727413985
  neurons.tau.6: 0.02058223637069925
  neurons.tau.7: 0.02058223637069925
  neurons.tau.8: 0.02058223637069925
  neurons.tau.9: 0.02058223637069925
  neurons.tau.10: 0.02058223637069925
  neurons.tau.11: 0.02058223637069925
  neurons.tau.12: 0.02058223637069925
  neurons.tau.13: 0.02058223637069925
  neurons.tau_prime.0: 0.24698683644839095
  neurons.tau_prime.1: 0.24698683644839095
  neurons.tau_prime.2: 0.4939736728967819
  neurons.tau_prime.3: 0.4939736728967819
  neurons.tau_prime.4: 0.4939736728967819
  neurons.tau_prime.5: 0.4939736728967819
  neurons.tau_prime.6: 0.24698683644839095
  neurons.tau_prime.7: 0.24698683644839095
  neurons.tau_prime.8: 0.24698683644839095
  neurons.tau_prime.9: 0.24698683644839095
  neurons.tau_prime.10: 0.24698683644839095
  neurons.tau_prime.11: 0.24698683644839095
  neurons.tau_prime.12: 0.24698683644839095
  neurons.tau_prime.13: 0.24698683644839095
  corrections.forces.0.force: [-790.545381367, 790.545381367]
  neurons.source.u0: "Taga 1991 (the 1991 walker's u0 = 5.5) [overridden here: u0 (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  muscles.source.m03_r_hip_flexor: "Taga 1991 (p_hf = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  muscles.source.m05_l_hip_flexor: "Taga 1991 (p_hf = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  muscles.source.m04_r_hip_extensor: "Taga 1991 (p_he = 85) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  muscles.source.m06_l_hip_extensor: "Taga 1991 (p_he = 85) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  muscles.source.m07_r_knee_flexor: "Taga 1991 (p_kf = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  muscles.source.m09_l_knee_flexor: "Taga 1991 (p_kf = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  muscles.source.m08_r_knee_extensor: "Taga 1991 (p_ke = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  muscles.source.m10_l_knee_extensor: "Taga 1991 (p_ke = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  muscles.source.m11_r_ankle_flexor: "Taga 1991 (re-implementation's p_af = 10, while the foot is on the ground) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  muscles.source.m13_l_ankle_flexor: "Taga 1991 (re-implementation's p_af = 10, while the foot is on the ground) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  muscles.source.m12_r_ankle_extensor: "Taga 1991 (re-implementation's p_ae = 124, while the foot is on the ground) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  muscles.source.m14_l_ankle_extensor: "Taga 1991 (re-implementation's p_ae = 124, while the foot is on the ground) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  muscles.source.m01_rectus_abdominis: "choice (thesis 4.1 names muscles 1-2; gain to be calibrated) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  muscles.source.m02_erector_spinae: "choice (thesis 4.1 names muscles 1-2; gain to be calibrated) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  source.impedance: "choice (MODEL.md: trunk upright always, stance knee and ankle stiffness, swing knee damping); values to be calibrated [overridden here: 0.k, 0.b, 1.k, 2.k, 1.b, 2.b, 3.k, 4.k, 3.set, 4.set, 5.k, 6.k, 7.b, 8.b (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  source.feedback: "Taga 1991 for the leg oscillators (Feed1-Feed12 with a1-a8, MODEL.md: S_i as in 1991); choice for the abdomen and the global-angle rows (MODEL.md: Phi and dPhi/dt at the hip oscillators, the 1995 addition; at the stance leg's hip and at the swing leg's hip flexor) [overridden here: 18.gain, 19.gain, 20.gain, 21.gain, 22.gain, 23.gain, 0.gain, 1.gain, 40.gain, 42.gain, 41.gain, 43.gain (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  neurons.wk.source: "choice (MODEL.md: w^k enable state-specific couplings; swing knee flexor driven by the stance hip extensor in single support); values to be calibrated [overridden here: sg2.entries.0.2, sg3.entries.0.2, sg5.entries.0.2, sg6.entries.0.2 (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  neurons.w0.source: "Taga 1991 (flexor-extensor -2, right-left hips -1, hip to knee and ankle extensors -1; entry [to, from, weight]); abdomen pair: Taga 1991's flexor-extensor -2 (MODEL.md); hips to abdomen: choice (one burst per hip swing gives twice the stride frequency, thesis 4.1) [overridden here: entries.26.2, entries.27.2 (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  initial.source.root: "choice: hip at the height where the right heel touches the ground, moving forward at 0.9 m/s (the 1991 walker's start) [overridden here: velocity.0 (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  corrections.source.stance_hold: "thesis 3.7.2 (a force on the stance foot during swing until t = 1.3 s); magnitude, direction and point: choice [overridden here: force.1 (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  neurons.source.tau: "Taga 1991 (0.05 s hips, 0.025 s knees and ankles); abdomen: choice (the faster pair, thesis 4.1: it oscillates at twice the frequency) [overridden here: 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13 (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  neurons.source.tau_prime: "Taga 1991 (0.6 s hips, 0.3 s knees and ankles); abdomen: choice [overridden here: 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13 (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
  corrections.source.forces: "thesis 3.7.1 (1118 N on the left shank for 65 ms at the start); direction (forward, at the centre of mass): choice [overridden here: 0.force (calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256; start_push_direction 1118 at 135 deg (scan of 24 directions, stage loaded))]"
