# Sweeps: a coarse grid (a checkpoint), then every fine step between coarse neighbours of
# different stability; the stable intervals of each sweep in sweeps/<kind>/<name>.json.

def _summaries(runs):
    return [f"{RES}/{r}/summary.json" for r in runs]


def _refined(kind, name):
    ck = getattr(checkpoints, f"{kind.replace('-', '_')}_coarse").get(name=name).output[0]
    return _summaries(pconfig.sweep_runs(CFG, kind, name, json.loads(Path(ck).read_text())["refine"]))


checkpoint robustness_coarse:
    input: lambda w: _summaries(pconfig.robustness_coarse(CFG, w.name))
    output: f"{RES}/sweeps/robustness/{{name}}.coarse.json"
    shell: "{PY} -m pipeline.taga.sweep_step coarse --axis factor --fine {CFG[robustness][fine]} --out {output} {VALIDATE} {input}"


rule robustness_range:
    input:
        coarse=lambda w: _summaries(pconfig.robustness_coarse(CFG, w.name)),
        fine=lambda w: _refined("robustness", w.name),
    output: f"{RES}/sweeps/robustness/{{name}}.json"
    params: reference=pconfig.sweep_reference(CFG, "robustness")
    shell: "{PY} -m pipeline.taga.sweep_step final --axis factor --reference {params.reference} --out {output} {VALIDATE} {input}"


checkpoint slopes_coarse:
    input: lambda w: _summaries(pconfig.slope_coarse(CFG, w.name))
    output: f"{RES}/sweeps/slopes/{{name}}.coarse.json"
    params: fine=lambda w: pconfig.slope_fine(CFG, w.name)
    shell: "{PY} -m pipeline.taga.sweep_step coarse --axis value --fine {params.fine} --out {output} {VALIDATE} {input}"


rule slopes_range:
    input:
        coarse=lambda w: _summaries(pconfig.slope_coarse(CFG, w.name)),
        fine=lambda w: _refined("slopes", w.name),
    output: f"{RES}/sweeps/slopes/{{name}}.json"
    params: reference=pconfig.sweep_reference(CFG, "slopes")
    shell: "{PY} -m pipeline.taga.sweep_step final --axis value --reference {params.reference} --out {output} {VALIDATE} {input}"


checkpoint gravity_coarse:
    input: lambda w: _summaries(pconfig.gravity_coarse(CFG, w.name))
    output: f"{RES}/sweeps/gravity/{{name}}.coarse.json"
    shell: "{PY} -m pipeline.taga.sweep_step coarse --axis value --fine {CFG[gravity][fine]} --out {output} {VALIDATE} {input}"


rule gravity_range:
    input:
        coarse=lambda w: _summaries(pconfig.gravity_coarse(CFG, w.name)),
        fine=lambda w: _refined("gravity", w.name),
    output: f"{RES}/sweeps/gravity/{{name}}.json"
    params: reference=pconfig.sweep_reference(CFG, "gravity")
    shell: "{PY} -m pipeline.taga.sweep_step final --axis value --reference {params.reference} --out {output} {VALIDATE} {input}"


# Issue 6: the same robustness sweep with CVODE as the rhythm generator's integrator.
checkpoint robustness_cvode_coarse:
    input: lambda w: _summaries(pconfig.robustness_coarse_cvode(CFG, w.name))
    output: f"{RES}/sweeps/robustness-cvode/{{name}}.coarse.json"
    shell: "{PY} -m pipeline.taga.sweep_step coarse --axis factor --fine {CFG[robustness][fine]} --out {output} {VALIDATE} {input}"


checkpoint robustness_cvode_range:
    input:
        coarse=lambda w: _summaries(pconfig.robustness_coarse_cvode(CFG, w.name)),
        fine=lambda w: _refined("robustness-cvode", w.name),
    output: f"{RES}/sweeps/robustness-cvode/{{name}}.json"
    params: reference=pconfig.sweep_reference(CFG, "robustness")
    shell: "{PY} -m pipeline.taga.sweep_step final --axis factor --reference {params.reference} --out {output} {VALIDATE} {input}"


# The diagonal CVODE sweep's verdicts at its edges, again with the dense solver.
rule robustness_cvode_dense:
    input:
        final=f"{RES}/sweeps/robustness-cvode/{{name}}.json",
        dense=lambda w: _summaries(pconfig.robustness_cvode_dense(CFG, w.name, json.loads(
            Path(checkpoints.robustness_cvode_range.get(name=w.name).output[0]).read_text()))),
    output: f"{RES}/sweeps/robustness-cvode/{{name}}.dense.json"
    shell: "{PY} -m pipeline.taga.sweep_step solvers --axis factor --final {input.final} --out {output} {VALIDATE} {input.dense}"
