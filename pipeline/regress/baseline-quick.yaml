# Written by `make regress UPDATE=1`; tolerances are kept across updates.
source: 'regression baseline: `make regress UPDATE=1`'
measures:
  robustness.feedback.high:
    value: 1.8
    tolerance: 0.015
  robustness.feedback.horizon_high:
    value: 1.8
    tolerance: 0.015
  robustness.feedback.horizon_low:
    value: 0.2
    tolerance: 0.015
  robustness.feedback.low:
    value: 0.2
    tolerance: 0.015
  robustness.rhythmic.high:
    value: null
    tolerance: 0.015
  robustness.rhythmic.horizon_high:
    value: null
    tolerance: 0.015
  robustness.rhythmic.horizon_low:
    value: null
    tolerance: 0.015
  robustness.rhythmic.low:
    value: null
    tolerance: 0.015
  steady.cycles:
    value: 2
    tolerance: 1
  steady.dphi_mean:
    value: 1.202369049
    tolerance: 0.02
  steady.mean_speed:
    value: 1.19669503
    tolerance: 0.02
  steady.outcome:
    value: walking
    tolerance: 0.0
  steady.phi_amplitude:
    value: 0.2158866963
    tolerance: 0.01
  steady.step_length:
    value: 0.681511464
    tolerance: 0.02
  steady.stride_period:
    value: 1.28219
    tolerance: 0.02
