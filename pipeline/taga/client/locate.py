"""Where the project's files are: the folder that holds params/ (and build/taga, results/, the
pipeline's config), looked up when the package is used, never taken from where the package's
own files lie.

- $TAGA_ROOT, when set: that folder (it must hold params/).
- Else the current directory, or the nearest folder above it, that holds params/ and
  pipeline/ (a checkout: make, Snakemake and the tests run from its top).
- Else an error that says so (ProjectNotFound, a SystemExit: its one line, exit 1).

runner.ROOT (and the modules' own constants from it) is this folder as found when the package
is first imported.

The simulator: $TAGA_BIN, else build/taga of that folder (taga_bin)."""
from __future__ import annotations

import functools
import os
from pathlib import Path

MARKERS = ("params", "pipeline")  # the folders a checkout's top holds


class ProjectNotFound(SystemExit):
    """No project folder: $TAGA_ROOT without params/, or none at or above the current directory."""


@functools.cache
def _root(env: str | None, cwd: str) -> Path:
    if env:
        p = Path(env).resolve()
        if not (p / "params").is_dir():
            raise ProjectNotFound(f"taga: TAGA_ROOT={env}: no params/ folder there (TAGA_ROOT names the checkout)")
        return p
    here = Path(cwd).resolve()
    for d in (here, *here.parents):
        if all((d / m).is_dir() for m in MARKERS):
            return d
    raise ProjectNotFound(f"taga: no checkout at or above {here} (a folder holding params/ and pipeline/): "
                          "run from the checkout or set TAGA_ROOT")


def root() -> Path:
    """The project folder: $TAGA_ROOT, else the checkout at or above the current directory."""
    return _root(os.environ.get("TAGA_ROOT") or None, os.getcwd())


def taga_bin() -> Path:
    """The simulator: $TAGA_BIN, else build/taga of the project folder."""
    env = os.environ.get("TAGA_BIN")
    return Path(env) if env else root() / "build" / "taga"
