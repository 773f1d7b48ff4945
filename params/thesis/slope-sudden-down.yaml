# Thesis 4.2.2, Figs. 4.11-4.13: a sudden slope change at x = 14 m, downslope.
# The target slope is the parameter (radians; positive is uphill):
#   build/taga run params/thesis/slope-sudden-down.yaml --set schedule.0.value=-0.03
schedule:
  - name: slope
    source: "thesis 4.2.2 (the hip passes x = 14 m) (at); value: choice: the pipeline sweeps it"
    at: {x: 14.0}
    action: slope
    value: -0.02
run:
  source: {duration: "choice: the change and outcome.measure.horizon (30 s) after it, the stable rule's window (the hip reaches 14 m by about 16 s at 0.9 m/s; the pipeline's runs stop at the horizon)", trace_every: "choice"}
  duration: 50.0
  trace_every: 0.01
