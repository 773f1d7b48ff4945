# Written by `make regress UPDATE=1`; tolerances are kept across updates.
source: 'regression baseline: `make regress QUICK=1 UPDATE=1` on the quick report
  (the corrected thesis walker, cycle at 15 s), 2026-12-24'
measures:
  cycle.converged_at:
    value: 14.41765
    tolerance: 0.01
  cycle.mean_speed:
    value: 1.247341784
    tolerance: 0.01
  cycle.phase:
    value: 0.5441
    tolerance: 0.01
  cycle.stride_period:
    value: 1.107626
    tolerance: 0.01
  global_angle.steady.outcome:
    value: walking
    tolerance: 0.0
  global_angle.steady.stable:
    value: true
    tolerance: 0.0
  gravity.increase.high:
    value: 14.81
    tolerance: 0.125
  gravity.increase.low:
    value: 9.81
    tolerance: 0.125
  integrators.cvode.speed:
    value: 1.259727902
    tolerance: 0.01
  integrators.fewest_substeps:
    value: null
    tolerance: 0.0
  integrators.substeps=1.outcome:
    value: fell
    tolerance: 0.0
  integrators.substeps=5.outcome:
    value: walking
    tolerance: 0.0
  perturbation.added-weight.outcome:
    value: walking
    tolerance: 0.0
  perturbation.added-weight.speed.after:
    value: 0.9462984258
    tolerance: 0.01
  perturbation.added-weight.speed.before:
    value: 1.248028961
    tolerance: 0.01
  perturbation.push-forward.outcome:
    value: fell
    tolerance: 0.0
  perturbation.push-forward.speed.after:
    value: null
    tolerance: 0.01
  perturbation.push-forward.speed.before:
    value: 1.248028961
    tolerance: 0.01
  pushmap.backward.smallest_fatal:
    value: 125.0
    tolerance: 2.5
  pushmap.backward.verdict_survived:
    value: 0
    tolerance: 2.5
  pushmap.forward.smallest_fatal:
    value: 125.0
    tolerance: 2.5
  pushmap.forward.verdict_survived:
    value: 0
    tolerance: 2.5
  robustness.feedback.high:
    value: 1.4
    tolerance: 0.005
  robustness.feedback.horizon_high:
    value: 1.6
    tolerance: 0.005
  robustness.feedback.horizon_low:
    value: 0.2
    tolerance: 0.005
  robustness.feedback.low:
    value: 0.2
    tolerance: 0.005
  robustness.rhythmic.high:
    value: 1.2
    tolerance: 0.005
  robustness.rhythmic.horizon_high:
    value: 1.2
    tolerance: 0.005
  robustness.rhythmic.horizon_low:
    value: 1.0
    tolerance: 0.005
  robustness.rhythmic.low:
    value: 1.0
    tolerance: 0.005
  scorecard.abdomen:
    value: true
    tolerance: 0.0
  scorecard.entrainment:
    value: false
    tolerance: 0.0
  scorecard.eq44:
    value: null
    tolerance: 0.0
  scorecard.filter:
    value: null
    tolerance: 0.0
  scorecard.floating:
    value: false
    tolerance: 0.0
  scorecard.gait:
    value: false
    tolerance: 0.0
  scorecard.gravity:
    value: null
    tolerance: 0.0
  scorecard.gravity_modes:
    value: null
    tolerance: 0.0
  scorecard.integrators:
    value: false
    tolerance: 0.0
  scorecard.per_state:
    value: null
    tolerance: 0.0
  scorecard.phi_shape:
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
  scorecard.robustness.rhythmic:
    value: false
    tolerance: 0.0
  scorecard.slopes.progressive:
    value: null
    tolerance: 0.0
  scorecard.slopes.sudden:
    value: null
    tolerance: 0.0
  scorecard.speed_F:
    value: true
    tolerance: 0.0
  scorecard.steady:
    value: true
    tolerance: 0.0
  scorecard.timestep:
    value: false
    tolerance: 0.0
  scorecard.weight:
    value: false
    tolerance: 0.0
  slopes.progressive-up.high:
    value: 0.0
    tolerance: 0.25
  slopes.progressive-up.low:
    value: 0.0
    tolerance: 0.25
  steady.cycles:
    value: 3
    tolerance: 1
  steady.dphi_mean:
    value: 1.211515128
    tolerance: 0.01
  steady.mean_speed:
    value: 1.27943453
    tolerance: 0.01
  steady.outcome:
    value: walking
    tolerance: 0.0
  steady.phi_amplitude:
    value: 0.2153020875
    tolerance: 0.005
  steady.step_length:
    value: 0.7009958886
    tolerance: 0.01
  steady.stride_period:
    value: 1.10877
    tolerance: 0.01
  timestep.dt=0.00013+gravity=per_body.outcome:
    value: stalled
    tolerance: 0.0
  timestep.dt=0.00013+gravity=per_body.stable:
    value: null
    tolerance: 0.0
  timestep.dt=0.00013+gravity=world.outcome:
    value: stalled
    tolerance: 0.0
  timestep.dt=0.00013+gravity=world.stable:
    value: null
    tolerance: 0.0
  timestep.dt=0.0005+gravity=per_body.outcome:
    value: stalled
    tolerance: 0.0
  timestep.dt=0.0005+gravity=per_body.stable:
    value: null
    tolerance: 0.0
  timestep.dt=0.0005+gravity=world.outcome:
    value: stalled
    tolerance: 0.0
  timestep.dt=0.0005+gravity=world.stable:
    value: null
    tolerance: 0.0
  timestep_cycle.dt=0.00013+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.00013+gravity=per_body.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.00013+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.00013+gravity=world.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.0005+gravity=per_body.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.0005+gravity=per_body.stable:
    value: true
    tolerance: 0.0
  timestep_cycle.dt=0.0005+gravity=world.outcome:
    value: walking
    tolerance: 0.0
  timestep_cycle.dt=0.0005+gravity=world.stable:
    value: true
    tolerance: 0.0
  verdict.3.6.1.per_body_gravity_allows_a_time_step_more_than_ten_times_larg:
    value: null
    tolerance: 0.0
  verdict.4.1.neurons_1_2_abdomen_oscillate_at_twice_the_frequency_of_the_:
    value: true
    tolerance: 0.0
  verdict.4.1.the_global_angle_rises_slowly_and_drops_fast:
    value: true
    tolerance: 0.0
  verdict.4.4.1.200_n_forward_at_the_hat_for_0_1_s_at_t_15_s_survived:
    value: false
    tolerance: 0.0
  verdict.4.4.1.200_n_forward_at_the_hat_for_0_1_s_at_t_15_s_the_global_angl:
    value: null
    tolerance: 0.0
  verdict.4.4.1.a_250_n_push_for_0_1_s_at_the_hat_forward_and_backward_is_su:
    value: false
    tolerance: 0.0
  verdict.4.4.2.15_kg_on_the_pelvis_at_t_15_s_phi_amplitude_and_mean_dphi_dt:
    value: false
    tolerance: 0.0
  verdict.4.6.at_small_time_steps_the_robot_starts_floating_gravity_s_infl:
    value: false
    tolerance: 0.0
  verdict.4.6.from_its_converged_cycle_the_walker_keeps_walking_at_every_t:
    value: true
    tolerance: 0.0
  verdict.4.7.2.within_the_stable_range_mean_speed_increases_with_f:
    value: null
    tolerance: 0.0
