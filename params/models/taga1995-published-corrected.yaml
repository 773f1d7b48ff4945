# Taga 1995 as published (taga1995-published.yaml) with the one correction that makes it walk on
# ODE: every neuron time constant tau and tau' x1.04, inside Taga's own +-10 % robustness range for
# them (Part I p. 104), and the correction an independent simulation of the printed equations
# found too (params/sources/PUBLISHED.md 5: x1.03 to x1.05). params/HISTORY.md, "Taga 1995 as
# published: does it walk?", gives the measurements: as printed the walker falls at 1.25 s (the left
# foot never lands: the hip oscillators switch while the left leg is mid-swing) at every dt from
# 0.25 to 0.05 ms, with 20 CPG sub-steps and with CVODE, so the numerics are not the cause; with
# x1.038 to x1.048 it walks 60 s into the same limit cycle (x1.035 and x1.05 fall in the start).
# The correction changes where the start from Appendix K lands, not the gait it reaches.

extends: taga1995-published.yaml

model:
  name: taga1995-published-corrected
  description: Taga 1995 as published with tau and tau' x1.04 (within Taga's +-10 %), the walking published model

neurons:
  source:
    tau: "choice: Taga 1995 App. J (b) tau_1..14 x1.04, the correction of params/HISTORY.md ('Taga 1995 as published: does it walk?'), inside Taga 1995 Part I's +-10 % range"
    tau_prime: "choice: Taga 1995 App. J (b) tau'_1..14 x1.04, the same correction"
  tau: [0.0325, 0.0325, 0.057777777777777775, 0.057777777777777775, 0.057777777777777775, 0.057777777777777775, 0.057777777777777775, 0.057777777777777775, 0.057777777777777775, 0.057777777777777775, 0.057777777777777775, 0.057777777777777775, 0.057777777777777775, 0.057777777777777775]
  tau_prime: [0.39156626506024095, 0.39156626506024095, 0.6961178045515395, 0.6961178045515395, 0.6961178045515395, 0.6961178045515395, 0.6961178045515395, 0.6961178045515395, 0.6961178045515395, 0.6961178045515395, 0.6961178045515395, 0.6961178045515395, 0.6961178045515395, 0.6961178045515395]
