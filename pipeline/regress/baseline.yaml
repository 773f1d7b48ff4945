# Written by `make regress UPDATE=1`; tolerances are kept across updates.
source: 'regression baseline: `make regress UPDATE=1`'
measures:
  robustness.feedback.high:
    value: 1.75
    tolerance: 0.015
  robustness.feedback.horizon_high:
    value: 1.75
    tolerance: 0.015
  robustness.feedback.horizon_low:
    value: 0.51
    tolerance: 0.015
  robustness.feedback.low:
    value: 0.51
    tolerance: 0.015
  robustness.impedance.high:
    value: 1.98
    tolerance: 0.015
  robustness.impedance.horizon_high:
    value: 2.01
    tolerance: 0.015
  robustness.impedance.horizon_low:
    value: 0.83
    tolerance: 0.015
  robustness.impedance.low:
    value: 0.83
    tolerance: 0.015
  robustness.rhythmic.high:
    value: 1.11
    tolerance: 0.015
  robustness.rhythmic.horizon_high:
    value: 1.11
    tolerance: 0.015
  robustness.rhythmic.horizon_low:
    value: 0.67
    tolerance: 0.015
  robustness.rhythmic.low:
    value: 0.67
    tolerance: 0.015
  robustness.time_constants.high:
    value: 1.14
    tolerance: 0.015
  robustness.time_constants.horizon_high:
    value: 1.15
    tolerance: 0.015
  robustness.time_constants.horizon_low:
    value: 0.57
    tolerance: 0.015
  robustness.time_constants.low:
    value: 0.57
    tolerance: 0.015
  robustness.weights.high:
    value: 1.46
    tolerance: 0.015
  robustness.weights.horizon_high:
    value: 1.5
    tolerance: 0.015
  robustness.weights.horizon_low:
    value: 0.83
    tolerance: 0.015
  robustness.weights.low:
    value: 0.83
    tolerance: 0.015
  steady.cycles:
    value: 7
    tolerance: 1
  steady.dphi_mean:
    value: 0.910711394
    tolerance: 0.02
  steady.mean_speed:
    value: 0.9526190255
    tolerance: 0.02
  steady.outcome:
    value: walking
    tolerance: 0.0
  steady.phi_amplitude:
    value: 0.1620851431
    tolerance: 0.01
  steady.step_length:
    value: 0.2849172129
    tolerance: 0.02
  steady.stride_period:
    value: 0.812994
    tolerance: 0.02
