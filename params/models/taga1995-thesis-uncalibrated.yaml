# The thesis's walker (taga1995-thesis.yaml: Taga 1995 as published with the thesis's documented
# deviations) with nothing calibrated in its gait. Only these change:
# - (reading) the 0.9/0.1 filter of eq. 3.2 on the sensed angular velocities (mode sensed), as in
#   the corrected walker: on the bodies the gait breaks at alpha >= 0.3 even from a converged cycle;
# - the contact joints: Taga's k_g 30000 N/m and b_g 1000 N s/m (App. J (a)) as their spring and
#   damper; friction mu 2.0 (choice): above what a converged cycle needs (from the corrected
#   walker's cycle mu 1.0 falls, 1.5 to 100 walk; the thesis gives none). No slip, Taga's own
#   ground (a horizontal spring to the touchdown point), was tried first: mu 1.0e+6 with the start
#   below falls, and from the corrected cycle mu 1.0e+3 and up fall, since ODE's rigid friction
#   then pulls a foot's heel and toe against each other (about 40 kN each way, the toe unloaded),
#   which Taga's compliant spring does not. That first try was judged on its 60 s run, so this
#   choice has seen one held-out check: said here, and in params/HISTORY.md;
# - the contact spheres: 10 mm (choice, not searched): the depth over which Taga's ground force
#   ramps in (1 cm), the parent's value;
# - the start-up of thesis 3.7, its only tuned part: the 1118 N push on the left shank for 65 ms
#   from t = 0 (3.7.1, given); its direction and point, and the size and direction of the 3.7.2
#   hold on the stance heel during single support until 1.3 s, found by a random search.
# The search (2 processes, 300 evaluations at mu 2.0): seed 1, Python random.Random(1), drawn in
# this order per evaluation: push angle theta U(-180, 180) deg from forward (+x) in the sagittal
# plane, push point U(0, 1) of the shank from its top (the knee), hold size H U(0, 1000) N, hold
# angle a U(-180, 0) deg; each evaluation
#   build/taga run params/models/taga1995-thesis-uncalibrated.yaml --duration 15 --no-trace
#     --quiet --no-sync --out DIR --set corrections.forces.0.at=AT
#     --set "corrections.forces.0.force=[1118 cos theta, 1118 sin theta]"
#     --set "corrections.stance_hold.force=[H cos a, H sin a]"        (values to 4 decimals)
# scored by DIR/summary.json only: outcome, then the earliest converged_at, then mean_speed.
# 3 of 300 walk 15 s (evaluations 54, 82, 188, 1.26-1.27 m/s); the rule picks evaluation 82. The
# search saw neither the 60 s run, the knockouts, the gait card nor the cycle's measures: those
# are its held-out checks (params/HISTORY.md, "The thesis's walker").

extends: taga1995-thesis.yaml

model:
  name: taga1995-thesis-uncalibrated
  description: the thesis's walker with nothing calibrated in its gait (Taga's ground numbers, mu 2); only the 3.7 start-up found

world:
  ground:
    source: {k: "Taga 1995 App. J (a) k_g as the contact joints' spring (the thesis gives none)",
             b: "Taga 1995 App. J (a) b_g as the contact joints' damper (the thesis gives none)",
             mu: "choice: 2.0, above the 1.2 a converged cycle needs (from the corrected walker's cycle 1.0 falls, 1.5-100 walk); no slip (1.0e+6) falls (header)"}
    k: 30000.0
    b: 1000.0
    mu: 2.0

numerics:
  source: {angular_velocity_filter: "thesis 3.6.1, eq. 3.2 read on the sensed angular velocities (mode sensed): a reading, the thesis does not say which velocities it corrects"}
  angular_velocity_filter: {mode: sensed, alpha: 0.9}

contacts:
  source: "thesis 2.2, 3.4.2 (heel and toe, the bottom ends of the foot's two parts)"
  r_heel: {radius: 0.01, source: {radius: "choice: 10 mm, the depth of Taga 1995's 1 cm ground-force ramp (not searched)"}}
  r_toe: {radius: 0.01, source: {radius: "choice: 10 mm, the depth of Taga 1995's 1 cm ground-force ramp (not searched)"}}
  l_heel: {radius: 0.01, source: {radius: "choice: 10 mm, the depth of Taga 1995's 1 cm ground-force ramp (not searched)"}}
  l_toe: {radius: 0.01, source: {radius: "choice: 10 mm, the depth of Taga 1995's 1 cm ground-force ramp (not searched)"}}

corrections:
  source:
    forces: "thesis 3.7.1 (1118 N, 65 ms, left shank)"
    stance_hold: "thesis 3.7.2 (a force on the stance foot during single support until 1.3 s)"
  forces:
    - segment: l_shank
      at: 0.7922
      force: [283.6213, -1081.4263]
      start: 0.0
      duration: 0.065
      source: {segment: "thesis 3.7.1 (1118 N, 65 ms, left shank)", start: "thesis 3.7.1 (at the start)",
               duration: "thesis 3.7.1 (1118 N, 65 ms, left shank)",
               force: "calibrated: direction -75.30 deg (size thesis 3.7.1, 1118 N); random search seed 1, evaluation 82 (header)",
               at: "calibrated: the point, 0.7922 of the shank from the knee; random search seed 1, evaluation 82"}
  stance_hold:
    enabled: true
    force: [448.0483, -206.2989]
    until: 1.3
    at: {right: r_heel, left: l_heel}
    source: {enabled: "thesis 3.7.2 (a force on the stance foot during single support)", until: "thesis 3.7.2 (until 1.3 s)",
             force: "calibrated: size 493.3 N, direction -24.72 deg (forward and down); random search seed 1, evaluation 82",
             at: "choice: the stance heel, the parent's point (not searched)"}
