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
    value: 0.6
    tolerance: 0.015
  robustness.feedback.low:
    value: 0.6
    tolerance: 0.015
  robustness.rhythmic.high:
    value: 1.2
    tolerance: 0.015
  robustness.rhythmic.horizon_high:
    value: 1.4
    tolerance: 0.015
  robustness.rhythmic.horizon_low:
    value: 0.8
    tolerance: 0.015
  robustness.rhythmic.low:
    value: 0.8
    tolerance: 0.015
  steady.cycles:
    value: 4
    tolerance: 1
  steady.dphi_mean:
    value: 0.9425332388
    tolerance: 0.02
  steady.mean_speed:
    value: 0.9857830203
    tolerance: 0.02
  steady.outcome:
    value: walking
    tolerance: 0.0
  steady.phi_amplitude:
    value: 0.1725908708
    tolerance: 0.01
  steady.step_length:
    value: 0.2867385582
    tolerance: 0.02
  steady.stride_period:
    value: 0.811655
    tolerance: 0.02
