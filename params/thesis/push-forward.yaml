# Thesis 4.4.1, Fig. 4.16: 200 N for 0.1 s at the HAT's centre of mass, forward.
#   build/taga run params/thesis/push-forward.yaml
schedule:
  - name: push
    source: "thesis 4.4.1 (200 N forward) (force); duration: thesis 4.4.1 (0.1 s); at: choice: after steady walking is reached (from t = 5 s)"
    at: {time: 5.0}
    action: force
    segment: hat
    at_point: com
    force: [200.0, 0.0]
    duration: 0.1
run:
  source: {duration: "choice: the change and outcome.measure.horizon (30 s) after it, the stable rule's window", trace_every: "choice"}
  duration: 35.1
  trace_every: 0.01
