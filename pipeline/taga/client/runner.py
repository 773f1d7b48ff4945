"""The simulator's client: every call of build/taga from Python goes through here.

`run` (a simulation, its summary), `resolve` (the resolved parameters, read with the one YAML
loader, yamltext.load), `resolve_hash` and `hash_each` (the parameters' hashes), `version`;
trace.py reads a run's files. Each raises TagaError (or its TagaTimeout) with the simulator's
own message: refused input (exit 2), output not written (exit 1), killed (a signal), too slow."""
from __future__ import annotations

import json
import shutil
import signal
import subprocess
import tempfile
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

from . import locate, safejson, yamltext

ROOT = locate.root()  # the project folder ($TAGA_ROOT, else the checkout at or above the current directory)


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
    """The simulator: $TAGA_BIN, else build/taga of the project folder (locate.py)."""
    return locate.taga_bin()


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


def _checked(proc: subprocess.CompletedProcess, what: str) -> str:
    """The process's stdout, or TagaError with its stderr (the simulator's own message)."""
    if proc.returncode < 0:
        try:
            name = signal.Signals(-proc.returncode).name
        except ValueError:
            name = f"signal {-proc.returncode}"
        msg = f"taga {what} was killed by {name}"
        raise TagaError(msg + (f": {proc.stderr.strip()[-500:]}" if proc.stderr.strip() else ""), proc.returncode)
    if proc.returncode != 0:
        raise TagaError(proc.stderr.strip() or f"taga {what} exited with {proc.returncode}", proc.returncode)
    return proc.stdout


def call(args: Sequence[str | Path], binary: Path | None = None, input: str | None = None,
         timeout: float | None = None, cwd: Path | None = None) -> str:
    """`taga ARGS` (relative paths from `cwd`, else from this process's folder); its standard output."""
    cmd = [str(binary or taga_bin()), *map(str, args)]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, input=input, timeout=timeout, cwd=cwd)
    except subprocess.TimeoutExpired as e:
        raise TagaTimeout(f"taga {args[0]} did not finish within {timeout:g} s (killed)", float(timeout or 0)) from e
    except OSError as e:
        raise TagaError(f"{cmd[0]}: cannot be run ({e.strerror}); build it with `make`") from e
    return _checked(proc, str(args[0]))


# `taga resolve` reads files and hashes them: seconds at most; a hang is a fault.
RESOLVE_TIMEOUT = 120.0


def resolve(files: Sequence[str | Path], sets: Mapping[str, Any] | Iterable[tuple[str, Any]] = (),
            binary: Path | None = None, cwd: Path | None = None) -> dict:
    """The resolved parameters of the files with these overrides (`taga resolve`), as a dict."""
    out = yamltext.load(call(["resolve", *files, *set_args(sets)], binary, timeout=RESOLVE_TIMEOUT, cwd=cwd))
    if not isinstance(out, dict):
        raise TagaError(f"taga resolve {' '.join(map(str, files))}: did not print a mapping")
    return out


def resolve_hash(files: Sequence[str | Path], sets: Mapping[str, Any] | Iterable[tuple[str, Any]] = (),
                 binary: Path | None = None, cwd: Path | None = None) -> str:
    """`HASH VERSION` of the resolved parameters (`taga resolve --hash`)."""
    return call(["resolve", *files, *set_args(sets), "--hash"], binary, timeout=RESOLVE_TIMEOUT, cwd=cwd).strip()


def hash_each(files: Sequence[str | Path], runs: Sequence[Sequence[str]], binary: Path | None = None,
              cwd: Path | None = None) -> list[str]:
    """One `taga resolve --hash-each -` for many runs of the same files: each run's `PATH=VALUE`
    texts in, a line per run out (`HASH VERSION`, or `error: WHY` for a run it refuses)."""
    lines = "".join(json.dumps(list(r)) + "\n" for r in runs)
    out = call(["resolve", *files, "--hash-each", "-"], binary, input=lines, timeout=RESOLVE_TIMEOUT,
               cwd=cwd).splitlines()
    if len(out) != len(runs):
        raise TagaError(f"taga resolve --hash-each answered {len(out)} of {len(runs)} runs")
    return out


def version(binary: Path | None = None) -> str:
    """`taga --version`: the version line and the build's identity."""
    return call(["--version"], binary, timeout=RESOLVE_TIMEOUT)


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
    args = ["run", *map(str, files), *set_args(sets), "--out", str(out), "--quiet",
            *(["--no-sync"] if tmp else []), *extra, *([] if trace else ["--no-trace"])]
    try:
        call(args, binary, timeout=timeout)
        return safejson.read(Path(out) / "summary.json")
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)
