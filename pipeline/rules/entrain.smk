# Part II's entrainment (Taga 1995 Part II; pipeline/taga/sweeps/entrain.py): from each walker's
# converged cycle (config `entrain.walkers`, names of `walkers:`), the rhythmic input of
# params/inputs/rhythmic-input.yaml ramped on at `entrain.at` over a grid of amplitudes and of
# periods around the walker's stride; which periods the step cycle locks to, and where it still
# walks: <results>/entrain/entrain.json (its schema: the module's docstring). Not yet an input of
# the report: `snakemake -s pipeline/Snakefile results/entrain/entrain.json` makes it. Reruns when
# a walker's files, the input's layer, the simulator, the code or the config's block change.
rule entrain:
    input:
        models=lambda w: sorted({f for n in CFG["entrain"]["walkers"]
                                 for f in pconfig.extends_chain(pconfig.walkers(CFG)[n])}),
        layer="params/inputs/rhythmic-input.yaml",
        steady="params/thesis/steady.yaml",
        taga=TAGA,
        code=stamps.code_files("pipeline/taga/sweeps/entrain.py"),
    output: f"{RES}/entrain/entrain.json"
    params:
        code=lambda w: stamps.code_hash(stamps.code_files("pipeline/taga/sweeps/entrain.py"), CFG.get("entrain")),
        quick="1" if CFG.get("quick") else "0",
    log: f"{RES}/entrain/entrain.log"
    threads: 2
    resources:
        mem_mb=600,
    shell:
        "{PY} -m pipeline.taga.sweeps.entrain --out {output} --quick {params.quick} --jobs {threads} > {log} 2>&1"
