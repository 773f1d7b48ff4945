"""`taga resolve --hash-each`: the hashes of many runs from one process, each what `--hash`
prints for that run; and the pipeline's cache check that uses it (pipeline/taga/run/stamps.py)."""
from __future__ import annotations

import json
import subprocess

import pytest
from helpers import ROOT

from pipeline.taga import pconfig
from pipeline.taga.client import runner
from pipeline.taga.run import stamps

MODEL = "params/models/taga1995-human-card.yaml"
SCEN = "params/thesis/robustness-weights.yaml"
RUNS = [[], ["schedule.0.factor=1.3"], ["schedule.0.factor=1.3", "outcome.measure.horizon=12", "run.duration=40"],
        ["numerics.planar=hinge_plane2d", "numerics.fixed_joints=joint", "schedule.0.factor=0.61"]]


def one(taga, sets: list[str]) -> str:
    p = subprocess.run([str(taga), "resolve", MODEL, SCEN, *[x for s in sets for x in ("--set", s)], "--hash"],
                       capture_output=True, text=True, cwd=ROOT)
    assert p.returncode == 0, p.stderr
    return p.stdout.strip()


def test_each_line_is_the_hash_of_that_run(taga, tmp_path):
    lines = tmp_path / "runs.jsonl"
    bad = [["schedule.0.factor=-1e999x"], ["no_such_block.x=1"], "not a list", [3]]
    lines.write_text("".join(json.dumps(r) + "\n" for r in RUNS + bad) + "{\n")
    p = subprocess.run([str(taga), "resolve", MODEL, SCEN, "--hash-each", str(lines)], capture_output=True,
                       text=True, cwd=ROOT)
    assert p.returncode == 0, p.stderr
    out = p.stdout.splitlines()
    assert len(out) == len(RUNS) + len(bad) + 1  # a line out for every line in, the refused ones too
    assert out[:len(RUNS)] == [one(taga, r) for r in RUNS]
    assert len(set(out[:len(RUNS)])) == len(RUNS)
    for i, line in enumerate(out[len(RUNS):], start=len(RUNS) + 1):
        assert line.startswith(f"error: --hash-each {lines}:{i}: "), line
    assert "no_such_block" in out[len(RUNS) + 1]
    # the common --set come first, and standard input is read with `-`
    p = subprocess.run([str(taga), "resolve", MODEL, SCEN, "--set", "schedule.0.factor=1.3", "--hash-each", "-"],
                       input='["outcome.measure.horizon=12", "run.duration=40"]\n', capture_output=True, text=True, cwd=ROOT)
    assert p.returncode == 0 and p.stdout.strip() == one(taga, RUNS[2])


def test_hash_each_refuses_what_it_cannot_read(taga, tmp_path):
    def code(*args: str) -> subprocess.CompletedProcess:
        return subprocess.run([str(taga), *args], capture_output=True, text=True, cwd=ROOT)
    r = code("resolve", MODEL, SCEN, "--hash-each", str(tmp_path / "missing"))
    assert r.returncode == 2 and "cannot read" in r.stderr and not r.stdout
    r = code("resolve", str(tmp_path / "nope.yaml"), "--hash-each", "-")
    assert r.returncode == 2 and "nope.yaml" in r.stderr
    for args in (["run", MODEL, "--hash-each", "-"], ["resolve", MODEL, "--numbers", "--hash-each", "-"]):
        r = code(*args)
        assert r.returncode == 2 and "--hash-each is an option of resolve" in r.stderr


def test_the_cache_check_hashes_a_batch_in_one_process(monkeypatch):
    cfg = pconfig.load({"quick": "0", "results": "R"})
    runs = [("robustness-weights", f"factor={f}") for f in (0.5, 0.7, 1.3)] + [("gravity-increase", "value=12.81")]
    calls = []
    real = subprocess.run

    def counted(cmd, *a, **k):
        calls.append(cmd)
        return real(cmd, *a, **k)
    monkeypatch.setattr(stamps, "_HASHES", {})
    monkeypatch.setattr(runner.subprocess, "run", counted)  # every call of build/taga (the client)
    stamps.prime(cfg, runs + [("robustness-weights", "nosuchaxis=1"), ("no-such-scenario", "default")])
    assert len(calls) == 2  # one per scenario; the runs that cannot be named are left to run_hash
    hashes = [stamps.run_hash(cfg, *r) for r in runs]
    assert len(calls) == 2
    monkeypatch.setattr(stamps, "_HASHES", {})
    assert [stamps.run_hash(cfg, *r) for r in runs] == hashes  # one at a time: the same
    assert len(calls) == 2 + len(runs)
    # a run taga refuses raises when it is asked for, not when its batch is hashed
    stamps.prime(cfg, [("robustness-weights", "factor=0.9"), ("robustness-weights", "dt=-1")])
    assert stamps.run_hash(cfg, "robustness-weights", "factor=0.9").split()[0]
    with pytest.raises(pconfig.ConfigError, match="numerics.dt"):
        stamps.run_hash(cfg, "robustness-weights", "dt=-1")
