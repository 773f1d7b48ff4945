# The pipeline's config (pipeline/config/config.yaml, with config-quick.yaml's top-level keys on top
# for QUICK=1), as JSON Schema (draft 2020-12, written in YAML). The Snakefile checks it with
# snakemake.utils.validate, every other Python loader with the jsonschema library
# (pipeline/taga/client/schemas.py, through pconfig.load and pconfig.check): the same file, the same
# messages (the key's path, what it is, the value found). What a schema cannot say stays in
# pconfig.check: a scenario, model or walker file exists, a grid's hi > lo, a grid contains its
# reference, a limit lies around its grid, fine <= step, a group named elsewhere is one of
# robustness.groups, a whole number is written without a decimal point.
# No `default:` here: snakemake.utils.validate would write defaults into the config, and the
# config is part of what the report is keyed on.
# Every count and size is bounded to what a machine can run (pushmap.phases:
# 1000000000 or floquet.eps: [1e300] were accepted and failed only when the runs started): each
# bound's reason is in its description. The number of points of a grid ((hi - lo) / step, and its
# extension to the limit) is bounded in pconfig.cross_check (a schema cannot divide).
$schema: "https://json-schema.org/draft/2020-12/schema"
title: the pipeline config
type: object
additionalProperties: false
required: [model, results, run_timeout_s, axes, extra_sets, durations, model_sets, traced, trace_every,
           single, robustness, slopes, gravity, timestep, integrators, stable]

$defs:
  seconds:
    allOf:
      - {type: number, exclusiveMinimum: 0, description: "seconds, a number > 0"}
      - {maximum: 3600, description: "seconds, at most 3600 (a pipeline runs hundreds of runs: an hour of simulated time each is already days of CPU)"}
  interval:
    allOf:
      - {type: number, exclusiveMinimum: 0, description: "seconds, a number > 0"}
      - {maximum: 1, description: "seconds, at most 1 (a trace row at least every second; the simulator also needs it >= numerics.dt)"}
  whole1: {type: integer, minimum: 1, description: "a whole number >= 1"}
  name: {type: string, minLength: 1}
  scenario: {type: string, minLength: 1, description: "a scenario of params/thesis or params/scenarios (its file name without .yaml)"}
  scenarios: {type: array, maxItems: 256, items: {$ref: "#/$defs/scenario"}, description: "a list of at most 256 scenarios"}
  grid:
    type: object
    description: "a coarse grid {lo, hi, step}: numbers, step > 0"
    additionalProperties: false
    required: [lo, hi, step]
    properties:
      lo: {type: number}
      hi: {type: number}
      step: {type: number, exclusiveMinimum: 0, description: "the grid's step, a number > 0"}
  optional_grid:
    type: [object, "null"]
    description: "a sweep's own coarse grid {lo, hi, step} (numbers, step > 0), or null: ours"
    additionalProperties: false
    required: [lo, hi, step]
    properties:
      lo: {type: number}
      hi: {type: number}
      step: {type: number, exclusiveMinimum: 0, description: "the grid's step, a number > 0"}
  limits:
    type: object
    description: "{lo, hi}: where a range that reaches the scan's end stops"
    additionalProperties: false
    required: [lo, hi]
    properties:
      lo: {type: number}
      hi: {type: number}
  groups:
    type: array
    maxItems: 64
    description: "a list of at most 64 robustness groups (names of robustness.groups)"
    items: {$ref: "#/$defs/name"}

properties:
  quick: {type: boolean, description: "set by pconfig.load when config-quick.yaml is on top"}
  model: {type: string, minLength: 1, description: "the model file every experiment runs on (set by pconfig.load from params/walker.yaml, or --config model=)"}
  walkers:
    type: object
    description: "a mapping of names (letters, digits, - and _) to model files"
    propertyNames: {pattern: "^[A-Za-z0-9_-]+$"}
    maxProperties: 64
    additionalProperties: {type: string, minLength: 1, description: "a model file"}
  functions:
    type: object
    description: "{at: seconds > 0 (the knockout time), after: seconds > 0 (judged this long after)}"
    additionalProperties: false
    required: [at, after]
    properties:
      at: {$ref: "#/$defs/seconds"}
      after: {$ref: "#/$defs/seconds"}
  results: {type: string, minLength: 1, description: "the results folder"}
  run_timeout_s: {type: number, exclusiveMinimum: 0, maximum: 86400,
                  description: "seconds a run may take, > 0 and <= 86400 (a day: a run that needs more is not a pipeline's run)"}
  prefixes: {type: boolean, description: "true or false"}
  cycle:
    type: object
    additionalProperties: false
    required: [at, load]
    description: "chapter 4 on the converged cycle: the unchanged walk saved at `at` s (rule cycle), every scheduled change fired there, the `load` scenarios started from it"
    properties:
      at: {type: number, exclusiveMinimum: 0, maximum: 600, description: "seconds, > 0 and at most 600: the cycle state's time, where every scheduled change fires"}
      load: {$ref: "#/$defs/scenarios"}
  entrain:
    type: object
    additionalProperties: false
    required: [walkers, at, duration, ramp, amplitudes, ratios, onsets, last, tol, spread, phase_tol]
    description: "Part II's entrainment (pipeline/taga/sweeps/entrain.py, rule entrain): the rhythmic input ramped on at `at` from each walker's cycle, over amplitudes x periods (ratios of its stride)"
    properties:
      walkers:
        type: array
        minItems: 1
        maxItems: 16
        items: {type: string, pattern: "^[A-Za-z0-9_-]+$", description: "a name of `walkers:`"}
      at: {type: number, exclusiveMinimum: 0, maximum: 600, description: "seconds, > 0 and at most 600: the cycle state's time, where the drive starts"}
      duration: {$ref: "#/$defs/seconds"}
      ramp: {type: number, minimum: 0, maximum: 600, description: "seconds, 0 to 600: the amplitude's ramp from 0"}
      amplitudes:
        type: array
        minItems: 1
        maxItems: 16
        items: {type: number, exclusiveMinimum: 0, maximum: 1000, description: "units of u0, > 0 and at most 1000 (the simulator's bound)"}
      ratios:
        type: array
        minItems: 1
        maxItems: 64
        items: {type: number, minimum: 0.1, maximum: 10, description: "the drive's period over the walker's stride, 0.1 to 10"}
      onsets:
        type: array
        minItems: 1
        maxItems: 16
        items: {type: number, minimum: 0, maximum: 1, description: "cycles, 0 to 1: the drive's phase at `at`"}
      last: {type: integer, minimum: 2, maximum: 1000, description: "strides judged at the end, 2 to 1000"}
      tol: {type: number, exclusiveMinimum: 0, maximum: 1, description: "the mean stride's largest distance from the period, a fraction of it"}
      spread: {type: number, exclusiveMinimum: 0, maximum: 1, description: "the strides' largest SD, a fraction of the period"}
      phase_tol: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "cycles: the drive's phase at the strikes, the largest distance from their mean"}
  batch_size:
    allOf:
      - {$ref: "#/$defs/whole1"}
      - {maximum: 10000, description: "runs per batch job, at most 10000 (one job's manifest and Python process)"}
  batch_jobs:
    allOf:
      - {$ref: "#/$defs/whole1"}
      - {maximum: 1024, description: "the fewest jobs a step is dealt to, at most 1024 (more jobs than cores only queue)"}
  axes:
    type: object
    description: "run-key axis names (identifiers) -> parameter paths (at most 256)"
    maxProperties: 256
    propertyNames: {pattern: "^[A-Za-z_][A-Za-z0-9_]*$"}
    additionalProperties: {type: string, pattern: "^[A-Za-z0-9_.]+$", description: "a parameter path"}
    # the edges' confirmations and the push map set these
    required: [horizon, stop, duration, fx, at]
  extra_sets:
    type: object
    description: "parameter path -> value, given to every run (at most 256: each is a --set of every run)"
    maxProperties: 256
    propertyNames: {pattern: "\\.", description: "a parameter path (with a dot)"}
    additionalProperties: {type: [number, string, boolean]}
  durations:
    type: object
    description: "scenario -> seconds replacing its own run.duration"
    additionalProperties: {$ref: "#/$defs/seconds"}
  model_sets:
    type: object
    description: "model name -> scenario -> {parameter path: value}"
    additionalProperties:
      type: object
      description: "a mapping of scenario to values"
      additionalProperties:
        type: object
        propertyNames: {pattern: "\\."}
  traced:
    type: object
    description: "scenario -> the run keys whose trace is written (\"*\": every key)"
    additionalProperties: {type: array, maxItems: 256, items: {type: string, minLength: 1}}
  trace_every: {$ref: "#/$defs/interval"}
  illustrate:
    type: array
    description: "the slope and gravity sweeps the report illustrates by their last surviving run and first failure (kind/name)"
    maxItems: 16
    items: {type: string, pattern: "^(slopes|gravity)/[A-Za-z0-9_-]+$"}
  gait:
    type: object
    description: "{scenario, duration, trace_every}: the gait card's run"
    additionalProperties: false
    required: [scenario, duration, trace_every]
    properties:
      scenario: {$ref: "#/$defs/scenario"}
      duration: {$ref: "#/$defs/seconds"}
      trace_every: {$ref: "#/$defs/interval"}
  single: {$ref: "#/$defs/scenarios"}
  stable:
    type: object
    description: "the stable rule of every run"
    additionalProperties: false
    required: [rule, horizon, stop_early, confirm, confirm_steps]
    properties:
      rule: {enum: [hold, horizon]}
      horizon: {$ref: "#/$defs/seconds"}
      stop_early: {type: boolean}
      confirm: {$ref: "#/$defs/seconds"}
      confirm_steps:
        allOf:
          - {type: integer, minimum: 0, description: "a whole number >= 0"}
          - {maximum: 100, description: "at most 100 (each step is another long run at an edge)"}
  robustness:
    type: object
    additionalProperties: false
    required: [groups, coarse, fine, reference, limit]
    properties:
      groups:
        type: object
        description: "group name -> its scenario (1 to 64 groups: each is a sweep)"
        minProperties: 1
        maxProperties: 64
        additionalProperties: {$ref: "#/$defs/scenario"}
      coarse: {$ref: "#/$defs/grid"}
      fine: {type: number, minimum: 1.0e-6, description: "the fine step, >= 1e-6 (a bisection to it takes log2(step / fine) runs per edge) and at most the coarse step"}
      reference: {type: number}
      limit: {$ref: "#/$defs/limits"}
  slopes:
    type: object
    additionalProperties: false
    required: [sweeps, coarse, fine, reference, limit]
    properties:
      sweeps:
        type: object
        maxProperties: 64
        description: "at most 64 sweeps"
        additionalProperties:
          type: object
          additionalProperties: false
          required: [scenario, sign]
          properties:
            scenario: {$ref: "#/$defs/scenario"}
            sign: {enum: [1, -1], description: "1 (up) or -1 (down)"}
      coarse: {$ref: "#/$defs/grid"}
      fine: {type: number, minimum: 1.0e-4, description: "degrees, >= 1e-4 (a bisection to it takes log2(step / fine) runs per edge) and at most the coarse step"}
      reference: {type: number}
      limit: {type: number, description: "degrees, at least the coarse scan's end"}
  gravity:
    type: object
    additionalProperties: false
    required: [sweeps, fine, reference]
    properties:
      sweeps:
        type: object
        maxProperties: 64
        description: "at most 64 sweeps"
        additionalProperties:
          type: object
          additionalProperties: false
          required: [scenario, coarse, limit]
          properties:
            scenario: {$ref: "#/$defs/scenario"}
            coarse:
              $ref: "#/$defs/grid"
              properties:
                lo: {type: number, exclusiveMinimum: 0, description: "gravity is > 0"}
                hi: {type: number, maximum: 1000, description: "m/s^2, at most 1000 (the simulator's bound of gravity)"}
            limit:
              $ref: "#/$defs/limits"
              properties:
                lo: {type: number, exclusiveMinimum: 0, description: "gravity is > 0"}
                hi: {type: number, maximum: 1000, description: "m/s^2, at most 1000 (the simulator's bound of gravity)"}
      fine: {type: number, minimum: 1.0e-4, description: "m/s^2, >= 1e-4 (a bisection to it takes log2(step / fine) runs per edge)"}
      reference: {type: number, exclusiveMinimum: 0}
  pushmap:
    type: object
    additionalProperties: false
    required: [scenario, phases, step, max, fine, after, base_duration, verdict]
    properties:
      scenario: {$ref: "#/$defs/scenario"}
      phases:
        allOf:
          - {$ref: "#/$defs/whole1"}
          - {maximum: 64, description: "phases of a stride, at most 64 (each phase is two lines of pushes, each line max / step runs and a bisection)"}
      step: {type: number, minimum: 1, description: "N, >= 1 (max / step pushes per line; at most 100, pconfig.cross_check)"}
      max: {type: number, exclusiveMinimum: 0, maximum: 100000, description: "N, > 0 and <= 100000 (the largest push; far past any walker's)"}
      fine: {type: number, minimum: 0.01, description: "N, >= 0.01 (a bisection to it takes log2(step / fine) runs per line)"}
      after: {$ref: "#/$defs/seconds"}
      base_duration: {$ref: "#/$defs/seconds"}
      verdict: {type: number, exclusiveMinimum: 0, maximum: 100000, description: "N, > 0 and <= 100000 (a push judged at every phase)"}
  robust:
    type: object
    description: "the search toward Taga's adaptability (pipeline/taga/sweeps/robust.py, pipeline/rules/atlas.smk)"
    additionalProperties: false
    required: [enabled, walker, printed, jobs, max_evals, beyond_evals, starting_evals]
    properties:
      enabled: {type: boolean, description: "false: rule robust is no target"}
      walker: {type: string, pattern: "^[A-Za-z0-9_-]+$", description: "a name of `walkers:`, the walker searched from"}
      printed: {type: string, pattern: "^[A-Za-z0-9_-]+$", description: "a name of `walkers:`, the printed values the ranges are factors of"}
      jobs:
        allOf:
          - {$ref: "#/$defs/whole1"}
          - {maximum: 64, description: "simulator processes at once, at most 64"}
      max_evals: {type: integer, minimum: 1, maximum: 10000, description: "candidates at most (each about 90 runs)"}
      beyond_evals: {type: integer, minimum: 0, maximum: 10000, description: "candidates of the labelled step beyond Taga's ranges, 0: none"}
      starting_evals: {type: integer, minimum: 0, maximum: 10000, description: "candidates of the search that must walk from Appendix K, 0: none"}
  atlas:
    type: object
    description: "the adaptability atlas (pipeline/taga/sweeps/atlas.py, pipeline/rules/atlas.smk)"
    additionalProperties: false
    required: [enabled, walkers, parts, jobs, settings]
    properties:
      enabled: {type: boolean, description: "false: no atlas rule is a target"}
      walkers:
        type: array
        maxItems: 16
        items: {type: string, pattern: "^[A-Za-z0-9_-]+$"}
        description: "names of `walkers:` (at most 16; each atlas is a few thousand runs)"
      parts:
        type: array
        minItems: 1
        items: {enum: [atlas, causes, sensitivity]}
      jobs:
        allOf:
          - {$ref: "#/$defs/whole1"}
          - {maximum: 64, description: "simulator processes at once per atlas, at most 64"}
      settings:
        type: object
        description: "values of pipeline/taga/sweeps/atlas.py Settings on top of its defaults (the module refuses unknown keys)"
        propertyNames: {pattern: "^[a-z_0-9]+$"}
        additionalProperties: {type: [number, array]}
  floquet:
    type: object
    additionalProperties: false
    required: [duration, eps, phases, agree]
    properties:
      duration: {$ref: "#/$defs/seconds"}
      eps:
        type: array
        minItems: 1
        maxItems: 16
        description: "1 to 16 perturbations (each a floquet job)"
        items: {type: number, exclusiveMinimum: 0, maximum: 10,
                description: "a perturbation in units of each coordinate's scale, > 0 and <= 10 (taga floquet --eps: at most 10)"}
      phases: {type: integer, minimum: 1, maximum: 64, description: "starts within a time step, 1 to 64 (taga floquet --phases: 1 to 64)"}
      agree: {type: number, exclusiveMinimum: 0, maximum: 10, description: "a relative tolerance, > 0 and <= 10"}
  timestep:
    type: object
    additionalProperties: false
    required: [scenario, dt, gravity]
    properties:
      scenario: {$ref: "#/$defs/scenario"}
      cycle_scenario: {$ref: "#/$defs/scenario"}
      cycle_filters:
        type: array
        minItems: 1
        maxItems: 3
        uniqueItems: true
        items: {enum: ["off", bodies, sensed]}
        description: "the angular-velocity filter modes (thesis 3.6.1, eq. 3.2) the sweep from the cycle runs each step with; absent: the model's own"
      dt:
        type: array
        minItems: 1
        maxItems: 64
        description: "1 to 64 time steps (each a run per gravity mode)"
        items:
          type: number
          minimum: 1.0e-6
          maximum: 0.05
          description: "a time step in seconds, > 0 and <= 0.05 (the simulator's own bound, c/README.md \"Limits\"), and >= 1e-6 (below it a run is millions of steps a simulated second)"
      gravity: {type: array, minItems: 1, maxItems: 2, uniqueItems: true, items: {enum: [per_body, world]}}
  integrators:
    type: object
    additionalProperties: false
    required: [steady, substeps, robustness_rtol, robustness_solver, shadow_solver]
    properties:
      scenario: {$ref: "#/$defs/scenario", description: "the scenario the integrator runs are keys of (default steady)"}
      steady: {type: array, maxItems: 2, uniqueItems: true, items: {enum: [euler, cvode]}}
      substeps:
        type: array
        maxItems: 32
        description: "at most 32 numbers of sub-steps (each a steady walk beside a CVODE copy)"
        items:
          allOf:
            - {$ref: "#/$defs/whole1"}
            - {maximum: 1000, description: "Euler sub-steps of the rhythm generator per physics step, at most 1000 (the cost grows with it; the simulator takes up to 100000)"}
      robustness_groups: {$ref: "#/$defs/groups"}
      robustness_rtol: {type: number, minimum: 1.0e-12, exclusiveMaximum: 1, description: "a tolerance from 1e-12 (below it CVODE cannot meet it in doubles) to 1"}
      robustness_solver: {enum: [dense, diagonal]}
      shadow_solver: {enum: [dense, diagonal]}
      robustness_coarse: {$ref: "#/$defs/optional_grid"}
      gait_rtol: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "a fraction between 0 and 1"}
  joints:
    type: object
    description: "the thesis's joints beside ours (pipeline/taga/joints.py)"
    additionalProperties: false
    properties:
      thesis:
        type: object
        description: "a mapping of run-key axis to value"
        additionalProperties: {type: string}
      steady: {type: boolean}
      steady_duration: {$ref: "#/$defs/seconds"}
      robustness_groups: {$ref: "#/$defs/groups"}
      coarse: {$ref: "#/$defs/optional_grid"}

# Keys that need others (each message says which)
allOf:
  - if: {required: [gait]}
    then:
      properties:
        axes: {required: [duration, trace], description: "gait needs the run-key axes duration and trace"}
  - if: {required: [walkers], properties: {walkers: {minProperties: 1}}}
    then: {required: [functions]}
  - if: {required: [joints], properties: {joints: {required: [steady_duration]}}}
    then:
      properties:
        axes: {required: [duration], description: "joints.steady_duration needs the run-key axis duration"}
        durations: {not: {required: [steady]}, description: "joints.steady_duration: durations.steady would replace it"}
