# Calibrated by `make calibrate` (params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15,
# objective 5.2979). Regenerate with: make calibrate; every value below is calibrated.
extends: taga1995-human-5-base.yaml
set:
  source: "calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15"
  impedance.0.k: 509.7490587325127
  impedance.0.b: 373.8814742254723
  impedance.1.k: 1371.249597789232
  impedance.2.k: 1371.249597789232
  impedance.1.b: 81.15948249011723
  impedance.2.b: 81.15948249011723
  impedance.1.set: 1.7012474998665474
  impedance.2.set: 1.7012474998665474
  impedance.3.k: 425.005431138851
  impedance.4.k: 425.005431138851
  impedance.3.b: 222.5780282297608
  impedance.4.b: 222.5780282297608
  impedance.3.set: -0.16107146922769455
  impedance.4.set: -0.16107146922769455
  impedance.5.k: 719.5518652776545
  impedance.6.k: 719.5518652776545
  impedance.5.b: 5.518801669541805
  impedance.6.b: 5.518801669541805
  impedance.7.b: 4.291338546847118
  impedance.8.b: 4.291338546847118
  impedance.9.k: 164.2786198121888
  impedance.10.k: 164.2786198121888
  impedance.9.b: 3.3667098938202975
  impedance.10.b: 3.3667098938202975
  impedance.9.set: 0.7981520082555695
  impedance.10.set: 0.7981520082555695
  impedance.11.k: 40.18319169060008
  impedance.12.k: 40.18319169060008
  impedance.11.b: 24.582960519713666
  impedance.12.b: 24.582960519713666
  impedance.11.set: 0.752790775458008
  impedance.12.set: 0.752790775458008
  impedance.13.set: 0.752790775458008
  impedance.14.set: 0.752790775458008
  impedance.13.k: 114.27357861369403
  impedance.14.k: 114.27357861369403
  impedance.19.k: 114.27357861369403
  impedance.20.k: 114.27357861369403
  impedance.13.b: 24.7228809795045
  impedance.14.b: 24.7228809795045
  impedance.19.b: 24.7228809795045
  impedance.20.b: 24.7228809795045
  impedance.19.set: 1.2715980552208361
  impedance.20.set: 1.2715980552208361
  impedance.15.k: 144.4143540436193
  impedance.16.k: 144.4143540436193
  impedance.21.k: 144.4143540436193
  impedance.22.k: 144.4143540436193
  impedance.15.b: 9.465612715311407
  impedance.16.b: 9.465612715311407
  impedance.21.b: 9.465612715311407
  impedance.22.b: 9.465612715311407
  impedance.15.set: -1.096834080526531
  impedance.16.set: -1.096834080526531
  impedance.21.set: -0.1795204576456636
  impedance.22.set: -0.1795204576456636
  impedance.17.k: 42.73559792756239
  impedance.18.k: 42.73559792756239
  impedance.23.k: 42.73559792756239
  impedance.24.k: 42.73559792756239
  impedance.17.b: 9.086906823152505
  impedance.18.b: 9.086906823152505
  impedance.23.b: 9.086906823152505
  impedance.24.b: 9.086906823152505
  impedance.17.set: 0.29647194187178083
  impedance.18.set: 0.29647194187178083
  impedance.23.set: 0.693088365835694
  impedance.24.set: 0.693088365835694
  muscles.m03_r_hip_flexor.terms.0.gain: 4.62865029844539
  muscles.m05_l_hip_flexor.terms.0.gain: 4.62865029844539
  muscles.m04_r_hip_extensor.terms.0.gain: 5.101207694805864
  muscles.m06_l_hip_extensor.terms.0.gain: 5.101207694805864
  muscles.m07_r_knee_flexor.terms.0.gain: 1.5033102267731135
  muscles.m09_l_knee_flexor.terms.0.gain: 1.5033102267731135
  muscles.m08_r_knee_extensor.terms.0.gain: 1.3577603447106459
  muscles.m10_l_knee_extensor.terms.0.gain: 1.3577603447106459
  muscles.m11_r_ankle_flexor.terms.0.gain: 0.7120923579071865
  muscles.m13_l_ankle_flexor.terms.0.gain: 0.7120923579071865
  muscles.m12_r_ankle_extensor.terms.0.gain: 1.7664594170290377
  muscles.m14_l_ankle_extensor.terms.0.gain: 1.7664594170290377
  muscles.m01_rectus_abdominis.terms.0.gain: 0.37085567184967644
  muscles.m02_erector_spinae.terms.0.gain: 0.7322427419032272
  muscles.m15_r_rectus_femoris.terms.0.gain_per_state.0: 10.042421954857288
  muscles.m15_r_rectus_femoris.terms.0.gain_per_state.1: 10.042421954857288
  muscles.m15_r_rectus_femoris.terms.0.gain_per_state.2: 10.042421954857288
  muscles.m16_l_rectus_femoris.terms.0.gain_per_state.3: 10.042421954857288
  muscles.m16_l_rectus_femoris.terms.0.gain_per_state.4: 10.042421954857288
  muscles.m16_l_rectus_femoris.terms.0.gain_per_state.5: 10.042421954857288
  muscles.m15_r_rectus_femoris.terms.0.gain_per_state.3: 5.461965898048331
  muscles.m16_l_rectus_femoris.terms.0.gain_per_state.0: 5.461965898048331
  muscles.m15_r_rectus_femoris.terms.0.gain_per_state.4: 6.30025512721698
  muscles.m15_r_rectus_femoris.terms.0.gain_per_state.5: 6.30025512721698
  muscles.m16_l_rectus_femoris.terms.0.gain_per_state.1: 6.30025512721698
  muscles.m16_l_rectus_femoris.terms.0.gain_per_state.2: 6.30025512721698
  muscles.m17_r_hamstrings.terms.0.gain_per_state.0: 32.43431703687649
  muscles.m17_r_hamstrings.terms.0.gain_per_state.1: 32.43431703687649
  muscles.m17_r_hamstrings.terms.0.gain_per_state.2: 32.43431703687649
  muscles.m18_l_hamstrings.terms.0.gain_per_state.3: 32.43431703687649
  muscles.m18_l_hamstrings.terms.0.gain_per_state.4: 32.43431703687649
  muscles.m18_l_hamstrings.terms.0.gain_per_state.5: 32.43431703687649
  muscles.m17_r_hamstrings.terms.0.gain_per_state.3: 10.717291750015068
  muscles.m18_l_hamstrings.terms.0.gain_per_state.0: 10.717291750015068
  muscles.m17_r_hamstrings.terms.0.gain_per_state.4: 1.2397787664425344
  muscles.m17_r_hamstrings.terms.0.gain_per_state.5: 1.2397787664425344
  muscles.m18_l_hamstrings.terms.0.gain_per_state.1: 1.2397787664425344
  muscles.m18_l_hamstrings.terms.0.gain_per_state.2: 1.2397787664425344
  muscles.m19_r_gastrocnemius.terms.0.gain_per_state.0: 11.488018242993487
  muscles.m19_r_gastrocnemius.terms.0.gain_per_state.1: 11.488018242993487
  muscles.m19_r_gastrocnemius.terms.0.gain_per_state.2: 11.488018242993487
  muscles.m20_l_gastrocnemius.terms.0.gain_per_state.3: 11.488018242993487
  muscles.m20_l_gastrocnemius.terms.0.gain_per_state.4: 11.488018242993487
  muscles.m20_l_gastrocnemius.terms.0.gain_per_state.5: 11.488018242993487
  muscles.m19_r_gastrocnemius.terms.0.gain_per_state.3: 33.027691211507396
  muscles.m20_l_gastrocnemius.terms.0.gain_per_state.0: 33.027691211507396
  muscles.m19_r_gastrocnemius.terms.0.gain_per_state.4: 0.051660926878899636
  muscles.m19_r_gastrocnemius.terms.0.gain_per_state.5: 0.051660926878899636
  muscles.m20_l_gastrocnemius.terms.0.gain_per_state.1: 0.051660926878899636
  muscles.m20_l_gastrocnemius.terms.0.gain_per_state.2: 0.051660926878899636
  neurons.u0: 3.1892567941855274
  feedback.18.gain: 0.011763076691028829
  feedback.19.gain: -0.011763076691028829
  feedback.20.gain: 0.011763076691028829
  feedback.21.gain: -0.011763076691028829
  feedback.22.gain: 0.28749516903188477
  feedback.23.gain: 0.28749516903188477
  feedback.40.gain: -0.9506892422849016
  feedback.42.gain: -0.9506892422849016
  feedback.41.gain: 0.36483820317294846
  feedback.43.gain: 0.36483820317294846
  initial.root.velocity.0: 1.7235816382364273
  corrections.forces.0.force.0: 266.91178236106475
  world.ground.k: 53183.823695959254
  world.ground.b: 1198.6668864718133
  impedance.0.source: "choice: the trunk held upright always (MODEL.md); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.1.source: "choice: the stance hip holds the pelvis at an anterior tilt while its foot is the stance foot (MODEL.md: which impedance rows act in which state, and about which angle, is our reconstruction; the tilt: human walking keeps the pelvis about 10 deg forward, params/HISTORY.md Search 7); k, b: calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100; set: choice, 1.70 rad (7.4 deg forward), from single probes (params/HISTORY.md, Search 7) [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.2.source: "choice: the stance hip holds the pelvis at an anterior tilt while its foot is the stance foot (MODEL.md: which impedance rows act in which state, and about which angle, is our reconstruction; the tilt: human walking keeps the pelvis about 10 deg forward, params/HISTORY.md Search 7); k, b: calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100; set: choice, 1.70 rad (7.4 deg forward), from single probes (params/HISTORY.md, Search 7) [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.3.source: "choice: stance-knee stiffness in the stance states (MODEL.md); set slightly flexed; start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.4.source: "choice: stance-knee stiffness in the stance states (MODEL.md); set slightly flexed; start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.5.source: "choice: stance-ankle stiffness in the stance states, set at the foot-flat neutral (MODEL.md); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.6.source: "choice: stance-ankle stiffness in the stance states, set at the foot-flat neutral (MODEL.md); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.7.source: "choice: the knee free in pre-swing (damping only), so that it can flex as the thigh comes forward (NORMS.md: 35-40 deg at toe off); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: b (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: b (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.8.source: "choice: the knee free in pre-swing (damping only), so that it can flex as the thigh comes forward (NORMS.md: 35-40 deg at toe off); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: b (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: b (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.9.source: "choice: pre-swing ankle stiffness, set searched (push-off plantarflexion or not); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.10.source: "choice: pre-swing ankle stiffness, set searched (push-off plantarflexion or not); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.11.source: "choice: the hip flexes the thigh toward the swing target from pre-swing on (segment angle of the thigh: a target in space, as the swing-leg placement of SIMBICON, Yin et al. 2007); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.12.source: "choice: the hip flexes the thigh toward the swing target from pre-swing on (segment angle of the thigh: a target in space, as the swing-leg placement of SIMBICON, Yin et al. 2007); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.13.source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: set, k, b (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: set, k, b (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.14.source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: set, k, b (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: set, k, b (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.19.source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.20.source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.15.source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.16.source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.21.source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.22.source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.17.source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.18.source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.23.source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  impedance.24.source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k, b, set (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m03_r_hip_flexor: "Taga 1991 (p_hf = 15) [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m05_l_hip_flexor: "Taga 1991 (p_hf = 15) [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m04_r_hip_extensor: "Taga 1991 (p_he = 85) [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m06_l_hip_extensor: "Taga 1991 (p_he = 85) [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m07_r_knee_flexor: "Taga 1991 (p_kf = 15) [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m09_l_knee_flexor: "Taga 1991 (p_kf = 15) [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m08_r_knee_extensor: "Taga 1991 (p_ke = 15) [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m10_l_knee_extensor: "Taga 1991 (p_ke = 15) [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m11_r_ankle_flexor: "Taga 1991 (re-implementation's p_af = 10, while the foot is on the ground) [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m13_l_ankle_flexor: "Taga 1991 (re-implementation's p_af = 10, while the foot is on the ground) [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m12_r_ankle_extensor: "Taga 1991 (re-implementation's p_ae = 124, while the foot is on the ground) [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m14_l_ankle_extensor: "Taga 1991 (re-implementation's p_ae = 124, while the foot is on the ground) [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m01_rectus_abdominis: "choice (thesis 4.1 names muscles 1-2; gain to be calibrated) [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m02_erector_spinae: "choice (thesis 4.1 names muscles 1-2; gain to be calibrated) [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m15_r_rectus_femoris: "choice (MODEL.md: two-joint, hip flexor and knee extensor, gated by the states; gains to be calibrated) [overridden here: terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2, terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5 (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2, terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5 (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m16_l_rectus_femoris: "choice (MODEL.md: two-joint, hip flexor and knee extensor, gated by the states; gains to be calibrated) [overridden here: terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5, terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2 (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5, terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2 (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m17_r_hamstrings: "choice (MODEL.md: two-joint, hip extensor and knee flexor; gains to be calibrated) [overridden here: terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2, terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5 (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2, terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5 (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m18_l_hamstrings: "choice (MODEL.md: two-joint, hip extensor and knee flexor; gains to be calibrated) [overridden here: terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5, terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2 (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5, terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2 (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m19_r_gastrocnemius: "choice (MODEL.md: two-joint, knee flexor and ankle plantarflexor; gains to be calibrated) [overridden here: terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2, terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5 (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2, terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5 (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  muscles.source.m20_l_gastrocnemius: "choice (MODEL.md: two-joint, knee flexor and ankle plantarflexor; gains to be calibrated) [overridden here: terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5, terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2 (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5, terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2 (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  neurons.source.u0: "Taga 1991 (the 1991 walker's u0 = 5.5) [overridden here: u0 (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: u0 (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  source.feedback: "Taga 1991 for the leg oscillators (Feed1-Feed12 with a1-a8, MODEL.md: S_i as in 1991); choice for the abdomen and the global-angle rows (MODEL.md: Phi and dPhi/dt at the hip oscillators, the 1995 addition; at the stance leg's hip and at the swing leg's hip flexor) [overridden here: 18.gain, 19.gain, 20.gain, 21.gain, 22.gain, 23.gain, 40.gain, 42.gain, 41.gain, 43.gain (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: 18.gain, 19.gain, 20.gain, 21.gain, 22.gain, 23.gain, 40.gain, 42.gain, 41.gain, 43.gain (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  initial.source.root: "choice: hip at the height where the right heel touches the ground, moving forward at 0.9 m/s (the 1991 walker's start) [overridden here: velocity.0 (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: velocity.0 (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  corrections.source.forces: "thesis 3.7.1 (1118 N on the left shank for 65 ms at the start); direction (forward, at the centre of mass): choice [overridden here: 0.force.0 (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: 0.force.0 (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  world.ground.source.k: "Taga 1991 (kg, per contact point) [overridden here: k (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: k (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
  world.ground.source.b: "Taga 1991 (bg, per contact point) [overridden here: b (calibrated: params/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)] [overridden here: b (calibrated: params/calibration/taga1995-human-5.free.yaml, seed 1, generation 15)]"
