# Written by `make regress UPDATE=1`; tolerances are kept across updates.
source: 'regression baseline: `make regress UPDATE=1`'
measures:
  robustness.feedback.high:
    value: 1.16
    tolerance: 0.015
  robustness.feedback.horizon_high:
    value: 1.17
    tolerance: 0.015
  robustness.feedback.horizon_low:
    value: 0.37
    tolerance: 0.015
  robustness.feedback.low:
    value: 0.38
    tolerance: 0.015
  robustness.impedance.high:
    value: 4.0
    tolerance: 0.015
  robustness.impedance.horizon_high:
    value: 4.0
    tolerance: 0.015
  robustness.impedance.horizon_low:
    value: 0.65
    tolerance: 0.015
  robustness.impedance.low:
    value: 0.65
    tolerance: 0.015
  robustness.rhythmic.high:
    value: 1.2
    tolerance: 0.015
  robustness.rhythmic.horizon_high:
    value: 1.2
    tolerance: 0.015
  robustness.rhythmic.horizon_low:
    value: 0.81
    tolerance: 0.015
  robustness.rhythmic.low:
    value: 0.81
    tolerance: 0.015
  robustness.time_constants.high:
    value: 1.51
    tolerance: 0.015
  robustness.time_constants.horizon_high:
    value: 1.51
    tolerance: 0.015
  robustness.time_constants.horizon_low:
    value: 0.97
    tolerance: 0.015
  robustness.time_constants.low:
    value: 0.97
    tolerance: 0.015
  robustness.weights.high:
    value: 1.43
    tolerance: 0.015
  robustness.weights.horizon_high:
    value: 1.43
    tolerance: 0.015
  robustness.weights.horizon_low:
    value: 0.69
    tolerance: 0.015
  robustness.weights.low:
    value: 0.69
    tolerance: 0.015
  steady.cycles:
    value: 5
    tolerance: 1
  steady.dphi_mean:
    value: 1.169267068
    tolerance: 0.02
  steady.mean_speed:
    value: 1.237107783
    tolerance: 0.02
  steady.outcome:
    value: walking
    tolerance: 0.0
  steady.phi_amplitude:
    value: 0.2010253186
    tolerance: 0.01
  steady.step_length:
    value: 0.6793216813
    tolerance: 0.02
  steady.stride_period:
    value: 1.10812
    tolerance: 0.02
