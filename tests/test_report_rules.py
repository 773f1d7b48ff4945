"""The report's own rules, on synthetic data: the trend test that judges "speed rises with F"
(report/claims.py), the runs' provenance records (pipeline/taga/run/provenance.py), the gait
section's reading of a card (report/gaitcard.py), and what the report's and the sweeps'
Snakemake rules are keyed on (pipeline/taga/run/stamps.py, reportplan.py)."""
from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest
import yaml
from helpers import MODEL91, ROOT

from pipeline.taga import pconfig, reportplan
from pipeline.taga.client import runner
from pipeline.taga.client.trace import Trace
from pipeline.taga.run import provenance, run_one, stamps, validate
from report import build, claims as C, gaitcard


# ---- the trend test -----------------------------------------------------------------------
def test_a_rising_trend_is_judged_over_every_point():
    f = [0.8, 0.9, 1.0, 1.1, 1.2, 1.3]
    ok, tr = C.rises(f, [0.90, 0.93, 0.95, 0.94, 0.99, 1.02], min_rho=0.7, min_points=5)
    assert ok is True and tr["direction"] == "rises" and tr["rho"] == pytest.approx(0.9429, abs=1e-4)
    assert tr["slope"] > 0 and tr["n"] == 6


def test_two_end_points_do_not_make_a_trend():
    """The report's old reading: the last point above the first. Speed falling from F = 0.5 to
    0.6-1.2 and rising only at the end is no rise."""
    f = [0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3]
    speed = [0.95, 0.90, 0.89, 0.88, 0.88, 0.87, 0.87, 0.86, 0.97]
    assert speed[-1] > speed[0]
    ok, tr = C.rises(f, speed, min_rho=0.7, min_points=5)
    assert ok is False and tr["direction"] != "rises" and tr["rho"] < 0


def test_too_few_points_leave_the_claim_undecided_and_ties_are_ranked():
    ok, tr = C.rises([1.0, 1.1, 1.2], [1, 2, 3], min_rho=0.7, min_points=5)
    assert ok is None and tr["direction"] is None and tr["rho"] == pytest.approx(1.0) and tr["slope"] == pytest.approx(10.0)
    assert list(C.ranks([3.0, 1.0, 3.0, 2.0])) == [3.5, 1.0, 3.5, 2.0]
    assert C.spearman([1, 2, 3, 4, 5], [2, 2, 2, 2, 2]) is None  # a flat measure has no rank order
    ok, tr = C.rises([1, 2, 3, 4, 5], [2, 2, 2, 2, 2], min_rho=0.7, min_points=5)
    assert ok is False and tr["direction"] == "none"


# ---- provenance ---------------------------------------------------------------------------
def test_provenance_names_the_compiler_python_packages_host_and_checkout(taga):
    rec = provenance.collect(taga)
    assert rec["compiler"] and rec["compiler"].startswith(("GCC:", "clang", "Debian clang"))
    assert rec["taga"].startswith("taga ") and rec["python"].count(".") == 2
    assert rec["packages"]["numpy"] and rec["packages"]["matplotlib"] and set(rec["host"]) == {"name", "system", "machine"}
    assert len(rec["date"]) == 10 and "dirty" in rec and "commit" in rec
    assert provenance.elf_comment(ROOT / "README.md") is None


def test_summarise_counts_what_differs_between_runs():
    a = {"commit": "c1", "dirty": False, "taga": "t", "compiler": "g", "python": "3", "packages": {"x": "1"},
         "host": {"name": "h"}, "date": "2026-01-02"}
    b = dict(a, commit="c2", date="2026-01-01")
    s = provenance.summarise([a, a, b, None])
    assert s["runs"] == 4 and s["recorded"] == 3 and s["dates"] == ["2026-01-01", "2026-01-02"]
    assert s["spread"]["commit"] == [["c1", 2], ["c2", 1]] and s["spread"]["packages"] == [[{"x": "1"}, 3]]


def test_a_pipeline_run_records_its_provenance_beside_its_summary(tmp_path):
    out = tmp_path / "run"
    p = subprocess.run([sys.executable, "-m", "pipeline.taga.run.run_one", "--model", str(MODEL91), "--scenario",
                        "params/thesis/steady.yaml", "--key", "duration=0.3", "--axes", '{"duration": "run.duration"}',
                        "--out", str(out)], cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    rec = provenance.read(out)
    same = {k: v for k, v in provenance.collect().items() if k != "date"}  # (a run made at midnight UTC)
    assert {k: v for k, v in rec.items() if k != "date"} == same and (out / "summary.json").exists()


@pytest.mark.parametrize("require_state", [False, True], ids=["walked", "crashed"])
def test_a_run_is_sealed_only_after_its_provenance_is_written(tmp_path, monkeypatch, require_state):
    """A pipeline interrupted between a run's seal and its provenance record left a summary the
    cache trusts and no record: the resumed pipeline kept the run and the report found no
    provenance for the steady walk. The seal is now the run's last write, walked or crashed."""
    out = tmp_path / "run"
    seen: list[bool] = []
    real = validate.seal

    def seal(path, data=None):
        seen.append((out / provenance.FILE).is_file())
        real(path, data)
    monkeypatch.setattr(validate, "seal", seal)
    extra = ["--require-state", "--load-state", str(tmp_path / "missing.state")] if require_state else []
    assert run_one.main(["--model", str(MODEL91), "--scenario", "params/thesis/steady.yaml", "--key", "duration=0.2",
                         "--axes", '{"duration": "run.duration"}', "--out", str(out), *extra]) == 0
    outcome = json.loads((out / "summary.json").read_text())["outcome"]
    assert (outcome == "crashed") == require_state and seen == [True]


# ---- the gait section ---------------------------------------------------------------------
def test_the_gait_section_reads_the_card_and_leaves_out_the_project_bookkeeping(tmp_path):
    cfg = {"gait": {"scenario": "steady", "duration": 20.0, "trace_every": 0.0005}}
    run = pconfig.gait_run(cfg)
    assert run == "runs/steady/duration=20+trace=0.0005"
    d = tmp_path / run
    d.mkdir(parents=True)
    card = {"analysis": {"trace_every": 0.0005, "from": 5.0, "strides": {"right": [[5, 6], [6, 7]]}},
            "spatiotemporal": {"speed": {"mean": 1.2}, "cadence": {"mean": 110.0}},
            "checks": [{"id": "speed", "label": "speed", "value": 1.2, "band": [1.0, 1.5], "unit": "m/s", "pass": True,
                        "source": "project choice; NORMS.md Spatio-temporal (free speed ~1.3-1.4 m/s)"},
                       {"id": "knee", "label": "knee stop", "value": {"right": 9.0, "left": 1.0}, "band": [None, 5.0],
                        "unit": "% cycle", "pass": False, "source": "project choice (< 5 %)"}],
            "checks_passed": 1, "checks_total": 2}
    (d / "gait.json").write_text(json.dumps(card))
    (d / "gait.png").write_bytes(b"\x89PNG\r\n\x1a\n")
    figs = tmp_path / "report" / "figures"
    figs.mkdir(parents=True)
    s = gaitcard.section(tmp_path, cfg, figs, tmp_path / "report")
    g = s["context"]["gait"]
    assert g["passed"] == 1 and g["total"] == 2 and g["strides"] == 2 and g["failed"] == ["knee stop"]
    assert [r["human"] for r in g["rows"]] == ["NORMS.md Spatio-temporal (free speed ~1.3-1.4 m/s)", "-"]
    assert g["rows"][1]["value"] == "R 9.00  L 1.00" and g["rows"][1]["band"] == "<= 5"
    assert s["figs"] == {"gait_card": "figures/gait_card_steady.png"} and (figs / "gait_card_steady.png").exists()
    assert gaitcard.section(tmp_path, {}, figs, tmp_path / "report")["context"] == {"gait": None}


def test_the_walkers_cards_side_by_side_keep_the_held_out_checks_apart():
    """Each check with every walker's value and verdict, held-out checks apart."""
    card = lambda v, ok: {"made": True, "checks": [                         # noqa: E731
        {"id": "speed", "label": "speed", "objective": "allowed", "pass": True, "value": "1.2", "band": "1 - 1.5", "unit": "m/s"},
        {"id": "trough", "label": "trough", "objective": "held_out", "pass": ok, "value": v, "band": "0.7 - 0.85", "unit": "BW"}]}
    rows = [{"name": "a", "card": card("0.80", True)}, {"name": "b", "card": card("0.57", False)}, {"name": "c", "card": {"made": False}}]
    t = gaitcard.walkers_side_by_side(rows)
    assert [r["id"] for r in t["allowed"]] == ["speed"] and [r["id"] for r in t["held_out"]] == ["trough"]
    assert t["held_out"][0]["cells"] == [{"value": "0.80", "band": "0.7 - 0.85", "pass": True},
                                         {"value": "0.57", "band": "0.7 - 0.85", "pass": False}, None]


def test_a_gait_run_traces_at_its_own_interval():
    cfg = pconfig.load({"quick": "0"})
    run = pconfig.gait_run(cfg)
    scenario, key = run.split("/")[1:]
    assert pconfig.traced(cfg, scenario, key) and run in pconfig.traced_runs(cfg)
    assert pconfig.trace_every(cfg, scenario, key) == f"{cfg['gait']['trace_every']:g}"
    assert pconfig.trace_every(cfg, "steady", "default") == str(cfg["trace_every"])
    assert f"--trace-every {cfg['gait']['trace_every']:g}" in stamps.args(cfg, scenario, key)


# ---- what the rules are keyed on ----------------------------------------------------------
def test_the_report_is_keyed_on_its_code_template_reference_and_config():
    cfg = pconfig.load({"quick": "1"})
    code = reportplan.report_code(cfg)
    for f in ("report/build.py", "report/figures.py", "report/stick.py", "report/claims.py", "report/player.py",
              "report/gaitcard.py", "report/templates/report.html.j2", "report/templates/player.js",
              "report/reference.yaml", "params/groups.yaml", "pipeline/taga/pconfig.py", "pipeline/taga/run/provenance.py", cfg["model"]):
        assert f in code, f
    assert reportplan.report_stamp(cfg) == reportplan.report_stamp(pconfig.load({"quick": "1"}))
    assert reportplan.report_stamp(cfg) != reportplan.report_stamp(pconfig.load({"quick": "0"}))  # the config counts
    steps = stamps.code_files("pipeline/taga/sweeps/sweep_step.py")
    assert "pipeline/taga/analysis/sweep.py" in steps
    # the schemas validate.py checks summaries with are code too: a change to one redoes the steps
    assert {"pipeline/schemas/summary.schema.json", "pipeline/schemas/config.schema.yaml"} <= set(steps)


def test_a_change_to_a_file_changes_the_stamp_and_touching_it_does_not(tmp_path, monkeypatch):
    for d in ("report", "pipeline"):
        shutil.copytree(ROOT / d, tmp_path / d, ignore=shutil.ignore_patterns("__pycache__", "*.smk"))
    (tmp_path / "params" / "sources").mkdir(parents=True)
    shutil.copy(ROOT / "params" / "sources" / "gait-checks.yaml", tmp_path / "params" / "sources")
    shutil.copy(ROOT / "params" / "groups.yaml", tmp_path / "params")
    shutil.copytree(ROOT / "params" / "models", tmp_path / "params" / "models")
    monkeypatch.setattr(stamps, "ROOT", tmp_path)
    monkeypatch.setattr(runner, "ROOT", tmp_path)
    cfg = {"model": "params/models/taga1995-human-card.yaml", "quick": True}
    before = reportplan.report_stamp(cfg)
    for f in ("report/build.py", "report/templates/report.html.j2", "report/reference.yaml", "params/groups.yaml",
              "report/stick.py"):
        p = tmp_path / f
        text = p.read_text()
        p.touch()
        assert reportplan.report_stamp(cfg) == before, f  # mtime alone: the same
        p.write_text(text + "\n")
        assert reportplan.report_stamp(cfg) != before, f
        p.write_text(text)
        assert reportplan.report_stamp(cfg) == before, f


# ---- every claim's rule, on data with a known answer -----------------------------------------
def claims_ref() -> dict:
    return yaml.safe_load((ROOT / "report" / "reference.yaml").read_text())


def synthetic(cols: dict) -> "object":
    names = list(cols)
    return Trace(names, np.stack([np.asarray(cols[n], dtype=float) for n in names], axis=1))


def test_the_steady_claims_read_the_neurons_and_the_global_angle():
    t = np.arange(0.0, 12.0, 0.005)
    saw = (t * 1.25) % 1.0  # Phi rises 80 % of each stride, drops in the last 20 %
    phi = 1.4 + 0.4 * np.where(saw < 0.8, saw / 0.8, (1.0 - saw) / 0.2)
    tr = synthetic({"t": t, "y_abd_f": np.sin(2 * np.pi * 2.5 * t), "y_rhip_f": np.sin(2 * np.pi * 1.25 * t), "phi": phi})
    part = build.steady_claims(tr, 2.0, claims_ref())
    twice, rises = part.checks
    assert twice["verdict"] is True and part.numbers["abdomen_to_hip_frequency"] == pytest.approx(2.0, abs=0.1)
    assert rises["verdict"] is True and part.numbers["phi_rising_fraction"] == pytest.approx(0.8, abs=0.02)
    tr = synthetic({"t": t, "y_abd_f": np.sin(2 * np.pi * 1.25 * t), "y_rhip_f": np.sin(2 * np.pi * 1.25 * t), "phi": phi[::-1]})
    twice, rises = build.steady_claims(tr, 2.0, claims_ref()).checks
    assert twice["verdict"] is False and rises["verdict"] is False  # the same frequency; Phi rising fast, dropping slowly


def test_the_weight_and_push_claims_compare_before_with_after(tmp_path):
    R = build.Results(tmp_path)
    row = {"scenario": "added-weight", "stable": True, "outcome": "walking", "phi_amp": [0.20, 0.18],
           "dphi_mean": [1.0, 0.9], "dphi_amp": [0.18, 0.19], "speed": [1.0, 1.0]}
    assert build.perturbation_claim(R, claims_ref(), row)["verdict"] is True
    assert build.perturbation_claim(R, claims_ref(), dict(row, dphi_amp=[0.18, 0.25]))["verdict"] is False  # 39 % is not "about the same"
    assert build.perturbation_claim(R, claims_ref(), dict(row, phi_amp=[0.20, 0.21]))["verdict"] is False
    assert build.perturbation_claim(R, claims_ref(), dict(row, phi_amp=[None, 0.21]))["verdict"] is None
    push = {"scenario": "push-forward", "stable": None, "outcome": "walking"}
    assert build.perturbation_claim(R, claims_ref(), push)["verdict"] is False
    assert build.perturbation_claim(R, claims_ref(), dict(push, stable=True))["verdict"] is True


def test_the_time_step_claim_needs_ten_times_the_step():
    rows = [{"dt": d, "gravity": g, "outcome": "walking" if d <= lim else "exploded"}
            for d in (1e-4, 2e-4, 1e-3, 2e-3) for g, lim in (("per_body", 2e-3), ("world", 2e-4))]
    largest, check = build.timestep_claim(rows, [1e-4, 2e-4, 1e-3, 2e-3])
    assert largest == {"per_body": 2e-3, "world": 2e-4} and check["verdict"] is True
    rows = [dict(r, outcome="walking" if r["dt"] <= 2e-4 else "exploded") for r in rows]
    assert build.timestep_claim(rows, [1e-4, 2e-4, 1e-3, 2e-3])[1]["verdict"] is False  # the same largest step
    stalled = [dict(r, outcome="stalled") for r in rows]
    assert build.timestep_claim(stalled, [1e-4, 2e-4, 1e-3, 2e-3])[1]["verdict"] is None  # nothing walked: undecided


def test_the_speed_claim_uses_every_stable_point_of_the_range(tmp_path):
    """feedback_speed reads the speed after the change of each stable point inside the range
    containing 1 (not the points outside it) and judges the trend over them."""
    res = tmp_path / "res"
    pts = []
    speeds = {0.7: 2.0, 0.8: 0.95, 0.9: 0.93, 1.0: 0.92, 1.1: 0.90, 1.2: 0.89, 1.3: 0.97, 1.4: 3.0}
    for f, v in speeds.items():
        d = res / "runs" / "robustness-feedback" / f"factor={f:g}"
        d.mkdir(parents=True)
        (d / "summary.json").write_text(json.dumps({"changes": [{"after": {"mean_speed": v}}]}))
        pts.append({"value": f, "stable": 0.8 <= f <= 1.3, "run": str(d)})
    (res / "sweeps" / "robustness").mkdir(parents=True)
    (res / "sweeps" / "robustness" / "feedback.json").write_text(json.dumps({"containing_reference": [0.8, 1.3]}))

    class Loose(build.Results):
        def summary(self, path):
            return json.loads(path.read_text()) if path.exists() else None
    figs = build.Figures(tmp_path / "report")
    part = build.feedback_speed(Loose(res), pts, figs, claims_ref())
    assert [p["value"] for p in part.numbers["feedback_speed"]] == [0.8, 0.9, 1.0, 1.1, 1.2, 1.3]
    (check,) = part.checks
    assert check["verdict"] is False and "all 6 stable points" in check["measure"]  # last > first, yet no rise
    assert "feedback_speed" in figs.paths


def test_a_push_is_judged_by_the_amplitude_once_released():
    t = np.arange(0.0, 10.0, 0.01)
    strikes = list(np.arange(0.0, 10.01, 1.0))
    amp = np.where((t >= 5.0) & (t < 7.0), 0.3, 0.2)
    phi = 1.5 + amp * np.sin(2 * np.pi * t)
    r = C.amplitude_after_release(t, phi, strikes, 5.0, before=3, after=2)
    assert r["verdict"] is True and r["after"] == pytest.approx(0.3, abs=0.01) and r["before"] == pytest.approx(0.2, abs=0.01)
    flat = 1.5 + 0.2 * np.sin(2 * np.pi * t)
    assert C.amplitude_after_release(t, flat, strikes, 5.0, 3, 2)["verdict"] is False  # scatter is no rise
    assert C.amplitude_after_release(t, flat, strikes, 0.5, 3, 2)["verdict"] is None  # no stride before the push


@pytest.mark.slow  # the whole report's code and matplotlib: 3 s; left out of `make test-fast`
def test_the_report_builds_on_results_without_runs(tmp_path):
    """Every section copes with what is missing (no run, no sweep, no card): the report still
    builds, saying so, with no number invented."""
    p = subprocess.run([sys.executable, "-m", "report.build", "--results", str(tmp_path), "--quick"], cwd=ROOT,
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr[-3000:]
    html = (tmp_path / "report" / "index.html").read_text()
    assert "The results hold no steady run." in html and "No gait card" in html and "(dates not recorded)" in html
    assert not re.search(r"\bNone\b|\bnan\b|\{\{", html)
