"""The package finds the project folder and the simulator from its configuration
(pipeline/taga/client/locate.py), not from where its own files lie: $TAGA_ROOT, else the checkout at
or above the current directory, else a one-line error; $TAGA_BIN, else build/taga there."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from pipeline.taga.client import locate

ROOT = Path(__file__).resolve().parents[1]


def where(tmp_path: Path, *, cwd: Path, **env: str) -> subprocess.CompletedProcess:
    """runner.ROOT and runner.taga_bin() as a fresh process sees them."""
    base = {k: v for k, v in os.environ.items() if k not in ("TAGA_ROOT", "TAGA_BIN")}
    code = "from pipeline.taga.client import runner; print(runner.ROOT); print(runner.taga_bin())"
    return subprocess.run([sys.executable, "-c", code], cwd=cwd, env={**base, **env}, capture_output=True,
                          text=True, timeout=60)


def fake_checkout(d: Path) -> Path:
    (d / "params").mkdir(parents=True)
    (d / "pipeline").mkdir()
    return d.resolve()


def test_the_checkout_at_or_above_the_current_directory(tmp_path):
    home = fake_checkout(tmp_path / "co")
    (home / "params" / "models").mkdir()
    for cwd in (home, home / "params" / "models"):
        p = where(tmp_path, cwd=cwd)
        assert p.returncode == 0, p.stderr
        assert p.stdout.split() == [str(home), str(home / "build" / "taga")]


def test_taga_root_and_taga_bin_win(tmp_path):
    home = fake_checkout(tmp_path / "other")
    p = where(tmp_path, cwd=ROOT, TAGA_ROOT=str(home), TAGA_BIN="/opt/taga")
    assert p.returncode == 0, p.stderr
    assert p.stdout.split() == [str(home), "/opt/taga"]


def test_no_project_folder_is_one_line_naming_what_to_do(tmp_path):
    (tmp_path / "params").mkdir()  # params/ alone is not a checkout
    p = where(tmp_path, cwd=tmp_path)
    assert p.returncode == 1 and p.stdout == ""
    assert p.stderr.strip().splitlines() == [
        f"taga: no checkout at or above {tmp_path.resolve()} (a folder holding params/ and pipeline/): "
        "run from the checkout or set TAGA_ROOT"], p.stderr


def test_a_taga_root_without_params_is_refused(tmp_path):
    p = where(tmp_path, cwd=ROOT, TAGA_ROOT=str(tmp_path))
    assert p.returncode == 1
    assert p.stderr.strip().splitlines() == [
        f"taga: TAGA_ROOT={tmp_path}: no params/ folder there (TAGA_ROOT names the checkout)"], p.stderr


def test_this_process_finds_this_checkout(monkeypatch):
    assert locate.root() == ROOT
    monkeypatch.delenv("TAGA_BIN", raising=False)
    assert locate.taga_bin() == ROOT / "build" / "taga"
