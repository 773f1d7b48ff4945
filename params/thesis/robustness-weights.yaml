# Thesis 4.7.1: robustness to the neural connections (all w0 and w^k), scaled suddenly by a factor once the gait is steady.
# The factor is the parameter; "stable" in summary.json (c/README.md, "Outcome") says if it held:
#   build/taga run params/thesis/robustness-weights.yaml --set schedule.0.factor=1.1
schedule:
  - name: scale
    source: "thesis 4.7.1 (group); at: choice: after steady walking is reached (the 1.3 s hold and two strides; outcome.measure.settle_time is 4 s); factor: choice: the pipeline sweeps it"
    at: {time: 5.0}
    action: scale
    group: weights
    factor: 1.0
run:
  source: {duration: "choice: the change and outcome.measure.horizon (30 s) after it, the stable rule's window", trace_every: "choice"}
  duration: 35.0
  trace_every: 0.01
