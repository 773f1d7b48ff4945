"""Where a pipeline run was made: recorded beside its summary (RUN_DIR/provenance.json) when the
run is made, so that the report states it from the runs, not from the checkout or the clock
at the time the report is built (the same results give the same report).

    python -m pipeline.taga.run.provenance [--binary build/taga]     # prints the record

The record: the UTC date of the run, the simulator (`taga --version`: version, ODE, SUNDIALS)
and the compiler that built it (the binary's ELF `.comment` section), Python and the versions
of the runtime's pinned packages (requirements.txt), the host (name, system, machine), and the checkout
(git commit and whether tracked files had uncommitted changes). It is computed once per
process (a pipeline batch runs many runs in one process).
"""
from __future__ import annotations

import argparse
import datetime as dt
import functools
import importlib.metadata
import json
import platform
import re
import struct
import subprocess
import sys
from pathlib import Path
from typing import Any

from ..client.runner import ROOT, TagaError, taga_bin, version

FILE = "provenance.json"


def elf_comment(binary: Path) -> str | None:
    """The `.comment` section of an ELF file (the compiler's identification, e.g. `GCC: (Debian
    12.2.0-14) 12.2.0`); None when the file is not a 64-bit little-endian ELF or has none."""
    try:
        data = binary.read_bytes()
    except OSError:
        return None
    if data[:4] != b"\x7fELF" or data[4] != 2 or data[5] != 1:
        return None
    shoff, = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x3A)
    if not shoff or shstrndx >= shnum:
        return None

    def section(i: int) -> tuple[int, int, int]:
        name, _, _, _, off, size = struct.unpack_from("<IIQQQQ", data, shoff + i * shentsize)
        return name, off, size
    _, stroff, _ = section(shstrndx)
    for i in range(shnum):
        name, off, size = section(i)
        end = data.find(b"\0", stroff + name)
        if data[stroff + name:end] == b".comment":
            parts = [p.decode("utf-8", "replace") for p in data[off:off + size].split(b"\0") if p]
            return "; ".join(dict.fromkeys(parts)) or None
    return None


def _out(cmd: list[str]) -> str | None:
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return p.stdout.strip() if p.returncode == 0 else None


def _version(binary: Path) -> str | None:
    try:
        return version(binary).strip()
    except TagaError:
        return None


def packages() -> dict[str, str | None]:
    """The installed version of every package pinned in requirements.txt."""
    out: dict[str, str | None] = {}
    for line in (ROOT / "requirements.txt").read_text().splitlines():
        name = re.split(r"[=<>!~;\s\[]", line.split("#")[0].strip(), maxsplit=1)[0]
        if name:
            try:
                out[name] = importlib.metadata.version(name)
            except importlib.metadata.PackageNotFoundError:
                out[name] = None
    return out


def checkout() -> dict[str, Any]:
    """The git commit of the checkout and whether tracked files differ from it (None: no git)."""
    commit = _out(["git", "rev-parse", "HEAD"])
    status = _out(["git", "status", "--porcelain", "--untracked-files=no"]) if commit else None
    return {"commit": commit, "dirty": None if status is None else bool(status)}


@functools.lru_cache(maxsize=None)
def _collect(binary: str) -> str:
    b = Path(binary)
    rec = {"date": dt.datetime.now(dt.timezone.utc).date().isoformat(),
           "taga": _version(b), "compiler": elf_comment(b),
           "python": platform.python_version(), "packages": packages(),
           "host": {"name": platform.node(), "system": f"{platform.system()} {platform.release()}",
                    "machine": platform.machine()},
           **checkout()}
    return json.dumps(rec, sort_keys=True)


def collect(binary: Path | None = None) -> dict[str, Any]:
    """The record for runs of `binary` (default: the pipeline's simulator, $TAGA_BIN or build/taga)."""
    return json.loads(_collect(str(binary or taga_bin())))


def read(run_dir: Path) -> dict[str, Any] | None:
    """A run's record, None when it has none (made before records were kept) or it is damaged."""
    try:
        d = json.loads((run_dir / FILE).read_text())
    except (OSError, ValueError):
        return None
    return d if isinstance(d, dict) else None


# What differs between the records of many runs (the report lists each value with its count).
SPREAD = ("commit", "dirty", "taga", "compiler", "python", "packages", "host")


def summarise(records: list[dict[str, Any] | None]) -> dict[str, Any]:
    """The records of a results folder's runs: how many runs and how many have a record, the
    first and last date, and for each of SPREAD its distinct values with the number of runs
    (most first; JSON text for a mapping)."""
    have = [r for r in records if r]
    spread: dict[str, list[list[Any]]] = {}
    for k in SPREAD:
        counts: dict[str, int] = {}
        for r in have:
            v = json.dumps(r.get(k), sort_keys=True)
            counts[v] = counts.get(v, 0) + 1
        spread[k] = [[json.loads(v), n] for v, n in sorted(counts.items(), key=lambda x: (-x[1], x[0]))]
    dates = sorted(r["date"] for r in have if r.get("date"))
    return {"runs": len(records), "recorded": len(have), "dates": [dates[0], dates[-1]] if dates else None,
            "spread": spread}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", type=Path, default=None, help="the simulator (default $TAGA_BIN, else build/taga)")
    a = ap.parse_args(argv)
    print(json.dumps(collect(a.binary), indent=1, sort_keys=True))
    return 0


if __name__ == "__main__":
    sys.exit(main())
