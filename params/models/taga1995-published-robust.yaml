# taga1995-published-robust: taga1995-published-corrected.yaml with the change of Taga's own numbers that the search toward his
# Part II adaptability found (pipeline/taga/sweeps/robust.py, every factor inside his Part I ranges, walking from Appendix K a constraint).
# Moved: pi2 x1.5 of the printed value (x1.5 of taga1995-published-corrected.yaml's); q2 x1.1 of the printed value (x1.1 of taga1995-published-corrected.yaml's).
# Measured by the search from the walker's cycle: score 2.636458 of 4, mean fatal push 162.5 N over 4 phases both ways;
# held out: 200 N survived forward at 2 and backward at 4 of 16 phases, 15 kg walks, 3 deg slopes sudden-up falls, sudden-down falls, ramp-up falls, ramp-down falls.
# Written by `python -m pipeline.taga.sweeps.robustwalker --from results/robust/robust.json`.

extends: taga1995-published-corrected.yaml

model:
  name: taga1995-published-robust
  description: "taga1995-published-corrected with pi2 x1.5 of the printed value (x1.5 of taga1995-published-corrected.yaml's); q2 x1.1 of the printed value (x1.1 of taga1995-published-corrected.yaml's)"

set:
  source: "calibrated: results/robust/robust.json of make report on 2026-12-24 (its runs on the simulator of 62d3f4b), the search toward Taga 1995 Part II (pipeline/taga/sweeps/robust.py): pi2 x1.5 of the printed value (x1.5 of taga1995-published-corrected.yaml's); q2 x1.1 of the printed value (x1.1 of taga1995-published-corrected.yaml's)"
  impedance.0.b: 15.0
  feedback.2.gain: -0.9900000000000001
  feedback.3.gain: 0.9900000000000001
