"""Sweeps over one axis: a coarse grid, then every step between coarse neighbours that
disagree (one stable, one not), so that each edge of the stable set is found to the fine
resolution without assuming the stable set is one interval."""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Iterable, Sequence, TypeVar

from ..client import safejson


def grid(lo: float, hi: float, step: float) -> list[float]:
    """lo, lo + step, ... up to hi, never past it (a step that does not divide hi - lo stops short;
    1e-9 of a step absorbs the rounding of a step that does)."""
    n = int(math.floor((hi - lo) / step + 1e-9))
    return [round(lo + i * step, 10) for i in range(n + 1)]


def grid_problem(g: Any, rb: dict, where: str) -> tuple[bool, str]:
    """(ok, message) for a robustness sweep's own coarse grid `where` ({lo, hi, step}): numbers,
    step > 0, containing the reference, lo and step on the fine grid (rb: config `robustness`)."""
    nums = isinstance(g, dict) and set(g) == {"lo", "hi", "step"} and all(
        isinstance(g[k], (int, float)) and not isinstance(g[k], bool) for k in g)
    if not (nums and g["step"] > 0 and g["lo"] <= rb["reference"] <= g["hi"]):
        return False, f"{where}: {{lo, hi, step}}, step > 0, containing robustness.reference (found {g!r})"
    on_fine = all(abs(x / rb["fine"] - round(x / rb["fine"])) < 1e-6 for x in (g["lo"], g["step"]))
    return on_fine, f"{where}: lo and step on the fine grid (multiples of robustness.fine, {rb['fine']:g})"


def stable_of(summary: dict) -> bool:
    return summary.get("stable") is True


def refinement(coarse: Sequence[tuple[float, bool]], fine: float) -> list[float]:
    """The fine points strictly between coarse neighbours of different stability."""
    pts = sorted(coarse)
    out: list[float] = []
    for (a, sa), (b, sb) in zip(pts, pts[1:]):
        if sa != sb:
            out += grid(a, b, fine)[1:-1]
    return out


X = TypeVar("X", int, float)


def intervals(points: Iterable[tuple[X, bool]]) -> list[tuple[X, X]]:
    """Maximal runs of stable points, as [lowest, highest] stable value."""
    out: list[tuple[X, X]] = []
    cur: list[X] | None = None
    for x, s in sorted(points):
        if s:
            cur = [x, x] if cur is None else [cur[0], x]
        elif cur is not None:
            out.append((cur[0], cur[1]))
            cur = None
    if cur is not None:
        out.append((cur[0], cur[1]))
    return out


def containing(ivs: Sequence[tuple[float, float]], x: float) -> tuple[float, float] | None:
    for lo, hi in ivs:
        if lo - 1e-9 <= x <= hi + 1e-9:
            return (lo, hi)
    return None


def read_points(files: Iterable[str | Path], value_of, load=None) -> list[tuple[float, bool, dict]]:
    """(value, stable, summary) of each file; `load` reads them all (validate.Checker.summaries)."""
    files = list(files)
    sums = load(files) if load else [safejson.read(f) for f in files]
    return [(value_of(f), stable_of(s), s) for f, s in zip(files, sums)]
