# Thesis 4.4.2, Fig. 4.17: the pelvis suddenly 15 kg heavier (its weight 147.15 N at g = 9.81).
# The 1991 model has no pelvis: add the mass to its HAT with --set schedule.0.segment=hat.
#   build/taga run params/thesis/added-weight.yaml
schedule:
  - name: weight
    source: "thesis 4.4.2 (15 kg, 147.15 N) (mass); segment: thesis 4.4.2 (the pelvis); at: choice: after steady walking is reached (from t = 5 s)"
    at: {time: 5.0}
    action: add_mass
    segment: pelvis
    mass: 15.0
run:
  source: {duration: "choice: the change and outcome.measure.horizon (30 s) after it, the stable rule's window", trace_every: "choice"}
  duration: 35.0
  trace_every: 0.01
