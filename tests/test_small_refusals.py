"""The smaller failures, each refused (or handled) clearly. A schedule's
errors name the file and line; --hash-each of a folder exits 2 as a missing file does; YAML
anchors are refused even without an alias; --save-state-at past the run's end is refused and at
0 the summary says nothing was judged; --sources checks a source a --set gives; a path index is
written as digits only; a read-only run folder is refused, not left behind as the temporary one."""
from __future__ import annotations

import json
import os
import shutil
import stat
import subprocess
import tempfile
from pathlib import Path

import pytest
from helpers import MODEL91, ROOT

SHORT = ["--duration", "0.01", "--quiet"]


# ---- the schedule's errors: file:line ---------------------------------------------------------
def test_a_schedules_errors_name_the_file_and_line(run_taga, tmp_path):
    f = tmp_path / "sched.yaml"
    f.write_text(f"extends: {MODEL91}\nschedule:\n  - name: bad\n    at: {{time: 1.0}}\n    action: set\n"
                 "    path: neurons.nonexistent\n    value: 1.0\n")
    r = run_taga("check", f)
    assert r.code == 2 and f"{f}:6: schedule.0 (bad): neurons.nonexistent names no number" in r.stderr, r.stderr
    g = tmp_path / "mass.yaml"
    g.write_text("schedule:\n  - name: heavier\n    at: {time: 1.0}\n    action: scale\n    path: segments.0.mass\n"
                 "    factor: 2\n")
    r = run_taga("check", MODEL91, g)
    assert r.code == 2 and f"{g}:5: schedule.0 (heavier): segments.0.mass cannot change during a run" in r.stderr
    s = "schedule=[{name: x, at: {time: 1}, action: set, path: neurons.nope, value: 1}]"
    r = run_taga("check", MODEL91, "--set", s)
    assert r.code == 2 and f"--set {s}: schedule.0 (x): neurons.nope names no number" in r.stderr, r.stderr


# ---- --hash-each of a folder --------------------------------------------------------------------
def test_hash_each_of_a_folder_exits_2_as_a_missing_file(run_taga, tmp_path):
    for what, why in ((tmp_path, "Is a directory"), (tmp_path / "missing", "No such file")):
        r = run_taga("resolve", MODEL91, "--hash-each", what)
        assert r.code == 2 and f"--hash-each {what}: cannot read: {why}" in r.stderr, r.stderr
        assert r.stdout == ""


# ---- YAML anchors ---------------------------------------------------------------------------------
@pytest.mark.parametrize("text, line", [
    ("neurons:\n  u0: &u 5.5\n", 2),               # on a value, never aliased
    ("world: &w\n  g: 9.8\n", 1),                  # on a mapping
    ("neurons:\n  tau: &t [0.1, 0.1]\n", 2),       # on a list
    ("world:\n  &k g: 9.8\n", 2),                  # on a key
])
def test_an_anchor_is_refused_even_without_an_alias(run_taga, tmp_path, text, line):
    f = tmp_path / "anchor.yaml"
    f.write_text(text)
    r = run_taga("check", MODEL91, f)
    assert r.code == 2, r.stderr
    assert f"{f}:{line}: YAML anchors and aliases are not supported in parameter files" in r.stderr, r.stderr


# ---- --save-state-at 0 and past the end -----------------------------------------------------------
@pytest.mark.parametrize("at", ["5", "0.0106"])
def test_save_state_at_past_the_runs_end_is_refused(run_taga, tmp_path, at):
    state = tmp_path / "s.state"
    r = run_taga("run", MODEL91, *SHORT, "--save-state", state, "--save-state-at", at)
    assert r.code == 2, r.stderr
    assert f"--save-state-at {at}: past the run's end (allowed: from 0 to run.duration = 0.01 s" in r.stderr
    assert not state.exists() and not r.out.exists()


def test_save_state_at_the_runs_end_is_the_end(run_taga, tmp_path):
    r = run_taga("run", MODEL91, *SHORT, "--save-state", tmp_path / "s.state", "--save-state-at", "0.01")
    assert r.code == 0, r.stderr
    assert r.summary["state_saved"]["time"] == pytest.approx(0.01) and r.summary["outcome"] == "walking"


def test_save_state_at_before_a_loaded_states_time_is_refused(run_taga, tmp_path):
    a = run_taga("run", MODEL91, "--duration", "0.02", "--quiet", "--save-state", tmp_path / "a.state",
                 "--save-state-at", "0.01", out="a")
    assert a.code == 0, a.stderr
    r = run_taga("run", MODEL91, "--duration", "0.02", "--quiet", "--load-state", tmp_path / "a.state",
                 "--save-state", tmp_path / "b.state", "--save-state-at", "0.005", out="b")
    assert r.code == 2 and "--save-state-at 0.005: before the loaded state's time" in r.stderr, r.stderr
    assert not (tmp_path / "b.state").exists()


def test_save_state_at_0_says_nothing_was_judged_and_continues_whole(run_taga, tmp_path):
    state = tmp_path / "s0.state"
    r = run_taga("run", MODEL91, "--duration", "0.02", "--quiet", "--save-state", state, "--save-state-at", "0",
                 out="a")
    assert r.code == 0, r.stderr
    assert r.summary["outcome"] == "not_started" and r.summary["steps"] == 0  # no 0-step run "walking"
    assert r.summary["state_saved"]["time"] == 0
    c = run_taga("run", MODEL91, "--duration", "0.02", "--quiet", "--load-state", state, out="b")
    assert c.code == 0, c.stderr
    assert c.summary["outcome"] == "walking" and c.summary["steps"] == 200


# ---- --sources and a source given by --set -------------------------------------------------------
def test_a_source_given_by_set_or_unused_in_a_file_is_checked(run_taga, tmp_path):
    r = run_taga("check", MODEL91, "--sources", "--set", "world.source=5")
    assert r.code == 2 and "--set world.source=5: world.source: '5' is not a source of a known kind" in r.stderr
    r = run_taga("check", MODEL91, "--sources", "--set", "world.source={g: thesis 4.1, slope: 7}")
    assert r.code == 2 and "world.source.slope: '7' is not a source of a known kind" in r.stderr, r.stderr
    f = tmp_path / "src.yaml"
    f.write_text(f"extends: {MODEL91}\nworld:\n  source: 5\n")  # no value under it in this file
    r = run_taga("check", f, "--sources")
    assert r.code == 2 and f"{f}:3: world.source: '5' is not a source of a known kind" in r.stderr, r.stderr
    assert run_taga("check", MODEL91, "--sources", "--set", "world.source=thesis 4.1").code == 0
    assert run_taga("check", MODEL91, "--set", "world.source=5").code == 0  # without --sources: not asked


# ---- a list index in a path -------------------------------------------------------------------------
@pytest.mark.parametrize("index", [" 1", "+1", "01", "1 ", "-1"])
def test_a_path_index_is_digits_only(run_taga, index):
    r = run_taga("resolve", MODEL91, "--set", f"neurons.tau.{index}=0.1", "--hash")
    assert r.code == 2, r.stdout
    assert f"'{index}' is not an index of the list at" in r.stderr, r.stderr
    ok = run_taga("resolve", MODEL91, "--set", "neurons.tau.1=0.1", "--hash")
    assert ok.code == 0 and ok.stdout.split()[0] != run_taga("resolve", MODEL91, "--hash").stdout.split()[0]


# ---- a read-only run folder ------------------------------------------------------------------------
def as_user() -> list[str]:
    """Permissions do not bind root: as root the runs are made as nobody (setpriv, util-linux)."""
    if os.geteuid() != 0:
        return []
    if not shutil.which("setpriv"):
        pytest.skip("root without setpriv: permissions cannot be tested")
    return ["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"]


def test_a_read_only_run_folder_is_refused_and_leaves_nothing_behind(taga):
    pre = as_user()
    d = Path(tempfile.mkdtemp(prefix="taga-ro-"))
    try:
        d.chmod(0o777)
        out = d / "run"

        def run() -> subprocess.CompletedProcess:
            return subprocess.run([*pre, str(taga), "run", str(MODEL91), *SHORT, "--out", str(out)], cwd=ROOT,
                                  capture_output=True, text=True, timeout=300)
        assert run().returncode == 0
        before = {f.name: f.read_bytes() for f in out.iterdir()}
        subprocess.run([*pre, "chmod", "555", str(out)], check=True)
        r = run()
        assert r.returncode == 1, r.stderr  # output not writable: exit 1, as for a full disk
        assert f"--out {out}: the folder of an earlier run is not writable" in r.stderr
        assert sorted(p.name for p in d.iterdir()) == ["run"]  # no .run.taga-tmp, no .run.lock
        assert {f.name: f.read_bytes() for f in out.iterdir()} == before
        subprocess.run([*pre, "chmod", "755", str(out)], check=True)
        # a read-only temporary folder that an earlier version left there: cleared, not blocking
        tmp = d / ".run.taga-tmp"
        subprocess.run([*pre, "cp", "-a", str(out), str(tmp)], check=True)
        subprocess.run([*pre, "chmod", "555", str(tmp)], check=True)
        r = run()
        assert r.returncode == 0, r.stderr
        assert sorted(p.name for p in d.iterdir()) == ["run"]
        assert json.loads((out / "summary.json").read_text())["outcome"] == "walking"
    finally:
        for p in [d, *d.rglob("*")]:
            if p.is_dir() and not p.is_symlink():
                p.chmod(stat.S_IRWXU)
        shutil.rmtree(d)
