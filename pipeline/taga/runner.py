"""Run build/taga and read its summary."""
from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import tempfile
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

from . import yamltext

ROOT = Path(__file__).resolve().parents[2]


def keep_interrupts() -> None:
    """Make Ctrl-C (SIGINT) raise KeyboardInterrupt wherever the process is, as Python's own
    handler does, but with a handler that is not Python's own. asyncio.run (Snakemake 9 builds
    its DAG in it) replaces only Python's own handler, with one that cancels its task instead,
    and a cancellation that Snakemake's code catches is lost: measured, a SIGINT that came while
    the DAG's input functions ran `taga resolve` (or while the ILP scheduler's CBC ran) let the
    pipeline finish with exit status 0. The Snakefile calls this."""

    def interrupt(signum: int, frame: Any) -> None:
        raise KeyboardInterrupt

    signal.signal(signal.SIGINT, interrupt)


def taga_bin() -> Path:
    """The simulator: $TAGA_BIN, else build/taga of this checkout."""
    return Path(os.environ.get("TAGA_BIN", ROOT / "build" / "taga"))


def set_args(sets: Mapping[str, Any] | Iterable[tuple[str, Any]]) -> list[str]:
    items = sets.items() if isinstance(sets, Mapping) else sets
    args: list[str] = []
    for path, value in items:
        args += ["--set", f"{path}={yamltext.text(value)}"]  # numbers as both readers read them
    return args


class TagaError(RuntimeError):
    """build/taga refused the input (exit 2), could not write its output (exit 1), or was
    killed by a signal (code -N: `signal` is N)."""

    def __init__(self, message: str, code: int | None = None):
        super().__init__(message)
        self.code = code

    @property
    def signal(self) -> int | None:
        return -self.code if self.code is not None and self.code < 0 else None


class TagaTimeout(TagaError):
    """build/taga did not finish within the timeout (it was killed)."""

    def __init__(self, message: str, timeout: float):
        super().__init__(message, None)
        self.timeout = timeout


def run(files: Sequence[str | Path], sets: Mapping[str, Any] | Iterable[tuple[str, Any]] = (),
        out: str | Path | None = None, trace: bool = False, timeout: float | None = None,
        binary: Path | None = None, extra: Sequence[str] = ()) -> dict:
    """Run one simulation and return summary.json as a dict.

    Without `out` the run goes to a temporary folder that is removed afterwards, unsynced
    (`taga run --no-sync`: a throwaway run, such as a calibration's candidate, needs no fsync)."""
    tmp = None
    if out is None:
        tmp = tempfile.mkdtemp(prefix="taga-")
        out = tmp
    cmd = [str(binary or taga_bin()), "run", *map(str, files), *set_args(sets), "--out", str(out), "--quiet",
           *(["--no-sync"] if tmp else []), *extra]
    if not trace:
        cmd.append("--no-trace")
    try:
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired as e:
            raise TagaTimeout(f"taga did not finish within {timeout:g} s (killed)", float(timeout or 0)) from e
        if proc.returncode < 0:
            try:
                name = signal.Signals(-proc.returncode).name
            except ValueError:
                name = f"signal {-proc.returncode}"
            msg = f"taga was killed by {name}"
            raise TagaError(msg + (f": {proc.stderr.strip()[-500:]}" if proc.stderr.strip() else ""), proc.returncode)
        if proc.returncode != 0:
            raise TagaError(proc.stderr.strip() or f"taga exited with {proc.returncode}", proc.returncode)
        return json.loads((Path(out) / "summary.json").read_text())
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)
