# Sweeps: a coarse grid (a checkpoint), then the search between coarse neighbours of different
# stability (rules/search.smk); the stable intervals of each sweep in sweeps/<kind>/<name>.json. Each
# step waits for the batches that run its runs (pipeline/taga/sweeps/batch.py) and reads their summaries.

# Each sweep step is keyed on its code (pipeline/taga/sweeps/sweep_step.py and what it imports) by a
# param: a change to it redoes the steps (not their runs, which are keyed on their parameters).
SWEEP_CODE = stamps.code_hash(stamps.code_files("pipeline/taga/sweeps/sweep_step.py"))
SWEEP_KIND = "|".join(pconfig.SWEEP_KINDS)  # the {kind} of the rule pair below


def _step(key):
    """A sweep step's argument of its kind (pconfig.sweep_step_args: axis, fine, reference)."""
    return lambda w: pconfig.sweep_step_args(CFG, w.kind, w.name)[key]


# Every kind of pconfig.SWEEP_KINDS: robustness, slopes, gravity, robustness-cvode (the
# robustness sweep with CVODE as the rhythm generator's integrator) and robustness-joints (with
# the thesis's joints: pipeline/taga/joints.py). The range is a checkpoint too: the CVODE
# sweep's dense-solver runs (below) are read from it.
checkpoint sweep_coarse:
    input: _waits("coarse.{kind}.{name}")
    output: f"{RES}/sweeps/{{kind}}/{{name}}.coarse.json"
    wildcard_constraints:
        kind=SWEEP_KIND,
    params:
        axis=_step("axis"),
        fine=_step("fine"),
        summaries=_reads("coarse.{kind}.{name}"),
        code=SWEEP_CODE,
    shell: "{PY} -m pipeline.taga.sweeps.sweep_step coarse --axis {params.axis} --fine {params.fine} --out {output} {VALIDATE} {params.summaries}"


checkpoint sweep_range:
    input: _waits("coarse.{kind}.{name}", "fine.{kind}.{name}")
    output: f"{RES}/sweeps/{{kind}}/{{name}}.json"
    wildcard_constraints:
        kind=SWEEP_KIND,
    params:
        axis=_step("axis"),
        reference=_step("reference"),
        summaries=_reads("coarse.{kind}.{name}", "fine.{kind}.{name}"),
        code=SWEEP_CODE,
    shell: "{PY} -m pipeline.taga.sweeps.sweep_step final --axis {params.axis} --reference {params.reference} --out {output} {VALIDATE} {params.summaries}"


# The diagonal CVODE sweep's verdicts at its edges, again with the dense solver.
rule robustness_cvode_dense:
    input:
        final=f"{RES}/sweeps/robustness-cvode/{{name}}.json",
        batches=_waits("dense.robustness-cvode.{name}"),
    output: f"{RES}/sweeps/robustness-cvode/{{name}}.dense.json"
    params:
        summaries=_reads("dense.robustness-cvode.{name}"),
        code=SWEEP_CODE,
    shell: "{PY} -m pipeline.taga.sweeps.sweep_step solvers --axis factor --final {input.final} --out {output} {VALIDATE} {params.summaries}"
