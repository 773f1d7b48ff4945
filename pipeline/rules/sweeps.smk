# Sweeps: a coarse grid (a checkpoint), then every fine step between coarse neighbours of
# different stability; the stable intervals of each sweep in sweeps/<kind>/<name>.json. Each
# step waits for the batches that run its runs (pipeline/taga/batch.py) and reads their summaries.

# Each sweep step is keyed on its code (pipeline/taga/sweep_step.py and what it imports) by a
# param: a change to it redoes the steps (not their runs, which are keyed on their parameters).
SWEEP_CODE = stamps.code_hash(stamps.code_files("pipeline/taga/sweep_step.py"))


def _waits(*steps):
    return lambda w: batch.manifests(CFG, [s.format(name=w.name) for s in steps], _read)


def _reads(*steps):
    return lambda w: batch.summaries(CFG, [s.format(name=w.name) for s in steps], _read)


checkpoint robustness_coarse:
    input: _waits("coarse.robustness.{name}")
    output: f"{RES}/sweeps/robustness/{{name}}.coarse.json"
    params:
        summaries=_reads("coarse.robustness.{name}"),
        code=SWEEP_CODE,
    shell: "{PY} -m pipeline.taga.sweep_step coarse --axis factor --fine {CFG[robustness][fine]} --out {output} {VALIDATE} {params.summaries}"


rule robustness_range:
    input: _waits("coarse.robustness.{name}", "fine.robustness.{name}")
    output: f"{RES}/sweeps/robustness/{{name}}.json"
    params:
        reference=pconfig.sweep_reference(CFG, "robustness"),
        summaries=_reads("coarse.robustness.{name}", "fine.robustness.{name}"),
        code=SWEEP_CODE,
    shell: "{PY} -m pipeline.taga.sweep_step final --axis factor --reference {params.reference} --out {output} {VALIDATE} {params.summaries}"


checkpoint slopes_coarse:
    input: _waits("coarse.slopes.{name}")
    output: f"{RES}/sweeps/slopes/{{name}}.coarse.json"
    params:
        fine=lambda w: pconfig.slope_fine(CFG, w.name),
        summaries=_reads("coarse.slopes.{name}"),
        code=SWEEP_CODE,
    shell: "{PY} -m pipeline.taga.sweep_step coarse --axis value --fine {params.fine} --out {output} {VALIDATE} {params.summaries}"


rule slopes_range:
    input: _waits("coarse.slopes.{name}", "fine.slopes.{name}")
    output: f"{RES}/sweeps/slopes/{{name}}.json"
    params:
        reference=pconfig.sweep_reference(CFG, "slopes"),
        summaries=_reads("coarse.slopes.{name}", "fine.slopes.{name}"),
        code=SWEEP_CODE,
    shell: "{PY} -m pipeline.taga.sweep_step final --axis value --reference {params.reference} --out {output} {VALIDATE} {params.summaries}"


checkpoint gravity_coarse:
    input: _waits("coarse.gravity.{name}")
    output: f"{RES}/sweeps/gravity/{{name}}.coarse.json"
    params:
        summaries=_reads("coarse.gravity.{name}"),
        code=SWEEP_CODE,
    shell: "{PY} -m pipeline.taga.sweep_step coarse --axis value --fine {CFG[gravity][fine]} --out {output} {VALIDATE} {params.summaries}"


rule gravity_range:
    input: _waits("coarse.gravity.{name}", "fine.gravity.{name}")
    output: f"{RES}/sweeps/gravity/{{name}}.json"
    params:
        reference=pconfig.sweep_reference(CFG, "gravity"),
        summaries=_reads("coarse.gravity.{name}", "fine.gravity.{name}"),
        code=SWEEP_CODE,
    shell: "{PY} -m pipeline.taga.sweep_step final --axis value --reference {params.reference} --out {output} {VALIDATE} {params.summaries}"


# Issue 6: the same robustness sweep with CVODE as the rhythm generator's integrator.
checkpoint robustness_cvode_coarse:
    input: _waits("coarse.robustness-cvode.{name}")
    output: f"{RES}/sweeps/robustness-cvode/{{name}}.coarse.json"
    params:
        summaries=_reads("coarse.robustness-cvode.{name}"),
        code=SWEEP_CODE,
    shell: "{PY} -m pipeline.taga.sweep_step coarse --axis factor --fine {CFG[robustness][fine]} --out {output} {VALIDATE} {params.summaries}"


checkpoint robustness_cvode_range:
    input: _waits("coarse.robustness-cvode.{name}", "fine.robustness-cvode.{name}")
    output: f"{RES}/sweeps/robustness-cvode/{{name}}.json"
    params:
        reference=pconfig.sweep_reference(CFG, "robustness"),
        summaries=_reads("coarse.robustness-cvode.{name}", "fine.robustness-cvode.{name}"),
        code=SWEEP_CODE,
    shell: "{PY} -m pipeline.taga.sweep_step final --axis factor --reference {params.reference} --out {output} {VALIDATE} {params.summaries}"


# The diagonal CVODE sweep's verdicts at its edges, again with the dense solver.
rule robustness_cvode_dense:
    input:
        final=f"{RES}/sweeps/robustness-cvode/{{name}}.json",
        batches=_waits("dense.robustness-cvode.{name}"),
    output: f"{RES}/sweeps/robustness-cvode/{{name}}.dense.json"
    params:
        summaries=_reads("dense.robustness-cvode.{name}"),
        code=SWEEP_CODE,
    shell: "{PY} -m pipeline.taga.sweep_step solvers --axis factor --final {input.final} --out {output} {VALIDATE} {params.summaries}"
