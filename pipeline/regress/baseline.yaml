# Written by `make regress UPDATE=1`; tolerances are kept across updates.
source: 'regression baseline: `make regress UPDATE=1` on the full report of the uncalibrated
  thesis walker, 2026-12-24 (results of 727 runs); the atlas and search measures added by
  `make regress UPDATE=1` on the full report of commit 987546f, 2026-12-24 (769 runs)'
measures:
  atlas.published-corrected.force.limit_n:
    value: 160.0
    tolerance: 5.0
  atlas.published-corrected.mass.limit_kg:
    value: 3.0
    tolerance: 0.5
  atlas.published-corrected.push.backward.smallest_fatal:
    value: 40.0
    tolerance: 2.5
  atlas.published-corrected.push.backward.survived_at_verdict:
    value: 0
    tolerance: 0.0
  atlas.published-corrected.push.forward.smallest_fatal:
    value: 35.0
    tolerance: 2.5
  atlas.published-corrected.push.forward.survived_at_verdict:
    value: 0
    tolerance: 0.0
  atlas.published-corrected.slope.ramp-down:
    value: 1.5
    tolerance: 0.125
  atlas.published-corrected.slope.ramp-up:
    value: 0.25
    tolerance: 0.125
  atlas.published-corrected.slope.sudden-down:
    value: 1.0
    tolerance: 0.125
  atlas.published-corrected.slope.sudden-up:
    value: 0.75
    tolerance: 0.125
  atlas.thesis-uncalibrated.force.limit_n:
    value: 120.0
    tolerance: 5.0
  atlas.thesis-uncalibrated.mass.limit_kg:
    value: 21.0
    tolerance: 0.5
  atlas.thesis-uncalibrated.push.backward.smallest_fatal:
    value: 100.0
    tolerance: 2.5
  atlas.thesis-uncalibrated.push.backward.survived_at_verdict:
    value: 2
    tolerance: 0.0
  atlas.thesis-uncalibrated.push.forward.smallest_fatal:
    value: 55.0
    tolerance: 2.5
  atlas.thesis-uncalibrated.push.forward.survived_at_verdict:
    value: 0
    tolerance: 0.0
  atlas.thesis-uncalibrated.slope.ramp-down:
    value: 0.75
    tolerance: 0.125
  atlas.thesis-uncalibrated.slope.ramp-up:
    value: 1.25
    tolerance: 0.125
  atlas.thesis-uncalibrated.slope.sudden-down:
    value: 0.75
    tolerance: 0.125
  atlas.thesis-uncalibrated.slope.sudden-up:
    value: 1.25
    tolerance: 0.125
  cycle.converged_at:
    value: 18.86274
    tolerance: 0.01
  cycle.mean_speed:
    value: 1.266736235
    tolerance: 0.01
  cycle.phase:
    value: 0.0418
    tolerance: 0.01
  cycle.stride_period:
    value: 1.113632
    tolerance: 0.01
  global_angle.no-global-angle-cycle.outcome:
    value: walking
    tolerance: 0.0
  global_angle.no-global-angle-cycle.stable:
    value: true
    tolerance: 0.0
  global_angle.no-global-angle.outcome:
    value: fell
    tolerance: 0.0
  global_angle.no-global-angle.stable:
    value: false
    tolerance: 0.0
  global_angle.states-without-phi-cycle.outcome:
    value: walking
    tolerance: 0.0
  global_angle.states-without-phi-cycle.stable:
    value: true
    tolerance: 0.0
  global_angle.states-without-phi.outcome:
    value: walking
    tolerance: 0.0
  global_angle.states-without-phi.stable:
    value: null
    tolerance: 0.0
  global_angle.steady.outcome:
    value: walking
    tolerance: 0.0
  global_angle.steady.stable:
    value: null
    tolerance: 0.0
  gravity.decrease.high:
    value: 9.81
    tolerance: 0.125
  gravity.decrease.low:
    value: 9.31
    tolerance: 0.125
  gravity.increase.high:
    value: 13.31
    tolerance: 0.125
  gravity.increase.low:
    value: 9.81
    tolerance: 0.125
  integrators.cvode.speed:
    value: 1.265322311
    tolerance: 0.01
  integrators.fewest_substeps:
    value: 1
    tolerance: 0.0
  integrators.substeps=1.outcome:
    value: walking
    tolerance: 0.0
  integrators.substeps=10.outcome:
    value: walking
    tolerance: 0.0
  integrators.substeps=2.outcome:
    value: walking
    tolerance: 0.0
  integrators.substeps=20.outcome:
    value: walking
    tolerance: 0.0
  integrators.substeps=5.outcome:
    value: walking
    tolerance: 0.0
  perturbation.added-weight.outcome:
    value: walking
    tolerance: 0.0
  perturbation.added-weight.speed.after:
    value: 0.8331631464
    tolerance: 0.01
  perturbation.added-weight.speed.before:
    value: 1.2659505
    tolerance: 0.01
  perturbation.push-backward.outcome:
    value: walking
    tolerance: 0.0
  perturbation.push-backward.speed.after:
    value: 1.266127299
    tolerance: 0.01
  perturbation.push-backward.speed.before:
    value: 1.2659505
    tolerance: 0.01
  perturbation.push-forward.outcome:
    value: fell
    tolerance: 0.0
  perturbation.push-forward.speed.after:
    value: null
    tolerance: 0.01
  perturbation.push-forward.speed.before:
    value: 1.2659505
    tolerance: 0.01
  pushmap.backward.smallest_fatal:
    value: 100.0
    tolerance: 2.5
  pushmap.backward.verdict_survived:
    value: 2
    tolerance: 2.5
  pushmap.forward.smallest_fatal:
    value: 55.0
    tolerance: 2.5
  pushmap.forward.verdict_survived:
    value: 0
    tolerance: 2.5
  robust.best:
    value: q2 x1.35; tau and tau' x1
    tolerance: 0.0
  robust.beyond.best:
    value: q2 x1.35; tau and tau' x1
    tolerance: 0.0
  robust.beyond.score:
    value: 2.825
    tolerance: 0.0
  robust.score:
    value: 2.825
    tolerance: 0.0
  robust.starting.best:
    value: pi2 x1.5; q2 x1.1
    tolerance: 0.0
  robust.starting.score:
    value: 2.636458
    tolerance: 0.0
  robust.verify.push_200.backward:
    value: 6 of 16
    tolerance: 0.0
  robust.verify.push_200.forward:
    value: 4 of 16
    tolerance: 0.0
  robust.verify.reached:
    value: false
    tolerance: 0.0
  robustness.feedback.high:
    value: 1.22
    tolerance: 0.005
  robustness.feedback.horizon_high:
    value: 1.22
    tolerance: 0.005
  robustness.feedback.horizon_low:
    value: 0.4
    tolerance: 0.005
  robustness.feedback.low:
    value: 0.4
    tolerance: 0.005
  robustness.impedance.high:
    value: 4.0
    tolerance: 0.005
  robustness.impedance.horizon_high:
    value: 4.0
    tolerance: 0.005
  robustness.impedance.horizon_low:
    value: 0.65
    tolerance: 0.005
  robustness.impedance.low:
    value: 0.65
    tolerance: 0.005
  robustness.rhythmic.high:
    value: 1.18
    tolerance: 0.005
  robustness.rhythmic.horizon_high:
    value: 1.18
    tolerance: 0.005
  robustness.rhythmic.horizon_low:
    value: 0.83
    tolerance: 0.005
  robustness.rhythmic.low:
    value: 0.83
    tolerance: 0.005
  robustness.time_constants.high:
    value: 1.55
    tolerance: 0.005
  robustness.time_constants.horizon_high:
    value: 1.55
    tolerance: 0.005
  robustness.time_constants.horizon_low:
    value: 0.96
    tolerance: 0.005
  robustness.time_constants.low:
    value: 0.96
    tolerance: 0.005
  robustness.weights.high:
    value: 1.36
    tolerance: 0.005
  robustness.weights.horizon_high:
    value: 1.36
    tolerance: 0.005
  robustness.weights.horizon_low:
    value: 0.61
    tolerance: 0.005
  robustness.weights.low:
    value: 0.61
    tolerance: 0.005
  scorecard.abdomen:
    value: true
    tolerance: 0.0
  scorecard.entrainment:
    value: true
    tolerance: 0.0
  scorecard.eq44:
    value: true
    tolerance: 0.0
  scorecard.filter:
    value: false
    tolerance: 0.0
  scorecard.floating:
    value: false
    tolerance: 0.0
  scorecard.gait:
    value: false
    tolerance: 0.0
  scorecard.gravity:
    value: true
    tolerance: 0.0
  scorecard.gravity_modes:
    value: false
    tolerance: 0.0
  scorecard.integrators:
    value: true
    tolerance: 0.0
  scorecard.per_state:
    value: true
    tolerance: 0.0
  scorecard.phi_shape:
    value: true
    tolerance: 0.0
  scorecard.push.backward:
    value: true
    tolerance: 0.0
  scorecard.push.forward:
    value: false
    tolerance: 0.0
  scorecard.push.map:
    value: false
    tolerance: 0.0
  scorecard.robustness.feedback:
    value: false
    tolerance: 0.0
  scorecard.robustness.impedance:
    value: false
    tolerance: 0.0
  scorecard.robustness.rhythmic:
    value: false
    tolerance: 0.0
  scorecard.robustness.time_constants:
    value: false
    tolerance: 0.0
  scorecard.robustness.weights:
    value: true
    tolerance: 0.0
  scorecard.slopes.progressive:
    value: false
    tolerance: 0.0
  scorecard.slopes.speed:
    value: false
    tolerance: 0.0
  scorecard.slopes.sudden:
    value: false
    tolerance: 0.0
  scorecard.speed_F:
    value: true
    tolerance: 0.0
  scorecard.steady:
    value: true
    tolerance: 0.0
  scorecard.timestep:
    value: true
    tolerance: 0.0
  scorecard.u0.published-corrected:
    value: true
    tolerance: 0.0
  scorecard.u0.thesis-uncalibrated:
    value: true
    tolerance: 0.0
  scorecard.weight:
    value: false
    tolerance: 0.0
  slopes.progressive-down.high:
    value: 0.49999734949886415
    tolerance: 0.25
  slopes.progressive-down.low:
    value: 0.0
    tolerance: 0.25
  slopes.progressive-up.high:
    value: 1.0000004285756798
    tolerance: 0.25
  slopes.progressive-up.low:
    value: 0.0
    tolerance: 0.25
  slopes.sudden-down.high:
    value: 0.49999734949886415
    tolerance: 0.25
  slopes.sudden-down.low:
    value: 0.0
    tolerance: 0.25
  slopes.sudden-up.high:
    value: 1.0000004285756798
    tolerance: 0.25
  slopes.sudden-up.low:
    value: 0.0
    tolerance: 0.25
  steady.cycles:
    value: 5
    tolerance: 1
  steady.dphi_mean:
    value: 1.175790107
    tolerance: 0.01
  steady.mean_speed:
    value: 1.250496735
    tolerance: 0.01
  steady.outcome:
    value: walking
    tolerance: 0.0
  steady.phi_amplitude:
    value: 0.2269255648
    tolerance: 0.005
  steady.step_length:
    value: 0.6954483077
    tolerance: 0.01
  steady.stride_period:
    value: 1.116622
    tolerance: 0.01
  timestep.dt=0.0001+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep.dt=0.0001+gravity=per_body.stable:
    value: null
    tolerance: 0.0
  timestep.dt=0.0001+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep.dt=0.0001+gravity=world.stable:
    value: null
    tolerance: 0.0
  timestep.dt=0.00013+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep.dt=0.00013+gravity=per_body.stable:
    value: null
    tolerance: 0.0
  timestep.dt=0.00013+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep.dt=0.00013+gravity=world.stable:
    value: null
    tolerance: 0.0
  timestep.dt=0.0002+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep.dt=0.0002+gravity=per_body.stable:
    value: null
    tolerance: 0.0
  timestep.dt=0.0002+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep.dt=0.0002+gravity=world.stable:
    value: null
    tolerance: 0.0
  timestep.dt=0.0003+gravity=per_body.outcome:
    value: fell
    tolerance: 0.0
  timestep.dt=0.0003+gravity=per_body.stable:
    value: false
    tolerance: 0.0
  timestep.dt=0.0003+gravity=world.outcome:
    value: fell
    tolerance: 0.0
  timestep.dt=0.0003+gravity=world.stable:
    value: false
    tolerance: 0.0
  timestep.dt=0.0005+gravity=per_body.outcome:
    value: fell
    tolerance: 0.0
  timestep.dt=0.0005+gravity=per_body.stable:
    value: false
    tolerance: 0.0
  timestep.dt=0.0005+gravity=world.outcome:
    value: fell
    tolerance: 0.0
  timestep.dt=0.0005+gravity=world.stable:
    value: false
    tolerance: 0.0
  timestep.dt=0.001+gravity=per_body.outcome:
    value: fell
    tolerance: 0.0
  timestep.dt=0.001+gravity=per_body.stable:
    value: false
    tolerance: 0.0
  timestep.dt=0.001+gravity=world.outcome:
    value: fell
    tolerance: 0.0
  timestep.dt=0.001+gravity=world.stable:
    value: false
    tolerance: 0.0
  timestep.dt=0.002+gravity=per_body.outcome:
    value: fell
    tolerance: 0.0
  timestep.dt=0.002+gravity=per_body.stable:
    value: false
    tolerance: 0.0
  timestep.dt=0.002+gravity=world.outcome:
    value: fell
    tolerance: 0.0
  timestep.dt=0.002+gravity=world.stable:
    value: false
    tolerance: 0.0
  timestep.dt=5e-05+gravity=per_body.outcome:
    value: fell
    tolerance: 0.0
  timestep.dt=5e-05+gravity=per_body.stable:
    value: false
    tolerance: 0.0
  timestep.dt=5e-05+gravity=world.outcome:
    value: fell
    tolerance: 0.0
  timestep.dt=5e-05+gravity=world.stable:
    value: false
    tolerance: 0.0
  timestep.dt=8e-05+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep.dt=8e-05+gravity=per_body.stable:
    value: null
    tolerance: 0.0
  timestep.dt=8e-05+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep.dt=8e-05+gravity=world.stable:
    value: null
    tolerance: 0.0
  timestep_cycle.dt=0.0001+filter=bodies+gravity=per_body.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=0.0001+filter=bodies+gravity=per_body.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=0.0001+filter=bodies+gravity=world.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=0.0001+filter=bodies+gravity=world.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=0.0001+filter=off+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.0001+filter=off+gravity=per_body.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.0001+filter=off+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.0001+filter=off+gravity=world.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.0001+filter=sensed+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.0001+filter=sensed+gravity=per_body.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.0001+filter=sensed+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.0001+filter=sensed+gravity=world.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.00013+filter=bodies+gravity=per_body.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=0.00013+filter=bodies+gravity=per_body.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=0.00013+filter=bodies+gravity=world.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=0.00013+filter=bodies+gravity=world.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=0.00013+filter=off+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.00013+filter=off+gravity=per_body.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.00013+filter=off+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.00013+filter=off+gravity=world.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.00013+filter=sensed+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.00013+filter=sensed+gravity=per_body.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.00013+filter=sensed+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.00013+filter=sensed+gravity=world.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.0002+filter=bodies+gravity=per_body.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=0.0002+filter=bodies+gravity=per_body.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=0.0002+filter=bodies+gravity=world.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=0.0002+filter=bodies+gravity=world.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=0.0002+filter=off+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.0002+filter=off+gravity=per_body.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.0002+filter=off+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.0002+filter=off+gravity=world.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.0002+filter=sensed+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.0002+filter=sensed+gravity=per_body.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.0002+filter=sensed+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.0002+filter=sensed+gravity=world.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.0003+filter=bodies+gravity=per_body.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=0.0003+filter=bodies+gravity=per_body.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=0.0003+filter=bodies+gravity=world.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=0.0003+filter=bodies+gravity=world.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=0.0003+filter=off+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.0003+filter=off+gravity=per_body.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.0003+filter=off+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.0003+filter=off+gravity=world.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.0003+filter=sensed+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.0003+filter=sensed+gravity=per_body.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.0003+filter=sensed+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.0003+filter=sensed+gravity=world.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.0005+filter=bodies+gravity=per_body.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=0.0005+filter=bodies+gravity=per_body.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=0.0005+filter=bodies+gravity=world.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=0.0005+filter=bodies+gravity=world.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=0.0005+filter=off+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.0005+filter=off+gravity=per_body.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.0005+filter=off+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.0005+filter=off+gravity=world.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.0005+filter=sensed+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.0005+filter=sensed+gravity=per_body.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.0005+filter=sensed+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.0005+filter=sensed+gravity=world.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.001+filter=bodies+gravity=per_body.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=0.001+filter=bodies+gravity=per_body.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=0.001+filter=bodies+gravity=world.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=0.001+filter=bodies+gravity=world.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=0.001+filter=off+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.001+filter=off+gravity=per_body.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.001+filter=off+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.001+filter=off+gravity=world.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.001+filter=sensed+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.001+filter=sensed+gravity=per_body.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.001+filter=sensed+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.001+filter=sensed+gravity=world.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.002+filter=bodies+gravity=per_body.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=0.002+filter=bodies+gravity=per_body.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=0.002+filter=bodies+gravity=world.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=0.002+filter=bodies+gravity=world.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=0.002+filter=off+gravity=per_body.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=0.002+filter=off+gravity=per_body.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=0.002+filter=off+gravity=world.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=0.002+filter=off+gravity=world.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=0.002+filter=sensed+gravity=per_body.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=0.002+filter=sensed+gravity=per_body.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=0.002+filter=sensed+gravity=world.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=0.002+filter=sensed+gravity=world.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=5e-05+filter=bodies+gravity=per_body.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=5e-05+filter=bodies+gravity=per_body.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=5e-05+filter=bodies+gravity=world.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=5e-05+filter=bodies+gravity=world.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=5e-05+filter=off+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=5e-05+filter=off+gravity=per_body.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=5e-05+filter=off+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=5e-05+filter=off+gravity=world.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=5e-05+filter=sensed+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=5e-05+filter=sensed+gravity=per_body.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=5e-05+filter=sensed+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=5e-05+filter=sensed+gravity=world.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=8e-05+filter=bodies+gravity=per_body.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=8e-05+filter=bodies+gravity=per_body.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=8e-05+filter=bodies+gravity=world.outcome:
    value: fell
    tolerance: 0.0
  timestep_cycle.dt=8e-05+filter=bodies+gravity=world.stable:
    value: false
    tolerance: 0.0
  timestep_cycle.dt=8e-05+filter=off+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=8e-05+filter=off+gravity=per_body.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=8e-05+filter=off+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=8e-05+filter=off+gravity=world.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=8e-05+filter=sensed+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=8e-05+filter=sensed+gravity=per_body.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=8e-05+filter=sensed+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=8e-05+filter=sensed+gravity=world.stable:
    value: true
    tolerance: 0.0
  verdict.3.6.1.per_body_gravity_allows_a_time_step_more_than_ten_times_larg:
    value: false
    tolerance: 0.0
  verdict.4.1.neurons_1_2_abdomen_oscillate_at_twice_the_frequency_of_the_:
    value: true
    tolerance: 0.0
  verdict.4.1.the_global_angle_rises_slowly_and_drops_fast:
    value: true
    tolerance: 0.0
  verdict.4.4.1.200_n_backward_at_the_hat_for_0_1_s_at_t_20_s_survived:
    value: true
    tolerance: 0.0
  verdict.4.4.1.200_n_backward_at_the_hat_for_0_1_s_at_t_20_s_the_global_ang:
    value: true
    tolerance: 0.0
  verdict.4.4.1.200_n_forward_at_the_hat_for_0_1_s_at_t_20_s_survived:
    value: false
    tolerance: 0.0
  verdict.4.4.1.200_n_forward_at_the_hat_for_0_1_s_at_t_20_s_the_global_angl:
    value: null
    tolerance: 0.0
  verdict.4.4.1.a_200_n_push_for_0_1_s_at_the_hat_forward_and_backward_is_su:
    value: false
    tolerance: 0.0
  verdict.4.4.2.15_kg_on_the_pelvis_at_t_20_s_phi_amplitude_and_mean_dphi_dt:
    value: false
    tolerance: 0.0
  verdict.4.5.no_global_angle_cycle_the_walker_reaches_and_keeps_a_stable_:
    value: true
    tolerance: 0.0
  verdict.4.5.no_global_angle_the_walker_reaches_and_keeps_a_stable_gait:
    value: false
    tolerance: 0.0
  verdict.4.5.states_without_phi_cycle_the_walker_reaches_and_keeps_a_stab:
    value: true
    tolerance: 0.0
  verdict.4.5.states_without_phi_the_walker_reaches_and_keeps_a_stable_gai:
    value: true
    tolerance: 0.0
  verdict.4.6.at_small_time_steps_the_robot_starts_floating_gravity_s_infl:
    value: false
    tolerance: 0.0
  verdict.4.6.from_its_converged_cycle_the_walker_keeps_walking_at_every_t:
    value: false
    tolerance: 0.0
  verdict.4.7.2.within_the_stable_range_mean_speed_increases_with_f:
    value: true
    tolerance: 0.0
