# Sweep axes and settings of the pipeline (pipeline/Snakefile). `make report` runs it;
# `make report QUICK=1` layers config-quick.yaml on top. Every number here is an experiment
# setting of the thesis's chapter 4, named with its section.

# The walker every experiment runs on (`model`) is not set here: it is the one params/walker.yaml
# names, the simulator's default walker too (pconfig.load reads it; --config model= or
# config-quick.yaml gives another): the thesis's walker with nothing calibrated in its gait
# (params/HISTORY.md, "The thesis's walker"); the corrected one, whose contact values a search
# found, stays among the walkers for comparison.
# The walkers the project ships: the report's first page gives each one's origin, its
# values by source, its function checks (knockouts from steady walking: pipeline/taga/analysis/functions.py,
# knocked out at functions.at s and judged functions.after s later) and its gait card.
walkers:
  published: params/models/taga1995-published.yaml
  published-corrected: params/models/taga1995-published-corrected.yaml
  published-robust: params/models/taga1995-published-robust.yaml   # the search's best that walks from Appendix K (section 9)
  thesis: params/models/taga1995-thesis.yaml
  thesis-corrected: params/models/taga1995-thesis-corrected.yaml
  thesis-uncalibrated: params/models/taga1995-thesis-uncalibrated.yaml
  human-card: params/models/taga1995-human-card.yaml
functions: {at: 10.0, after: 30.0}
results: results                        # where runs, figures and the report go
# Seconds one run may take (wall time); a run still going then is killed and recorded as
# outcome `timeout`. The costliest setting measured, CVODE at rtol 1e-8, takes 2.5 s of wall time
# per simulated second (bench/RESULTS.md): under a minute for a 20 s run; 600 s leaves room for a
# loaded machine.
run_timeout_s: 600

# Every run of a sweep starts from its sweep's shared prefix: the scenario simulated once up to
# its scheduled change and saved (c/README.md, "State snapshots"), and each long confirmation of an
# edge goes on from where its sweep's run stopped (results/ends/); the results are the same bit
# for bit as runs from t = 0, which `prefixes: false` gives.
prefixes: true

# Chapter 4 on the walker's limit cycle, not its start-up. Rule `cycle` runs the unchanged walk
# (the steady scenario) to `at` s and saves its state there (results/cycle/cycle.state, with
# cycle.json: its time, the phase of its stride, the gait); the walk's gait must have converged by
# then (the limit-cycle rule, c/README.md "The limit cycle"), else the pipeline stops. Every
# scheduled change of chapter 4 (robustness, slopes, gravity, pushes, added weight) fires at `at`
# and its runs go on from that state (the same runs as from t = 0: the state only saves the time);
# the `load` scenarios (the time step, the global-angle ablations) start from it with their own
# numerics or states (the state is their input). The corrected thesis walker converges at 14.4 s.
# The thesis's own protocol, from Appendix K (the first walk 4.1, the ablations 4.5, the time
# step 4.6), stays in the scenario files: the report shows both.
cycle:
  at: 20.0
  load: [timestep-cycle, states-without-phi-cycle, no-global-angle-cycle, steady-cycle]

# Part II's entrainment (rule entrain, pipeline/taga/sweeps/entrain.py): from each walker's cycle at
# `at` s the rhythmic input (params/inputs/rhythmic-input.yaml) ramped from 0 to each amplitude
# (units of u0) over `ramp` s, its period each ratio times the walker's own stride, its phase at
# `at` each of `onsets` (cycles), run `duration` s on. Locked (from every onset): walking at the
# end, the last `last` strides' mean within `tol` of the period, their SD within `spread` of it,
# the drive's phase at their strikes within `phase_tol` cycles of their mean.
entrain:
  walkers: [thesis-uncalibrated, published-corrected]
  at: 20.0
  duration: 40.0
  ramp: 5.0
  # 132 runs of 40 s; the measurement that chose this grid also ran 0.025 (locks only at the own
  # stride) and 0.4 (locks to 1.02-1.07 of the stride on the thesis walker, walks at 6 of 15 periods)
  amplitudes: [0.05, 0.1, 0.2]
  ratios: [0.96, 0.97, 0.98, 0.99, 1.0, 1.01, 1.02, 1.03, 1.04, 1.05, 1.06]
  onsets: [0.0, 0.5]
  last: 10
  tol: 0.01
  spread: 0.01
  phase_tol: 0.02

# Runs per pipeline job (pipeline/taga/sweeps/batch.py): each step of the plan (a sweep's coarse grid or
# its refinement, the single runs, ...) is dealt to ceil(runs / batch_size) jobs, and to at least
# batch_jobs of them when it has that many runs, so that the cores share even a small step. Each
# run is still its own simulator process and its own cached result; these only set how many
# Snakemake jobs (and Python processes) carry them.
batch_size: 10
batch_jobs: 2

# Short names for the parameter paths a run key may set (results/runs/<scenario>/<key>).
axes:
  factor: schedule.0.factor
  value: schedule.0.value
  ramp: schedule.0.ramp
  dt: numerics.dt
  gravity: world.gravity
  integrator: numerics.cpg_integrator
  substeps: numerics.cpg_substeps
  shadow: numerics.cpg_shadow
  rtol: numerics.cvode.rtol
  solver: numerics.cvode.linear_solver
  filter: numerics.angular_velocity_filter.mode
  duration: run.duration
  trace: run.trace_every
  planar: numerics.planar
  fixed: numerics.fixed_joints
  horizon: outcome.measure.horizon
  stop: outcome.stop_when_converged
  fx: schedule.0.force.0
  at: schedule.0.at.time

# Values every run gets, and per-scenario durations replacing the scenario's own (quick mode).
extra_sets: {}
durations: {}

# The one stable rule of every run (c/README.md, "Outcome"): no fall and no explosion for
# `horizon` seconds after the last scheduled change has finished, forward speed >= min_speed,
# and over the last strides the global states in order and no flight. A run of a scenario with a
# change stops early (`stop_early`) once its gait has converged (then judged stable early), once
# the horizon has passed, or after a fall. Each edge of a range is confirmed by `confirm`-second
# runs on either side, without the early stop; an inside point that fails moves the edge inward
# by a fine step, at most `confirm_steps` times (pipeline/taga/sweeps/search.py).
stable:
  rule: horizon
  horizon: 30.0
  stop_early: true
  confirm: 60.0
  confirm_steps: 10

# Per model (the file's name without .yaml), values a scenario needs on it: the 1991 walker
# has no pelvis, so the added weight goes to its HAT.
model_sets:
  taga1991:
    added-weight: {schedule.0.segment: hat}
  # Thesis 4.5 from the cycle, by the thesis's method: the mean global angle and its rate in each
  # global state over this walker's converged strides (symmetric states averaged), measured by
  # rule cycle (results/cycle/cycle.json, per_state) and copied here, as the thesis copied its
  # own into its code; the report says whether they are still this cycle's.
  taga1995-thesis-uncalibrated:
    no-global-angle-cycle:
      global_angle.per_state.phi: "[1.5309, 1.494, 1.6766, 1.5309, 1.494, 1.6766]"
      global_angle.per_state.dphi: "[1.1823, 1.2134, 1.1833, 1.1823, 1.2134, 1.1833]"
  taga1995-thesis-corrected:
    no-global-angle-cycle:
      global_angle.per_state.phi: "[1.5078, 1.5004, 1.6782, 1.5078, 1.5004, 1.6782]"
      global_angle.per_state.dphi: "[1.1879, 1.2024, 1.1661, 1.1879, 1.2024, 1.1661]"

# Runs whose trace the report draws (stick figures, time series); the others skip trace.csv.
traced:
  steady: [default]
  timestep: ["*"]
  timestep-cycle: ["*"]
  push-forward: [default]
  push-backward: [default]
  added-weight: [default]
  states-without-phi: [default]
  no-global-angle: [default]
  states-without-phi-cycle: [default]
  no-global-angle-cycle: [default]
trace_every: 0.01
# The sweeps whose figures show their edge: the last run that survives beside the first that falls,
# each again with a trace (thesis Figs. 4.8-4.15: slopes and gravity), labelled in the report.
illustrate: [slopes/progressive-up, slopes/sudden-up, gravity/increase, gravity/decrease]

# The gait card of the report's "Does it walk like a person?" (pipeline/taga/analysis/gait.py, rule gait):
# the steady walk for `duration` s, traced every `trace_every` s (the card's 20 ms force
# averages need 0.5 ms or finer: a 65 MB trace.csv for 20 s, about 150 MB of memory to read).
gait: {scenario: steady, duration: 20.0, trace_every: 0.0005}

# Thesis 4.1, 4.4, 4.5: single runs.
single: [steady, push-forward, push-backward, added-weight, states-without-phi, no-global-angle,
         states-without-phi-cycle, no-global-angle-cycle]

# Thesis 4.7.1-4.7.5: the factor of each group, a coarse grid and then 1 % steps at every edge.
# A group is one of params/groups.yaml (its paths and the published ranges the report compares
# with), swept by its scenario (tests/README.md: a new group is these three files).
robustness:
  groups:
    weights: robustness-weights
    feedback: robustness-feedback
    impedance: robustness-impedance
    rhythmic: robustness-rhythmic
    time_constants: robustness-time-constants
  # From 0.1: a factor 0 of the time constants is tau = 0, which the reader refuses (tau > 0), also
  # as a scheduled scale; every lower edge measured lies above 0.3 (pipeline/regress/baseline.yaml).
  coarse: {lo: 0.1, hi: 2.0, step: 0.1}
  fine: 0.01                            # edges found by bisection to this step
  reference: 1.0                        # the unchanged factor: the range reported contains it
  limit: {lo: 0.1, hi: 4.0}             # a range that reaches the scan's end is extended by coarse steps up to here

# Thesis 4.2: the largest slope (degrees) that still walks, progressive and sudden, up and down.
slopes:
  sweeps:
    progressive-up: {scenario: slope-progressive-up, sign: 1}
    progressive-down: {scenario: slope-progressive-down, sign: -1}
    sudden-up: {scenario: slope-sudden-up, sign: 1}
    sudden-down: {scenario: slope-sudden-down, sign: -1}
  coarse: {lo: 0.0, hi: 16.0, step: 2.0}
  fine: 0.5
  reference: 0.0                        # flat ground (rad)
  limit: 30.0                           # degrees: how far a range reaching the scan's end is extended

# Thesis 4.3: the gravity reached by a gradual change (m/s^2), with the ramp of the scenario.
gravity:
  sweeps:
    increase: {scenario: gravity-increase, coarse: {lo: 9.81, hi: 21.81, step: 1.0}, limit: {lo: 9.81, hi: 39.81}}
    decrease: {scenario: gravity-decrease, coarse: {lo: 1.81, hi: 9.81, step: 1.0}, limit: {lo: 0.31, hi: 9.81}}
  fine: 0.25
  reference: 9.81                       # the model's g (world.g); every coarse range contains it

# The push-phase map. Pushes forward and backward at the HAT for 0.1 s
# (params/scenarios/push-phase.yaml) of `step` to `max` N, at `phases` phases of the first stride
# from a right heel strike at or after `after` s once the unpushed walk (steady, `base_duration` s)
# has converged; the smallest fatal push of each direction bisected to `fine` N; the thesis's
# 200 N (`verdict`, thesis 4.4.1) read at every phase.
pushmap:
  scenario: push-phase
  phases: 16
  step: 100.0
  max: 500.0
  fine: 5.0
  after: 20.0           # cycle.at: the pushes start from the cycle state (its stride's phases after it)
  base_duration: 23.0   # the unpushed walk to a whole stride after `after`
  verdict: 200.0

# The Floquet multipliers of the steady gait (`taga floquet`) at each of these
# perturbations (units of each coordinate's scale); the largest |multiplier| is the stability
# margin only when the estimates agree within `agree` (relative), else the report says it is not
# determined.
floquet:
  duration: 20.0
  eps: [0.5, 1.0]
  phases: 4
  agree: 0.1

# Thesis 4.6 and 3.6.1 (Figs. 4.20, 3.6): time steps (s) with both gravity modes.
timestep:
  scenario: timestep              # the thesis's protocol: 10 s from Appendix K
  cycle_scenario: timestep-cycle  # from the converged cycle (cycle.at), judged 30 s on
  cycle_filters: [sensed, "off", bodies]   # eq. 3.2 on the sensed rates (the walker's), none, on the bodies ("off" quoted: YAML reads off as false)
  dt: [5.0e-5, 8.0e-5, 1.0e-4, 1.3e-4, 2.0e-4, 3.0e-4, 5.0e-4, 1.0e-3, 2.0e-3]
  gravity: [per_body, world]

# The rhythm generator's integrator (Euler against CVODE). The steady walk with CVODE, and with Euler at
# each number of sub-steps beside a CVODE copy on the same inputs (numerics.cpg_shadow); the
# robustness ranges of these groups again with CVODE.
integrators:
  scenario: steady-cycle        # from the converged cycle (cycle.load); steady: from Appendix K
  steady: [euler, cvode]
  substeps: [1, 2, 5, 10, 20]
  robustness_groups: [feedback]
  robustness_rtol: 1.0e-6       # CVODE's tolerance in those sweeps (1e-8 costs 6x more; bench/)
  # The CVODE sweep runs on ours' grid. `robustness_coarse: {lo, hi, step}` would give it its own
  # (also its extension's step), cheaper but not comparable point for point: measured on the
  # shipped walker at 0.25, the CVODE sweep read feedback 0.00-1.63 where Euler's on 0.1 reads
  # 0.12-1.63 (its 0.25 grid never ran the unstable 0.02-0.11).
  robustness_solver: diagonal   # CVODE's diagonal Jacobian (a third of the dense one's cost a step: bench/RESULTS.md); the points on
                                # either side of each edge are run again with the dense solver, and
                                # the report compares the two verdicts
  shadow_solver: diagonal       # Euler's CVODE shadow (the same tolerance; the solver sets the cost)
  gait_rtol: 0.01               # Euler's gait "matches" CVODE's: speed and stride within this fraction

# The thesis's own joints beside ours (pipeline/taga/joints.py): the run-key axes and values of
# that realisation (thesis 3.4: ODE hinges, a plane-2d joint, ODE fixed joints in the feet;
# ours: ball joints with a projection, merged feet), the steady walk again with them, and the
# robustness groups swept again with them (the same grid and refinement as ours).
joints:
  thesis: {planar: hinge_plane2d, fixed: joint}
  steady: true
  steady_duration: 35.0     # s, both realisations' steady walks compared: the start-up, the 30 s horizon and 1 s
  robustness_groups: [weights, feedback, impedance, rhythmic, time_constants]
  # Their sweeps run on ours' grid, so that the two are compared point for point. `coarse: {lo,
  # hi, step}` would give them their own (also their extension's step), cheaper (a step with ODE
  # hinges costs 2.3 times ours and cannot start from a shared prefix) but grid-dependent where
  # the stable set is fragmented: on the shipped walker the rhythmic range reads 0.39-1.40 on
  # ours (0.1), 0.39-1.61 on a 0.2 grid and 0.46-1.40 on a 0.25 grid, and feedback 0.12-1.66 on
  # ours but 0.00-1.66 on 0.2 (never running the unstable 0.02-0.11); each edge was confirmed by
  # its 60 s runs.

# Taga Part II's adaptability atlas of these walkers (pipeline/taga/sweeps/atlas.py, rule atlas): from each
# walker's cycle (the main cycle state for the report's walker), the smallest fatal push per phase
# and direction, the slope limits, the added pelvis mass and downward force, speed against u0;
# `causes` adds the candidate causes tested from the cycle, `sensitivity` each of Taga's groups and
# named parameters at +-10 %. `settings` replaces the module's defaults (its Settings).
atlas:
  enabled: true
  walkers: [published-corrected, thesis-uncalibrated]
  parts: [atlas, causes, sensitivity]
  jobs: 2
  settings: {}

# The smallest change of Taga's own numbers toward his Part II adaptability (pipeline/taga/sweeps/robust.py,
# rule robust): named parameters of `walker`, each inside Taga's Part I robustness range of the
# printed values of `printed` (a name of `walkers:`), searched from the walker's cycle, fewest moved
# first, at most `max_evals` candidates; the best verified on checks the search never saw.
robust:
  enabled: true
  walker: published-corrected
  printed: published
  jobs: 2
  max_evals: 160
  beyond_evals: 40             # the labelled step beyond Taga's ranges (the ground, the passive torques)
  starting_evals: 160          # the search again, walking from Appendix K a constraint, when the best does not
