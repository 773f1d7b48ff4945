# The report: figures and tables from the runs, as HTML and PDF (report/build.py). Each
# section that draws figures is its own job, run as soon as its runs are done; the last job
# merges them (pipeline/taga/reportplan.py).

# Both rules also read the report's code, template, reference values and config
# (reportplan.report_code), and take their hash as a param: a change to any rebuilds the report.
rule report_part:
    input:
        lambda w: reportplan.part_inputs(CFG, w.part, _read),
        code=reportplan.report_code(CFG),
    output: f"{RES}/report-parts/{{part}}.json"
    params:
        quick="--quick" if CFG.get("quick") else "",
        code=reportplan.report_stamp(CFG),
    shell: "{PY} -m report.build --results {RES} --model {CFG[model]} {params.quick} --part {wildcards.part} --out {output}"


rule report:
    input:
        reportplan.report_inputs(CFG),
        parts=reportplan.part_files(CFG),
        code=reportplan.report_code(CFG),
    # update(): Snakemake neither deletes the previous report before the job nor after a
    # failure; build.py writes report.part/ and swaps it in when complete.
    output:
        html=update(f"{RES}/report/index.html"),
        pdf=update(f"{RES}/report/report.pdf"),
        numbers=update(f"{RES}/report/numbers.json"),
    params:
        quick="--quick" if CFG.get("quick") else "",
        code=reportplan.report_stamp(CFG),
    shell: "{PY} -m report.build --results {RES} --model {CFG[model]} {params.quick} --parts {RES}/report-parts"


# The nightly regression's measures: the robustness ranges, the steady walk, and every other
# experiment's headline numbers and every claim's verdict from the report (its numbers.json).
rule regress:
    input:
        sweeps=reportplan.sweep_files(CFG, ("robustness",)),
        confirm=reportplan.confirm_files(CFG, ("robustness",)),
        steady=batch.manifests_of(CFG, ["runs/steady/default"]),
        numbers=f"{RES}/report/numbers.json",
    output: f"{RES}/regress/measures.json"
    params: steady=f"{RES}/runs/steady/default/summary.json"
    shell: "{PY} -m pipeline.taga.regress collect --sweeps {input.sweeps} --confirm {input.confirm} --steady {params.steady} --numbers {input.numbers} --out {output} {VALIDATE}"


# The gait card of the steady walk (pipeline/taga/analysis/gait.py), for the report's "Does it walk
# like a person?": gait.json and gait.png beside the run's trace.
if pconfig.gait_run(CFG):
    rule gait:
        input:
            batch.manifests_of(CFG, [pconfig.gait_run(CFG)]),
            code=reportplan.GAIT_CODE,
        output: reportplan.gait_files(CFG)
        params:
            run=f"{RES}/{pconfig.gait_run(CFG)}",
            code=reportplan.gait_stamp(),
        resources:
            mem_mb=600,
        shell: "{PY} -m pipeline.taga.analysis.gait {params.run} > {params.run}/gait.log"
