"""The report's first page on synthetic numbers: the scorecard's rows follow the runs' results
(a changed result changes its verdict), every difference carries a cause, a trend is read from
its curve's shape, and the walkers' changes are computed from their resolved parameters."""
from __future__ import annotations

import copy
import json
import subprocess
from pathlib import Path

import pytest

from pipeline.taga.run import validate
from report import adaptability as AD, build, scorecard as SC, walkerdiff as WD

REF = build.reference()  # report/reference.yaml and the robustness groups' rows (params/groups.yaml)


def numbers() -> dict:
    """A small numbers.json as report/build.py merges it: a walker that walks and holds every claim."""
    ok = {"claim": "", "section": "", "measure": "m (band)", "verdict": True}
    return {
        "cycle": {"mean_speed": 1.25, "stride_period": 1.11, "converged_at": 14.0},
        "steady": {"outcome": "walking", "mean_speed": 1.24},
        "robustness": {"weights": {"range": [0.5, 2.5]}, "feedback": {"range": [0.5, 1.6]}},
        "feedback_speed": [{"value": v, "speed": s} for v, s in [(0.6, 1.0), (0.8, 1.1), (1.0, 1.2), (1.2, 1.25)]],
        "slopes_deg": {"progressive-up": 3.0, "progressive-down": -3.0, "sudden-up": 3.0, "sudden-down": -3.0},
        "gravity": {"increase": 11.0, "decrease": 8.5},
        "stability": {"pushmap": {"forward": {"smallest_fatal": 300, "verdict_survived": 16, "verdict_phases": 16},
                                  "backward": {"smallest_fatal": 320, "verdict_survived": 16, "verdict_phases": 16}}},
        "perturbations": [
            {"scenario": "push-forward", "outcome": "walking", "stable": True, "speed": [1.25, 1.25],
             "phi_amp": [0.2, 0.2], "dphi_mean": [1.2, 1.2], "dphi_amp": [0.08, 0.08]},
            {"scenario": "added-weight", "outcome": "walking", "stable": True, "speed": [1.25, 1.1],
             "phi_amp": [0.2, 0.15], "dphi_mean": [1.2, 0.9], "dphi_amp": [0.08, 0.085]}],
        "global_angle_variants": [
            {"scenario": "no-global-angle", "outcome": "walking", "in_order": True, "stable": None, "speed": 1.2},
            {"scenario": "no-global-angle-cycle", "outcome": "walking", "in_order": True, "stable": True, "speed": 1.2}],
        "timestep": [{"dt": 1e-4, "outcome": "walking"}, {"dt": 1e-3, "outcome": "fell"}],
        "timestep_cycle_stable_range": {"lo": 5e-5, "hi": 1e-3},
        "checks": [dict(ok, claim="Neurons 1-2 (abdomen) oscillate"), dict(ok, claim="The global angle rises slowly"),
                   dict(ok, claim="200 N forward at the hat: the global angle's amplitude increases when released"),
                   dict(ok, claim="+15 kg on the pelvis", section="4.4.2")],
    }


def by_id(rows: list[dict]) -> dict:
    return {r["id"]: r for r in rows}


def test_a_walker_that_does_what_the_thesis_says_holds_every_row_it_is_judged_on():
    rows = by_id(SC.build(numbers(), REF))
    for rid in ("steady", "abdomen", "phi_shape", "speed_F", "slopes.progressive", "slopes.sudden", "gravity",
                "push.map", "push.forward", "weight", "per_state", "timestep"):
        assert rows[rid]["verdict"] is True, (rid, rows[rid])
    assert rows["robustness.weights"]["verdict"] is True  # 0.5 .. 2.5 holds the thesis's 0.89 .. 1.11


@pytest.mark.parametrize("rid, change, cause_has", [
    ("push.map", lambda n: n["stability"]["pushmap"]["forward"].update(verdict_survived=3, smallest_fatal=60),
     "60 N forward"),
    ("push.forward", lambda n: n["perturbations"][0].update(outcome="fell", stable=False), "fell"),
    ("weight", lambda n: n["perturbations"][1].update(dphi_amp=[0.08, 0.2]) or n["checks"][3].update(verdict=False),
     "slows the walk from 1.25 to 1.10"),
    ("robustness.feedback", lambda n: n["robustness"]["feedback"].update(range=[0.9, 1.2]), "thesis's low end x0.80"),
    ("per_state", lambda n: n["global_angle_variants"][1].update(outcome="fell", stable=False), "cycle too"),
    ("gravity", lambda n: n["gravity"].update(decrease=9.7), "0.25"),
    ("slopes.sudden", lambda n: n["slopes_deg"].update({"sudden-up": 0.5}), "PUBLISHED.md 5.1"),
    ("steady", lambda n: n["steady"].update(outcome="fell"), "fell"),
])
def test_one_changed_result_changes_its_verdict_and_names_a_cause(rid, change, cause_has):
    before = by_id(SC.build(numbers(), REF))[rid]
    n = copy.deepcopy(numbers())
    change(n)
    after = by_id(SC.build(n, REF))[rid]
    assert before["verdict"] is True and after["verdict"] is False
    assert cause_has in after["cause"], after["cause"]


def test_a_fall_from_the_start_that_walks_from_the_cycle_is_the_start_ups():
    n = numbers()
    n["global_angle_variants"][0].update(outcome="fell", in_order=False)
    r = by_id(SC.build(n, REF))["per_state"]
    assert r["verdict"] is True and r["start"] == "fell" and "the start-up" in r["cause"]


def test_the_time_step_rows_say_the_start_up_when_only_the_cycle_walks_at_every_step():
    n = numbers()
    n["timestep"] = [{"dt": 2e-4, "outcome": "walking"}, {"dt": 1e-4, "outcome": "fell"}]
    r = by_id(SC.build(n, REF))["timestep"]
    assert r["verdict"] is True and "from Appendix K it walks only at 0.2 ms" in r["cause"]
    n["timestep"] = [{"dt": 2e-4, "outcome": "fell"}, {"dt": 1e-4, "outcome": "fell"}]
    r = by_id(SC.build(n, REF))["timestep"]
    assert r["verdict"] is False and "fell at every step" in r["cause"]


def test_every_difference_has_a_cause_and_the_tally_adds_up():
    n = numbers()
    n["robustness"]["feedback"]["range"] = [0.95, 1.05]
    n["perturbations"][0].update(outcome="fell", stable=False)
    n["stability"]["pushmap"]["backward"].update(verdict_survived=0)
    rows = SC.build(n, REF)
    assert all(r["cause"] for r in rows if r["verdict"] is False), [r["id"] for r in rows if r["verdict"] is False and not r["cause"]]
    t = SC.tally(rows)
    assert t["holds"] + t["differs"] + t["not_judged"] == t["total"] == len(rows) and t["differs"] >= 3


def test_a_trend_is_its_curves_shape_not_a_correlation_threshold():
    s = SC.shape([0.4, 0.6, 0.8, 0.9, 1.0, 1.1, 1.2], [1.0, 1.1, 1.2, 1.25, 1.252, 1.251, 1.249])
    assert s["rises_to_peak"] is True and s["peak"] == [1.0, 1.252] and s["flat_from"] == 0.9
    assert "saturates" in s["text"] and "rises from 1.000 at 0.4 to 1.252 at 1" in s["text"]
    dip = SC.shape([0.8, 0.9, 1.0, 1.3], [0.95, 0.90, 0.91, 0.97])  # falls 5 %, then jumps at the end
    assert dip["rises_to_peak"] is False and "does not rise steadily" in dip["text"]
    fall = SC.shape([1, 2, 3, 4], [1.3, 1.2, 1.0, 0.9])
    assert fall["monotone"] == "falling" and "then falls" in SC.shape([1, 2, 3], [1.0, 1.5, 1.2])["text"]
    assert SC.shape([1], [1])["rises_to_peak"] is None


# ---- the walkers' changes ---------------------------------------------------------------------
def test_walker_changes_skip_sources_merge_sides_and_carry_the_files_source():
    base = {"model": {"name": "a"}, "world": {"source": {"g": "Taga"}, "g": 9.8, "ground": {"mu": 1.0}},
            "joints": {"l_knee": {"k": 1.0}, "r_knee": {"k": 1.0}, "l_hip": {"k": 2.0}, "r_hip": {"k": 2.0}},
            "feedback": [{"w": 1.0}, {"w": 2.0}]}
    walker = copy.deepcopy(base)
    walker["model"]["name"] = "b"
    walker["world"]["source"]["g"] = "thesis"  # a source alone is no change
    walker["world"]["ground"].update(mu=2.0, source={"mu": "choice: above 1.2"})
    walker["joints"]["l_knee"]["k"] = walker["joints"]["r_knee"]["k"] = 10.0  # both sides alike: one line
    walker["joints"]["l_hip"]["k"] = 3.0  # one side only: its own line
    walker["feedback"][1]["w"] = 5.0
    ch = {c["path"]: c for c in WD.changes(base, walker)}
    assert set(ch) == {"world.ground.mu", "joints.l/r_knee.k", "joints.l_hip.k", "feedback.1.w"}
    walker["world"]["ground"]["model"] = "spring"  # a block's own `model` is a value, unlike the top-level one
    assert "world.ground.model" in {c["path"] for c in WD.changes(base, walker)}
    assert ch["world.ground.mu"] == {"path": "world.ground.mu", "was": 1.0, "now": 2.0, "source": "choice: above 1.2"}
    assert [g["block"] for g in WD.grouped(list(ch.values()))] == ["feedback", "joints.l/r_knee", "joints.l_hip", "world.ground"]


def test_a_walkers_parent_is_the_nearest_shipped_walker_it_extends(tmp_path):
    (tmp_path / "paper.yaml").write_text("model: {name: paper}\n")
    (tmp_path / "mid.yaml").write_text("extends: paper.yaml\n")
    (tmp_path / "thesis.yaml").write_text("extends: mid.yaml\n")
    (tmp_path / "mine.yaml").write_text("extends: thesis.yaml\n")
    shipped = {"paper": tmp_path / "paper.yaml", "thesis": tmp_path / "thesis.yaml", "mine": tmp_path / "mine.yaml"}
    assert WD.parent(tmp_path / "mine.yaml", shipped) == "thesis"
    assert WD.parent(tmp_path / "thesis.yaml", shipped) == "paper"  # through a file that is not shipped
    assert WD.parent(tmp_path / "paper.yaml", shipped) is None


def test_the_filter_row_compares_the_modes_from_the_cycle():
    n = numbers()
    n["timestep_cycle"] = [{"filter": m, "dt": dt} for m in ("sensed", "off", "bodies") for dt in (1e-4, 1e-3)]
    n["timestep_cycle_by_filter"] = {"sensed": [1e-4, 1e-3], "off": [1e-4], "bodies": []}
    assert by_id(SC.build(n, REF))["filter"]["verdict"] is True  # walks unfiltered, and more steps filtered
    n["timestep_cycle_by_filter"]["off"] = [1e-4, 1e-3]
    r = by_id(SC.build(n, REF))["filter"]
    assert r["verdict"] is False and "adds no stability" in r["cause"] and "stable at none" in r["cause"]


def test_the_first_page_lists_each_walkers_changes_from_its_runs(tmp_path, taga):
    """The walkers section reads the walkers' baseline runs (resolved parameters) and says what
    the corrected published walker changed from the paper: Taga's time constants x1.04."""
    cfg = {"walkers": {"published": "params/models/taga1995-published.yaml",
                       "published-corrected": "params/models/taga1995-published-corrected.yaml"}}
    for name, model in cfg["walkers"].items():
        d = tmp_path / "walkers" / name / "baseline"
        d.mkdir(parents=True)
        p = subprocess.run([str(taga), "resolve", model], cwd=Path(__file__).resolve().parents[1], capture_output=True,
                           text=True, timeout=60, check=True)
        (d / "params.resolved.yaml").write_text(p.stdout)
    part = build.walkers_section(build.Results(tmp_path), cfg, build.Figures(tmp_path / "report"))
    rows = {r["name"]: r for r in part.context["walker_rows"]}
    c = rows["published-corrected"]["changes"]["paper"]
    assert c["from"] == "published" and c["n"] == 28
    assert c["words"] == ["neurons.tau.* (14) x1.04", "neurons.tau_prime.* (14) x1.04"]
    assert rows["published"]["changes"] == {}


def test_the_entrainment_row_reads_the_locked_periods(tmp_path):
    """Part II's entrainment (report/adaptability.py): an amplitude that locks the stride to at
    least 3 periods of the grid holds the claim; locking only at the walker's own period does not."""

    e = {"protocol": {"at": 20.0}, "walkers": {"w": {"undriven": {"mean": 1.1}, "amplitudes": [
        {"amplitude": 0.05, "range": {"locked": [1.1], "min": 1.1, "max": 1.1}, "range_any": {}, "walks": [1.0, 1.1],
         "runs": [{"period": 1.0}, {"period": 1.1}, {"period": 1.2}]}]}}}
    (tmp_path / "entrain").mkdir()
    (tmp_path / "entrain" / "entrain.json").write_text(json.dumps(e))
    d = AD.section(tmp_path, {"entrain": {"walkers": ["w"]}})
    n = numbers() | d["numbers"]
    r = by_id(SC.build(n, REF))["entrainment"]
    assert r["verdict"] is False and "locks to 1 period," in r["cycle"] and r["cause"]
    e["walkers"]["w"]["amplitudes"][0]["range"] = {"locked": [1.0, 1.1, 1.2], "min": 1.0, "max": 1.2}
    (tmp_path / "entrain" / "entrain.json").write_text(json.dumps(e))
    r = by_id(SC.build(numbers() | AD.section(tmp_path, {"entrain": {"walkers": ["w"]}})["numbers"], REF))["entrainment"]
    assert r["verdict"] is True and "0.91 to 1.09 of its stride" in r["cycle"]
    assert AD.section(tmp_path, {})["numbers"] == {"entrainment": None, "atlas": None, "robust": None}  # not configured: no row
    assert "entrainment" not in by_id(SC.build(numbers() | {"entrainment": None}, REF))


def test_a_damaged_entrainment_file_stops_the_report_naming_it(tmp_path):
    """report/build.py's main turns InvalidSummary into one line naming the file, no traceback."""
    (tmp_path / "entrain").mkdir()
    (tmp_path / "entrain" / "entrain.json").write_text("{not json")
    with pytest.raises(validate.InvalidSummary, match="entrain.json"):
        AD.section(tmp_path, {"entrain": {"walkers": ["w"]}})
