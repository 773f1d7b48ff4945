# The first calibrated 1995 walker (taga1995-first.yaml, shipped until 2026-12-15) with the structural changes that the human gait card
# allows in the parts of MODEL.md that are our reconstruction, as the starting point of the
# human-gait search (params/archive/calibration/taga1995-human.free.yaml, make calibrate).
# Every value this file sets names its reason; the searched values are set by the candidate
# files taga1995-human-*.yaml that extend this one.
#
# 1. Ground: Taga 1991's kg = 10 kN/m per contact point lets one loaded point sink
#    633 N / 10 kN/m = 6.3 cm (the shipped gait's toe goes 6.7 cm into the plane). A stiffer,
#    better damped contact (a starting value; the search moves it) keeps body weight on one
#    point to 6 mm.
# 2. Impedance: a swing-ankle row (the dorsiflexors hold the swing foot near neutral, NORMS.md:
#    ankle ~0 through mid and late swing) where the 1995 structure left the swing foot to its
#    passive limit, so that the foot can land heel first. The list replaces the shipped one
#    (a list is replaced whole by `extends:`): rows 0-8 keep taga1995-first.yaml's values.
extends: taga1995-first.yaml

world:
  ground:
    source: {model: "thesis 3.4.2 (temporary ODE contact joints at heel and toe)",
             k: "choice: body weight on one contact point sinks 6 mm (Taga 1991's 10 kN/m: 6.3 cm); the search's starting value",
             b: "choice: damping ratio ~0.4 for the body on one contact point at k = 100 kN/m; the search's starting value",
             mu: "choice"}
    model: ode_contact
    k: 100000.0
    b: 2000.0
    mu: 1.0

impedance:
  - {source: "calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256 (k, b; taga1995.yaml); row: choice (MODEL.md: trunk upright always)",
     joint: abdomen, angle: segment, segment: hat, k: 1011.9752185074917, b: 33.43290799881571, set: 1.5707963267948966, damping: constant}
  - {source: "calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256 (k, b; taga1995.yaml); row: choice (stance hip holds the pelvis upright)",
     joint: r_hip, angle: segment, segment: pelvis, k: 3288.4984472256037, b: 32.140933230935545, set: 1.5707963267948966, damping: constant, gate: {states: [1, 2, 3, 4]}}
  - {source: "calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256 (k, b; taga1995.yaml); row: choice (stance hip holds the pelvis upright)",
     joint: l_hip, angle: segment, segment: pelvis, k: 3288.4984472256037, b: 32.140933230935545, set: 1.5707963267948966, damping: constant, gate: {states: [4, 5, 6, 1]}}
  - {source: "calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256 (k, set; taga1995.yaml); b and row: choice (MODEL.md: stance knee stiffness)",
     joint: r_knee, angle: joint, k: 7.875812923663498, b: 10.0, set: -0.06795772797021526, damping: constant, gate: {states: [1, 2, 3]}}
  - {source: "calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256 (k, set; taga1995.yaml); b and row: choice (MODEL.md: stance knee stiffness)",
     joint: l_knee, angle: joint, k: 7.875812923663498, b: 10.0, set: -0.06795772797021526, damping: constant, gate: {states: [4, 5, 6]}}
  - {source: "calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256 (k; taga1995.yaml); b, set and row: choice (MODEL.md: stance ankle stiffness, set at the foot-flat neutral)",
     joint: r_ankle, angle: joint, k: 575.0145708655077, b: 5.0, set: 0.6621, damping: constant, gate: {states: [1, 2, 3, 4]}}
  - {source: "calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256 (k; taga1995.yaml); b, set and row: choice (MODEL.md: stance ankle stiffness, set at the foot-flat neutral)",
     joint: l_ankle, angle: joint, k: 575.0145708655077, b: 5.0, set: 0.6621, damping: constant, gate: {states: [4, 5, 6, 1]}}
  - {source: "calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256 (b; taga1995.yaml); row: choice (MODEL.md: swing knee damping)",
     joint: r_knee, angle: joint, k: 0.0, b: 1.6436113403902783, set: 0.0, damping: constant, gate: {states: [5, 6]}}
  - {source: "calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation 256 (b; taga1995.yaml); row: choice (MODEL.md: swing knee damping)",
     joint: l_knee, angle: joint, k: 0.0, b: 1.6436113403902783, set: 0.0, damping: constant, gate: {states: [2, 3]}}
  - {source: "choice: swing-ankle dorsiflexor stiffness (for the human gait card: which impedance rows act in which state is our reconstruction; NORMS.md ankle ~0 in swing); values: starting point of the search",
     joint: r_ankle, angle: joint, k: 30.0, b: 1.0, set: 0.6621, damping: constant, gate: {states: [5, 6]}}
  - {source: "choice: swing-ankle dorsiflexor stiffness (for the human gait card: which impedance rows act in which state is our reconstruction; NORMS.md ankle ~0 in swing); values: starting point of the search",
     joint: l_ankle, angle: joint, k: 30.0, b: 1.0, set: 0.6621, damping: constant, gate: {states: [2, 3]}}
