"""The pipeline's cache proves what it holds (issue 10, item 3): a run's summary is checked
(JSON, keys, types, the rule's params_hash) before a sweep, the regression or the report uses
it; `validate purge` removes what fails; a simulator killed by a signal is tried once more and
then recorded as `killed`; a run past its timeout is recorded as `timeout`; writes are atomic."""
from __future__ import annotations

import json
import os
import shlex
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import ROOT
from pipeline.taga import atomic, pconfig, stamps, validate
from pipeline.taga.runner import taga_bin

PY = sys.executable
RUNS = [("robustness-feedback", {"factor": 0.6}), ("robustness-feedback", {"factor": 1.0}),
        ("steady", {})]  # the last one is traced, every 0.01 s (its scenario says 0.005)


def run_one(cfg: dict, res: Path, scenario: str, key: str, env: dict | None = None, extra: tuple = ()):
    """One run exactly as the pipeline's rule runs it (pipeline/rules/runs.smk)."""
    cmd = [PY, "-m", "pipeline.taga.run_one", "--model", cfg["model"], "--scenario", f"params/scenarios/{scenario}.yaml",
           "--out", str(res / "runs" / scenario / key), *shlex.split(stamps.args(cfg, scenario, key)), *extra]
    return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300, env=env)


@pytest.fixture(scope="module")
def cfg() -> dict:
    return pconfig.load({"quick": "1"})


@pytest.fixture(scope="module")
def made(cfg, tmp_path_factory) -> Path:
    res = tmp_path_factory.mktemp("cache")
    for sc, over in RUNS:
        p = run_one(cfg, res, sc, pconfig.naming.encode(over))
        assert p.returncode == 0, p.stderr
    return res


@pytest.fixture
def res(made, tmp_path) -> Path:
    """A copy of the runs that a test may damage."""
    return Path(shutil.copytree(made, tmp_path / "res"))


def summary(res: Path, scenario: str, over: dict) -> Path:
    return res / pconfig.run(scenario, **over) / "summary.json"


def test_the_rules_hash_is_the_summarys_traced_or_not(cfg, made):
    ch = validate.Checker(cfg)
    paths = [summary(made, sc, over) for sc, over in RUNS]
    for p, s in zip(paths, ch.summaries(paths)):
        sc, key = p.parent.parent.name, p.parent.name
        assert s["params_hash"] == stamps.run_hash(cfg, sc, key).split()[0]
        assert s["outcome"] in validate.SIM_OUTCOMES
    assert (summary(made, *RUNS[2]).parent / "trace.csv").exists()  # a traced run: trace_every is in its hash


@pytest.mark.parametrize("damage", ["truncated", "empty object", "wrong type", "another run's"])
def test_sweep_step_refuses_an_invalid_summary_naming_it(res, damage):
    bad, other = summary(res, *RUNS[1]), summary(res, *RUNS[0])
    good = json.loads(bad.read_text())
    if damage == "truncated":
        bad.write_text(bad.read_text()[:200])
    elif damage == "empty object":
        bad.write_text("{}")
    elif damage == "wrong type":
        bad.write_text(json.dumps({**good, "stable": "yes"}))
    else:
        shutil.copy(other, bad)
    out = res / "sweeps" / "robustness" / "feedback.coarse.json"
    p = subprocess.run([PY, "-m", "pipeline.taga.sweep_step", "coarse", "--axis", "factor", "--fine", "0.2", "--out",
                        str(out), "--quick", "1", str(other), str(bad)], cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 2, p.stderr
    assert f"sweep_step: cannot go on: {bad}: " in p.stderr
    reason = {"truncated": "not valid JSON", "empty object": "missing key 'outcome'", "wrong type": "'stable' is 'yes'",
              "another run's": "is not the rule's"}[damage]
    assert reason in p.stderr
    assert "Traceback" not in p.stderr
    assert not out.exists()


def test_sweep_step_and_regress_accept_valid_summaries(res, tmp_path):
    a, b = summary(res, *RUNS[0]), summary(res, *RUNS[1])
    out = res / "sweeps" / "robustness" / "feedback.json"
    p = subprocess.run([PY, "-m", "pipeline.taga.sweep_step", "final", "--axis", "factor", "--reference", "1.0", "--out",
                        str(out), "--quick", "1", str(a), str(b)], cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    sw = json.loads(out.read_text())
    assert [pt["value"] for pt in sw["points"]] == [0.6, 1.0]
    assert not list(out.parent.glob("*.part"))
    # the regression's collect checks its summary the same way
    m = tmp_path / "m.json"
    collect = [PY, "-m", "pipeline.taga.regress", "collect", "--sweeps", str(out), "--steady", str(b), "--out", str(m),
               "--quick", "1"]
    ok = subprocess.run(collect, cwd=ROOT, capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    assert json.loads(m.read_text())["robustness.feedback.high"] == sw["containing_reference"][1]
    m.unlink()
    b.write_text(json.dumps({**json.loads(b.read_text()), "outcome": "flying"}))
    bad = subprocess.run(collect, cwd=ROOT, capture_output=True, text=True)
    assert bad.returncode == 2 and f"regress: cannot go on: {b}: 'outcome' is 'flying'" in bad.stderr
    assert not m.exists()


def test_purge_removes_what_fails_its_check_and_keeps_the_rest(cfg, res):
    bad, killed, good = summary(res, *RUNS[1]), summary(res, *RUNS[2]), summary(res, *RUNS[0])
    bad.write_text(bad.read_text()[:100])
    k = json.loads(killed.read_text())
    killed.write_text(json.dumps({"outcome": "killed", "exit": -9, "error": "taga was killed by SIGKILL", "signal": 9,
                                  "attempts": 2, "stable": False, "files": k["files"], "sets": k["sets"],
                                  "params_hash": k["params_hash"], "version": k["version"]}))
    validate.read(killed, validate.Checker(cfg).expected(killed))  # a valid record...
    (res / "sweeps" / "slopes").mkdir(parents=True)
    (res / "sweeps" / "slopes" / "x.json").write_text('{"axis": "val')
    before = good.read_bytes()
    p = subprocess.run([PY, "-m", "pipeline.taga.validate", "purge", "--results", str(res), "--quick", "1"], cwd=ROOT,
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert f"validate: removing {bad}: not valid JSON" in p.stderr
    assert f"validate: removing {killed}: the simulator was killed by a signal" in p.stderr  # ...tried again
    assert not bad.exists() and not killed.exists() and not (res / "sweeps" / "slopes" / "x.json").exists()
    assert good.read_bytes() == before


FAKE = """#!/bin/bash
# build/taga that is killed by SIGKILL on its first $KILLS runs, or sleeps $SLEEP seconds, or
# writes a broken summary ($BROKEN)
if [ "$1" = run ]; then
  n=$(( $(cat "$COUNT" 2>/dev/null || echo 0) + 1 )); echo $n > "$COUNT"
  [ "$n" -le "${KILLS:-0}" ] && kill -KILL $$
  [ -n "$SLEEP" ] && exec sleep "$SLEEP"
  if [ -n "$BROKEN" ]; then  # exits 0 with a summary cut short
    while [ $# -gt 0 ]; do [ "$1" = --out ] && out="$2"; shift; done
    mkdir -p "$out"; printf '{"outc' > "$out/summary.json"; exit 0
  fi
fi
exec "$REAL" "$@"
"""


def fake_env(tmp_path: Path, **kw: str) -> dict:
    fake = tmp_path / "taga"
    fake.write_text(FAKE)
    fake.chmod(0o755)
    return {**os.environ, "TAGA_BIN": str(fake), "REAL": str(taga_bin()), "COUNT": str(tmp_path / "count"), **kw}


@pytest.mark.parametrize("kills", [1, 2])
def test_a_killed_simulator_is_tried_once_more_then_recorded_as_killed(cfg, tmp_path, kills):
    sc, over = RUNS[1]
    key = pconfig.naming.encode(over)
    p = run_one(cfg, tmp_path, sc, key, env=fake_env(tmp_path, KILLS=str(kills)))
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "count").read_text().strip() == "2"  # two attempts, no more
    assert "trying once more" in p.stderr
    s = validate.read(summary(tmp_path, sc, over), validate.Checker(cfg).expected(summary(tmp_path, sc, over)))
    if kills == 1:
        assert s["outcome"] in validate.SIM_OUTCOMES  # the second attempt ran
    else:
        assert s["outcome"] == "killed" and s["signal"] == 9 and s["attempts"] == 2
        assert "SIGKILL" in s["error"] and s["stable"] is False


def test_a_run_past_its_timeout_is_recorded_as_timeout(cfg, tmp_path):
    sc, over = RUNS[1]
    key = pconfig.naming.encode(over)
    t0 = time.monotonic()
    p = run_one(cfg, tmp_path, sc, key, env=fake_env(tmp_path, SLEEP="60"), extra=("--timeout", "1.5"))
    assert p.returncode == 0, p.stderr
    assert time.monotonic() - t0 < 30
    s = validate.read(summary(tmp_path, sc, over), validate.Checker(cfg).expected(summary(tmp_path, sc, over)))
    assert s["outcome"] == "timeout" and s["timeout_s"] == 1.5 and s["stable"] is False
    assert (tmp_path / "count").read_text().strip() == "1"  # a timeout is not retried
    # a larger limit in the config makes purge recompute it; the same limit keeps it
    assert validate.stale_reason(s, 600) and not validate.stale_reason(s, 1.5)


def test_a_summary_the_simulator_cut_short_is_recorded_as_crashed(cfg, tmp_path):
    sc, over = RUNS[1]
    p = run_one(cfg, tmp_path, sc, pconfig.naming.encode(over), env=fake_env(tmp_path, BROKEN="1"))
    assert p.returncode == 0, p.stderr
    s = validate.read(summary(tmp_path, sc, over), validate.Checker(cfg).expected(summary(tmp_path, sc, over)))
    assert s["outcome"] == "crashed" and "no valid summary" in s["error"]


def test_the_config_timeout_is_checked(tmp_path):
    cfg = pconfig.load({"quick": "1"})
    cfg["run_timeout_s"] = 0
    with pytest.raises(pconfig.ConfigError, match="run_timeout_s"):
        pconfig.check(cfg)


def test_atomic_write_replaces_whole_or_not_at_all(tmp_path):
    f = tmp_path / "a.json"
    atomic.write_json(f, {"x": 1})
    assert json.loads(f.read_text()) == {"x": 1}
    with pytest.raises(ValueError):
        atomic.write_json(f, {"x": float("nan")})  # refused before anything is written
    assert json.loads(f.read_text()) == {"x": 1}
    assert not list(tmp_path.glob("*.part"))
    d, new = tmp_path / "report", tmp_path / "report.part"
    d.mkdir()
    (d / "index.html").write_text("old")
    new.mkdir()
    (new / "index.html").write_text("new")
    atomic.replace_dir(new, d)
    assert (d / "index.html").read_text() == "new" and not new.exists() and not atomic.old_of(d).exists()
    os.replace(d, atomic.old_of(d))  # a crash between the two renames of a later swap
    atomic.recover_dir(d)
    assert (d / "index.html").read_text() == "new"
