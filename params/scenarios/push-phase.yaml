# After thesis 4.4.1 (Fig. 4.16), at every phase: a push at the HAT's centre of mass for 0.1 s, its force and time
# set by the pipeline's push-phase map (pipeline/config/config.yaml `pushmap`; pipeline/README.md, "Report and pipeline").
#   build/taga run params/scenarios/push-phase.yaml --set schedule.0.force.0=-300.0 --set schedule.0.at.time=12.4
schedule:
  - name: push
    source: "thesis 4.4.1 (at the HAT's centre of mass, for 0.1 s) (segment, at_point, duration); force, at: choice: the pipeline sets both (the map's magnitude and phase); 12 s: after the gait has converged (10.7 s, README)"
    at: {time: 12.0}
    action: force
    segment: hat
    at_point: com
    force: [200.0, 0.0]
    duration: 0.1
run:
  source: {duration: "choice: the push and outcome.measure.horizon (30 s) after it, the stable rule's window", trace_every: "choice"}
  duration: 43.0
  trace_every: 0.01
