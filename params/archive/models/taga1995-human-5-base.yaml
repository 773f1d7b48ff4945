# The start of the seventh human-gait search (to mend the last two failures of the shipped
# walker; params/HISTORY.md, "Search 7"): the structure of taga1995-human-4-base.yaml (Taga 1991's
# oscillators, feedback and muscles, the impedance rows phased by the global states) with every
# value of generation 100 of params/archive/calibration/taga1995-human-4.free.yaml (seed 1), i.e. the
# walker shipped as taga1995.yaml on 2026-12-15, copied here so that this file does not change
# when taga1995.yaml is rewritten; and one change of *about which angle* an impedance row acts:
# the stance hip holds the pelvis at an anterior tilt (impedance rows 1 and 2, `set`) instead of
# upright. Human walking keeps the pelvis tilted forward by about 10 deg (Perry and Burnfield,
# Gait Analysis, 2nd ed. 2010, ch. 10; Winter 2009), and NORMS.md's hip angle, like the card's,
# is the thigh's angle from the pelvis: with the pelvis upright, generation 100's thigh reaches
# 27 deg of extension from the pelvis in late stance (NORMS.md: 10-15) and rests 15 % of the
# cycle on the hip's 20 deg passive limit. The tilt's start value, 1.70 rad (7.4 deg forward;
# segment angles from the forward horizontal, clockwise, top to bottom: above pi/2 the pelvis's
# top, the lumbar joint, is ahead of the hips), is a choice from single probes (20 s runs: 1.65
# gives a hip passive share of 0.12, 1.70 0.03, 1.75 0); the search moves it. The trunk (HAT) is
# still held upright by the abdomen's row, so the abdomen joint takes the tilt.
# Search it: .venv/bin/python -m pipeline.taga.calibration.calibrate params/archive/calibration/taga1995-human-5.free.yaml
extends: taga1995-human-4-base.yaml
set:
  source: "calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100"
  impedance.0.k: 417.41522326189727
  impedance.0.b: 324.9348271128842
  impedance.1.k: 1462.313806278502
  impedance.2.k: 1462.313806278502
  impedance.1.b: 76.66801018545954
  impedance.2.b: 76.66801018545954
  impedance.3.k: 348.9840893590543
  impedance.4.k: 348.9840893590543
  impedance.3.b: 257.70984105314085
  impedance.4.b: 257.70984105314085
  impedance.3.set: -0.15062895959511502
  impedance.4.set: -0.15062895959511502
  impedance.5.k: 657.6881726192382
  impedance.6.k: 657.6881726192382
  impedance.5.b: 6.988304855089609
  impedance.6.b: 6.988304855089609
  impedance.7.b: 4.830419530478801
  impedance.8.b: 4.830419530478801
  impedance.9.k: 207.5623096677633
  impedance.10.k: 207.5623096677633
  impedance.9.b: 3.0730429619129933
  impedance.10.b: 3.0730429619129933
  impedance.9.set: 0.7793044524973944
  impedance.10.set: 0.7793044524973944
  impedance.11.k: 37.305798001505764
  impedance.12.k: 37.305798001505764
  impedance.11.b: 20.780463518848325
  impedance.12.b: 20.780463518848325
  impedance.11.set: 0.7676918728440185
  impedance.12.set: 0.7676918728440185
  impedance.13.set: 0.7676918728440185
  impedance.14.set: 0.7676918728440185
  impedance.13.k: 143.29626414202903
  impedance.14.k: 143.29626414202903
  impedance.19.k: 143.29626414202903
  impedance.20.k: 143.29626414202903
  impedance.13.b: 17.49677415788573
  impedance.14.b: 17.49677415788573
  impedance.19.b: 17.49677415788573
  impedance.20.b: 17.49677415788573
  impedance.19.set: 1.2601422621032448
  impedance.20.set: 1.2601422621032448
  impedance.15.k: 184.25842618476455
  impedance.16.k: 184.25842618476455
  impedance.21.k: 184.25842618476455
  impedance.22.k: 184.25842618476455
  impedance.15.b: 10.165181021341047
  impedance.16.b: 10.165181021341047
  impedance.21.b: 10.165181021341047
  impedance.22.b: 10.165181021341047
  impedance.15.set: -1.1247092949350033
  impedance.16.set: -1.1247092949350033
  impedance.21.set: -0.18034511566784617
  impedance.22.set: -0.18034511566784617
  impedance.17.k: 52.935791321999986
  impedance.18.k: 52.935791321999986
  impedance.23.k: 52.935791321999986
  impedance.24.k: 52.935791321999986
  impedance.17.b: 11.299667440103573
  impedance.18.b: 11.299667440103573
  impedance.23.b: 11.299667440103573
  impedance.24.b: 11.299667440103573
  impedance.17.set: 0.2780271983906666
  impedance.18.set: 0.2780271983906666
  impedance.23.set: 0.687300874574142
  impedance.24.set: 0.687300874574142
  muscles.m03_r_hip_flexor.terms.0.gain: 4.524751408256828
  muscles.m05_l_hip_flexor.terms.0.gain: 4.524751408256828
  muscles.m04_r_hip_extensor.terms.0.gain: 4.887256874210896
  muscles.m06_l_hip_extensor.terms.0.gain: 4.887256874210896
  muscles.m07_r_knee_flexor.terms.0.gain: 1.1518047965697213
  muscles.m09_l_knee_flexor.terms.0.gain: 1.1518047965697213
  muscles.m08_r_knee_extensor.terms.0.gain: 1.8171094522263864
  muscles.m10_l_knee_extensor.terms.0.gain: 1.8171094522263864
  muscles.m11_r_ankle_flexor.terms.0.gain: 0.6056070020877644
  muscles.m13_l_ankle_flexor.terms.0.gain: 0.6056070020877644
  muscles.m12_r_ankle_extensor.terms.0.gain: 2.2074293155238873
  muscles.m14_l_ankle_extensor.terms.0.gain: 2.2074293155238873
  muscles.m01_rectus_abdominis.terms.0.gain: 0.3892322624395444
  muscles.m02_erector_spinae.terms.0.gain: 0.7180830239550577
  muscles.m15_r_rectus_femoris.terms.0.gain_per_state.0: 9.61071561077585
  muscles.m15_r_rectus_femoris.terms.0.gain_per_state.1: 9.61071561077585
  muscles.m15_r_rectus_femoris.terms.0.gain_per_state.2: 9.61071561077585
  muscles.m16_l_rectus_femoris.terms.0.gain_per_state.3: 9.61071561077585
  muscles.m16_l_rectus_femoris.terms.0.gain_per_state.4: 9.61071561077585
  muscles.m16_l_rectus_femoris.terms.0.gain_per_state.5: 9.61071561077585
  muscles.m15_r_rectus_femoris.terms.0.gain_per_state.3: 8.758231235686772
  muscles.m16_l_rectus_femoris.terms.0.gain_per_state.0: 8.758231235686772
  muscles.m15_r_rectus_femoris.terms.0.gain_per_state.4: 3.0733433367992364
  muscles.m15_r_rectus_femoris.terms.0.gain_per_state.5: 3.0733433367992364
  muscles.m16_l_rectus_femoris.terms.0.gain_per_state.1: 3.0733433367992364
  muscles.m16_l_rectus_femoris.terms.0.gain_per_state.2: 3.0733433367992364
  muscles.m17_r_hamstrings.terms.0.gain_per_state.0: 31.104669424920452
  muscles.m17_r_hamstrings.terms.0.gain_per_state.1: 31.104669424920452
  muscles.m17_r_hamstrings.terms.0.gain_per_state.2: 31.104669424920452
  muscles.m18_l_hamstrings.terms.0.gain_per_state.3: 31.104669424920452
  muscles.m18_l_hamstrings.terms.0.gain_per_state.4: 31.104669424920452
  muscles.m18_l_hamstrings.terms.0.gain_per_state.5: 31.104669424920452
  muscles.m17_r_hamstrings.terms.0.gain_per_state.3: 8.870650876078418
  muscles.m18_l_hamstrings.terms.0.gain_per_state.0: 8.870650876078418
  muscles.m17_r_hamstrings.terms.0.gain_per_state.4: 2.9432060840942356
  muscles.m17_r_hamstrings.terms.0.gain_per_state.5: 2.9432060840942356
  muscles.m18_l_hamstrings.terms.0.gain_per_state.1: 2.9432060840942356
  muscles.m18_l_hamstrings.terms.0.gain_per_state.2: 2.9432060840942356
  muscles.m19_r_gastrocnemius.terms.0.gain_per_state.0: 8.314903860216361
  muscles.m19_r_gastrocnemius.terms.0.gain_per_state.1: 8.314903860216361
  muscles.m19_r_gastrocnemius.terms.0.gain_per_state.2: 8.314903860216361
  muscles.m20_l_gastrocnemius.terms.0.gain_per_state.3: 8.314903860216361
  muscles.m20_l_gastrocnemius.terms.0.gain_per_state.4: 8.314903860216361
  muscles.m20_l_gastrocnemius.terms.0.gain_per_state.5: 8.314903860216361
  muscles.m19_r_gastrocnemius.terms.0.gain_per_state.3: 23.994839705566417
  muscles.m20_l_gastrocnemius.terms.0.gain_per_state.0: 23.994839705566417
  muscles.m19_r_gastrocnemius.terms.0.gain_per_state.4: 0.26060693926330175
  muscles.m19_r_gastrocnemius.terms.0.gain_per_state.5: 0.26060693926330175
  muscles.m20_l_gastrocnemius.terms.0.gain_per_state.1: 0.26060693926330175
  muscles.m20_l_gastrocnemius.terms.0.gain_per_state.2: 0.26060693926330175
  neurons.u0: 3.406059671777814
  feedback.18.gain: -0.1356044080992076
  feedback.19.gain: 0.1356044080992076
  feedback.20.gain: -0.1356044080992076
  feedback.21.gain: 0.1356044080992076
  feedback.22.gain: 0.4108218468117051
  feedback.23.gain: 0.4108218468117051
  feedback.40.gain: -0.5963024204971448
  feedback.42.gain: -0.5963024204971448
  feedback.41.gain: 0.2192921982963032
  feedback.43.gain: 0.2192921982963032
  initial.root.velocity.0: 1.7152148953866364
  corrections.forces.0.force.0: 205.58356486855791
  world.ground.k: 53363.90579183457
  world.ground.b: 1090.2979753334423
  impedance.0.source: "choice: the trunk held upright always (MODEL.md); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.1.source: "choice: the stance hip holds the pelvis at an anterior tilt while its foot is the stance foot (MODEL.md: which impedance rows act in which state, and about which angle, is our reconstruction; the tilt: human walking keeps the pelvis about 10 deg forward, params/HISTORY.md Search 7); k, b: calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100; set: choice, 1.70 rad (7.4 deg forward), from single probes (params/HISTORY.md, Search 7)"
  impedance.2.source: "choice: the stance hip holds the pelvis at an anterior tilt while its foot is the stance foot (MODEL.md: which impedance rows act in which state, and about which angle, is our reconstruction; the tilt: human walking keeps the pelvis about 10 deg forward, params/HISTORY.md Search 7); k, b: calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100; set: choice, 1.70 rad (7.4 deg forward), from single probes (params/HISTORY.md, Search 7)"
  impedance.3.source: "choice: stance-knee stiffness in the stance states (MODEL.md); set slightly flexed; start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.4.source: "choice: stance-knee stiffness in the stance states (MODEL.md); set slightly flexed; start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.5.source: "choice: stance-ankle stiffness in the stance states, set at the foot-flat neutral (MODEL.md); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.6.source: "choice: stance-ankle stiffness in the stance states, set at the foot-flat neutral (MODEL.md); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.7.source: "choice: the knee free in pre-swing (damping only), so that it can flex as the thigh comes forward (NORMS.md: 35-40 deg at toe off); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.8.source: "choice: the knee free in pre-swing (damping only), so that it can flex as the thigh comes forward (NORMS.md: 35-40 deg at toe off); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.9.source: "choice: pre-swing ankle stiffness, set searched (push-off plantarflexion or not); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.10.source: "choice: pre-swing ankle stiffness, set searched (push-off plantarflexion or not); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.11.source: "choice: the hip flexes the thigh toward the swing target from pre-swing on (segment angle of the thigh: a target in space, as the swing-leg placement of SIMBICON, Yin et al. 2007); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.12.source: "choice: the hip flexes the thigh toward the swing target from pre-swing on (segment angle of the thigh: a target in space, as the swing-leg placement of SIMBICON, Yin et al. 2007); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.13.source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: set, k, b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.14.source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: set, k, b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.19.source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.20.source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.15.source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.16.source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.21.source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.22.source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.17.source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.18.source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.23.source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.24.source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/HISTORY.md, Search 6) [overridden here: k, b, set (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m03_r_hip_flexor: "Taga 1991 (p_hf = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m05_l_hip_flexor: "Taga 1991 (p_hf = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m04_r_hip_extensor: "Taga 1991 (p_he = 85) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m06_l_hip_extensor: "Taga 1991 (p_he = 85) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m07_r_knee_flexor: "Taga 1991 (p_kf = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m09_l_knee_flexor: "Taga 1991 (p_kf = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m08_r_knee_extensor: "Taga 1991 (p_ke = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m10_l_knee_extensor: "Taga 1991 (p_ke = 15) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m11_r_ankle_flexor: "Taga 1991 (re-implementation's p_af = 10, while the foot is on the ground) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m13_l_ankle_flexor: "Taga 1991 (re-implementation's p_af = 10, while the foot is on the ground) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m12_r_ankle_extensor: "Taga 1991 (re-implementation's p_ae = 124, while the foot is on the ground) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m14_l_ankle_extensor: "Taga 1991 (re-implementation's p_ae = 124, while the foot is on the ground) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m01_rectus_abdominis: "choice (thesis 4.1 names muscles 1-2; gain to be calibrated) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m02_erector_spinae: "choice (thesis 4.1 names muscles 1-2; gain to be calibrated) [overridden here: terms.0.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m15_r_rectus_femoris: "choice (MODEL.md: two-joint, hip flexor and knee extensor, gated by the states; gains to be calibrated) [overridden here: terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2, terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m16_l_rectus_femoris: "choice (MODEL.md: two-joint, hip flexor and knee extensor, gated by the states; gains to be calibrated) [overridden here: terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5, terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m17_r_hamstrings: "choice (MODEL.md: two-joint, hip extensor and knee flexor; gains to be calibrated) [overridden here: terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2, terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m18_l_hamstrings: "choice (MODEL.md: two-joint, hip extensor and knee flexor; gains to be calibrated) [overridden here: terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5, terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m19_r_gastrocnemius: "choice (MODEL.md: two-joint, knee flexor and ankle plantarflexor; gains to be calibrated) [overridden here: terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2, terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  muscles.source.m20_l_gastrocnemius: "choice (MODEL.md: two-joint, knee flexor and ankle plantarflexor; gains to be calibrated) [overridden here: terms.0.gain_per_state.3, terms.0.gain_per_state.4, terms.0.gain_per_state.5, terms.0.gain_per_state.0, terms.0.gain_per_state.1, terms.0.gain_per_state.2 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  neurons.source.u0: "Taga 1991 (the 1991 walker's u0 = 5.5) [overridden here: u0 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  source.feedback: "Taga 1991 for the leg oscillators (Feed1-Feed12 with a1-a8, MODEL.md: S_i as in 1991); choice for the abdomen and the global-angle rows (MODEL.md: Phi and dPhi/dt at the hip oscillators, the 1995 addition; at the stance leg's hip and at the swing leg's hip flexor) [overridden here: 18.gain, 19.gain, 20.gain, 21.gain, 22.gain, 23.gain, 40.gain, 42.gain, 41.gain, 43.gain (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  initial.source.root: "choice: hip at the height where the right heel touches the ground, moving forward at 0.9 m/s (the 1991 walker's start) [overridden here: velocity.0 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  corrections.source.forces: "thesis 3.7.1 (1118 N on the left shank for 65 ms at the start); direction (forward, at the centre of mass): choice [overridden here: 0.force.0 (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  world.ground.source.k: "Taga 1991 (kg, per contact point) [overridden here: k (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  world.ground.source.b: "Taga 1991 (bg, per contact point) [overridden here: b (calibrated: params/archive/calibration/taga1995-human-4.free.yaml, seed 1, generation 100)]"
  impedance.1.set: 1.70
  impedance.2.set: 1.70
