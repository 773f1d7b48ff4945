# The robustness sweeps again with the thesis's joints (ODE hinges, a plane-2d joint and fixed
# joints; pipeline/taga/joints.py, config `joints:`): the same steps as ours, sweep kind
# robustness-joints.

checkpoint robustness_joints_coarse:
    input: _waits("coarse.robustness-joints.{name}")
    output: f"{RES}/sweeps/robustness-joints/{{name}}.coarse.json"
    params:
        summaries=_reads("coarse.robustness-joints.{name}"),
        code=SWEEP_CODE,
    shell: "{PY} -m pipeline.taga.sweep_step coarse --axis factor --fine {CFG[robustness][fine]} --out {output} {VALIDATE} {params.summaries}"


rule robustness_joints_range:
    input: _waits("coarse.robustness-joints.{name}", "fine.robustness-joints.{name}")
    output: f"{RES}/sweeps/robustness-joints/{{name}}.json"
    params:
        reference=pconfig.sweep_reference(CFG, "robustness"),
        summaries=_reads("coarse.robustness-joints.{name}", "fine.robustness-joints.{name}"),
        code=SWEEP_CODE,
    shell: "{PY} -m pipeline.taga.sweep_step final --axis factor --reference {params.reference} --out {output} {VALIDATE} {params.summaries}"
