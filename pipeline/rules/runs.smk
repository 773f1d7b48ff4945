# One job runs a batch of runs (pipeline/taga/sweeps/batch.py): the runs of a step of the plan (a
# sweep's coarse grid or refinement, the single runs, ...) dealt to a few batches, each run
# its own taga process into runs/<scenario>/<key> with its own run.log, its failures recorded
# in its summary.json (pipeline/taga/run/run_one.py). The job's output is the batch's manifest.
# It reruns when what feeds one of its runs changes: every run's parameter hash, the program
# version and its arguments are params (make runs snakemake with --rerun-triggers params input
# code, not mtime); it then redoes only the runs whose summary is not valid for them. The
# simulator is $TAGA_BIN (make passes its BUILD's), else build/taga; a run may take
# run_timeout_s (config) before it is recorded as `timeout`.

rule run:
    input:
        scenarios=lambda w: batch.scenario_files(CFG, w.batch, _read),
        model=CFG["model"],
        models=MODEL_CHAIN,
        taga=TAGA,
        prefixes=lambda w: batch.prefix_states(CFG, w.batch, _read),
        plan=lambda w: [_checkpoint(*c) for c in batch.checkpoints_read(w.batch)],
    output:
        manifest=f"{RES}/batches/{{batch}}.json",
    params:
        content=lambda w: batch.content(CFG, w.batch, _read),
    log:
        f"{RES}/batches/{{batch}}.log",
    resources:
        mem_mb=300,
        runtime=lambda w: batch.runtime_min(CFG, w.batch, _read),
    shell:
        "{PY} -m pipeline.taga.sweeps.batch --batch {wildcards.batch} --out {output.manifest} --results {RES} {VALIDATE} 2> {log}"


# The prefix every run of a sweep shares: the scenario simulated once up to its scheduled
# change and saved there (taga run --save-state-at change); each run of the sweep continues
# from it bit for bit (c/README.md, "State snapshots"). A prefix that cannot be made leaves an
# empty file, and its runs start from t = 0.
rule prefix:
    input:
        scenario=lambda w: naming.scenario_file(w.scenario),
        model=CFG["model"],
        models=MODEL_CHAIN,
        taga=TAGA,
    output:
        state=f"{RES}/prefix/{{scenario}}/{{key}}.state",
    params:
        content=lambda w: stamps.run_hash(CFG, w.scenario, w.key),
        sets=lambda w: stamps.prefix_args(CFG, w.scenario, w.key),
        out=lambda w: f"{RES}/prefix/{w.scenario}/{w.key}",
    log:
        f"{RES}/prefix/{{scenario}}/{{key}}.log",
    resources:
        mem_mb=200,
        runtime=30,
    shell:
        "{TAGA} run {input.model} {input.scenario} {params.sets} --no-trace --quiet --out {params.out} "
        "--save-state {output.state} --save-state-at change 2> {log} || : > {output.state}"


# The walker's converged cycle (config `cycle`, pipeline/taga/run/cycle.py): the unchanged walk to
# cycle.at, saved there; it fails when the gait has not converged by then. The runs whose change
# fires at cycle.at go on from it (the same runs as from t = 0), the `cycle.load` scenarios start
# from it with their own numerics or states.
rule cycle:
    input:
        scenario="params/thesis/steady.yaml",
        model=CFG["model"],
        models=MODEL_CHAIN,
        taga=TAGA,
    output:
        state=pconfig.cycle_files(CFG)[0],
        info=pconfig.cycle_files(CFG)[1],
    params:
        content=lambda w: stamps.cycle_content(CFG),
        out=f"{RES}/cycle",
    log:
        f"{RES}/cycle/cycle.log",
    resources:
        mem_mb=300,
        runtime=10,
    shell:
        "{PY} -m pipeline.taga.run.cycle --out {params.out} {VALIDATE} 2> {log}"
