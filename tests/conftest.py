"""Shared fixtures: the simulator binary and a runner for it."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
from pipeline.taga.runner import taga_bin  # noqa: E402

MODEL91 = ROOT / "params" / "models" / "taga1991.yaml"
MODEL95 = ROOT / "params" / "models" / "taga1995.yaml"
MODEL95U = ROOT / "params" / "models" / "taga1995-uncalibrated.yaml"
# under the sanitizers every run is several times slower: tests shorten what they can
SANITIZED = bool(os.environ.get("TAGA_SANITIZED"))


def pytest_configure(config):
    # `make test-fast` runs -m "not slow": the edit-compile-test loop; `make test` runs everything
    config.addinivalue_line("markers", "slow: a long test (the pipeline, a calibration, a long walk), "
                                       "left out of `make test-fast`")


@pytest.fixture(scope="session")
def taga() -> Path:
    b = taga_bin()
    if not b.exists():
        pytest.fail(f"{b} not built (run make)")
    return b


class Result:
    def __init__(self, proc: subprocess.CompletedProcess, out: Path | None):
        self.code = proc.returncode
        self.stdout = proc.stdout
        self.stderr = proc.stderr
        self.out = out

    @property
    def summary(self) -> dict:
        return json.loads((self.out / "summary.json").read_text())


def _runner(taga: Path, where: Path):
    def _run(*args: str, out: str | Path | None = "run", timeout: float = 600) -> Result:
        cmd = [str(taga), *map(str, args)]
        outdir = None
        if out is not None and args and args[0] == "run":
            outdir = where / out
            cmd += ["--out", str(outdir)]
        proc = subprocess.run(cmd, capture_output=True, text=True, errors="backslashreplace", timeout=timeout, cwd=ROOT)
        return Result(proc, outdir)
    return _run


@pytest.fixture
def run_taga(taga: Path, tmp_path: Path):
    return _runner(taga, tmp_path)


@pytest.fixture(scope="session")
def shipped_walk(taga: Path, tmp_path_factory) -> Result:
    """The shipped 1995 walker's 20 s run with a fine trace (every 0.5 ms), simulated once for
    the tests that read it (test_calibrate.py its speed and stride, test_gait.py its gait card):
    the trace is output only, the summary is the untraced run's."""
    return _runner(taga, tmp_path_factory.mktemp("shipped"))(
        "run", str(MODEL95), "--duration", "20", "--trace-every", "0.0005", "--quiet")
