# The adaptability atlas of each walker of config `atlas.walkers` (pipeline/taga/sweeps/atlas.py):
# <results>/atlas/<name>/atlas.json, its runs cached in <results>/atlas/<name>/cache/ (a rerun
# redoes only the runs whose arguments changed). The report's walker starts from the main cycle
# state (rule cycle); another walker's atlas makes its own the same way. Reruns when the walker's
# files, the simulator, the atlas's code or the config's `atlas` block change.
rule atlas:
    input:
        model=lambda w: pconfig.walkers(CFG)[w.name],
        models=lambda w: pconfig.extends_chain(pconfig.walkers(CFG)[w.name]),
        state=lambda w: pconfig.atlas_state(CFG, w.name),
        taga=TAGA,
        code="pipeline/taga/sweeps/atlas.py",
    output: f"{RES}/atlas/{{name}}/atlas.json"
    params:
        out=lambda w: f"{RES}/atlas/{w.name}",
        args=lambda w: pconfig.atlas_args(CFG, w.name),
    log: f"{RES}/atlas/{{name}}.log"
    threads: pconfig.atlas_jobs(CFG)
    resources:
        mem_mb=600,
    shell:
        "{PY} -m pipeline.taga.sweeps.atlas --model {input.model} --out {params.out} {params.args} > {log} 2>&1"


# The search toward Taga's adaptability (pipeline/taga/sweeps/robust.py): <results>/robust/robust.json,
# its runs cached in <results>/robust/cache/. Reruns when its walkers, the simulator, its code or
# the config's `robust` block change.
rule robust:
    input:
        models=lambda w: pconfig.extends_chain(pconfig.walkers(CFG)[CFG["robust"]["walker"]]),
        taga=TAGA,
        code=["pipeline/taga/sweeps/robust.py", "pipeline/taga/sweeps/atlas.py"],
    output: f"{RES}/robust/robust.json"
    params:
        out=f"{RES}/robust",
        args=lambda w: pconfig.robust_args(CFG),
    log: f"{RES}/robust.log"
    threads: lambda w: int(CFG["robust"]["jobs"])
    resources:
        mem_mb=600,
    shell:
        "{PY} -m pipeline.taga.sweeps.robust --out {params.out} {params.args} > {log} 2>&1"


rule atlas_all:
    input: pconfig.atlas_targets(CFG)
