# The searches after each sweep's coarse grid, the long confirmations of its edges, and the
# push-phase map (pipeline/taga/sweeps/search.py, pushmap.py). A search job runs the points of
# one task (a bisection of an edge, or an extension past a stable end of the scan) one after the
# other, each its own cached run; the sweep's final step reads their results
# (sweeps/KIND/NAME.search.J.json, one per task of the coarse checkpoint). The edges of the range
# containing the reference are then confirmed by `stable.confirm`-second runs on either side
# (sweeps/KIND/NAME.edge.lo|hi.json, merged into NAME.confirm.json).

SEARCH_CODE = stamps.code_hash(stamps.code_files("pipeline/taga/sweeps/search.py", "pipeline/taga/sweeps/pushmap.py",
                                                 "pipeline/taga/sweeps/sweep_step.py"))


rule sweep_search:
    input:
        coarse=lambda w: _checkpoint(w.kind, w.name, "coarse"),
        prefixes=lambda w: search.prefix_inputs(CFG, w.kind, w.name, _read),
        model=CFG["model"],
        models=MODEL_CHAIN,
        taga=TAGA,
    output: f"{RES}/sweeps/{{kind}}/{{name}}.search.{{task}}.json"
    wildcard_constraints:
        kind="[^./]+",
        task="[0-9]+",
    params:
        content=lambda w: search.content(CFG, w.kind, w.name, f"task {w.task}: " + json.dumps(
            (_read(w.kind, w.name, "coarse")["tasks"] + [None])[int(w.task)]), _read),
        code=SEARCH_CODE,
    log: f"{RES}/sweeps/{{kind}}/{{name}}.search.{{task}}.log"
    resources:
        mem_mb=300,
        runtime=60,
    shell:
        "{PY} -m pipeline.taga.sweeps.search task --kind {wildcards.kind} --name {wildcards.name} --task {wildcards.task} "
        "--out {output} --results {RES} {VALIDATE} 2> {log}"


rule sweep_confirm:
    input:
        final=f"{RES}/sweeps/{{kind}}/{{name}}.json",
        model=CFG["model"],
        models=MODEL_CHAIN,
        taga=TAGA,
    output: f"{RES}/sweeps/{{kind}}/{{name}}.edge.{{side}}.json"
    wildcard_constraints:
        kind="[^./]+",
        side="lo|hi",
    params:
        content=lambda w: search.content(CFG, w.kind, w.name, f"confirm {w.side}", _read),
        code=SEARCH_CODE,
    log: f"{RES}/sweeps/{{kind}}/{{name}}.edge.{{side}}.log"
    resources:
        mem_mb=300,
        runtime=60,
    shell:
        "{PY} -m pipeline.taga.sweeps.search confirm --kind {wildcards.kind} --name {wildcards.name} --side {wildcards.side} "
        "--out {output} --results {RES} {VALIDATE} 2> {log}"


rule sweep_confirmed:
    input:
        lo=f"{RES}/sweeps/{{kind}}/{{name}}.edge.lo.json",
        hi=f"{RES}/sweeps/{{kind}}/{{name}}.edge.hi.json",
    output: f"{RES}/sweeps/{{kind}}/{{name}}.confirm.json"
    wildcard_constraints:
        kind="[^./]+",
    params: code=SEARCH_CODE,
    shell: "{PY} -m pipeline.taga.sweeps.search merge --out {output} {input.lo} {input.hi}"


# The push-phase map: the phases from the unpushed walk, the grid of pushes, the bisections of
# the smallest fatal push per direction, the map.
checkpoint pushmap_phases:
    input: lambda w: batch.manifests_of(CFG, [pushmap.base_run(CFG)])
    output: f"{RES}/sweeps/pushmap/{{name}}.phases.json"
    params:
        base=lambda w: f"{RES}/{pushmap.base_run(CFG)}/summary.json",
        code=SEARCH_CODE,
    shell: "{PY} -m pipeline.taga.sweeps.pushmap phases --base {params.base} --out {output} {VALIDATE}"


checkpoint pushmap_coarse:
    input:
        batches=_waits("coarse.pushmap.{name}"),
        phases=f"{RES}/sweeps/pushmap/{{name}}.phases.json",
    output: f"{RES}/sweeps/pushmap/{{name}}.coarse.json"
    params:
        summaries=_reads("coarse.pushmap.{name}"),
        code=SEARCH_CODE,
    shell: "{PY} -m pipeline.taga.sweeps.pushmap coarse --phases {input.phases} --out {output} {VALIDATE} {params.summaries}"


rule pushmap_range:
    input:
        coarse=f"{RES}/sweeps/pushmap/{{name}}.coarse.json",
        phases=f"{RES}/sweeps/pushmap/{{name}}.phases.json",
        searches=lambda w: batch.search_outputs(CFG, "pushmap", w.name, _read),
    output: f"{RES}/sweeps/pushmap/{{name}}.json"
    params: code=SEARCH_CODE,
    shell: "{PY} -m pipeline.taga.sweeps.pushmap final --phases {input.phases} --coarse {input.coarse} --out {output} {VALIDATE} {input.searches}"


# The Floquet multipliers of the steady gait at each perturbation of config `floquet` (taga
# floquet: the return map's Jacobian at a converged right heel strike).
rule floquet:
    input:
        model=CFG["model"],
        models=MODEL_CHAIN,
        taga=TAGA,
    output: f"{RES}/floquet/eps={{eps}}/floquet.json"
    wildcard_constraints:
        eps="[0-9.]+",
    params:
        content=lambda w: search.floquet_content(CFG, w.eps),
        out=lambda w: f"{RES}/floquet/eps={w.eps}",
    log: f"{RES}/floquet/eps={{eps}}.log"
    resources:
        mem_mb=300,
        runtime=30,
    shell:
        "{TAGA} floquet {input.model} --duration {CFG[floquet][duration]} --eps {wildcards.eps} "
        "--phases {CFG[floquet][phases]} --out {params.out} --quiet 2> {log}"
