# The fourth human-gait structure (the human gait card; params/HISTORY.md "Search 6: a state-phased
# impedance walker with the 1991 oscillators"): Taga 1991's oscillators, feedback and muscles
# mapped onto the 8-segment body (taga1995-uncalibrated.yaml), with the impedance controller's
# rows phased by the global states of thesis 2.6 for each leg: stance (right leg sg1-3),
# pre-swing (sg4), early swing (sg5: the centre of gravity behind the stance foot) and late swing
# (sg6: ahead of it); the left leg's mirrored (stance sg4-6, pre-swing sg1, swing sg2-3).
# Thesis 2.5 (eq. 2.3): T_mi is stiffness and viscosity chosen by the global state; which rows act
# in which state, and about which angle, is our reconstruction (sources/MODEL.md) and is the part
# this file changes: the stance hip holds the pelvis upright, the swing hip carries the thigh
# toward a target angle in space (a swing-leg placement as in SIMBICON, Yin, Loken and van de
# Panne 2007, ACM Trans. Graph. 26(3):105), the knee is free in pre-swing, flexed in early swing
# and extended for heel strike, the swing ankle dorsiflexed for clearance. Every value here is a
# start value (see the sources) of params/archive/calibration/taga1995-human-4.free.yaml (`make calibrate
# CALIBRATION=params/archive/calibration/taga1995-human-4.free.yaml`), which searches them all.
#
# Start-up (thesis 3.7): the 1118 N push and the stance-foot hold are the thesis's aids for its
# walker; this structure starts from the initial posture and speed alone (the push's forward
# component is a searched value, started at 0; the hold is off), see params/HISTORY.md.
extends: taga1995-uncalibrated.yaml

impedance:
  - {source: "choice: the trunk held upright always (MODEL.md); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: abdomen, angle: segment, segment: hat, k: 578.6097390837205, b: 66.56722865064518, set: 1.5707963267948966, damping: constant}
  - {source: "choice: the stance hip holds the pelvis upright while its foot is the stance foot (MODEL.md: which impedance rows act in which state is our reconstruction); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: r_hip, angle: segment, segment: pelvis, k: 3125.84713534158, b: 54.59976191667956, set: 1.5707963267948966, damping: constant, gate: {states: [1, 2, 3]}}
  - {source: "choice: the stance hip holds the pelvis upright while its foot is the stance foot (MODEL.md: which impedance rows act in which state is our reconstruction); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: l_hip, angle: segment, segment: pelvis, k: 3125.84713534158, b: 54.59976191667956, set: 1.5707963267948966, damping: constant, gate: {states: [4, 5, 6]}}
  - {source: "choice: stance-knee stiffness in the stance states (MODEL.md); set slightly flexed; start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: r_knee, angle: joint, k: 481.9515838572028, b: 86.0786983166124, set: -0.004378610474668032, damping: constant, gate: {states: [1, 2, 3]}}
  - {source: "choice: stance-knee stiffness in the stance states (MODEL.md); set slightly flexed; start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: l_knee, angle: joint, k: 481.9515838572028, b: 86.0786983166124, set: -0.004378610474668032, damping: constant, gate: {states: [4, 5, 6]}}
  - {source: "choice: stance-ankle stiffness in the stance states, set at the foot-flat neutral (MODEL.md); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: r_ankle, angle: joint, k: 611.241498001911, b: 9.492393275541415, set: 0.6621, damping: constant, gate: {states: [1, 2, 3]}}
  - {source: "choice: stance-ankle stiffness in the stance states, set at the foot-flat neutral (MODEL.md); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: l_ankle, angle: joint, k: 611.241498001911, b: 9.492393275541415, set: 0.6621, damping: constant, gate: {states: [4, 5, 6]}}
  - {source: "choice: the knee free in pre-swing (damping only), so that it can flex as the thigh comes forward (NORMS.md: 35-40 deg at toe off); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: r_knee, angle: joint, k: 0.0, b: 6.306884861238277, set: 0.0, damping: constant, gate: {states: [4]}}
  - {source: "choice: the knee free in pre-swing (damping only), so that it can flex as the thigh comes forward (NORMS.md: 35-40 deg at toe off); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: l_knee, angle: joint, k: 0.0, b: 6.306884861238277, set: 0.0, damping: constant, gate: {states: [1]}}
  - {source: "choice: pre-swing ankle stiffness, set searched (push-off plantarflexion or not); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: r_ankle, angle: joint, k: 432.14696856039757, b: 10.0, set: 0.8753437540024609, damping: constant, gate: {states: [4]}}
  - {source: "choice: pre-swing ankle stiffness, set searched (push-off plantarflexion or not); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: l_ankle, angle: joint, k: 432.14696856039757, b: 10.0, set: 0.8753437540024609, damping: constant, gate: {states: [1]}}
  - {source: "choice: the hip flexes the thigh toward the swing target from pre-swing on (segment angle of the thigh: a target in space, as the swing-leg placement of SIMBICON, Yin et al. 2007); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: r_hip, angle: segment, segment: r_thigh, k: 117.35927292464311, b: 54.42384767161829, set: 0.5978178496082607, damping: constant, gate: {states: [4]}}
  - {source: "choice: the hip flexes the thigh toward the swing target from pre-swing on (segment angle of the thigh: a target in space, as the swing-leg placement of SIMBICON, Yin et al. 2007); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: l_hip, angle: segment, segment: l_thigh, k: 117.35927292464311, b: 54.42384767161829, set: 0.5978178496082607, damping: constant, gate: {states: [1]}}
  - {source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: r_hip, angle: segment, segment: r_thigh, k: 1119.371844091849, b: 136.65190296855172, set: 0.5978178496082607, damping: constant, gate: {states: [5]}}
  - {source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: l_hip, angle: segment, segment: l_thigh, k: 1119.371844091849, b: 136.65190296855172, set: 0.5978178496082607, damping: constant, gate: {states: [2]}}
  - {source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: r_knee, angle: joint, k: 252.8213740440347, b: 5.382634517163026, set: -1.2988241139130017, damping: constant, gate: {states: [5]}}
  - {source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: l_knee, angle: joint, k: 252.8213740440347, b: 5.382634517163026, set: -1.2988241139130017, damping: constant, gate: {states: [2]}}
  - {source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: r_ankle, angle: joint, k: 145.51491713365706, b: 4.339467043405786, set: 0.17717654495741553, damping: constant, gate: {states: [5]}}
  - {source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: l_ankle, angle: joint, k: 145.51491713365706, b: 4.339467043405786, set: 0.17717654495741553, damping: constant, gate: {states: [2]}}
  - {source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: r_hip, angle: segment, segment: r_thigh, k: 1119.371844091849, b: 136.65190296855172, set: 1.219957255614341, damping: constant, gate: {states: [6]}}
  - {source: "choice: swing-hip stiffness toward a thigh angle in space, one target in early and one in late swing (early: COG behind the stance foot, late: ahead; thesis 2.6's states); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: l_hip, angle: segment, segment: l_thigh, k: 1119.371844091849, b: 136.65190296855172, set: 1.219957255614341, damping: constant, gate: {states: [3]}}
  - {source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: r_knee, angle: joint, k: 252.8213740440347, b: 5.382634517163026, set: -0.01200516481250724, damping: constant, gate: {states: [6]}}
  - {source: "choice: swing-knee stiffness, flexed in early swing and extended for heel strike in late swing (NORMS.md: 60-65 deg peak, ~0 at heel strike); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: l_knee, angle: joint, k: 252.8213740440347, b: 5.382634517163026, set: -0.01200516481250724, damping: constant, gate: {states: [3]}}
  - {source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: r_ankle, angle: joint, k: 145.51491713365706, b: 4.339467043405786, set: 0.6871375013876383, damping: constant, gate: {states: [6]}}
  - {source: "choice: swing-ankle stiffness, dorsiflexed for clearance in early swing and near neutral for heel strike in late swing (NORMS.md); start value: choice, from a survival search (params/HISTORY.md, Search 6)",
     joint: l_ankle, angle: joint, k: 145.51491713365706, b: 4.339467043405786, set: 0.6871375013876383, damping: constant, gate: {states: [3]}}

set:
  source: "choice: the start of params/archive/calibration/taga1995-human-4.free.yaml, taken from a survival search on this structure (params/HISTORY.md, Search 6: CMA-ES, 14 candidates, 25 generations of 8 s runs scored by survival and a 1.2 m/s speed, from every impedance row a hand-set start, the muscles at 0.2 x Taga 1991): the muscle gains there were Taga 1991's (p_hf 15, p_he 85, p_kf 15, p_ke 15, the re-implementation's p_af 10, p_ae 124; the abdomen's 20: choice) times a searched common factor (0.039) and per-group factors; u0 and the start speed searched; the ground stiffer than Taga 1991's (100 kN/m per contact point: body weight on one point sinks 6 mm, where 10 kN/m lets it sink 6 cm); no start-up push and no stance hold (thesis 3.7's aids, see the header)"
  muscles.m01_rectus_abdominis.terms.0.gain: 0.7794232640443828
  muscles.m02_erector_spinae.terms.0.gain: 0.7794232640443828
  muscles.m03_r_hip_flexor.terms.0.gain: 4.322156307572847
  muscles.m05_l_hip_flexor.terms.0.gain: 4.322156307572847
  muscles.m04_r_hip_extensor.terms.0.gain: 3.706083073001261
  muscles.m06_l_hip_extensor.terms.0.gain: 3.706083073001261
  muscles.m07_r_knee_flexor.terms.0.gain: 0.5845674480332871
  muscles.m09_l_knee_flexor.terms.0.gain: 0.5845674480332871
  muscles.m08_r_knee_extensor.terms.0.gain: 0.5845674480332871
  muscles.m10_l_knee_extensor.terms.0.gain: 0.5845674480332871
  muscles.m11_r_ankle_flexor.terms.0.gain: 0.3897116320221914
  muscles.m13_l_ankle_flexor.terms.0.gain: 0.3897116320221914
  muscles.m12_r_ankle_extensor.terms.0.gain: 2.9047283217789035
  muscles.m14_l_ankle_extensor.terms.0.gain: 2.9047283217789035
  neurons.u0: 4.720951660811643
  initial.root.velocity.0: 1.0309615850803497
  world.ground.k: 100000.0
  world.ground.b: 2000.0
  corrections.forces.0.force: [0.0, 0.0]
  corrections.stance_hold.enabled: false
