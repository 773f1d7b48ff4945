# Thesis 4.7.5: robustness to the neuron time constants (tau and tau'), scaled suddenly by a factor once the gait is steady.
# The factor is the parameter; "stable" in summary.json (c/README.md, "Outcome") says if it held:
#   build/taga run params/thesis/robustness-time-constants.yaml --set schedule.0.factor=1.1
schedule:
  - name: scale
    source: "thesis 4.7.5 (group); at: choice: after steady walking is reached, as 4.7.1; factor: choice: the pipeline sweeps it"
    at: {time: 5.0}
    action: scale
    group: time_constants
    factor: 1.0
run:
  source: {duration: "choice: the change and outcome.measure.horizon (30 s) after it, the stable rule's window", trace_every: "choice"}
  duration: 35.0
  trace_every: 0.01
