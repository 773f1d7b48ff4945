"""The build's identity in the version: the compiler and its version, the
flags, ODE's and SUNDIALS' versions are in `taga --version` and summary.json ("build"), and their
hash ends the version, which a state and a cached summary are checked against: a
`make OPT="-O2 -ffast-math"` build (traces differ from 1e-9 on) loads no state of the default
build and its purge keeps none of its summaries."""
from __future__ import annotations

import hashlib
import json
import os
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
from helpers import MODEL91, ROOT, SANITIZED

from pipeline.taga import pconfig
from pipeline.taga.client.runner import taga_bin
from pipeline.taga.run import stamps

PY = sys.executable


def version(binary: Path) -> str:
    p = subprocess.run([str(binary), "--version"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_the_version_names_the_build(run_taga, taga):
    line = version(taga)
    v = line.split()[1]
    build = line.split("; build: ", 1)[1].rstrip(")\n")
    for word in ("-std=c11", "-Wall", "ODE ", "SUNDIALS "):
        assert word in build, (word, build)
    assert v.rsplit(".", 1)[1] == hashlib.sha256((build + "\n").encode()).hexdigest()[:8]
    if (taga.parent / "build-id").exists():  # built by the Makefile: the identity it recorded
        assert (taga.parent / "build-id").read_text() == build + "\n"
    r = run_taga("run", str(MODEL91), "--duration", "0.01", "--quiet")
    assert r.code == 0, r.stderr
    assert r.summary["version"] == v and r.summary["build"] == build
    h = run_taga("resolve", str(MODEL91), "--hash")
    assert h.stdout.split()[1] == v  # what the pipeline's params and the purge compare


@pytest.mark.slow  # a second build of the simulator, about 30 CPU-s
@pytest.mark.skipif(SANITIZED, reason="builds the plain simulator with other flags")
def test_a_build_with_other_flags_takes_no_state_nor_summary_of_another(tmp_path):
    build = tmp_path / "fast-math"
    p = subprocess.run(["make", "-j2", f"BUILD={build}", "OPT=-O2 -ffast-math", f"{build}/taga"], cwd=ROOT,
                       capture_output=True, text=True, timeout=1200)
    assert p.returncode == 0, p.stderr[-3000:]
    fm, ours = build / "taga", taga_bin()
    assert "-O2 -ffast-math" in version(fm) and "-ffast-math" not in version(ours)
    assert version(fm).split()[1] != version(ours).split()[1]
    # the same sources: only the build's part of the version differs
    assert version(fm).split()[1].rsplit(".", 1)[0] == version(ours).split()[1].rsplit(".", 1)[0]

    state = tmp_path / "s.state"
    run = [str(MODEL91), "--duration", "0.2", "--quiet"]
    a = subprocess.run([str(ours), "run", *run, "--save-state", str(state), "--save-state-at", "0.1", "--out",
                        str(tmp_path / "a")], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert a.returncode == 0, a.stderr
    b = subprocess.run([str(fm), "run", *run, "--load-state", str(state), "--out", str(tmp_path / "b")], cwd=ROOT,
                       capture_output=True, text=True, timeout=300)
    assert b.returncode == 2 and "a state continues only on the build that saved it" in b.stderr, b.stderr
    assert not (tmp_path / "b" / "summary.json").exists()

    # a cached summary of the default build: the fast-math build's purge removes it, ours keeps it
    res = tmp_path / "res"
    cfg = pconfig.load({"quick": "1", "results": str(res)})
    key = pconfig.naming.encode({"factor": 1.0})
    out = res / "runs" / "robustness-feedback" / key
    r = subprocess.run([PY, "-m", "pipeline.taga.run.run_one", "--model", cfg["model"], "--scenario",
                        "params/thesis/robustness-feedback.yaml", "--out", str(out),
                        *shlex.split(stamps.args(cfg, "robustness-feedback", key))],
                       cwd=ROOT, capture_output=True, text=True, timeout=300, env={**os.environ, "TAGA_BIN": str(ours)})
    assert r.returncode == 0, r.stderr
    before = (out / "summary.json").read_bytes()
    purge = [PY, "-m", "pipeline.taga.run.validate", "purge", "--results", str(res), "--quick", "1"]
    keep = subprocess.run(purge, cwd=ROOT, capture_output=True, text=True, timeout=300,
                          env={**os.environ, "TAGA_BIN": str(ours)})
    assert keep.returncode == 0 and (out / "summary.json").read_bytes() == before, keep.stderr
    gone = subprocess.run(purge, cwd=ROOT, capture_output=True, text=True, timeout=300,
                          env={**os.environ, "TAGA_BIN": str(fm)})
    assert gone.returncode == 0, gone.stderr
    assert f"validate: removing {out / 'summary.json'}: version {json.loads(before)['version']} is not the " \
           f"simulator's {version(fm).split()[1]}" in gone.stderr
    assert not (out / "summary.json").exists()
