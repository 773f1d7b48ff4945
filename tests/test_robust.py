"""The search toward Taga's adaptability (pipeline/taga/sweeps/robust.py): its items and ranges, its
objective and its fewest-moved-first search on a fake evaluator (no simulation), the report's
reading of its file, and one tiny run on the simulator."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from pipeline.taga.client import runner
from pipeline.taga.run import validate
from pipeline.taga.sweeps import atlas, robust, robustwalker as W
from report import adaptability as AD, robust as rrobust

ROOT = Path(__file__).resolve().parents[1]
CORRECTED = "params/models/taga1995-published-corrected.yaml"
PRINTED = "params/models/taga1995-published.yaml"


def rec(pushes: list[float | None], up: float, down: float, mass: bool, factors: dict | None = None) -> dict:
    push = {f"forward-{i:02d}": v for i, v in enumerate(pushes)}
    vals = [400.0 if v is None else v for v in pushes]
    r = {"ok": True, "factors": factors or {}, "mass_15kg": mass,
         "measures": {"push": push, "push_mean": sum(vals) / len(vals), "push_min": min(vals),
                      "slope_up_deg": up, "slope_down_deg": down}}
    r["score"], r["tie"] = robust.score(r)
    return r


def test_score_caps_each_target_so_no_margin_buys_a_shortfall():
    assert robust.score(rec([200.0] * 8, 3.0, 3.0, True))[0] == 4.0
    assert robust.score(rec([None] * 8, 9.0, 9.0, True))[0] == 4.0      # past every target: still 4
    assert robust.score(rec([100.0] * 8, 0.0, 0.0, False))[0] == 0.5
    a, b = rec([400.0] * 4 + [0.0] * 4, 3.0, 3.0, True), rec([200.0] * 8, 3.0, 3.0, True)
    assert a["score"] < b["score"] and a["tie"] == b["tie"]             # strong lines do not pay for fatal ones
    assert robust.score(rec([200.0] * 8, 1.5, 3.0, True))[0] == 3.5


def test_items_are_taga_named_parameters_inside_his_ranges():
    params, printed = runner.resolve([CORRECTED]), runner.resolve([PRINTED])
    its = {i.name: i for i in robust.items(params, printed)}
    assert {f"q{k}" for k in range(1, 9)} <= set(its) and {f"pi{k}" for k in range(1, 8)} <= set(its)
    assert {"connections (w0, w^k)", "rhythmic gains", "tau and tau'"} <= set(its)
    tau = its["tau and tau'"]
    assert tau.base == pytest.approx(1.04)  # the corrected walker has used +4 % of the printed +-10 %
    lo, hi = tau.bounds()
    assert lo * 1.04 == pytest.approx(0.9) and hi * 1.04 == pytest.approx(1.1)
    assert all(abs(g - 1.0) > 1e-6 for g in tau.grid()) and min(tau.grid()) >= lo - 1e-9 and max(tau.grid()) <= hi + 1e-9
    for it in its.values():
        lo, hi = it.bounds()
        assert all(lo - 1e-9 <= g <= hi + 1e-9 for g in it.grid()), it.name
        assert robust.RANGES[it.kind] == (lo * it.base, hi * it.base) or abs(lo * it.base - robust.RANGES[it.kind][0]) < 1e-9
    # without the printed file every factor is the walker's own
    assert all(i.base == 1.0 for i in robust.items(params, None))


class FakeEv:
    """An evaluator whose score is a sum of per-item gains at their best factor (no simulation)."""

    def __init__(self, gains: dict[str, dict[float, float]]):
        self.items = {n: robust.Item(n, "sensory", 1.0, lambda f, t, p: []) for n in gains}
        self.gains, self.memo = gains, {}

    def __call__(self, cand: dict) -> dict:
        key = json.dumps(sorted(cand.items()))
        if key not in self.memo:
            g = sum(self.gains[n].get(f, -1.0) for n, f in cand.items())
            s = min(4.0, 1.0 + g)
            self.memo[key] = {"ok": True, "factors": dict(cand), "score": s, "tie": s * 100}
        return self.memo[key]


def test_search_moves_fewest_first_and_keeps_only_what_helps():
    grid = robust.Item("x", "sensory", 1.0, lambda f, t, p: []).grid()
    hi, lo = grid[-1], grid[0]
    ev = FakeEv({"a": {hi: 1.0}, "b": {lo: 0.5}, "c": {hi: -0.2}, "d": {}})
    res = robust.search(ev, robust.Search(max_evals=200))
    assert res["steps"][0]["step"] == "best single" and res["steps"][0]["factors"] == {"a": hi}
    assert res["best"]["factors"] == {"a": hi, "b": lo}            # c and d never help, so never kept
    assert res["best"]["record"]["score"] == 2.5
    assert all(s["moved"] if "moved" in s else True for s in res["singles"])


def test_the_step_beyond_starts_from_the_best_and_keeps_it():
    grid = robust.Item("x", "sensory", 1.0, lambda f, t, p: []).grid()
    ev = FakeEv({"a": {grid[-1]: 1.0}, "g": {grid[0]: 0.5}, "h": {}})
    start = {"a": grid[-1]}
    res = robust.search(ev, robust.Search(), ["g", "h"], start, budget=50)
    assert all(s["factors"]["a"] == grid[-1] for s in res["singles"])   # every candidate keeps the start
    assert res["best"]["factors"] == {"a": grid[-1], "g": grid[0]} and res["best"]["record"]["score"] == 2.5
    assert all(s["item"] in ("g", "h") for s in res["singles"])


def test_search_respects_its_budget():
    ev = FakeEv({n: {} for n in "abcdefgh"})
    robust.search(ev, robust.Search(max_evals=7))
    assert len(ev.memo) <= 8  # the budget, and the walker itself


def test_report_reads_the_search(tmp_path):
    r = {"model": CORRECTED, "targets": {"push_n": 200.0, "slope_deg": 3.0, "mass_kg": 15.0},
         "items": [{"name": "q6", "kind": "sensory", "base": 1.0, "bounds": [0.85, 1.35]},
                   {"name": "tau and tau'", "kind": "time", "base": 1.04, "bounds": [0.9 / 1.04, 1.1 / 1.04]}],
         "baseline": rec([50.0] * 8, 0.25, 1.25, False),
         "singles": [{"item": "q6", "kind": "sensory", "factor": 0.85, **rec([150.0] * 8, 1.0, 2.0, False)},
                     {"item": "tau and tau'", "kind": "time", "factor": 0.961538, "ok": False,
                      "why": "mean_speed 1.2 is +9.0 % from the walker's 1.1"}],
         "steps": [{"step": "best single", "factors": {"q6": 0.85}, "score": 1.5, "tie": 150.0}],
         "best": {"factors": {"q6": 0.85}, "record": rec([150.0] * 8, 1.0, 2.0, False)},
         "search": {"tolerance": 0.05},
         "verify": {"walks": True, "push_200_lines": 16, "push_200_survived": {"forward": 3, "backward": 16},
                    "targets": {"push_n": 200.0, "slope_deg": 3.0, "mass_kg": 15.0},
                    "slope_3deg": {"sudden-up": False, "sudden-down": True, "ramp-up": True, "ramp-down": True},
                    "mass_15kg": False, "knockouts_fall": {"connections x0": True, "sensory x0": True, "tau x0.01": True}},
         "runs": {"evaluations": 3, "count": 200}}
    s = rrobust.summary(r)
    assert s["verify"]["reached"] is False and s["verify"]["push_200"]["forward"] == "3 of 16"
    assert "push lines fatal at or below 200 N: 8 of 8 (least 150 N)" in s["binds"] and "15 kg at the pelvis falls" in s["binds"]
    h = rrobust.html(r)
    assert "not reached" in h and "q6 x0.85" in h and "speed or stride off by &gt; 5 %: 1" in h
    assert rrobust.printed_factor(r, "tau and tau'", 0.961538) == pytest.approx(1.0, abs=1e-4)
    r["starting"] = {"singles": [{"item": "tau and tau'", "ok": False, "why": "does not walk from Appendix K (outcome fell)"}],
                     "steps": [{"step": "best single", "factors": {"q6": 0.85}, "score": 1.5, "tie": 150.0}],
                     "best": {"factors": {"q6": 0.85}, "record": rec([150.0] * 8, 1.0, 2.0, False)}, "verify": None}
    h = rrobust.html(r)
    assert "Walking from Taga's start" in h and "1 single changes refused by it" in h
    assert rrobust.summary(r)["starting"]["best"] == "q6 x0.85"
    r["verify"]["push_200_survived"]["forward"] = 16
    r["verify"]["slope_3deg"]["sudden-up"] = True
    r["verify"]["mass_15kg"] = True
    assert rrobust.summary(r)["verify"]["reached"] is True


@pytest.mark.skipif(not (ROOT / "build" / "taga").exists(), reason="needs build/taga")
def test_every_item_at_its_range_ends_is_a_schedule_the_reader_takes():
    params = runner.resolve([CORRECTED])
    for it in robust.items(params, runner.resolve([PRINTED])):
        for f in it.bounds():
            sched = it.make(f, 20.0, "r0")
            assert sched and len(sched) < atlas.MAX_CHANGES
            runner.call(["check", CORRECTED, atlas.STEADY, "--set", f"schedule={atlas._flow(sched)}"], cwd=ROOT)


@pytest.mark.skipif(not (ROOT / "build" / "taga").exists(), reason="needs build/taga")
def test_quick_search_end_to_end(tmp_path):
    out = tmp_path / "r"
    cmd = [sys.executable, "-m", "pipeline.taga.sweeps.robust", "--model", CORRECTED, "--printed", PRINTED, "--out", str(out),
           "--quick", "--max-evals", "3", "--beyond-evals", "2", "--starting-evals", "2", "--jobs", "2"]
    subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, timeout=300)
    r = json.loads((out / "robust.json").read_text())
    assert r["schema"] == robust.SCHEMA and r["runs"]["evaluations"] <= 4 + 3 + 4 and r["baseline"]["factors"] == {}
    for rec in (r.get("starting") or {}).get("singles") or []:  # each candidate first walked from Appendix K
        assert "start" in rec
    assert {i["kind"] for i in r["beyond"]["items"]} <= {"ground", "passive"} and len(r["beyond"]["singles"]) <= 2
    assert r["baseline"]["ok"] and 0.0 <= r["baseline"]["score"] <= 4.0
    assert "reached" not in json.dumps(r)  # the verdict is the report's reading, not the search's
    subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, timeout=300)
    assert json.loads((out / "robust.json").read_text())["runs"]["new"] == 0  # a rerun is all cache


def test_group_patterns_cover_their_numbers():
    assert W.covered("impedance.3.k", "impedance.*.k") and not W.covered("impedance.3.b", "impedance.*.k")
    assert W.covered("neurons.tau.4", "neurons.tau") and not W.covered("neurons.tau_prime.4", "neurons.tau")
    assert not W.covered("neurons", "neurons.tau")


@pytest.mark.skipif(not (ROOT / "build" / "taga").exists(), reason="needs build/taga")
def test_the_best_as_a_walker_file_moves_exactly_its_numbers(tmp_path):
    """The walker file of a search's best: the reader takes it, each moved number is the walker's
    times its factor, every other number is the walker's."""
    res = {"model": CORRECTED, "items": [{"name": "pi2", "kind": "impedance", "base": 1.0},
                                         {"name": "q6", "kind": "sensory", "base": 1.0}],
           "best": {"factors": {"pi2": 1.5, "q6": 0.925}, "record": {"score": 2.0, "measures": {"push_mean": 100.0}}},
           "verify": {"push_200_survived": {"forward": 3, "backward": 10}, "push_200_lines": 16, "mass_15kg": True,
                      "slope_3deg": {"sudden-up": False}}}
    f = tmp_path / "robust.yaml"  # beside nothing: it extends the shipped walker by its absolute path
    t = W.text(res, "robust.json", "zz-robust", "main")
    assert "\nextends: taga1995-published-corrected.yaml\n" in t
    f.write_text(t.replace("\nextends: taga1995-published-corrected.yaml\n", f"\nextends: {ROOT / CORRECTED}\n"))
    new = json.loads(runner.call(["resolve", str(f), "--numbers"], cwd=ROOT))
    old = json.loads(runner.call(["resolve", CORRECTED, "--numbers"], cwd=ROOT))
    params = runner.resolve([CORRECTED])
    q6 = atlas.q_rows(params)["q6"]
    moved = {f"feedback.{i}.gain" for i in q6} | set(atlas.impedance_paths(params)["pi2"])
    for p, v in old.items():
        if p in moved:
            assert new[p] == pytest.approx(v * (1.5 if p.startswith("impedance") else 0.925), rel=1e-12), p
        elif not p.startswith("model."):
            assert new[p] == v, p


@pytest.mark.skipif(not (ROOT / "build" / "taga").exists(), reason="needs build/taga")
def test_walking_from_appendix_k_as_a_constraint(tmp_path):
    """Taga's printed tau walks from the corrected walker's cycle but falls at 1.2 s from his
    initial state: with `starts` it is refused before any measure; the walker itself passes."""
    st = atlas.QUICK
    state, _ = atlas.make_cycle(CORRECTED, tmp_path, st)
    sim = atlas.Sim(CORRECTED, state, st.cycle_at, tmp_path / "cache", st)
    its = robust.items(runner.resolve([CORRECTED]), runner.resolve([PRINTED]))
    own = {"mean_speed": 1.0, "stride_period": 1.0}
    ev = robust.Evaluator(sim, its, tmp_path, 2, own, robust.Search(tolerance=10.0), starts=True)
    r = ev({"tau and tau'": round(1 / 1.04, 6)})
    assert r["ok"] is False and r["why"].startswith("does not walk from Appendix K") and r["start"]["fall"]
    assert "measures" not in r  # refused before the cycle's measures
    assert ev.start({})["outcome"] == "walking"
    assert ev.start({})["converged_at"] <= st.cycle_at


def test_the_scorecard_cause_says_how_far_the_search_gets():
    s = {"best": "q2 x1.35", "verify": {"walks": True, "reached": False, "push_200": {"forward": "4 of 16", "backward": "6 of 16"}}}
    t = AD.robust_cause(s)
    assert "best change found (q2 x1.35) survives 200 N at 4 of 16 phases forward and 6 of 16 backward" in t
    assert t.endswith("does not reach it") and AD.robust_cause(None) == "" and AD.robust_cause({"verify": {"walks": False}}) == ""
    a = {"published-corrected": {"push": {"forward": {"survived_at_verdict": 0, "phases": 16, "smallest_fatal": 35.0},
                                          "backward": {"survived_at_verdict": 0, "phases": 16, "smallest_fatal": 40.0}},
                                 "slope": {"sudden-up": 0.75, "sudden-down": 1.0}, "mass_kg": 3.0, "lever": None}}
    assert AD.atlas_cause(a, robust=s).endswith(t) and t not in AD.atlas_cause(a)


def test_whole_newtons_keep_their_zeros():
    assert rrobust._f(90.0, 0) == "90" and rrobust._f(50.0, 0) == "50" and rrobust._f(2.50, 3) == "2.5"
    assert rrobust._f(None) == "-" and rrobust._f(True) == "yes"


def test_the_walker_file_never_replaces_what_it_reads(tmp_path):
    src = tmp_path / "robust.json"
    src.write_text(json.dumps({"schema": robust.SCHEMA, "model": CORRECTED, "best": {"factors": {"q6": 0.85}, "record": {}}}))
    for out in (src, ROOT / CORRECTED, ROOT / PRINTED):
        r = subprocess.run([sys.executable, "-m", "pipeline.taga.sweeps.robustwalker", "--from", str(src), "--out", str(out)],
                           cwd=ROOT, capture_output=True, text=True, timeout=60)
        assert r.returncode != 0 and "is a file this reads" in r.stderr, out
    assert json.loads(src.read_text())["model"] == CORRECTED


@pytest.mark.parametrize("text, says", [('{"model": ', "not valid JSON"), ('{"model": "x"}', "not a search's file"),
                                         ('{"schema": "taga-atlas/1", "model": "x", "best": {}}', "not a search's file"),
                                         ('[1, 2]', "")])
def test_a_damaged_search_file_is_one_line_not_a_traceback(tmp_path, text, says):
    src = tmp_path / "robust.json"
    src.write_text(text)
    r = subprocess.run([sys.executable, "-m", "pipeline.taga.sweeps.robustwalker", "--from", str(src), "--out",
                        str(tmp_path / "w.yaml")], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert r.returncode != 0 and "Traceback" not in r.stderr and r.stderr.startswith("robustwalker: "), r.stderr
    assert says in r.stderr and not (tmp_path / "w.yaml").exists()


def test_the_report_names_a_search_or_atlas_file_of_another_schema(tmp_path):
    (tmp_path / "robust").mkdir()
    (tmp_path / "robust" / "robust.json").write_text(json.dumps({"schema": "something/1", "best": {}}))
    with pytest.raises(validate.InvalidSummary, match="robust.json: schema 'something/1', not 'taga-robust/1'"):
        AD.section(tmp_path, {"robust": {"enabled": True}})
    (tmp_path / "atlas" / "w").mkdir(parents=True)
    (tmp_path / "atlas" / "w" / "atlas.json").write_text(json.dumps({"walker": "w"}))
    with pytest.raises(validate.InvalidSummary, match="atlas.json: schema None, not 'taga-atlas/1'"):
        AD.section(tmp_path, {"atlas": {"enabled": True, "walkers": ["w"]}})
