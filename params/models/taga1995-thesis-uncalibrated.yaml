# The thesis's walker (taga1995-thesis.yaml: Taga 1995 as published with the thesis's documented
# deviations) with nothing calibrated in its gait. Only these change:
# - (reading) the 0.9/0.1 filter of eq. 3.2 on the sensed angular velocities (mode sensed), as in
#   the corrected walker: on the bodies the gait breaks at alpha >= 0.3 even from a converged cycle;
# - the contact joints: Taga's k_g 30000 N/m and b_g 1000 N s/m (App. J (a)) as their spring and
#   damper; mu 1.0e+6 (choice): Taga's ground has no Coulomb friction (a horizontal spring to the
#   touchdown point: no slip), so "no slip" is its counterpart;
# - the contact spheres: 10 mm (choice, not searched): the depth over which Taga's ground force
#   ramps in (1 cm), the parent's value;
# - the start-up of thesis 3.7, its only tuned part: the 1118 N push on the left shank for 65 ms
#   from t = 0 (3.7.1, given); its direction and point, and the size and direction of the 3.7.2
#   hold on the stance heel during single support until 1.3 s, found by a random search.
# The search (/tmp script, 2 processes; 600 evaluations): seeds 1 and 2, 300 each, Python
# random.Random(seed), drawn in this order per evaluation: push angle theta U(-180, 180) deg from
# forward (+x) in the sagittal plane, push point U(0, 1) of the shank from its top (the knee),
# hold size U(0, 1000) N, hold angle U(-180, 0) deg; each evaluation
#   build/taga run params/models/taga1995-thesis-uncalibrated.yaml --duration 15 --no-trace
#     --quiet --no-sync --out DIR --set corrections.forces.0.at=AT
#     --set "corrections.forces.0.force=[1118 cos theta, 1118 sin theta]"
#     --set "corrections.stance_hold.force=[H cos a, H sin a]"        (values to 4 decimals)
# scored by DIR/summary.json only: outcome, then the earliest converged_at, then mean_speed.
# 54 of 600 walk 15 s (31 of seed 1, 23 of seed 2), none converged within 15 s, 0.47-0.80 m/s;
# the rule picks seed 2 evaluation 270 (0.799 m/s). The held-out checks (params/README.md, "The
# thesis's walker") say it is not a gait: it falls at 20.1 s of the 60 s run. Not in the
# pipeline's walkers. Its start is its own: the corrected walker's cycle (a borrowed start) falls
# 3.2 s after too. No slip is the cause: from that cycle mu 1.5-100 walk, 1.0e+3 and up fall.

extends: taga1995-thesis.yaml

model:
  name: taga1995-thesis-uncalibrated
  description: the thesis's walker with nothing calibrated in its gait (Taga's ground, no slip); only the 3.7 start-up found

world:
  ground:
    source: {k: "Taga 1995 App. J (a) k_g as the contact joints' spring (the thesis gives none)",
             b: "Taga 1995 App. J (a) b_g as the contact joints' damper (the thesis gives none)",
             mu: "choice: no slip (1.0e+6), Taga's ground being a horizontal spring to the touchdown point with no Coulomb friction"}
    k: 30000.0
    b: 1000.0
    mu: 1.0e+6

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
      at: 0.5547
      force: [63.6991, -1116.1839]
      start: 0.0
      duration: 0.065
      source: {segment: "thesis 3.7.1 (1118 N, 65 ms, left shank)", start: "thesis 3.7.1 (at the start)",
               duration: "thesis 3.7.1 (1118 N, 65 ms, left shank)",
               force: "calibrated: direction -86.73 deg (size thesis 3.7.1, 1118 N); random search seed 2, evaluation 270 (header)",
               at: "calibrated: the point, 0.5547 of the shank from the knee; random search seed 2, evaluation 270"}
  stance_hold:
    enabled: true
    force: [-255.7194, -220.7244]
    until: 1.3
    at: {right: r_heel, left: l_heel}
    source: {enabled: "thesis 3.7.2 (a force on the stance foot during single support)", until: "thesis 3.7.2 (until 1.3 s)",
             force: "calibrated: size 337.8 N, direction -139.20 deg (backward and down); random search seed 2, evaluation 270",
             at: "choice: the stance heel, the parent's point (not searched)"}
