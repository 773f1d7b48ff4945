# Written by `make regress UPDATE=1`; tolerances are kept across updates.
source: 'regression baseline: `make regress UPDATE=1`'
measures:
  robustness.feedback.high:
    value: 1.63
    tolerance: 0.015
  robustness.feedback.horizon_high:
    value: 1.63
    tolerance: 0.015
  robustness.feedback.horizon_low:
    value: 0.12
    tolerance: 0.015
  robustness.feedback.low:
    value: 0.12
    tolerance: 0.015
  robustness.impedance.high:
    value: 4.0
    tolerance: 0.015
  robustness.impedance.horizon_high:
    value: 4.0
    tolerance: 0.015
  robustness.impedance.horizon_low:
    value: 0.64
    tolerance: 0.015
  robustness.impedance.low:
    value: 0.64
    tolerance: 0.015
  robustness.rhythmic.high:
    value: 1.36
    tolerance: 0.015
  robustness.rhythmic.horizon_high:
    value: 1.36
    tolerance: 0.015
  robustness.rhythmic.horizon_low:
    value: 0.49
    tolerance: 0.015
  robustness.rhythmic.low:
    value: 0.49
    tolerance: 0.015
  robustness.time_constants.high:
    value: 1.48
    tolerance: 0.015
  robustness.time_constants.horizon_high:
    value: 1.49
    tolerance: 0.015
  robustness.time_constants.horizon_low:
    value: 0.01
    tolerance: 0.015
  robustness.time_constants.low:
    value: 0.01
    tolerance: 0.015
  robustness.weights.high:
    value: 1.46
    tolerance: 0.015
  robustness.weights.horizon_high:
    value: 1.47
    tolerance: 0.015
  robustness.weights.horizon_low:
    value: 0.0
    tolerance: 0.015
  robustness.weights.low:
    value: 0.0
    tolerance: 0.015
  steady.cycles:
    value: 3
    tolerance: 1
  steady.dphi_mean:
    value: 1.193910082
    tolerance: 0.02
  steady.mean_speed:
    value: 1.188004505
    tolerance: 0.02
  steady.outcome:
    value: walking
    tolerance: 0.0
  steady.phi_amplitude:
    value: 0.2208907055
    tolerance: 0.01
  steady.step_length:
    value: 0.6948466251
    tolerance: 0.02
  steady.stride_period:
    value: 1.31599
    tolerance: 0.02
