# `make report QUICK=1`: the same pipeline on coarse sweeps and short runs (for the tests).
# Each top-level key here replaces the one of config.yaml.
extra_sets:
  outcome.measure.hold_time: 2.0
  outcome.measure.settle_time: 2.0
  outcome.measure.after_settle: 0.5
traced:
  steady: [default]
  timestep: ["*"]
  timestep-cycle: ["*"]
  push-forward: [default]
illustrate: [gravity/increase]
# the pipeline's wiring on the corrected thesis walker, which converges by 15 s (the report's
# walker converges at 18.9 s)
model: params/models/taga1995-thesis-corrected.yaml
cycle: {at: 15.0, load: [timestep-cycle]}
single: [steady, push-forward, added-weight]
gait: {scenario: steady, duration: 6.0, trace_every: 0.0005}   # the card's section, on a short run
stable: {rule: horizon, horizon: 3.0, stop_early: true, confirm: 9.0, confirm_steps: 2}   # 3 s: a few strides for the states-in-order check
pushmap: {scenario: push-phase, phases: 2, step: 250.0, max: 500.0, fine: 125.0, after: 15.0, base_duration: 18.0,
          verdict: 250.0}
floquet: {duration: 20.0, eps: [0.5, 1.0], phases: 1, agree: 0.1}
robustness:
  groups:
    feedback: robustness-feedback
    rhythmic: robustness-rhythmic
  coarse: {lo: 0.6, hi: 1.4, step: 0.4}
  fine: 0.2
  reference: 1.0
  limit: {lo: 0.2, hi: 1.8}
slopes:
  sweeps:
    progressive-up: {scenario: slope-progressive-up, sign: 1}
  coarse: {lo: 0.0, hi: 8.0, step: 4.0}
  fine: 2.0
  reference: 0.0
  limit: 12.0
gravity:
  sweeps:
    increase: {scenario: gravity-increase, coarse: {lo: 9.81, hi: 13.81, step: 2.0}, limit: {lo: 9.81, hi: 15.81}}
  fine: 1.0
  reference: 9.81
timestep:
  scenario: timestep
  cycle_scenario: timestep-cycle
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
joints:
  thesis: {planar: hinge_plane2d, fixed: joint}
  steady: true
  robustness_groups: [feedback]
durations:                      # seconds, per scenario, replacing the scenario's own
  steady: 6.0
  push-forward: 7.5
  added-weight: 7.5
  robustness-feedback: 5.5
  robustness-rhythmic: 7.5
  slope-progressive-up: 10.5
  gravity-increase: 15.5
  timestep: 3.0
walkers: {published-corrected: params/models/taga1995-published-corrected.yaml}
functions: {at: 4.0, after: 3.0}   # short: the pipeline's wiring, not the verdicts
# the entrainment on the quick pipeline's one walker, from its cycle at 15 s (converged at 10.5 s): one
# amplitude, three periods
entrain: {walkers: [published-corrected], at: 15.0, duration: 12.0, ramp: 2.0, amplitudes: [0.1], ratios: [0.98, 1.0, 1.02],
          onsets: [0.0], last: 5, tol: 0.01, spread: 0.01, phase_tol: 0.02}
# the atlas on tiny grids (its wiring, not its verdicts): pipeline/taga/sweeps/atlas.py QUICK, fewer points
atlas:
  enabled: false
  walkers: [published-corrected]
  parts: [atlas]
  jobs: 1
  settings: {phases: 2, push_coarse: 400.0, push_fine: 200.0, push_checks: 0, slope_max: 2.0, slope_coarse: 2.0,
             slope_fine: 2.0, mass_max: 10.0, mass_coarse: 10.0, mass_fine: 10.0, force_max: 100.0,
             force_coarse: 100.0, force_fine: 100.0, u0_lo: 6.0, u0_hi: 6.0}

# the search toward Taga's adaptability, off here (its wiring is tests/test_robust.py's)
robust:
  enabled: false
  walker: published-corrected
  printed: published-corrected   # the quick config's one walker (the ranges then of its own values)
  jobs: 1
  max_evals: 4
  beyond_evals: 0
  starting_evals: 0
