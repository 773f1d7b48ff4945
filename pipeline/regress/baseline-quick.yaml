# Written by `make regress UPDATE=1`; tolerances are kept across updates.
source: 'regression baseline: `make regress UPDATE=1`'
measures:
  robustness.feedback.high:
    value: 1.4
    tolerance: 0.015
  robustness.feedback.horizon_high:
    value: 1.4
    tolerance: 0.015
  robustness.feedback.horizon_low:
    value: 0.2
    tolerance: 0.015
  robustness.feedback.low:
    value: 0.2
    tolerance: 0.015
  robustness.rhythmic.high:
    value: 1.0
    tolerance: 0.015
  robustness.rhythmic.horizon_high:
    value: 1.0
    tolerance: 0.015
  robustness.rhythmic.horizon_low:
    value: 1.0
    tolerance: 0.015
  robustness.rhythmic.low:
    value: 1.0
    tolerance: 0.015
  steady.cycles:
    value: 2
    tolerance: 1
  steady.dphi_mean:
    value: 1.175898285
    tolerance: 0.02
  steady.mean_speed:
    value: 1.170674153
    tolerance: 0.02
  steady.outcome:
    value: walking
    tolerance: 0.0
  steady.phi_amplitude:
    value: 0.2229507498
    tolerance: 0.01
  steady.step_length:
    value: 0.6867512908
    tolerance: 0.02
  steady.stride_period:
    value: 1.32028
    tolerance: 0.02
