"""What the tests share besides fixtures, imported as a module (`from helpers import ROOT`):
the checkout's paths, the shipped models, whether the build is sanitized, and a runner of the
simulator for a test's own folder. The fixtures are conftest.py's."""
from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

MODEL91 = ROOT / "params" / "models" / "taga1991.yaml"
MODEL95 = ROOT / "params" / "models" / "taga1995-human-card.yaml"
MODEL95U = ROOT / "params" / "archive" / "models" / "taga1995-uncalibrated.yaml"
# under the sanitizers every run is several times slower: tests shorten what they can
SANITIZED = bool(os.environ.get("TAGA_SANITIZED"))


class Result:
    def __init__(self, proc: subprocess.CompletedProcess, out: Path | None):
        self.code = proc.returncode
        self.stdout = proc.stdout
        self.stderr = proc.stderr
        self.out = out

    @property
    def summary(self) -> dict:
        return json.loads((self.out / "summary.json").read_text())


def taga_runner(taga: Path, where: Path):
    """`run("run", FILE, ..., out="run")`: taga run from the checkout, its output in where/out."""
    def _run(*args: str, out: str | Path | None = "run", timeout: float = 600) -> Result:
        cmd = [str(taga), *map(str, args)]
        outdir = None
        if out is not None and args and args[0] == "run":
            outdir = where / out
            cmd += ["--out", str(outdir)]
        proc = subprocess.run(cmd, capture_output=True, text=True, errors="backslashreplace", timeout=timeout, cwd=ROOT)
        return Result(proc, outdir)
    return _run
