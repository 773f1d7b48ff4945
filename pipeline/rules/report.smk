# The report: figures and tables from the runs, as HTML and PDF (report/build.py). Each
# section that draws figures is its own job, run as soon as its runs are done; the last job
# merges them (pipeline/taga/reportplan.py).

rule report_part:
    input: lambda w: reportplan.part_inputs(CFG, w.part)
    output: f"{RES}/report-parts/{{part}}.json"
    params:
        quick="--quick" if CFG.get("quick") else "",
    shell: "{PY} report/build.py --results {RES} --model {CFG[model]} {params.quick} --part {wildcards.part} --out {output}"


rule report:
    input:
        reportplan.report_inputs(CFG),
        parts=reportplan.part_files(CFG),
    # update(): Snakemake neither deletes the previous report before the job nor after a
    # failure; build.py writes report.part/ and swaps it in when complete.
    output:
        html=update(f"{RES}/report/index.html"),
        pdf=update(f"{RES}/report/report.pdf"),
        numbers=update(f"{RES}/report/numbers.json"),
    params:
        quick="--quick" if CFG.get("quick") else "",
    shell: "{PY} report/build.py --results {RES} --model {CFG[model]} {params.quick} --parts {RES}/report-parts"


rule regress:
    input:
        sweeps=reportplan.sweep_files(CFG, ("robustness",)),
        steady=batch.manifests_of(CFG, ["runs/steady/default"]),
    output: f"{RES}/regress/measures.json"
    params: steady=f"{RES}/runs/steady/default/summary.json"
    shell: "{PY} -m pipeline.taga.regress collect --sweeps {input.sweeps} --steady {params.steady} --out {output} {VALIDATE}"
