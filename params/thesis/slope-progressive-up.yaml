# Thesis 4.2.1, Figs. 4.8-4.9: a progressive slope change, upslope.
# The slope ramps from 0 to the target over 5 s and then holds; 20 s runs. The target is
# the parameter (radians; positive is uphill):
#   build/taga run params/thesis/slope-progressive-up.yaml --set schedule.0.value=0.05
schedule:
  - name: slope
    source: "thesis 4.2.1 (5 s) (ramp); at: choice: after the start-up corrections (1.3 s) and two strides, as thesis 4.7.2 waits 3 s; value: choice: a slope the walker can take; the pipeline sweeps it"
    at: {time: 3.0}
    action: slope
    value: 0.03
    ramp: 5.0
run:
  source: {duration: "choice: the change and outcome.measure.horizon (30 s) after it, the stable rule's window", trace_every: "choice"}
  duration: 38.0
  trace_every: 0.01
