# One rule runs one scenario with the overrides of its key into runs/<scenario>/<key>.
# It reruns when what feeds it changes: its parameter hash and the program version are
# params (make runs snakemake with --rerun-triggers params input code, not mtime). The
# simulator is $TAGA_BIN (make passes its BUILD's), else build/taga; a run may take
# run_timeout_s (config) before it is recorded as `timeout`.

rule run:
    input:
        scenario="params/scenarios/{scenario}.yaml",
        model=CFG["model"],
        models=stamps.model_files(),
        taga=TAGA,
        prefix=lambda w: pconfig.prefix_state(CFG, w.scenario, w.key),
    output:
        summary=f"{RES}/runs/{{scenario}}/{{key}}/summary.json",
    params:
        content=lambda w: stamps.content(CFG, w.scenario, w.key),
        args=lambda w: stamps.args(CFG, w.scenario, w.key),
        out=lambda w: f"{RES}/runs/{w.scenario}/{w.key}",
    benchmark:
        f"{RES}/runs/{{scenario}}/{{key}}/benchmark.tsv"
    log:
        f"{RES}/runs/{{scenario}}/{{key}}/run.log",
    resources:
        mem_mb=200,
        runtime=30,
    shell:
        "{PY} -m pipeline.taga.run_one --model {input.model} --scenario {input.scenario} "
        "--out {params.out} --timeout {CFG[run_timeout_s]} {params.args} 2> {log}"


# The prefix every run of a sweep shares: the scenario simulated once up to its scheduled
# change and saved there (taga run --save-state-at change); each run of the sweep continues
# from it bit for bit (README, "State snapshots"). A prefix that cannot be made leaves an
# empty file, and its runs start from t = 0.
rule prefix:
    input:
        scenario="params/scenarios/{scenario}.yaml",
        model=CFG["model"],
        models=stamps.model_files(),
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
