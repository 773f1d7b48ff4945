# The shipped walkers' function checks and gait cards (pipeline/taga/analysis/functions.py --gait), for
# the report's first page: <results>/walkers/<name>/functions.json, the baseline run and its card
# in <results>/walkers/<name>/baseline/. Reruns when the walker's files (it and what it extends),
# the simulator, the checks' code or the config's functions timing change.
rule walker_functions:
    input:
        model=lambda w: pconfig.walkers(CFG)[w.name],
        models=lambda w: pconfig.extends_chain(pconfig.walkers(CFG)[w.name]),
        taga=TAGA,
        code=reportplan.FUNCTIONS_CODE,
    output: f"{RES}/walkers/{{name}}/functions.json"
    params:
        out=lambda w: f"{RES}/walkers/{w.name}",
        code=reportplan.functions_stamp(CFG),
    log: f"{RES}/walkers/{{name}}.log"
    resources:
        mem_mb=600,
    shell:
        "{PY} -m pipeline.taga.analysis.functions {input.model} --at {CFG[functions][at]} --after {CFG[functions][after]} "
        "--out {params.out} --jobs 1 --gait --taga {TAGA} > {log} 2>&1"
