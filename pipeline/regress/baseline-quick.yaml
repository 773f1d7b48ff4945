# Written by `make regress UPDATE=1`; tolerances are kept across updates.
source: 'regression baseline: `make regress UPDATE=1`'
measures:
  robustness.feedback.high:
    value: 1.4
    tolerance: 0.015
  robustness.feedback.horizon_high:
    value: 1.6
    tolerance: 0.015
  robustness.feedback.horizon_low:
    value: 0.2
    tolerance: 0.015
  robustness.feedback.low:
    value: 0.2
    tolerance: 0.015
  robustness.rhythmic.high:
    value: 1.2
    tolerance: 0.015
  robustness.rhythmic.horizon_high:
    value: 1.2
    tolerance: 0.015
  robustness.rhythmic.horizon_low:
    value: 1.0
    tolerance: 0.015
  robustness.rhythmic.low:
    value: 1.0
    tolerance: 0.015
  steady.cycles:
    value: 3
    tolerance: 1
  steady.dphi_mean:
    value: 1.211515128
    tolerance: 0.02
  steady.mean_speed:
    value: 1.27943453
    tolerance: 0.02
  steady.outcome:
    value: walking
    tolerance: 0.0
  steady.phi_amplitude:
    value: 0.2153020875
    tolerance: 0.01
  steady.step_length:
    value: 0.7009958886
    tolerance: 0.02
  steady.stride_period:
    value: 1.10877
    tolerance: 0.02
