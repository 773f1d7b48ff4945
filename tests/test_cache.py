"""The pipeline's cache proves what it holds: a run's summary is checked
(JSON, keys, types, the rule's params_hash) before a sweep, the regression or the report uses
it; `validate purge` removes what fails; a simulator killed by a signal is tried once more and
then recorded as `killed`; a run past its timeout is recorded as `timeout`; writes are atomic."""
from __future__ import annotations

import fcntl
import json
import os
import shlex
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from helpers import ROOT

from pipeline.taga import pconfig
from pipeline.taga.client import atomic, naming, safejson
from pipeline.taga.client.runner import taga_bin
from pipeline.taga.run import run_one as run_one_mod, stamps, validate
from pipeline.taga.sweeps import batch

PY = sys.executable
RUNS = [("robustness-feedback", {"factor": 0.6}), ("robustness-feedback", {"factor": 1.0}),
        ("steady", {})]  # the last one is traced, every 0.01 s (its scenario says 0.005)


def run_one(cfg: dict, res: Path, scenario: str, key: str, env: dict | None = None, extra: tuple = ()):
    """One run exactly as the pipeline's rule runs it (pipeline/rules/runs.smk)."""
    cmd = [PY, "-m", "pipeline.taga.run.run_one", "--model", cfg["model"], "--scenario", naming.scenario_file(scenario),
           "--out", str(res / "runs" / scenario / key), *shlex.split(stamps.args(cfg, scenario, key)), *extra]
    return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300, env=env)


@pytest.fixture(scope="module")
def cfg(tmp_path_factory) -> dict:
    # its own results folder: a shared prefix state left in the project's results/ by a make report
    # (results/prefix/...) must not reach these runs
    return pconfig.load({"quick": "1", "results": str(tmp_path_factory.mktemp("results"))})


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
    p = subprocess.run([PY, "-m", "pipeline.taga.sweeps.sweep_step", "coarse", "--axis", "factor", "--fine", "0.2", "--out",
                        str(out), "--quick", "1", str(other), str(bad)], cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 2, p.stderr
    assert f"sweep_step: cannot go on: {bad}: " in p.stderr
    reason = {"truncated": "not valid JSON", "empty object": "missing key 'outcome'",
              "wrong type": "stable: 'yes' is not of type 'boolean', 'null'",
              "another run's": "is not the rule's"}[damage]
    assert reason in p.stderr
    assert "Traceback" not in p.stderr
    assert not out.exists()


def test_sweep_step_and_regress_accept_valid_summaries(res, tmp_path):
    a, b = summary(res, *RUNS[0]), summary(res, *RUNS[1])
    out = res / "sweeps" / "robustness" / "feedback.json"
    p = subprocess.run([PY, "-m", "pipeline.taga.sweeps.sweep_step", "final", "--axis", "factor", "--reference", "1.0", "--out",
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
    assert bad.returncode == 2 and f"regress: cannot go on: {b}: outcome: 'flying' is not one of walking, stalled, fell, exploded" in bad.stderr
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
    p = subprocess.run([PY, "-m", "pipeline.taga.run.validate", "purge", "--results", str(res), "--quick", "1"], cwd=ROOT,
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
    # the stand-in sleeps 60 s: only a run stopped at its 1.5 s limit is recorded as a timeout
    p = run_one(cfg, tmp_path, sc, key, env=fake_env(tmp_path, SLEEP="60"), extra=("--timeout", "1.5"))
    assert p.returncode == 0, p.stderr
    s = validate.read(summary(tmp_path, sc, over), validate.Checker(cfg).expected(summary(tmp_path, sc, over)))
    assert s["outcome"] == "timeout" and s["timeout_s"] == 1.5 and s["stable"] is False
    assert (tmp_path / "count").read_text().strip() == "1"  # a timeout is not retried
    # a larger limit in the config makes purge recompute it; the same
    # limit does too: a wall-clock timeout (a busy machine) is never a cached verdict
    assert validate.stale_reason(s, 600) and validate.stale_reason(s, 1.5)
    assert "tried again" in validate.stale_reason(s, 1.5)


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


# ---- the batch runner (pipeline/taga/sweeps/batch.py): many runs in one job, each its own cached result ----
def batch_job(cfg: dict, res: Path, name: str, env: dict | None = None) -> tuple[subprocess.CompletedProcess, dict]:
    """One job of rule `run` exactly as the pipeline runs it (pipeline/rules/runs.smk)."""
    out = res / "batches" / f"{name}.json"
    p = subprocess.run([PY, "-m", "pipeline.taga.sweeps.batch", "--batch", name, "--out", str(out), "--results", str(res),
                        "--quick", "1", "--model", cfg["model"]], cwd=ROOT, capture_output=True, text=True,
                       timeout=600, env=env)
    return p, (json.loads(out.read_text()) if out.exists() else {})


def test_every_run_of_the_plan_is_in_exactly_one_batch_and_a_step_shares_the_cores():
    for quick in ("0", "1"):
        c = pconfig.load({"quick": quick, "results": "R"})
        owner = batch.static_owners(c)
        steps = [f"coarse.{k}.{n}" for k, n in batch.sweeps(c)] + list(batch.STATIC)
        for step in steps:
            pairs = batch.step_runs(c, step, batch.file_reader("R"))
            mine = [r for r, b in pairs if b.rpartition(".")[0] == step]
            jobs = {b for r, b in pairs if r in mine}
            assert all(owner[r] == b for r, b in pairs)
            assert sorted(r for j in jobs for r in batch.batch_runs(c, j, batch.file_reader("R"))) == sorted(mine)
            assert all(len(batch.batch_runs(c, j, None)) <= c["batch_size"] for j in jobs)
            assert len(jobs) == (min(len(mine), max(-(-len(mine) // c["batch_size"]), c["batch_jobs"])) if mine else 0)
        for r in batch.static_owners(c):
            assert pconfig.traced(c, *batch.scenario_and_key(r)) == ("--trace" in batch.run_argv(c, r))
    full = pconfig.load({"quick": "0", "results": "R"})
    traced = "runs/slope-progressive-up/value=0.0349066"  # a traced run that is a point of a coarse grid
    assert batch.static_owners(full)[traced].startswith("coarse.slopes.progressive-up.")
    # a sweep's search names no batch: its jobs run their points one after the other
    # (pipeline/taga/sweeps/search.py), and what waits for it waits for their results, one per task
    coarse = {"tasks": [{"task": "bisect", "a": 0, "b": 4, "stable_a": True}, {"task": "extend", "from": 32, "dir": 1}]}
    assert batch.step_runs(full, "fine.slopes.progressive-up", lambda k, n, s: coarse) == []
    assert batch.manifests(full, ["fine.slopes.progressive-up"], lambda k, n, s: coarse) == [
        "R/sweeps/slopes/progressive-up.search.0.json", "R/sweeps/slopes/progressive-up.search.1.json"]
    # a step known later (the push map's grid, once its phases are known) deals its own runs,
    # leaving out those an earlier step owns
    ph = {"times": [round(12.3 + 0.05 * i, 4) for i in range(16)]}
    pairs = batch.step_runs(full, "coarse.pushmap.map", lambda k, n, s: ph)
    assert len(pairs) == 2 * 16 * 5 and all(b.startswith("coarse.pushmap.map.") for _, b in pairs)
    assert "runs/push-phase/at=12.3+fx=-200" in dict(pairs)
    assert batch.checkpoints_read("coarse.pushmap.map.0") == [("pushmap", "map", "phases")]


def test_a_batch_runs_only_what_is_not_cached_and_each_run_keeps_its_own_log(cfg, made, tmp_path):
    res = Path(shutil.copytree(made, tmp_path / "res"))
    c = {**cfg, "results": str(res)}
    name = batch.static_owners(c)["runs/robustness-feedback/factor=0.6"]
    runs = batch.batch_runs(c, name, None)
    assert "runs/robustness-feedback/factor=0.6" in runs and len(runs) >= 2
    p, m = batch_job(cfg, res, name)
    assert p.returncode == 0, p.stderr
    ran = {r["run"]: r["ran"] for r in m["runs"]}
    assert list(ran) == runs
    for r in runs:  # the two made by run_one are cached; the others are run, each with its own run.log
        assert ran[r] == (r not in [str(pconfig.run(sc, **over)) for sc, over in RUNS])
        assert (res / r / "summary.json").exists() and (res / r / "run.log").exists() == ran[r]
    times = {r: (res / r / "summary.json").stat().st_mtime for r in runs}
    p, m = batch_job(cfg, res, name)  # an unchanged tree reruns nothing
    assert p.returncode == 0 and not any(r["ran"] for r in m["runs"])
    assert all((res / r / "summary.json").stat().st_mtime == t for r, t in times.items())
    # another run's summary in one folder: exactly that run is redone
    other = next(r for r in runs if r != "runs/robustness-feedback/factor=0.6")
    shutil.copy(summary(res, *RUNS[0]), res / other / "summary.json")
    p, m = batch_job(cfg, res, name)
    assert p.returncode == 0, p.stderr
    assert [r["run"] for r in m["runs"] if r["ran"]] == [other]
    assert "is not the rule's" in p.stderr
    s = validate.read(res / other / "summary.json", validate.Checker(c).expected(res / other / "summary.json"))
    assert s["outcome"] in validate.SIM_OUTCOMES


def test_a_killed_simulator_in_a_batch_is_recorded_for_its_run_alone(cfg, tmp_path):
    c = {**cfg, "results": str(tmp_path)}
    name = batch.static_owners(c)["runs/robustness-feedback/factor=0.6"]
    runs = batch.batch_runs(c, name, None)
    assert len(runs) >= 2, runs
    p, m = batch_job(cfg, tmp_path, name, env=fake_env(tmp_path, KILLS="2"))  # the first run, twice
    assert p.returncode == 0, p.stderr
    first = validate.read(tmp_path / runs[0] / "summary.json")
    assert first["outcome"] == "killed" and first["attempts"] == 2 and first["signal"] == 9
    assert "trying once more" in (tmp_path / runs[0] / "run.log").read_text()
    for r in runs[1:]:
        assert validate.read(tmp_path / r / "summary.json")["outcome"] in validate.SIM_OUTCOMES
    assert [r["outcome"] for r in m["runs"]][0] == "killed"
    # the next job tries the killed run again, and only it
    (tmp_path / "again").mkdir()
    p, m = batch_job(cfg, tmp_path, name, env=fake_env(tmp_path / "again"))
    assert p.returncode == 0, p.stderr
    assert [r["run"] for r in m["runs"] if r["ran"]] == [runs[0]]
    assert validate.read(tmp_path / runs[0] / "summary.json")["outcome"] in validate.SIM_OUTCOMES


def test_two_jobs_that_need_the_same_run_make_it_once(tmp_path, monkeypatch):
    """The long confirmations of both edges of a one-point range need the same run: each job
    checks it again under the run's lock, so the second waits and uses the first's result
    instead of starting a second simulator into a folder that is locked (it had read that
    simulator's failure as the run's verdict)."""

    cfg = {"results": str(tmp_path)}
    run = "runs/robustness-rhythmic/duration=10+factor=1"
    made, calls = tmp_path / "made", []

    def fake_main(argv, log=None):  # the simulator: slow, leaves the run made
        calls.append(argv)
        time.sleep(0.3)
        made.write_text("x")
        return 0
    monkeypatch.setattr(batch, "why_rerun", lambda c, ch, r: None if made.exists() else "no summary")
    monkeypatch.setattr(run_one_mod, "main", fake_main)
    said, results = [], []
    jobs = [threading.Thread(target=lambda: results.append(batch.ensure(cfg, None, run, ["--x"], said.append)))
            for _ in range(2)]
    for j in jobs:
        j.start()
    for j in jobs:
        j.join()
    assert len(calls) == 1 and sorted(results, key=str) == [None, "no summary"]
    assert said == [f"{run}: running (no summary)"]
    assert (tmp_path / "runs" / "robustness-rhythmic" / ".duration=10+factor=1.job.lock").exists()
    assert batch.ensure(cfg, None, run, ["--x"], said.append) is None and len(calls) == 1  # made: nothing to do


# ---- what the purge removes is remade; a transient failure is no verdict ------------

def test_a_run_whose_output_cannot_be_written_is_an_infrastructure_failure_and_retried(cfg, tmp_path):
    """taga's exit 1 (here: the run's lock held by another process, as a second run into the same
    folder finds it) is not the model's doing: recorded as `infrastructure`, never `crashed`, and
    removed by the next purge so that it is run again."""
    sc, over = RUNS[1]
    key = pconfig.naming.encode(over)
    out = tmp_path / "runs" / sc / key
    out.parent.mkdir(parents=True)
    with open(out.parent / f".{key}.lock", "w") as lock:  # the lock file taga takes (c/README.md, "The output folder")
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        p = run_one(cfg, tmp_path, sc, key)
    assert p.returncode == 0, p.stderr
    s = validate.read(summary(tmp_path, sc, over), validate.Checker(cfg).expected(summary(tmp_path, sc, over)))
    assert s["outcome"] == "infrastructure" and s["exit"] == 1 and s["stable"] is False, s
    assert "in use" in s["error"] or "lock" in s["error"], s["error"]
    assert validate.stale_reason(s, cfg["run_timeout_s"])
    p = subprocess.run([PY, "-m", "pipeline.taga.run.validate", "purge", "--results", str(tmp_path), "--quick", "1"],
                       cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert "could not write its output" in p.stderr and not summary(tmp_path, sc, over).exists()


def test_purge_survives_a_summary_that_is_not_utf8_or_is_a_folder_and_lists_what_to_force(cfg, res):
    """A summary that was not UTF-8 (UnicodeDecodeError) or a folder
    (IsADirectoryError) crashed the purge, and every later make report with it. What it removes of
    the rules' outputs is listed in .purged for Snakemake's --forcerun until it exists again."""
    bin_, folder, good = summary(res, *RUNS[0]), summary(res, *RUNS[1]), summary(res, *RUNS[2])
    bin_.write_bytes(b'{"outcome": "\xff\xfe"}')
    folder.unlink()
    folder.mkdir()
    (folder / "x").write_text("1")
    (res / "batches").mkdir()
    manifest = res / "batches" / "coarse.robustness.feedback.0.json"
    manifest.write_text(json.dumps({"runs": [str(bin_.parent.relative_to(res)), str(good.parent.relative_to(res))]}))
    kept = res / "batches" / "single.0.json"
    kept.write_text(json.dumps({"runs": [str(good.parent.relative_to(res))]}))
    before = good.read_bytes()
    p = subprocess.run([PY, "-m", "pipeline.taga.run.validate", "purge", "--results", str(res), "--quick", "1"], cwd=ROOT,
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert f"validate: removing {bin_}: not valid JSON" in p.stderr
    assert f"validate: removing {folder}: cannot be read" in p.stderr
    assert not bin_.exists() and not folder.exists() and good.read_bytes() == before
    assert not manifest.exists() and kept.exists()
    assert (res / ".purged").read_text().splitlines() == [str(manifest), str(res / "report" / "index.html")]
    # a purge that finds nothing keeps what is still missing; `settled` drops what exists again
    time.sleep(0.01)
    p = subprocess.run([PY, "-m", "pipeline.taga.run.validate", "purge", "--results", str(res), "--quick", "1"], cwd=ROOT,
                       capture_output=True, text=True)
    assert p.returncode == 0 and (res / ".purged").read_text().splitlines()[0] == str(manifest)
    manifest.write_text("{}")
    (res / "report").mkdir()
    (res / "report" / "index.html").write_text("made again")
    p = subprocess.run([PY, "-m", "pipeline.taga.run.validate", "settled", "--results", str(res), "--quick", "1"], cwd=ROOT,
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert not (res / ".purged").exists()


# ---- damaged cache files are invalid, never a traceback or a hang ----------
def purge(res: Path) -> subprocess.CompletedProcess:
    # a hang guard, not a timing: a FIFO once blocked the purge forever
    return subprocess.run([PY, "-m", "pipeline.taga.run.validate", "purge", "--results", str(res), "--quick", "1"], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)


def purge_here(res: Path, capsys) -> subprocess.CompletedProcess:
    """The purge in this process (no file here can block it: the FIFOs are purge()'s)."""
    capsys.readouterr()
    rc = validate.main(["purge", "--results", str(res), "--quick", "1"])
    return subprocess.CompletedProcess([], rc, "", capsys.readouterr().err)


DAMAGE = {
    "nested": lambda p: p.write_bytes(b"[" * 100_000 + b"]" * 100_000),  # was a RecursionError
    "long integer": lambda p: p.write_text('{"runs": [], "n": ' + "7" * 5000 + "}"),  # was a ValueError
    "fifo": lambda p: (p.unlink(missing_ok=True), os.mkfifo(p)),  # blocked the purge forever
    "too big": lambda p: os.truncate(p, safejson.MAX_BYTES + 1),  # a sparse file: nothing written
    "duplicate key": lambda p: p.write_text('{"runs": [], "runs": []}'),
}


@pytest.mark.parametrize("where", ["summary", "manifest", "sweep"])
def test_a_damaged_cache_file_is_removed_by_the_purge(cfg, res, where):
    """A summary, batch manifest or sweep file of 100,000 nested brackets, a 5,000-digit number, a
    FIFO, a file past the size limit, a key given twice: the purge removes each (exit 0, a line
    naming it) and the rest is recomputed; nothing raises, nothing hangs. (One purge per kind of
    file, each damage in a file of its own.)"""
    good = summary(res, *RUNS[2])
    (res / "batches").mkdir(exist_ok=True)
    (res / "sweeps" / "slopes").mkdir(parents=True, exist_ok=True)
    targets = {}
    for i, damage in enumerate(DAMAGE):
        if where == "summary":
            t = summary(res, "robustness-feedback", {"factor": round(0.2 + 0.1 * i, 1)})
            t.parent.mkdir(parents=True, exist_ok=True)
        else:
            t = res / "batches" / f"single.{i}.json" if where == "manifest" else res / "sweeps" / "slopes" / f"x{i}.json"
        t.write_text("{}")
        DAMAGE[damage](t)
        targets[damage] = t
    before = good.read_bytes()
    p = purge(res)
    assert p.returncode == 0, p.stderr
    for damage, t in targets.items():
        assert f"validate: removing {t}: " in p.stderr, (damage, p.stderr)
        assert not os.path.lexists(t), damage
    assert "Traceback" not in p.stderr
    assert good.read_bytes() == before


@pytest.mark.parametrize("damage", list(DAMAGE))
def test_every_reader_of_the_cache_refuses_a_damaged_file_naming_it(tmp_path, damage):
    f = tmp_path / "summary.json"
    f.write_text("{}")
    DAMAGE[damage](f)
    with pytest.raises(validate.InvalidSummary, match=str(f)):
        validate.read(f)
    with pytest.raises(validate.InvalidSummary, match=str(f)):
        validate.load_json(f)
    with pytest.raises(safejson.JsonFileError, match=str(f)):
        safejson.read_object(f)


def test_the_bounds_keep_what_the_pipeline_writes():
    ok = {"a": [1, {"b": "x[[[{"}], "n": int("9" * safejson.MAX_INT_DIGITS), "nested": [[[[[[[[1]]]]]]]]}
    assert safejson.loads(json.dumps(ok).encode()) == ok
    assert safejson.loads(b"[" * safejson.MAX_DEPTH + b"]" * safejson.MAX_DEPTH)
    with pytest.raises(safejson.JsonFileError, match="deeper than"):
        safejson.loads(b"[" * (safejson.MAX_DEPTH + 1) + b"]" * (safejson.MAX_DEPTH + 1))


def test_a_summary_edited_within_its_schema_is_detected_and_recomputed(cfg, res, capsys):
    """A forged mean_speed (valid by the schema, the rule's hash) does not match the sha256 run_one
    recorded: the purge removes it, a batch would run it again."""
    forged = summary(res, *RUNS[0])
    s = json.loads(forged.read_text())
    s["mean_speed"] = 1.234
    forged.write_text(json.dumps(s))
    validate.Checker(cfg).summary(forged)  # valid by everything a summary says of itself...
    c = dict(cfg, results=str(res))
    why = batch.why_rerun(c, validate.Checker(c), str(forged.parent.relative_to(res)))
    assert why and "edited since" in why  # ...but not the run's own: a batch runs it again
    unsealed = summary(res, *RUNS[1])
    safejson.sidecar(unsealed).unlink()
    p = purge_here(res, capsys)
    assert p.returncode == 0, p.stderr
    assert f"validate: removing {forged}: its sha256" in p.stderr and "edited since" in p.stderr
    assert f"validate: removing {unsealed}: no checksum recorded" in p.stderr
    assert not forged.exists() and not safejson.sidecar(forged).exists() and not unsealed.exists()
    assert summary(res, *RUNS[2]).exists()


def test_run_one_seals_what_it_leaves(made):
    for sc, over in RUNS:
        p = summary(made, sc, over)
        assert validate.seal_problem(p) is None
        assert safejson.sidecar(p).read_text() == f"{safejson.sha256(p.read_bytes())}  summary.json\n"


def test_a_timed_out_run_is_not_a_cached_verdict(cfg, res, capsys):
    """A wall-clock timeout once stayed cached under the same run_timeout_s."""
    t = summary(res, *RUNS[1])
    k = json.loads(t.read_text())
    t.write_text(json.dumps({"outcome": "timeout", "exit": None, "error": "taga run did not finish within 600 s (killed)",
                             "timeout_s": cfg["run_timeout_s"], "attempts": 1, "stable": False, "files": k["files"],
                             "sets": k["sets"], "params_hash": k["params_hash"], "version": k["version"]}))
    validate.seal(t)
    validate.read(t, validate.Checker(cfg).expected(t), sealed=True)  # a valid, sealed record...
    p = purge_here(res, capsys)
    assert p.returncode == 0, p.stderr
    assert f"validate: removing {t}: timed out" in p.stderr and "tried again" in p.stderr  # ...run again
    assert not t.exists()


def test_the_forced_list_holds_only_targets_of_the_configuration_run(cfg, res, capsys):
    """`make regress` (full) then `make report QUICK=1` in one folder stopped as
    Snakemake built its DAG (`batch: unknown step 'coarse.robustness-joints.time_constants'`):
    the quick purge had removed and listed the full configuration's batches for --forcerun. Now
    what is not a target of the configuration run is dropped from .purged, with a note."""
    (res / "batches").mkdir()
    full_only = res / "batches" / "coarse.robustness-joints.time_constants.0.json"  # its run is gone
    full_only.write_text(json.dumps({"runs": ["runs/robustness-joints/factor=1.2+fixed=joint"]}))
    ours = res / "batches" / "coarse.robustness.feedback.0.json"
    ours.write_text(json.dumps({"runs": ["runs/robustness-feedback/factor=1.3"]}))
    stale = [f"{res}/batches/coarse.robustness.nosuch.0.json", f"{res}/sweeps/robustness-joints/weights.json",
             f"{res}/batches/dense.robustness-cvode.feedback.0.json", f"{res}/batches/single.0.log",
             "/elsewhere/batches/single.0.json"]
    kept = f"{res}/batches/single.0.json"
    (res / validate.FORCED).write_text("".join(t + "\n" for t in [*stale, kept]))
    p = purge_here(res, capsys)
    assert p.returncode == 0, p.stderr
    assert f"validate: removing {full_only}: its run" in p.stderr and f"validate: removing {ours}: its run" in p.stderr
    forced = (res / validate.FORCED).read_text().splitlines()
    assert str(ours) in forced and kept in forced and f"{res}/report/index.html" in forced
    for t in [str(full_only), *stale]:
        assert t not in forced
        assert f"validate: not forcing {t}: " in p.stderr, (t, p.stderr)
    assert "no step coarse.robustness-joints.time_constants in this configuration" in p.stderr
    # every entry left is one the quick plan can name: rule `run` resolves its batch
    c = dict(cfg, results=str(res))
    for t in forced:
        if "/batches/" in t:
            batch.batch_runs(c, Path(t).name[:-len(".json")], batch.file_reader(res))
