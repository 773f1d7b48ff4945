# The report: figures and tables from the runs, as HTML and PDF (report/build.py).

def report_inputs(w=None):
    runs = pconfig.single_runs(CFG) + pconfig.timestep_runs(CFG) + pconfig.integrator_runs(CFG)
    runs += pconfig.traced_runs(CFG)
    sweeps = [f"{RES}/sweeps/robustness/{g}.json" for g in CFG["robustness"]["groups"]]
    sweeps += [f"{RES}/sweeps/slopes/{s}.json" for s in CFG["slopes"]["sweeps"]]
    sweeps += [f"{RES}/sweeps/gravity/{s}.json" for s in CFG["gravity"]["sweeps"]]
    sweeps += [f"{RES}/sweeps/robustness-cvode/{g}.json" for g in CFG["integrators"].get("robustness_groups") or []]
    sweeps += [f"{RES}/sweeps/robustness-cvode/{g}.dense.json" for g in CFG["integrators"].get("robustness_groups") or []]
    return sorted(set(f"{RES}/{r}/summary.json" for r in runs)) + sweeps


rule report:
    input: report_inputs
    # update(): Snakemake neither deletes the previous report before the job nor after a
    # failure; build.py writes report.part/ and swaps it in when complete.
    output:
        html=update(f"{RES}/report/index.html"),
        pdf=update(f"{RES}/report/report.pdf"),
        numbers=update(f"{RES}/report/numbers.json"),
    params:
        quick="--quick" if CFG.get("quick") else "",
    shell: "{PY} report/build.py --results {RES} --model {CFG[model]} {params.quick}"


rule regress:
    input:
        sweeps=[f"{RES}/sweeps/robustness/{g}.json" for g in CFG["robustness"]["groups"]],
        steady=f"{RES}/runs/steady/default/summary.json",
    output: f"{RES}/regress/measures.json"
    shell: "{PY} -m pipeline.taga.regress collect --sweeps {input.sweeps} --steady {input.steady} --out {output} {VALIDATE}"
