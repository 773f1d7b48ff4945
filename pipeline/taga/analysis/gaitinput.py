"""What the gait card (card.py) needs of a run's files before it reads a stride of them: each
problem one line naming the file, the line where there is one, and why (a
repeated trace row gave a ZeroDivisionError, NaN in t or a reversed event time a traceback, and
NaN, infinities or 1e308 were taken silently)."""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from ..client.trace import Trace

LIMIT = 1e12  # the simulator's own bound on every number (c/README.md, "Limits")


def trace_problem(trace: Trace, path: Path) -> str | None:
    """Every value a finite number within LIMIT, and t strictly increasing (line numbers count
    the header as line 1)."""
    if not trace.has("t"):
        return f"{path}: no column t"
    bad = ~np.isfinite(trace.data) | (np.abs(np.nan_to_num(trace.data, nan=0.0, posinf=0.0, neginf=0.0)) > LIMIT)
    if bad.any():
        row, col = (int(x) for x in np.argwhere(bad)[0])
        return f"{path}:{row + 2}: column {trace.columns[col]}: {float(trace.data[row, col])!r} is not a finite number within {LIMIT:g}"
    t = trace.t
    steps = np.flatnonzero(np.diff(t) <= 0)
    if steps.size:
        i = int(steps[0]) + 1
        return (f"{path}:{i + 2}: t {float(t[i])!r} is not after the row before's {float(t[i - 1])!r} "
                "(a repeated or reversed row)")
    return None


def events_problem(events: list[dict], path: Path) -> str | None:
    """Each event's t a finite number, in order, with a kind."""
    last = -math.inf
    for i, e in enumerate(events):
        line = i + 2
        try:
            t = float(e.get("t") or "")
        except (TypeError, ValueError):
            return f"{path}:{line}: t {e.get('t')!r} is not a number"
        if not math.isfinite(t) or abs(t) > LIMIT:
            return f"{path}:{line}: t {e.get('t')!r} is not a finite number within {LIMIT:g}"
        if t < last:
            return f"{path}:{line}: t {t!r} is before the event above's {last!r} (events are in time order)"
        if not e.get("kind"):
            return f"{path}:{line}: no kind"
        last = t
    return None


def params_problem(params: dict[str, Any], path: Path) -> str | None:
    """segments, joints and contacts: mappings that are not empty (segments and joints of mappings)."""
    for key in ("segments", "joints", "contacts"):
        block = params.get(key)
        if not isinstance(block, dict):
            return f"{path}: key '{key}' missing or not a mapping"
        if not block:
            return f"{path}: '{key}' is empty (the card needs the walker's {key})"
        for name, v in block.items():
            if name == "source":  # the provenance of the block's values (c/README.md "Sources"): text
                continue
            if key != "contacts" and not isinstance(v, dict):
                return f"{path}: {key}.{name} is not a mapping"
    return None
