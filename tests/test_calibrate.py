"""The calibration tool on a tiny budget, and the shipped 1995 walker."""
from __future__ import annotations

import csv
import fcntl
import json
import math
import os
import pickle
import re
import shutil
import subprocess
import sys
import time

import pytest
import yaml
from helpers import ROOT, SANITIZED

from pipeline.taga.analysis.sourcekinds import covering_source, overridden_sources
from pipeline.taga.calibration import calibrate as cal
from pipeline.taga.calibration.calibrate import load_config
from pipeline.taga.client.runner import taga_bin

FREE = ROOT / "params" / "archive" / "calibration" / "taga1995.free.yaml"


def calibrate(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pipeline.taga.calibration.calibrate", str(FREE), *args], cwd=ROOT,
                          capture_output=True, text=True, timeout=600)


@pytest.mark.slow  # a CMA-ES search: several seconds to half a minute
def test_tiny_calibration_end_to_end(tmp_path, run_taga):
    out = tmp_path / "cal"
    p = calibrate("--out", str(out), "--generations", "1", "--population", "4", "--duration", "0.5", "--jobs", "2")
    assert p.returncode == 0, p.stderr[-2000:]
    assert "stage 1/4 (assisted) generation 1/1" in p.stderr
    assert "stage 4/4 (loaded) generation 1/1" in p.stderr
    gens = list(csv.DictReader((out / "generations.csv").open()))
    assert [g["stage"] for g in gens] == ["1", "2", "3", "4"]
    assert all(float(g["evals_per_s"]) > 0 for g in gens)
    evals = list(csv.DictReader((out / "evaluations.csv").open()))
    assert len(evals) == 16
    terms = json.loads(evals[-1]["terms"])
    assert set(terms) == {"dt0.16ms-push-forward", "dt0.10ms-push-backward", "u0-5%-added-weight", "u0+5%"}
    assert {"survival", "speed", "period", "states", "upright", "joints", "torque"} <= set(terms["u0+5%"])
    # the best candidate as a parameter file: valid, every value sourced, runnable
    model = tmp_path / "calibrated.yaml"
    a = calibrate("--out", str(out), "--apply", str(model))
    assert a.returncode == 0, a.stderr
    text = model.read_text()
    assert "calibrated: params/archive/calibration/taga1995.free.yaml, seed 1, generation" in text
    # the finish step: the thesis's 1118 N back in place of the searched forward component, tried
    # in every direction of the file's scan (0 to 345 degrees by 15), the best of them written
    tried = {float(a): float(f) for a, f in
             re.findall(r"finish start_push_direction: 1118 at ([0-9.]+) deg: objective (\S+)", p.stderr)}
    assert sorted(tried) == [15.0 * i for i in range(24)], sorted(tried)
    assert "corrections.forces.0.force.0" not in text
    vec = yaml.safe_load(text)["set"]["corrections.forces.0.force"]
    assert math.hypot(*vec) == pytest.approx(1118.0, rel=1e-9)
    # the vector's components are rounded to 1e-9 N (calibrate.Finish.sets): its direction is a
    # scanned one to 1e-6 degrees
    chosen = round(math.degrees(math.atan2(vec[1], vec[0])) % 360.0, 6) % 360.0
    assert chosen in tried, chosen
    # and the best: the log prints each objective to 4 decimals, so to within 1e-4 of the lowest
    assert tried[chosen] <= min(tried.values()) + 1e-4, (chosen, tried)
    assert run_taga("check", model, "--sources").code == 0
    r = run_taga("run", model, "--duration", "0.3", "--no-trace")
    assert r.code == 0


HUMAN = ROOT / "params" / "archive" / "calibration" / "taga1995-human-3.free.yaml"


@pytest.mark.slow  # a CMA-ES search scored by the gait card: about half a minute
def test_tiny_gait_calibration_end_to_end(tmp_path, run_taga):
    """A stage of objective `kind: gait` (the human-gait searches): each candidate is
    scored by its gait card; a candidate that falls is not run under the stage's other conditions."""
    out = tmp_path / "cal"
    p = subprocess.run([sys.executable, "-m", "pipeline.taga.calibration.calibrate", str(HUMAN), "--out", str(out),
                        "--generations", "1", "--population", "4", "--duration", "6", "--jobs", "2"],
                       cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr[-2000:]
    assert "stage 2/2 (long) generation 1/1" in p.stderr
    evals = list(csv.DictReader((out / "evaluations.csv").open()))
    assert len(evals) == 8
    for row in evals:
        terms = json.loads(row["terms"])
        first = terms["nominal"]
        if first["survival"] > 0:           # fell: no card, and the second condition not run
            assert first["f"] >= 1000 and first["checks"] == 0
            assert row["stage"] == "1" or set(terms) == {"nominal"}
        else:                               # walked: the card's checks and the tracking term counted
            assert {"checks", "failed", "track", "per_check", "walked_s"} <= set(first)
            assert set(first["per_check"]) >= {"knee_swing_peak", "heel_loaded", "penetration"}
            assert first["track"] > 0
    stage2 = [json.loads(r["terms"]) for r in evals if r["stage"] == "2"]
    assert any("filter-off" in t for t in stage2) or all(t["nominal"]["survival"] > 0 for t in stage2)
    model = tmp_path / "human.yaml"
    a = subprocess.run([sys.executable, "-m", "pipeline.taga.calibration.calibrate", str(HUMAN), "--out", str(out),
                        "--apply", str(model)], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert a.returncode == 0, a.stderr
    assert "calibrated: params/archive/calibration/taga1995-human-3.free.yaml, seed 1, generation" in model.read_text()
    assert run_taga("check", model, "--sources").code == 0


def calibrate_with(tmp_path, capsys, block: str, key: str, value: float) -> subprocess.CompletedProcess:
    """make calibrate's command on the human search's free file with objective.<block>.<key> set,
    its main() in this process (test_calibration_refuses_a_bad_file runs the program itself)."""
    bad = tmp_path / "bad.free.yaml"
    raw = yaml.safe_load(HUMAN.read_text())
    raw["model"] = str(HUMAN.parent / raw["model"])
    raw["objective"][block][key] = value
    bad.write_text(yaml.safe_dump(raw))
    argv = [str(bad), "--out", str(tmp_path / "o")]
    code = cal.main(argv)
    out = capsys.readouterr()
    return subprocess.CompletedProcess(argv, code, out.out, out.err)


def test_a_gait_objective_with_an_unknown_term_is_refused(tmp_path, capsys):
    r = calibrate_with(tmp_path, capsys, "weights", "knees", 1.0)
    assert r.returncode == 2
    assert "unknown terms or checks ['knees']" in r.stderr


def test_a_gait_objective_naming_a_held_out_check_is_refused(tmp_path, capsys):
    """The checks marked held_out in gait-checks.yaml are a test, never the
    objective; a free file whose gait objective scales one is refused, naming it."""
    r = calibrate_with(tmp_path, capsys, "scales", "vertical_trough", 0.1)
    assert r.returncode == 2
    assert "names held-out checks ['vertical_trough']" in r.stderr
    assert not (tmp_path / "o").exists() or not list((tmp_path / "o").iterdir())


@pytest.mark.slow  # a CMA-ES search: several seconds to half a minute
def test_until_ends_the_search_at_a_global_generation_then_finishes(tmp_path):
    out = tmp_path / "cal"
    p = calibrate("--out", str(out), "--generations", "1", "--population", "4", "--duration", "0.3", "--jobs", "2",
                  "--until", "2")
    assert p.returncode == 0, p.stderr[-2000:]
    gens = list(csv.DictReader((out / "generations.csv").open()))
    assert [(g["stage"], g["generation"]) for g in gens] == [("1", "1"), ("2", "2")]
    assert "--until 2: the search ends at generation 2 (stage 2, held-5s)" in p.stderr
    best = (out / "best.yaml").read_text()
    assert "start_push_direction 1118 at" in best and "stage held-5s" in best


@pytest.mark.slow  # a CMA-ES search: several seconds to half a minute
def test_calibration_resumes_after_a_kill(tmp_path):
    out = tmp_path / "cal"
    # the tiny search's 0.3 s per candidate (TINY): the kill and the resume are the generations' bookkeeping,
    # not the walk's (its 4 stages x 3 generations leave many to do after the first one saved)
    args = [sys.executable, "-m", "pipeline.taga.calibration.calibrate", str(FREE), "--out", str(out), "--population", "4",
            "--duration", "0.3", "--jobs", "2", "--generations", "3"]
    p = subprocess.Popen(args, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 600  # a hang guard
    while time.time() < deadline and not (out / "state.json").exists():
        time.sleep(0.1)
    p.kill()
    p.wait()
    saved = list(csv.DictReader((out / "generations.csv").open()))
    assert saved, "no generation was saved before the kill"
    r = subprocess.run(args, cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "resuming" in r.stderr
    gens = [int(g["generation"]) for g in csv.DictReader((out / "generations.csv").open())]
    assert gens == sorted(set(gens)), "a generation was done twice"
    assert gens[: len(saved)] == [int(g["generation"]) for g in saved]
    assert gens[-1] > len(saved)


def test_calibration_refuses_a_bad_file(tmp_path):
    bad = tmp_path / "bad.free.yaml"
    bad.write_text("model: ../nowhere.yaml\nparameters: []\nstages: []\n")
    p = subprocess.run([sys.executable, "-m", "pipeline.taga.calibration.calibrate", str(bad)], cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 2 and "calibrate:" in p.stderr


@pytest.mark.slow  # a 20 s walk, simulated once for this and test_gait.py; left out of `make test-fast`
@pytest.mark.skipif(SANITIZED, reason="20 s of the 1995 walker is covered by the plain build")
def test_shipped_1995_walker_walks_20_s(shipped_walk):
    r = shipped_walk  # 20 s (conftest.py), shared with test_gait.py
    assert r.code == 0, r.stderr
    s = r.summary
    assert s["outcome"] == "walking", s["fall"]
    # The band the calibration must reach (params/archive/calibration/taga1995.free.yaml `targets`:
    # human walking, 0.9-1.8 m/s with a 0.8-1.4 s stride, around its 1.0-1.6 m/s and 0.9-1.3 s
    # targets). Wide on purpose: this checks that the shipped walker walks like a person, not that
    # its gait is unchanged (the regression baseline's tolerances do that, `make regress`).
    assert 0.9 <= s["mean_speed"] <= 1.8
    assert 0.8 <= s["stride_period"] <= 1.4


def test_a_stage_in_progress_may_change_its_budget_but_not_its_set_up():

    cfg = load_config(FREE)
    before = [cfg.digest(k) for k in range(len(cfg.stages))]
    cfg.stages[1].raw = {**cfg.stages[1].raw, "generations": 3}
    assert cfg.digest(1) == before[1]          # the stage in progress: budget free
    assert cfg.digest(2) != before[2]          # a later stage: where stage 2 ended counts
    cfg.stages[1].raw = {**cfg.stages[1].raw, "duration": 1.0}
    assert cfg.digest(1) != before[1]          # anything else of the stage counts


# ---- the state is JSON, resumes exactly, refuses other settings -------------
TINY = ["--generations", "2", "--population", "4", "--duration", "0.3", "--jobs", "2"]


def rows(path):
    return list(csv.DictReader(path.open()))


@pytest.fixture(scope="module")
def first_generation(tmp_path_factory):
    """The tiny search's first generation (TINY, --until 1), searched once: the tests that go on
    from it, damage it or resume it with other settings each take a copy (the folder names no
    path)."""
    out = tmp_path_factory.mktemp("first") / "cal"
    p = calibrate("--out", str(out), *TINY, "--until", "1")
    assert p.returncode == 0, p.stderr[-2000:]
    return out


def copy_of(folder, where):
    return shutil.copytree(folder, where)


@pytest.mark.slow  # a CMA-ES search: several seconds to half a minute
def test_a_resumed_calibration_is_the_uninterrupted_one(tmp_path, first_generation):
    whole = tmp_path / "whole"
    assert calibrate("--out", str(whole), *TINY, "--until", "3").returncode == 0
    parts = copy_of(first_generation, tmp_path / "parts")  # TINY --until 1
    r = calibrate("--out", str(parts), *TINY, "--until", "3")
    assert r.returncode == 0, r.stderr[-2000:]
    assert "resuming" in r.stderr
    state = json.loads((parts / "state.json").read_text())  # plain JSON: no pickle to load
    assert state["gen"] == 3 and len(state["history"]) == state["stage_gen"]
    a, b = rows(whole / "evaluations.csv"), rows(parts / "evaluations.csv")
    assert [(e["generation"], e["x"], e["f"]) for e in a] == [(e["generation"], e["x"], e["f"]) for e in b]
    assert [(g["generation"], g["best"], g["median"]) for g in rows(whole / "generations.csv")] == \
           [(g["generation"], g["best"], g["median"]) for g in rows(parts / "generations.csv")]


@pytest.mark.slow  # a CMA-ES search: several seconds to half a minute
def test_resume_refuses_other_settings_naming_them(tmp_path, first_generation):
    out = copy_of(first_generation, tmp_path / "cal")  # TINY --until 1
    before = (out / "state.json").read_bytes()
    r = calibrate("--out", str(out), "--generations", "2", "--population", "6", "--duration", "0.4", "--jobs", "2",
                  "--until", "2")
    assert r.returncode == 2
    assert "--population: saved 4, now 6" in r.stderr
    assert "--duration of stage 1 (assisted): saved 0.3 s, now 0.4 s" in r.stderr
    assert (out / "state.json").read_bytes() == before
    # the budget of the stage in progress may change (pipeline/README.md, "Calibration")
    ok = calibrate("--out", str(out), "--generations", "3", "--population", "4", "--duration", "0.3", "--jobs", "2",
                   "--until", "2")
    assert ok.returncode == 0, ok.stderr[-2000:]


@pytest.mark.slow  # a CMA-ES search: several seconds to half a minute
def test_a_generation_logged_but_not_saved_is_logged_once(tmp_path):
    out = tmp_path / "cal"
    assert calibrate("--out", str(out), *TINY, "--until", "2").returncode == 0
    # a kill after generation 3's log rows, before its state: the rows are there, the state says 2
    g, e = out / "generations.csv", out / "evaluations.csv"
    g.write_text(g.read_text() + "2,3,99,1,1,1,0.1,1.0\n2,4,9")
    e.write_text(e.read_text() + '2,3,0,1,"{}","[0.5]"\n')
    r = calibrate("--out", str(out), *TINY, "--until", "3")
    assert r.returncode == 0, r.stderr[-2000:]
    gens = [int(x["generation"]) for x in rows(g)]
    assert gens == [1, 2, 3]
    assert rows(g)[-1]["evaluations"] != "99"
    assert [int(x["generation"]) for x in rows(e)].count(3) == 4  # one row per candidate of the rerun generation
    assert all(x["terms"] != "{}" for x in rows(e))


@pytest.mark.slow  # a CMA-ES search: several seconds to half a minute
def test_a_damaged_or_pickled_state_is_refused_naming_the_file(tmp_path, first_generation):

    out = copy_of(first_generation, tmp_path / "cal")  # TINY --until 1
    st = out / "state.json"
    st.write_text(st.read_text()[:150])
    for args in ([*TINY, "--until", "2"], ["--apply", str(tmp_path / "m.yaml")]):
        r = calibrate("--out", str(out), *args)
        assert r.returncode == 2, r.stderr
        assert f"calibrate: {st}: damaged: not readable JSON" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "m.yaml").exists()
    # a state.pkl (the old format) is never loaded: loading this one would create a file
    old = tmp_path / "old"
    old.mkdir()
    witness = tmp_path / "pwned"

    class Evil:
        def __reduce__(self):
            return (open, (str(witness), "w"))

    (old / "state.pkl").write_bytes(pickle.dumps(Evil()))
    r = calibrate("--out", str(old), *TINY, "--until", "1")
    assert r.returncode == 2 and "old pickle format" in r.stderr and str(old / "state.pkl") in r.stderr
    assert not witness.exists()


def make(*args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    build = os.path.relpath(taga_bin().parent, ROOT)
    return subprocess.run(["make", f"BUILD={build}", *args], cwd=ROOT, capture_output=True, text=True, timeout=timeout)


@pytest.mark.slow  # a CMA-ES search: several seconds to half a minute
def test_make_calibrate_applies_the_folder_it_searched_and_holds_its_lock(tmp_path):
    out, model = tmp_path / "cal", tmp_path / "model.yaml"
    args = f"CAL_ARGS=--out {out} {' '.join(TINY)} --until 1"
    p = make("calibrate", args, f"CAL_APPLY={model}")
    assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-2000:]
    st = json.loads((out / "state.json").read_text())
    text = model.read_text()
    assert f"generation {st['best_gen']}," in text and f"objective {st['best_f']:.4f})" in text
    assert f"--out {out} --apply {model}" in p.stdout
    # a second make calibrate on the same folder while the first runs: refused at once
    with open(out / ".lock", "w") as f:
        fcntl.flock(f, fcntl.LOCK_EX)
        # at once: make holds the lock with flock -n, so a wait would hang here (the timeout's guard)
        q = make("calibrate", args, f"CAL_APPLY={tmp_path / 'other.yaml'}", timeout=300)
    assert q.returncode != 0
    assert f"{out} is in use by another make report, regress or calibrate" in q.stderr
    assert not (tmp_path / "other.yaml").exists()


def test_the_source_texts_that_a_calibration_overrides_say_so():
    """A text such as "Taga 1991 (p_hf = 15)" must not stand beside a calibrated gain."""
    tree = {"source": {"impedance": "choice: rows"},
            "muscles": {"source": {"m03": "Taga 1991 (p_hf = 15)"}, "m03": {"terms": [{"gain": 15.0}]}},
            "impedance": [{"k": 1.0}, {"source": "Taga 1991 (b1)", "k": 2.0, "b": 10.0}],
            "initial": {"source": {"root": "choice: 0.9 m/s"}, "root": {"velocity": [0.9, 0.0]}}}
    assert covering_source(tree, "muscles.m03.terms.0.gain") == ("muscles.source.m03", "Taga 1991 (p_hf = 15)", "terms.0.gain")
    assert covering_source(tree, "impedance.0.k") == ("source.impedance", "choice: rows", "0.k")
    assert covering_source(tree, "impedance.1.b") == ("impedance.1.source", "Taga 1991 (b1)", "b")
    got = overridden_sources(tree, ["muscles.m03.terms.0.gain", "initial.root.velocity.0", "impedance.1.b", "impedance.1.k"],
                             "calibrated: x, seed 1, generation 3")
    assert got == {"muscles.source.m03": "Taga 1991 (p_hf = 15) [overridden here: terms.0.gain (calibrated: x, seed 1, generation 3)]",
                   "initial.source.root": "choice: 0.9 m/s [overridden here: velocity.0 (calibrated: x, seed 1, generation 3)]",
                   "impedance.1.source": "Taga 1991 (b1) [overridden here: b, k (calibrated: x, seed 1, generation 3)]"}


HUMAN4 = ROOT / "params" / "archive" / "calibration" / "taga1995-human-4.free.yaml"


def _with_condition(tmp_path, stage: int, cond: dict):
    raw = yaml.safe_load(HUMAN4.read_text())
    raw["model"] = str(HUMAN4.parent / raw["model"])
    raw["stages"][stage]["conditions"] = [cond]
    bad = tmp_path / "c.free.yaml"
    bad.write_text(yaml.safe_dump(raw))
    return bad


@pytest.mark.parametrize("cond, message", [
    ({"name": "x", "target": 1.0}, "conditions.0: unknown keys ['target']"),
    ({"name": "x", "target_speed": 0}, "conditions.0: target_speed 0: a speed in m/s"),
    ({"name": "x", "target_speed": "fast"}, "conditions.0: target_speed 'fast': a speed in m/s"),
])
def test_a_bad_condition_is_refused_naming_it(tmp_path, cond, message):
    with pytest.raises(cal.ConfigError, match=re.escape(message)):
        cal.load_config(_with_condition(tmp_path, 0, cond))


def test_target_speed_needs_a_gait_stage(tmp_path):
    raw = yaml.safe_load(FREE.read_text())
    raw["model"] = str(FREE.parent / raw["model"])
    raw["stages"][0]["conditions"][0]["target_speed"] = 1.2
    bad = tmp_path / "w.free.yaml"
    bad.write_text(yaml.safe_dump(raw))
    with pytest.raises(cal.ConfigError, match="target_speed needs a stage objective of kind gait"):
        cal.load_config(bad)


def test_each_condition_is_scored_against_its_own_target_speed(tmp_path, monkeypatch):
    """A condition's target_speed replaces the stage's (so that speed can be asked to follow u0)."""
    cfg = cal.load_config(HUMAN4)
    st = next(s for s in cfg.stages if s.name == "robust")
    seen: dict[str, float] = {}

    def fake(files, sets, duration, checks, weights=None, scales=None, target_speed=None, **kw):
        seen[str(sets.get("neurons.u0", "nominal"))] = target_speed
        return 1.0, {}, None
    monkeypatch.setattr(cal.gaitobjective, "evaluate", fake)
    cal.evaluate_sets(cfg, st, {"neurons.u0": 4.0}, yaml.safe_load((HUMAN4.parent / "../models/taga1995-uncalibrated.yaml").read_text()), HUMAN4.parent)
    assert seen[str(4.0 * 0.9)] == 1.05 and seen[str(4.0 * 1.1)] == 1.35
    assert seen["4.0"] == st.gait.target_speed
