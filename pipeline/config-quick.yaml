# `make report QUICK=1`: the same pipeline on coarse sweeps and short runs (for the tests).
# Each top-level key here replaces the one of config.yaml.
extra_sets:
  outcome.measure.hold_time: 2.0
  outcome.measure.settle_time: 2.0
  outcome.measure.after_settle: 0.5
traced:
  steady: [default]
  timestep: ["*"]
  push-forward: [default]
single: [steady, push-forward, added-weight]
robustness:
  groups:
    feedback: robustness-feedback
    rhythmic: robustness-rhythmic
  coarse: {lo: 0.6, hi: 1.4, step: 0.4}
  fine: 0.2
  reference: 1.0
slopes:
  sweeps:
    progressive-up: {scenario: slope-progressive-up, sign: 1}
  coarse: {lo: 0.0, hi: 8.0, step: 4.0}
  fine: 2.0
  reference: 0.0
gravity:
  sweeps:
    increase: {scenario: gravity-increase, coarse: {lo: 9.81, hi: 13.81, step: 2.0}}
  fine: 1.0
  reference: 9.81
timestep:
  scenario: timestep
  dt: [1.3e-4, 5.0e-4]
  gravity: [per_body, world]
integrators:
  steady: [euler, cvode]
  substeps: [1, 5]
  robustness_groups: []
  robustness_rtol: 1.0e-6
  robustness_solver: diagonal
  shadow_solver: diagonal
  gait_rtol: 0.01               # Euler's gait "matches" CVODE's: speed and stride within this fraction
durations:                      # seconds, per scenario, replacing the scenario's own
  steady: 6.0
  push-forward: 7.5
  added-weight: 7.5
  robustness-feedback: 5.5
  robustness-rhythmic: 7.5
  slope-progressive-up: 10.5
  gravity-increase: 15.5
  timestep: 3.0
