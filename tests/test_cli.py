"""The command line: help, version, check, resolve, and what a run writes."""
from __future__ import annotations

import csv
import hashlib
import os
import shutil
import signal
import subprocess
import time

from helpers import MODEL91, MODEL95, MODEL95U, ROOT

from pipeline.taga.client.runner import taga_bin


def test_help_answers(run_taga):
    r = run_taga("--help")
    assert r.code == 0
    for word in ("run", "check", "resolve", "--set", "--duration", "--out", "--trace-every", "exit status"):
        assert word in r.stdout
    assert run_taga("run", "--help", out=None).code == 0


def test_version_names_ode_precision(run_taga):
    r = run_taga("--version")
    assert r.code == 0
    assert r.stdout.startswith("taga ")
    assert "double precision" in r.stdout and "SUNDIALS" in r.stdout


def test_unknown_command_and_option(run_taga):
    assert run_taga("walk").code == 2
    r = run_taga("run", str(MODEL91), "--fast")
    assert r.code == 2 and "unknown option --fast" in r.stderr


def test_check_models_and_their_sources(run_taga):
    for model in (MODEL91, MODEL95, MODEL95U):
        r = run_taga("check", str(model), "--sources")
        assert r.code == 0, r.stderr
        assert r.stdout.startswith("ok: ")


def test_sources_check_fails_on_an_untagged_value(run_taga, tmp_path):
    f = tmp_path / "untagged.yaml"
    f.write_text("neurons:\n  u0: 6.0\n")
    r = run_taga("check", str(MODEL91), str(f), "--sources")
    assert r.code == 2
    assert "untagged.yaml:2: neurons.u0: no source" in r.stderr


def test_run_writes_every_file(run_taga):
    r = run_taga("run", MODEL91, "--duration", "2", "--trace-every", "0.05")
    assert r.code == 0, r.stderr
    for name in ("summary.json", "trace.csv", "events.csv", "params.resolved.yaml"):
        assert (r.out / name).exists(), name
    assert not list(r.out.glob("*.part"))
    rows = list(csv.DictReader((r.out / "trace.csv").open()))
    assert len(rows) == 41  # t = 0, 0.05, ..., 2.0
    assert abs(float(rows[-1]["t"]) - 2.0) < 1e-9
    for col in ("hat_x", "r_thigh_th", "phi", "dphi", "state", "y_rhip_f", "Tm_r_hip_extensor", "T_r_knee",
                "Tr_r_knee", "Ti_r_knee", "Tp_r_knee", "grf_r_y", "F_r_ankle_y"):
        assert col in rows[0], col
    s = r.summary
    for key in ("outcome", "fall", "distance", "mean_speed", "stride_period", "step_length", "cycles",
                "states_in_order", "phi_amplitude", "dphi_mean", "wall_time", "steps", "real_time_factor",
                "params_hash", "version"):
        assert key in s, key
    assert s["steps"] == 20000
    kinds = {e["kind"] for e in csv.DictReader((r.out / "events.csv").open())}
    assert {"touchdown", "liftoff", "state"} <= kinds


def test_no_sync_writes_the_same_run_without_fsync(run_taga, tmp_path):
    """--no-sync (a calibration's throwaway candidates) writes the same files, whole, and syncs nothing."""
    a = run_taga("run", MODEL95, "--duration", "1", "--trace-every", "0.01", out="synced")
    b = run_taga("run", MODEL95, "--duration", "1", "--trace-every", "0.01", "--no-sync", out="unsynced")
    assert a.code == 0 and b.code == 0, a.stderr + b.stderr
    for name in ("trace.csv", "events.csv", "params.resolved.yaml"):
        assert hashlib.sha256((a.out / name).read_bytes()).digest() == hashlib.sha256((b.out / name).read_bytes()).digest(), name
    timing = {"wall_time", "real_time_factor", "step_cost_us"}
    assert {k: v for k, v in a.summary.items() if k not in timing} == {k: v for k, v in b.summary.items() if k not in timing}
    assert not list(b.out.glob("*.part"))
    assert run_taga("check", MODEL95, "--no-sync").code == 2
    strace = shutil.which("strace")
    if strace:  # the fsyncs themselves: some without the option, none with it
        def fsyncs(name: str, *extra: str) -> int:
            log = tmp_path / f"{name}.strace"
            cmd = [strace, "-f", "-e", "trace=fsync,fdatasync", "-o", str(log), str(taga_bin()), "run", str(MODEL95),
                   "--duration", "0.2", "--quiet", "--out", str(tmp_path / name), *extra]
            env = {**os.environ, "ASAN_OPTIONS": "detect_leaks=0"}  # LeakSanitizer cannot run under ptrace
            p = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, env=env)
            assert p.returncode == 0, p.stderr[-500:]
            return sum("fsync(" in line or "fdatasync(" in line for line in log.read_text().splitlines())

        assert fsyncs("st-synced") > 0
        assert fsyncs("st-unsynced", "--no-sync") == 0


def test_a_fall_is_a_result(run_taga):
    r = run_taga("run", MODEL95U, "--duration", "3", "--no-trace")
    assert r.code == 0, r.stderr
    s = r.summary
    assert s["outcome"] == "fell"
    assert s["fall"]["rule"] and 0 < s["fall"]["time"] < 3
    assert not (r.out / "trace.csv").exists()


def test_resolve_prints_the_merged_parameters(run_taga):
    r = run_taga("resolve", MODEL95, "--set", "neurons.u0=6.5")
    assert r.code == 0
    assert "extends" not in r.stdout
    assert "u0: 6.5" in r.stdout


def test_interrupted_run_leaves_nothing_that_looks_complete(taga, tmp_path):
    out = tmp_path / "killed"
    p = subprocess.Popen([str(taga), "run", str(MODEL91), "--duration", "600", "--out", str(out), "--quiet"],
                         cwd=ROOT)
    part = tmp_path / ".killed.taga-tmp" / "trace.csv.part"  # a run writes beside --out (README)
    deadline = time.time() + 300  # a hang guard
    while time.time() < deadline and not part.exists():
        time.sleep(0.05)
    time.sleep(0.3)
    p.send_signal(signal.SIGKILL)
    p.wait()
    assert part.exists()
    for name in ("summary.json", "trace.csv", "events.csv", "params.resolved.yaml"):
        assert not (out / name).exists(), name
        assert not (part.parent / name).exists(), name
