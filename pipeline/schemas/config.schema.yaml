# The pipeline's config (pipeline/config/config.yaml, with config-quick.yaml's top-level keys on top
# for QUICK=1), as JSON Schema (draft 2020-12, written in YAML). The Snakefile checks it with
# snakemake.utils.validate, every other Python loader with the jsonschema library
# (pipeline/taga/schemas.py, through pconfig.load and pconfig.check): the same file, the same
# messages (the key's path, what it is, the value found). What a schema cannot say stays in
# pconfig.check: a scenario, model or walker file exists, a grid's hi > lo, a grid contains its
# reference, a limit lies around its grid, fine <= step, a group named elsewhere is one of
# robustness.groups, a whole number is written without a decimal point.
# No `default:` here: snakemake.utils.validate would write defaults into the config, and the
# config is part of what the report is keyed on.
$schema: "https://json-schema.org/draft/2020-12/schema"
title: the pipeline config
type: object
additionalProperties: false
required: [model, results, run_timeout_s, axes, extra_sets, durations, model_sets, traced, trace_every,
           single, robustness, slopes, gravity, timestep, integrators, stable]

$defs:
  seconds: {type: number, exclusiveMinimum: 0, description: "seconds, a number > 0"}
  positive: {type: number, exclusiveMinimum: 0, description: "a number > 0"}
  whole1: {type: integer, minimum: 1, description: "a whole number >= 1"}
  name: {type: string, minLength: 1}
  scenario: {type: string, minLength: 1, description: "a scenario of params/scenarios (its file name without .yaml)"}
  scenarios: {type: array, items: {$ref: "#/$defs/scenario"}, description: "a list of scenarios"}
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
    description: "a list of robustness groups (names of robustness.groups)"
    items: {$ref: "#/$defs/name"}

properties:
  quick: {type: boolean, description: "set by pconfig.load when config-quick.yaml is on top"}
  model: {type: string, minLength: 1, description: "the model file every experiment runs on"}
  walkers:
    type: object
    description: "a mapping of names (letters, digits, - and _) to model files"
    propertyNames: {pattern: "^[A-Za-z0-9_-]+$"}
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
  run_timeout_s: {type: number, exclusiveMinimum: 0, description: "seconds a run may take, a number > 0"}
  prefixes: {type: boolean, description: "true or false"}
  cycle:
    type: object
    additionalProperties: false
    required: [at, load]
    description: "chapter 4 on the converged cycle: the unchanged walk saved at `at` s (rule cycle), every scheduled change fired there, the `load` scenarios started from it"
    properties:
      at: {type: number, exclusiveMinimum: 0, maximum: 600, description: "seconds, > 0 and at most 600: the cycle state's time, where every scheduled change fires"}
      load: {$ref: "#/$defs/scenarios"}
  batch_size: {$ref: "#/$defs/whole1"}
  batch_jobs: {$ref: "#/$defs/whole1"}
  axes:
    type: object
    description: "run-key axis names (identifiers) -> parameter paths"
    propertyNames: {pattern: "^[A-Za-z_][A-Za-z0-9_]*$"}
    additionalProperties: {type: string, pattern: "^[A-Za-z0-9_.]+$", description: "a parameter path"}
    # the edges' confirmations and the push map set these
    required: [horizon, stop, duration, fx, at]
  extra_sets:
    type: object
    description: "parameter path -> value, given to every run"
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
    additionalProperties: {type: array, items: {type: string, minLength: 1}}
  trace_every: {$ref: "#/$defs/seconds"}
  gait:
    type: object
    description: "{scenario, duration, trace_every}: the gait card's run"
    additionalProperties: false
    required: [scenario, duration, trace_every]
    properties:
      scenario: {$ref: "#/$defs/scenario"}
      duration: {$ref: "#/$defs/seconds"}
      trace_every: {$ref: "#/$defs/seconds"}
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
      confirm_steps: {type: integer, minimum: 0, description: "a whole number >= 0"}
  robustness:
    type: object
    additionalProperties: false
    required: [groups, coarse, fine, reference, limit]
    properties:
      groups:
        type: object
        description: "group name -> its scenario"
        minProperties: 1
        additionalProperties: {$ref: "#/$defs/scenario"}
      coarse: {$ref: "#/$defs/grid"}
      fine: {type: number, exclusiveMinimum: 0, description: "the fine step, > 0 and at most the coarse step"}
      reference: {type: number}
      limit: {$ref: "#/$defs/limits"}
  slopes:
    type: object
    additionalProperties: false
    required: [sweeps, coarse, fine, reference, limit]
    properties:
      sweeps:
        type: object
        additionalProperties:
          type: object
          additionalProperties: false
          required: [scenario, sign]
          properties:
            scenario: {$ref: "#/$defs/scenario"}
            sign: {enum: [1, -1], description: "1 (up) or -1 (down)"}
      coarse: {$ref: "#/$defs/grid"}
      fine: {type: number, exclusiveMinimum: 0, description: "degrees, > 0 and at most the coarse step"}
      reference: {type: number}
      limit: {type: number, description: "degrees, at least the coarse scan's end"}
  gravity:
    type: object
    additionalProperties: false
    required: [sweeps, fine, reference]
    properties:
      sweeps:
        type: object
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
            limit:
              $ref: "#/$defs/limits"
              properties:
                lo: {type: number, exclusiveMinimum: 0, description: "gravity is > 0"}
      fine: {type: number, exclusiveMinimum: 0}
      reference: {type: number, exclusiveMinimum: 0}
  pushmap:
    type: object
    additionalProperties: false
    required: [scenario, phases, step, max, fine, after, base_duration, verdict]
    properties:
      scenario: {$ref: "#/$defs/scenario"}
      phases: {$ref: "#/$defs/whole1"}
      step: {type: number, exclusiveMinimum: 0, description: "N, a number > 0"}
      max: {type: number, exclusiveMinimum: 0, description: "N, a number > 0"}
      fine: {type: number, exclusiveMinimum: 0, description: "N, a number > 0"}
      after: {$ref: "#/$defs/seconds"}
      base_duration: {$ref: "#/$defs/seconds"}
      verdict: {type: number, exclusiveMinimum: 0, description: "N, a number > 0"}
  floquet:
    type: object
    additionalProperties: false
    required: [duration, eps, phases, agree]
    properties:
      duration: {$ref: "#/$defs/seconds"}
      eps: {type: array, minItems: 1, items: {$ref: "#/$defs/positive"}}
      phases: {$ref: "#/$defs/whole1"}
      agree: {type: number, exclusiveMinimum: 0, description: "a relative tolerance, > 0"}
  timestep:
    type: object
    additionalProperties: false
    required: [scenario, dt, gravity]
    properties:
      scenario: {$ref: "#/$defs/scenario"}
      cycle_scenario: {$ref: "#/$defs/scenario"}
      dt:
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 0.05, description: "a time step in seconds, > 0 and <= 0.05"}
      gravity: {type: array, items: {enum: [per_body, world]}}
  integrators:
    type: object
    additionalProperties: false
    required: [steady, substeps, robustness_rtol, robustness_solver, shadow_solver]
    properties:
      steady: {type: array, items: {enum: [euler, cvode]}}
      substeps: {type: array, items: {$ref: "#/$defs/whole1"}}
      robustness_groups: {$ref: "#/$defs/groups"}
      robustness_rtol: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "a tolerance between 0 and 1"}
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
