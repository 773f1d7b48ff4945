"""The adaptability atlas (pipeline/taga/sweeps/atlas.py): its bisection and survival rule on fake
runners (no simulation), and one small run of the whole atlas on the simulator."""
from __future__ import annotations

import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from pipeline.taga.client import runner, yamltext
from pipeline.taga.sweeps import atlas
from report import atlas as ratlas

ROOT = Path(__file__).resolve().parents[1]


def threshold(t: float, calls: list[float] | None = None):
    """A fake runner: survives every magnitude below t."""
    def probe(x: float) -> bool:
        if calls is not None:
            calls.append(x)
        return x < t
    return probe


def test_survival_rule_is_the_stable_field():
    assert atlas.survived({"stable": True, "outcome": "walking"})
    assert not atlas.survived({"stable": False, "outcome": "walking"})
    assert not atlas.survived({"stable": None, "outcome": "walking"})  # too short to judge: not survived
    assert not atlas.survived({"outcome": "crashed"})
    assert atlas.walking({"outcome": "walking"}) and not atlas.walking({"outcome": "fell"})
    assert not atlas.walking({"outcome": "stalled"})


@pytest.mark.parametrize("t", [3.0, 5.0, 52.0, 137.0, 199.0, 200.0, 201.0, 399.0])
def test_edge_brackets_a_threshold_to_the_fine_step(t):
    e = atlas.edge(threshold(t), 400.0, 50.0, 5.0, checks=3)
    assert e["smallest_fatal"] is not None
    assert e["largest_survived"] < t <= e["smallest_fatal"]
    assert e["smallest_fatal"] - e["largest_survived"] <= 5.0 + 1e-9
    assert e["monotone"]
    # the checks above the edge (and the rest of the grid) were run and are fatal
    if e["smallest_fatal"] < 400.0:
        assert sum(1 for x, s in e["points"] if x > e["smallest_fatal"]) >= 1


def test_edge_when_everything_survives_or_nothing():
    e = atlas.edge(lambda x: True, 400.0, 50.0, 5.0, checks=3)
    assert e["smallest_fatal"] is None and e["largest_survived"] == 400.0 and e["monotone"]
    e = atlas.edge(lambda x: False, 400.0, 50.0, 5.0, checks=3)
    assert e["largest_survived"] == 0.0 and e["smallest_fatal"] == 5.0


def test_edge_flags_a_survival_above_the_fatal_force():
    # fatal in a window 60-110 N only: the edge is found at 60, and the 150 N grid point survives again
    def probe(x: float) -> bool:
        return not (60.0 <= x < 110.0)
    e = atlas.edge(probe, 400.0, 50.0, 5.0, checks=3)
    assert e["largest_survived"] == 55.0 and e["smallest_fatal"] == 60.0
    assert not e["monotone"]  # the grid points from 150 N survived above the edge
    assert [150.0, True] in e["points"] and [400.0, True] in e["points"]


def test_edge_runs_each_magnitude_once_and_few_of_them():
    calls: list[float] = []
    atlas.edge(threshold(137.0, calls), 400.0, 50.0, 5.0, checks=3)
    assert len(calls) == len(set(calls))
    assert len(calls) <= 8 + 4 + 3  # the 8 grid points, 4 bisections of 50 N to 5 N, 3 checks
    assert set(atlas.grid(400.0, 50.0)) <= set(calls)


def test_grid_includes_the_end():
    assert atlas.grid(10.0, 1.0)[-1] == 10.0
    assert atlas.grid(10.0, 3.0) == [3.0, 6.0, 9.0, 10.0]


def test_walks_range_is_contiguous_around_the_base():
    pts = [{"u0": u, "survived": s} for u, s in [(4.0, True), (5.0, False), (5.5, True), (6.0, True), (6.5, True),
                                                 (7.0, False), (8.0, True)]]
    assert atlas.walks_range(pts, 6.0) == [5.5, 6.5]
    assert atlas.walks_range(pts, 5.0) is None


def test_verdict_reads_the_point_at_the_force_first():
    line = {"smallest_fatal": 50.0, "largest_survived": 45.0, "points": [[50.0, False], [200.0, True]]}
    assert atlas.verdict(line, 200.0)          # survived at 200 N although 50 N is fatal
    assert not atlas.verdict(line, 150.0)      # not run: by the edge
    assert atlas.verdict({"smallest_fatal": None, "largest_survived": 400.0, "points": []}, 200.0)


def test_directions_count_the_verdict_and_the_least():
    st = atlas.Settings()
    lines = {"forward-00": {"smallest_fatal": 65.0, "largest_survived": 60.0, "monotone": True},
             "forward-01": {"smallest_fatal": None, "largest_survived": 400.0, "monotone": True},
             "backward-00": {"smallest_fatal": 210.0, "largest_survived": 205.0, "monotone": False},
             "backward-01": {"smallest_fatal": 65.0, "largest_survived": 60.0, "monotone": True}}
    d = atlas.directions(lines, st)
    assert d["forward"]["smallest_fatal"] == 65.0 and d["forward"]["at_phases"] == [0]
    assert d["forward"]["survived_at_verdict"] == 1 and d["forward"]["monotone"]
    assert d["backward"]["survived_at_verdict"] == 1 and not d["backward"]["monotone"]
    assert d["forward"]["median_fatal"] == pytest.approx((65.0 + 400.0) / 2)


def test_effect_and_rank():
    st = atlas.Settings()
    base = {"push": {"forward-00": 60.0, "backward-00": None}, "push_mean": 230.0, "push_min": 60.0,
            "slope_up_deg": 1.0, "slope_down_deg": 2.0}
    m = {"push": {"forward-00": 80.0, "backward-00": 100.0}, "push_mean": 90.0, "push_min": 80.0,
         "slope_up_deg": 1.5, "slope_down_deg": 2.0}
    e = atlas.effect(m, base, st)
    assert e["push"] == {"forward-00": 20.0, "backward-00": -300.0} and e["slope_up_deg"] == 0.5
    sens = [{"parameter": "a", "group": "g", "factor": 0.9, "effect": {"push_mean": 5.0, "slope_up_deg": 0.0, "slope_down_deg": 0.0}},
            {"parameter": "a", "group": "g", "factor": 1.1, "effect": {"push_mean": -20.0, "slope_up_deg": 0.25, "slope_down_deg": 0.0}},
            {"parameter": "b", "group": "g", "factor": 0.9, "effect": None},
            {"parameter": "c", "group": "g", "factor": 0.9, "effect": {"push_mean": 1.0, "slope_up_deg": 0.0, "slope_down_deg": 0.0}}]
    r = atlas.rank(sens, st)
    assert [x["parameter"] for x in r] == ["b", "a", "c"]
    assert r[0]["lost_cycle"] == [0.9] and r[1]["push_mean"] == 20.0


def test_settings_refuse_unknown_keys():
    assert atlas.settings_from({"push_fine": 10.0, "cheap_phases": [0, 8]}, False).cheap_phases == (0, 8)
    with pytest.raises(SystemExit):
        atlas.settings_from({"push_finest": 1.0}, False)


def test_schedule_text_is_yaml_both_readers_read():
    ch = [atlas.push_change(20.5, -65.0, atlas.Settings())]
    assert yamltext.load(atlas._flow(ch)) == [{"name": "push", "at": {"time": 20.5}, "action": "force",
                                               "segment": "hat", "at_point": "com", "force": [-65.0, 0.0],
                                               "duration": 0.1}]


def test_slope_refs_move_every_gravity_reference():
    params = {"feedback": [{"feature": "angle", "ref": math.pi / 2}, {"feature": "joint_angle", "ref": 0.0},
                           {"feature": "phi", "ref": math.pi / 2}],
              "impedance": [{"joint": "r_hip", "angle": "segment", "set": 1.7}, {"joint": "abdomen", "angle": "joint", "set": 0.0}],
              "global_states": {"phi_threshold": math.pi / 2}}
    ch = atlas.slope_refs(params, 20.0, "phi")(0.05)
    paths = {c["path"]: c["value"] for c in ch}
    assert set(paths) == {"feedback.2.ref", "impedance.0.set", "global_states.phi_threshold"}
    assert paths["impedance.0.set"] == pytest.approx(1.75) and all(c["at"]["time"] == 20.0 for c in ch)
    paths = {c["path"]: c["value"] for c in atlas.slope_refs(params, 20.0, "segments")(-0.05)}
    assert set(paths) == {"feedback.0.ref", "impedance.0.set"} and paths["feedback.0.ref"] == pytest.approx(math.pi / 2 - 0.05)


@pytest.mark.skipif(not (ROOT / "build" / "taga").exists(), reason="needs build/taga")
def test_quick_atlas_end_to_end(tmp_path):
    """The whole atlas on tiny settings: from the published walker's cycle, every block present,
    and a rerun served from the cache (no new run)."""
    out = tmp_path / "a"
    settings = json.dumps({"phases": 2, "push_coarse": 400.0, "push_fine": 200.0, "push_checks": 0,
                           "slope_max": 2.0, "slope_coarse": 2.0, "slope_fine": 2.0, "mass_max": 10.0,
                           "mass_coarse": 10.0, "mass_fine": 10.0, "force_max": 100.0, "force_coarse": 100.0,
                           "force_fine": 100.0, "u0_lo": 6.0, "u0_hi": 6.0})
    cmd = [sys.executable, "-m", "pipeline.taga.sweeps.atlas", "--model", "params/models/taga1995-published-corrected.yaml",
           "--out", str(out), "--quick", "--settings", settings, "--jobs", "2"]
    subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, timeout=300)
    a = json.loads((out / "atlas.json").read_text())
    assert a["schema"] == atlas.SCHEMA and a["survival_rule"] == atlas.SURVIVAL_RULE
    assert len(a["push"]["phases"]["times"]) == 2 and set(a["push"]["lines"]) == {"forward-00", "forward-01",
                                                                                "backward-00", "backward-01"}
    assert set(a["slope"]) == {"sudden-up", "sudden-down", "ramp-up", "ramp-down"}
    assert {"limit_kg", "verdict_survived"} <= set(a["mass"]) and {"limit_n", "note"} <= set(a["force"])
    assert a["u0"]["points"][0]["u0"] == 6.0 and a["u0"]["points"][0]["survived"]  # u0 set to its own value walks on
    assert a["runs"]["new"] == a["runs"]["count"] > 0
    # the cycle made again (its state's bytes differ: timing fields), and given as --state: all cached
    shutil.rmtree(out / "cycle-run")
    (out / "cycle.state").unlink()
    subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, timeout=300)
    b = json.loads((out / "atlas.json").read_text())
    assert b["runs"]["new"] == 0 and b["push"] == a["push"]
    subprocess.run(cmd + ["--state", str(out / "cycle.state")], cwd=ROOT, check=True, capture_output=True, timeout=300)
    assert json.loads((out / "atlas.json").read_text())["runs"]["new"] == 0


@pytest.mark.skipif(not (ROOT / "build" / "taga").exists(), reason="needs build/taga")
@pytest.mark.parametrize("model", ["params/models/taga1995-published-corrected.yaml",
                                   "params/models/taga1995-thesis-uncalibrated.yaml"])
def test_every_cause_and_sensitivity_change_is_a_schedule_the_reader_takes(model):
    """Each candidate cause and each +-10 % of the sensitivity is only numbers the model has:
    `taga check` builds the model with its scheduled changes (no simulation)."""
    params = runner.resolve([model])
    specs = [c["changes"] for c in atlas.causes(params, 20.0)]
    specs += [s["changes"] for s in atlas.sensitivity_specs(params, 20.0, 0.1)]
    specs += [[atlas.push_change(20.0, 1.0, atlas.Settings())] + atlas.slope_refs(params, 20.0, w)(0.05)
              for w in ("phi", "segments")]
    names = {s["parameter"] for s in atlas.sensitivity_specs(params, 20.0, 0.1)}
    assert {f"q{i}" for i in range(1, 9)} <= names and {f"pi{i}" for i in range(1, 8)} <= names
    assert {"weights", "feedback", "impedance", "rhythmic", "time_constants", "global-angle rate terms (q7 + q8)",
            "passive torques", "ground k", "ground b"} <= names
    for sched in specs:
        assert sched and len(sched) < atlas.MAX_CHANGES  # room for the push the measures add
        runner.call(["check", model, atlas.STEADY, "--set", f"schedule={atlas._flow(sched)}"], cwd=ROOT)


def test_report_section_from_atlas_dicts(tmp_path):
    """report/atlas.py: figures and rows from atlas.json dicts (made up here, no simulation)."""
    st = atlas.Settings(phases=2)
    lines = {f"{d}-{i:02d}": {"phase": i / 2, "time": 20.0 + i, "largest_survived": 60.0, "smallest_fatal": 65.0,
                              "monotone": i == 0, "points": [[50.0, True], [65.0, False]]}
             for d in ("forward", "backward") for i in range(2)}
    sl = {"limit_deg": 0.75, "smallest_fatal_deg": 1.0, "monotone": True, "points": []}
    a = {"walker": "w", "survival_rule": atlas.SURVIVAL_RULE, "settings": {"push_max": 400.0, "verdict_force": 200.0, "phases": 16,
                                                                       "verdict_slope": 3.0, "ramp": 5.0, "verdict_mass": 15.0},
         "push": {"lines": lines, "directions": atlas.directions(lines, st)},
         "slope": {k: sl for k in ("sudden-up", "sudden-down", "ramp-up", "ramp-down")},
         "mass": {"limit_kg": 3.0, "verdict_survived": False}, "force": {"limit_n": 160.0, "verdict_survived": True},
         "u0": {"points": [{"u0": 5.5, "survived": True, "mean_speed": 0.9, "stride_period": 1.2},
                           {"u0": 6.0, "survived": True, "mean_speed": 1.0, "stride_period": 1.1},
                           {"u0": 6.5, "survived": False, "mean_speed": None, "stride_period": None}], "walks": [5.5, 6.0]},
         "baseline": {"measures": {"push_mean": 60.0}},
         "causes": [{"cause": "c", "change": "x2", "measures": {"push_mean": 70.0, "push_min": 50.0, "slope_up_deg": 1.0,
                                                                 "slope_down_deg": 1.0},
                     "effect": {"push_mean": 10.0, "push_min": -5.0, "slope_up_deg": 0.25, "slope_down_deg": 0.0}}],
         "sensitivity_ranked": [{"parameter": "q5", "group": "sensory", "push_mean": 12.0, "slope_deg": 0.5,
                                 "lost_cycle": [], "by_factor": {"0.9": {"push_mean": -12.0, "slope_up_deg": 0.0,
                                                                          "slope_down_deg": 0.5}}}],
         "leaders": {"walker": {"walks": True, "push_200_lines": 16, "push_200_survived": {"forward": 0, "backward": 2},
                                "slope_3deg": {"sudden-up": False, "sudden-down": True, "ramp-up": False, "ramp-down": True},
                                "mass_15kg": False},
                     "leaders": [{"parameter": "weights", "group": "group", "factor": 0.9, "push_mean_change": 137.5,
                                  "held_out": {"walks": False}}]}}
    res = ratlas.section({"w": a}, tmp_path)
    assert "200 N at each of 16 phases, 3 deg slopes up and down (sudden, and over a 5 s ramp), 15 kg" in res["html"]
    assert [(r["parameter"], r["push_bw"], r["slopes"], r["mass"]) for r in res["leaders"]] == [
        ("the walker itself", "2 of 16", "sudden-down, ramp-down", "falls"), ("weights", "-", "the changed walk fell", "-")]
    assert all(p.exists() and p.stat().st_size > 0 for p in res["figures"])
    assert res["rows"][0]["w"] == "65 N at 0, 1/2" and "200 N" in res["rows"][0]["thesis"]
    assert any(r["measure"].startswith("u0") and r["w"] == "u0 5.5-6; 0.90-1.00 m/s" for r in res["rows"])
    assert res["causes"][0]["push_mean"] == "70 (+10)" and res["sensitivity"][0]["parameter"] == "q5"
    assert "<table>" in res["html"]


@pytest.mark.skipif(not (ROOT / "build" / "taga").exists(), reason="needs build/taga")
def test_start_cause_measures_from_appendix_k_not_the_cycle(tmp_path):
    """The start against the cycle: the cheap measures from the walk at start_at s after Taga's
    initial state, beside the cycle's; a second call is all cache."""
    st = atlas.QUICK
    m = "params/models/taga1995-published-corrected.yaml"
    state, _ = atlas.make_cycle(m, tmp_path, st)
    sim = atlas.Sim(m, state, st.cycle_at, tmp_path / "cache", st)
    base = atlas.cheap(sim, 2)
    c = atlas.start_cause(sim, tmp_path, 2, base)
    assert c["cause"] == "the start (Appendix K) against the cycle" and c["measures"] and c["effect"] is not None
    assert (tmp_path / "states" / f"start-{st.start_at:g}.state").exists()
    assert set(c["measures"]["push"]) == set(base["push"])
    n = sim.counter.new
    assert atlas.start_cause(sim, tmp_path, 2, base) == c and sim.counter.new == n


def test_leaders_are_the_first_ranked_with_a_cycle_at_their_better_factor(monkeypatch, tmp_path):
    """measure_leaders: the first `leaders` ranked parameters that kept a cycle, each at the factor
    that raised the mean fatal push more, from the sensitivity's own states (no simulation here)."""
    params = runner.resolve(["params/models/taga1995-published-corrected.yaml"])
    derived: list[str] = []

    class FakeSim:
        st, t0 = atlas.Settings(leaders=2), 20.0

        def derive(self, changes, settle, where, ramp):
            derived.append(where.name)
            return object(), {}
    monkeypatch.setattr(atlas, "held_out", lambda d, jobs, knockouts=True: {"walks": True, "knockouts": knockouts})
    ranked = [{"parameter": "rhythmic", "group": "group", "lost_cycle": [1.1, 0.9]},
              {"parameter": "weights", "group": "group", "by_factor": {"0.9": {"push_mean": 137.5}, "1.1": {"push_mean": -57.5}}},
              {"parameter": "q6", "group": "sensory", "by_factor": {"0.9": {"push_mean": -58.0}, "1.1": {"push_mean": 93.0}}},
              {"parameter": "pi1", "group": "impedance", "by_factor": {"1.1": {"push_mean": 96.9}}}]
    res = atlas.measure_leaders(FakeSim(), params, tmp_path, 1, ranked, object())
    assert [(r["parameter"], r["factor"], r["push_mean_change"]) for r in res["leaders"]] == [("weights", 0.9, 137.5), ("q6", 1.1, 93.0)]
    specs = atlas.sensitivity_specs(params, 20.0, 0.1)
    want = [next(k for k, sp in enumerate(specs) if (sp["parameter"], sp["factor"]) == pf) for pf in (("weights", 0.9), ("q6", 1.1))]
    assert derived == [f"sens-{k:03d}.state" for k in want]  # the sensitivity's own states: its runs cached
    assert res["walker"] == {"walks": True, "knockouts": False} and all(r["held_out"]["knockouts"] is False for r in res["leaders"])


@pytest.mark.skipif(not (ROOT / "build" / "taga").exists(), reason="needs build/taga")
def test_the_atlas_cache_follows_the_groups_paths_not_the_files_comments(tmp_path, monkeypatch):
    """The atlas's and the search's cache keyed on the groups file's bytes: a comment or a
    meaning edited there redid every cached run (about an hour on 2 cores). Only a group's paths
    change a run, so only they are in the key; a file that does not read as groups is keyed by
    its bytes, without a traceback here (the simulator refuses it, naming its line)."""
    text = (ROOT / "params" / "groups.yaml").read_text()
    assert "paths: [neurons.feedback_scale]" in text and 'meaning: "sensory inputs' in text
    f = tmp_path / "groups.yaml"

    def paths(t: str) -> dict | str:
        f.write_text(t)
        return atlas.group_paths(f)
    same = paths(text)
    assert isinstance(same, dict) and same["feedback"] == ["neurons.feedback_scale"] and len(same) >= 5
    assert paths("# a new comment\n" + text.replace('meaning: "sensory inputs', 'meaning: "the sensory inputs')) == same
    assert paths(text.replace("paths: [neurons.feedback_scale]", "paths: [neurons.feedback_scale, neurons.u0]")) != same
    for bad in ("groups: [not, a, mapping\n", "groups: [a, b]\n", "groups: {g: {meaning: x}}\n", "\xff"):
        assert isinstance(paths(bad), str)
    f.write_bytes(b"\xff\xfe not utf-8")
    assert isinstance(atlas.group_paths(f), str)
    f.unlink()
    os.mkfifo(f)  # in the file's place: refused at once, not read (which would wait for a writer)
    assert atlas.group_paths(f).startswith("unreadable: ")
    # and the runs' key holds them
    model = "params/models/taga1995-published-corrected.yaml"
    change = [{"action": "scale", "group": "feedback", "factor": 1.1, "at": {"time": 20.5}}]
    keys = []
    for g in ({"feedback": ["neurons.feedback_scale"]}, {"feedback": ["neurons.u0"]}):
        monkeypatch.setattr(atlas, "group_paths", lambda _p, g=g: g)
        keys.append(atlas.Sim(model, tmp_path / "cycle.state", 20.0, tmp_path / "cache", atlas.QUICK).key(change, 5.0, True))
    assert keys[0] != keys[1]
