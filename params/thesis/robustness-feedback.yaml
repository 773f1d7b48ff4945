# Thesis 4.7.2: robustness to the sensory inputs (every S_i multiplied by F), scaled suddenly by a factor once the gait is steady.
# The factor is the parameter; "stable" in summary.json (c/README.md, "Outcome") says if it held:
#   build/taga run params/thesis/robustness-feedback.yaml --set schedule.0.factor=1.1
schedule:
  - name: scale
    source: "thesis 4.7.2 (from t = 3 s) (at); group: thesis 4.7.2; factor: choice: the pipeline sweeps it"
    at: {time: 3.0}
    action: scale
    group: feedback
    factor: 1.0
run:
  source: {duration: "choice: the change and outcome.measure.horizon (30 s) after it, the stable rule's window", trace_every: "choice"}
  duration: 33.0
  trace_every: 0.01
