# Written by `make regress UPDATE=1`; tolerances are kept across updates.
source: 'regression baseline: `make regress UPDATE=1`'
measures:
  robustness.feedback.high:
    value: 4.0
    tolerance: 0.015
  robustness.feedback.horizon_high:
    value: 4.0
    tolerance: 0.015
  robustness.feedback.horizon_low:
    value: 0.11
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
    value: 0.74
    tolerance: 0.015
  robustness.impedance.low:
    value: 0.75
    tolerance: 0.015
  robustness.rhythmic.high:
    value: 3.54
    tolerance: 0.015
  robustness.rhythmic.horizon_high:
    value: 3.54
    tolerance: 0.015
  robustness.rhythmic.horizon_low:
    value: 0.44
    tolerance: 0.015
  robustness.rhythmic.low:
    value: 0.44
    tolerance: 0.015
  robustness.time_constants.high:
    value: 1.5
    tolerance: 0.015
  robustness.time_constants.horizon_high:
    value: 1.52
    tolerance: 0.015
  robustness.time_constants.horizon_low:
    value: 0.01
    tolerance: 0.015
  robustness.time_constants.low:
    value: 0.01
    tolerance: 0.015
  robustness.weights.high:
    value: 1.54
    tolerance: 0.015
  robustness.weights.horizon_high:
    value: 1.54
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
    value: 1.195001297
    tolerance: 0.02
  steady.mean_speed:
    value: 1.189463948
    tolerance: 0.02
  steady.outcome:
    value: walking
    tolerance: 0.0
  steady.phi_amplitude:
    value: 0.2142381065
    tolerance: 0.01
  steady.step_length:
    value: 0.6794945499
    tolerance: 0.02
  steady.stride_period:
    value: 1.284963333
    tolerance: 0.02
