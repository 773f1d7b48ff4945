"""The plan's pieces that decide what runs: shared prefixes, and the edges a second CVODE solver checks."""
from __future__ import annotations

import json
import subprocess
import sys

from helpers import ROOT

from pipeline.taga import joints, pconfig
from pipeline.taga.run import stamps
from pipeline.taga.sweeps import batch, search


def cfg(**over):
    c = pconfig.load({"quick": "0", "results": "R"})
    c.update(over)
    return c


def test_prefix_key_drops_only_the_scheduled_change():
    c = cfg()
    assert pconfig.prefix_key(c, "robustness-feedback", "factor=0.8") == "default"
    assert pconfig.prefix_key(c, "robustness-feedback", "factor=0.8+integrator=cvode+rtol=1e-06") == \
        "integrator=cvode+rtol=1e-06"
    # with the cycle (config `cycle`), the prefix of a run that sets only its change is the cycle state
    assert pconfig.prefix_state(c, "gravity-increase", "value=11.81") == ["R/cycle/cycle.state"]
    assert pconfig.prefix_state(c, "robustness-feedback", "factor=0.8+integrator=cvode+rtol=1e-06") == \
        ["R/prefix/robustness-feedback/integrator=cvode+rtol=1e-06.state"]
    assert pconfig.prefix_state(c, "timestep-cycle", "dt=0.0005+gravity=world") == ["R/cycle/cycle.state"]  # its input
    nocycle = {k: v for k, v in c.items() if k != "cycle"}
    assert pconfig.prefix_state(nocycle, "gravity-increase", "value=11.81") == ["R/prefix/gravity-increase/default.state"]
    assert pconfig.prefix_key(c, "timestep", "dt=0.0005+gravity=world") is None  # no scheduled change
    assert pconfig.prefix_key(c, "steady", "default") is None
    traced = next(k for k in c["traced"]["push-forward"])
    assert pconfig.prefix_key(c, "push-forward", traced) is None  # its trace starts at t = 0
    assert pconfig.prefix_key(c, "slope-progressive-up", "trace=0.01+value=0.0174533") is None  # an illustration
    assert pconfig.prefix_key(cfg(prefixes=False), "robustness-feedback", "factor=0.8") is None


def test_a_confirmation_goes_on_from_its_sweep_runs_end():
    """A point of a confirmed sweep saves its end; the long run that confirms it tries that
    state first, then the sweep's prefix (taga continues across the horizon and the early stop)."""
    c = cfg()

    long = search.confirm_run(c, "robustness", "weights", 1.46, 5.0)
    scen, key = long.split("/")[1:]
    assert key == "duration=60+factor=1.46+horizon=55+stop=false"
    assert pconfig.end_state(c, scen, "factor=1.46") == [f"R/ends/{scen}/factor=1.46.state"]
    assert pconfig.confirm_states(c, scen, key) == [f"R/ends/{scen}/factor=1.46.state", "R/cycle/cycle.state"]
    args = stamps.args(c, scen, key)
    assert args.index("--load-state R/ends/") < args.index("--load-state R/cycle/") and "--save-state" not in args
    assert "--require-state" not in args  # the cycle state only saves time here: the run from t = 0 is the same
    assert f"--save-state R/ends/{scen}/factor=1.46.state" in stamps.args(c, scen, "factor=1.46")
    # the thesis's joints, a slope and a gravity sweep too; the shared prefix of the joints
    thesis = "factor=0.61+fixed=joint+planar=hinge_plane2d"
    assert pconfig.end_state(c, "robustness-impedance", thesis) == [f"R/ends/robustness-impedance/{thesis}.state"]
    assert pconfig.prefix_key(c, "robustness-impedance", f"duration=60+{thesis}+horizon=55+stop=false") == \
        "fixed=joint+planar=hinge_plane2d"
    assert pconfig.end_state(c, "gravity-increase", "value=12.56")
    assert pconfig.end_state(c, "slope-sudden-down", "value=-0.0523599")
    # not: CVODE (its state holds the solver's whole history), a push (never confirmed), a run
    # that is not a sweep's point, a long run itself, or with prefixes off
    assert pconfig.end_state(c, scen, "factor=1.46+integrator=cvode+rtol=1e-06+solver=diagonal") == []
    assert pconfig.end_state(c, "push-phase", "at=13.14+fx=220") == []
    assert pconfig.end_state(c, "steady", "duration=15") == []
    assert pconfig.end_state(c, scen, key) == []
    assert pconfig.end_state(cfg(prefixes=False), scen, "factor=1.46") == []
    assert pconfig.confirm_states(cfg(prefixes=False), scen, key) == []
    assert pconfig.confirm_states(c, scen, "factor=1.46") == ["R/cycle/cycle.state"]


def test_edge_values_are_both_sides_of_every_change_of_verdict():
    pts = [{"value": v, "stable": s} for v, s in
           [(0.4, False), (0.5, True), (1.0, True), (1.6, True), (1.7, False), (1.8, True), (1.9, False)]]
    assert pconfig.edge_values(pts) == [0.4, 0.5, 1.6, 1.7, 1.8, 1.9]
    assert pconfig.edge_values([{"value": 1, "stable": True}, {"value": 2, "stable": True}]) == []


def test_solvers_step_compares_verdicts_point_by_point(run_taga, tmp_path):
    real = run_taga("run", ROOT / "params/models/taga1991.yaml", "--duration", "0.5", "--no-trace", out="real")
    assert real.code == 0, real.stderr
    runs = {}
    for v, st in ((0.5, True), (0.6, False)):
        d = tmp_path / "runs" / "a-scenario-of-this-test" / f"factor={v}"  # no such scenario: no hash to check
        d.mkdir(parents=True)
        (d / "summary.json").write_text(json.dumps({**real.summary, "outcome": "walking" if st else "fell",
                                                    "stable": st}))
        runs[v] = d / "summary.json"
    final = tmp_path / "final.json"
    final.write_text(json.dumps({"points": [{"value": 0.5, "stable": True}, {"value": 0.6, "stable": True}]}))
    out = tmp_path / "dense.json"
    p = subprocess.run([sys.executable, "-m", "pipeline.taga.sweeps.sweep_step", "solvers", "--axis", "factor", "--final",
                        str(final), "--out", str(out), *map(str, runs.values())], cwd=ROOT, capture_output=True,
                       text=True)
    assert p.returncode == 0, p.stderr
    res = json.loads(out.read_text())
    assert [(r["value"], r["sweep"], r["check"], r["agree"]) for r in res["points"]] == \
        [(0.5, True, True, True), (0.6, True, False, False)]
    assert (res["agree"], res["compared"]) == (1, 2)
    # a sweep without an edge has no runs to check
    p = subprocess.run([sys.executable, "-m", "pipeline.taga.sweeps.sweep_step", "solvers", "--axis", "factor", "--final",
                        str(final), "--out", str(out)], cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 0 and json.loads(out.read_text())["compared"] == 0


def test_one_rule_pair_steps_every_sweep_of_the_plan_each_with_its_kinds_arguments():
    """rules/sweeps.smk's sweep_coarse and sweep_range take every kind of the plan (their {kind}
    wildcard is pconfig.SWEEP_KINDS); each kind's axis, fine step and reference come from its
    own config section (sweep_step_args)."""
    for quick in ("0", "1"):
        c = pconfig.load({"quick": quick, "results": "R"})
        kinds = {k for k, _ in batch.sweeps(c)}
        assert kinds <= set(pconfig.SWEEP_KINDS), kinds - set(pconfig.SWEEP_KINDS)
        for kind, name in batch.sweeps(c):
            a = pconfig.sweep_step_args(c, kind, name)
            section = c[pconfig.SWEEP_SECTION[kind]]
            assert a["reference"] == float(section["reference"])
            # the axis is the one the kind's runs set in their keys
            first = batch.coarse_runs(c, kind, name)[0]
            assert first.split("/")[2].split("=")[0] == a["axis"], (kind, first)
            if kind == "slopes":  # degrees in the config, radians in the runs
                assert a["fine"] == pconfig.slope_fine(c, name) != section["fine"]
            else:
                assert a["fine"] == section["fine"]
    assert joints.KIND in pconfig.SWEEP_KINDS and "pushmap" not in pconfig.SWEEP_KINDS  # the push map has its own rules


def test_a_sweeps_illustration_is_its_last_surviving_run_and_first_failure_traced():
    """Config `illustrate`: the report draws a slope or gravity sweep by the last run inside the
    stable range on its swept side and the first failing run beyond it, each again with a trace
    (batch step edge.KIND.NAME, known once the sweep's range is)."""
    c = cfg()
    up = {"reference": 9.81, "containing_reference": [9.81, 13.31],
          "points": [{"value": v, "stable": ok} for v, ok in [(9.81, True), (11.81, True), (13.31, True), (13.81, False),
                                                              (14.81, True), (15.81, False)]]}
    assert [p["value"] for p in pconfig.edge_pair(up)] == [13.31, 13.81]  # not the stable 14.81 past the edge
    down = {"reference": 9.81, "containing_reference": [9.31, 9.81],
            "points": [{"value": v, "stable": ok} for v, ok in [(7.81, False), (8.81, False), (9.31, True), (9.81, True)]]}
    assert [p["value"] for p in pconfig.edge_pair(down)] == [9.31, 8.81]
    end = dict(up, points=[p for p in up["points"] if p["value"] <= 13.31])  # the scan ends stable: no failure to draw
    assert [p["value"] for p in pconfig.edge_pair(end)] == [13.31]
    runs = pconfig.illustrate_runs(c, "gravity", "increase", up)
    assert runs == ["runs/gravity-increase/trace=0.01+value=13.31", "runs/gravity-increase/trace=0.01+value=13.81"]
    for r in runs:  # traced, from t = 0 (a trace starts there), and no end state for a confirmation
        _, sc, key = r.split("/")
        assert pconfig.traced(c, sc, key) and pconfig.prefix_state(c, sc, key) == [] and pconfig.end_state(c, sc, key) == []
    step = batch.step_runs(c, "edge.gravity.increase", lambda k, n, s: up)
    assert [r for r, _ in step] == runs and {b for _, b in step} <= {"edge.gravity.increase.0", "edge.gravity.increase.1"}
    assert batch.checkpoints_read("edge.gravity.increase.0") == [("gravity", "increase", "coarse"), ("gravity", "increase", "range")]
    assert pconfig.target_problem(c, "batches/edge.gravity.increase.0.json") is None
    assert pconfig.target_problem(c, "batches/edge.gravity.nothing.0.json")


def test_an_illustration_of_no_such_sweep_is_refused_at_load():
    c = cfg()
    c["illustrate"] = ["slopes/sideways"]
    try:
        pconfig.check(c)
    except pconfig.ConfigError as e:
        assert "illustrate: 'slopes/sideways' is not a sweep of this config" in str(e)
    else:
        raise AssertionError("accepted")
