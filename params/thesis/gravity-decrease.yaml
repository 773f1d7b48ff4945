# Thesis 4.3, Fig. 4.15: a gradual decrease of gravity. Target and rate are the parameters:
# g ramps from 9.81 m/s^2 to schedule.0.value over schedule.0.ramp seconds, then holds.
#   build/taga run params/thesis/gravity-decrease.yaml --set schedule.0.value=8.5 --set schedule.0.ramp=10
schedule:
  - name: gravity
    source: "choice: after the start-up, as the slopes (at); value: choice: the pipeline sweeps it; ramp: choice: 0.1 m/s^3 (thesis 4.3: gradual; less gradual fails sooner)"
    at: {time: 3.0}
    action: gravity
    value: 8.81
    ramp: 10.0
run:
  source: {duration: "choice: the change and outcome.measure.horizon (30 s) after it, the stable rule's window", trace_every: "choice"}
  duration: 43.0
  trace_every: 0.01
