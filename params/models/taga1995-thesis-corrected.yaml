# The thesis's walker (taga1995-thesis.yaml: Taga 1995 as published with the thesis's documented
# deviations) with the corrections that make it walk on ODE, found in this order: (a)
# readings of the thesis where it is open, (b) numerics; no parameter of Taga's (c) was needed.
# params/HISTORY.md, "The thesis's walker: does it walk?", gives each with its reason and effect:
# - (a) the 0.9/0.1 filter of eq. 3.2 on the sensed angular velocities, not set back on the
#   bodies (the thesis does not say which velocities it corrects; on the bodies nothing walked);
# - (a) the start-up corrections of 3.7 left out: their size, direction and point are not given,
#   and none of the 150 tried (with Taga's ground) walks; the start from Appendix K needs none here;
# - (a) contact spheres of 3.9 mm (the thesis gives no radius; 10 mm starts the left foot 2 cm
#   into the ground where Taga's is 1 cm);
# - (b) the contact joints' softness and friction: k 25397 N/m, b 629 N s/m, mu 1.853 (Taga's
#   k_g 30000 and b_g 1000 together fall within 3.5 s).
# The values were found by a random search (200 evaluations of 15 s runs: radius log-uniform
# 1-20 mm, k 1e4-3e5 and b 100-5000 log-uniform, mu 0.5-2.0, dt and sub-steps among the thesis's
# choices), then held out: 60 s and the function checks, which the search never saw. The basin is
# narrow (k 30000 or 22000, b 500, mu 1.0, radius 3 or 5 mm each fall): a found point.

extends: taga1995-thesis.yaml

model:
  name: taga1995-thesis-corrected
  description: the thesis's walker (Taga 1995 with the thesis's ODE deviations) with the readings and contact numerics that make it walk

world:
  ground:
    source: {k: "calibrated: a random search (params/HISTORY.md 'The thesis's walker', stage bs seed 5 evaluation 10)",
             b: "calibrated: the same search", mu: "calibrated: the same search"}
    k: 25397.1
    b: 629.0
    mu: 1.853

numerics:
  source: {angular_velocity_filter: "thesis 3.6.1, eq. 3.2 read on the sensed angular velocities (mode sensed): correction (a), a reading"}
  angular_velocity_filter: {mode: sensed, alpha: 0.9}

contacts:
  source: "thesis 2.2, 3.4.2 (heel and toe, the bottom ends of the foot's two parts)"
  r_heel: {radius: 0.003891, source: {radius: "calibrated: the same search (correction (a): the thesis gives no radius)"}}
  r_toe: {radius: 0.003891, source: {radius: "calibrated: the same search (correction (a): the thesis gives no radius)"}}
  l_heel: {radius: 0.003891, source: {radius: "calibrated: the same search (correction (a): the thesis gives no radius)"}}
  l_toe: {radius: 0.003891, source: {radius: "calibrated: the same search (correction (a): the thesis gives no radius)"}}

corrections:
  source: "thesis 3.7 left out (correction (a): their size, direction and point are not given, and none tried walks)"
  forces: []
  stance_hold: {enabled: false, force: [0.0, 0.0], until: 0.0, at: {right: r_heel, left: l_heel}}
