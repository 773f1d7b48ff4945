"""The rules by which the report judges the thesis's claims in words, each stated beside its
verdict (the thresholds are in report/reference.yaml, `claims`).

A trend ("speed rises with F") is judged over every point of the range, not from its two ends:
Spearman's rank correlation rho between the swept value and the measure. It rises when rho >=
min_rho, falls when rho <= -min_rho; with fewer than min_points points the claim is undecided.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np


def ranks(x: Sequence[float]) -> np.ndarray:
    """Ranks from 1, ties given their mean rank."""
    a = np.asarray(x, dtype=float)
    order = np.argsort(a, kind="stable")
    r = np.empty(len(a))
    r[order] = np.arange(1, len(a) + 1)
    for v in np.unique(a):
        tie = a == v
        if tie.sum() > 1:
            r[tie] = r[tie].mean()
    return r


def spearman(x: Sequence[float], y: Sequence[float]) -> float | None:
    """Spearman's rank correlation of x and y; None for fewer than 2 points or a constant side."""
    if len(x) != len(y) or len(x) < 2:
        return None
    rx, ry = ranks(x), ranks(y)
    sx, sy = rx.std(), ry.std()
    if sx == 0 or sy == 0:
        return None
    return float(((rx - rx.mean()) * (ry - ry.mean())).mean() / (sx * sy))


def slope(x: Sequence[float], y: Sequence[float]) -> float | None:
    """The least-squares slope of y on x (units of y per unit of x), None for fewer than 2 points."""
    if len(x) < 2 or np.ptp(np.asarray(x, dtype=float)) == 0:
        return None
    return float(np.polyfit(np.asarray(x, dtype=float), np.asarray(y, dtype=float), 1)[0])


def trend(x: Sequence[float], y: Sequence[float], min_rho: float, min_points: int) -> dict:
    """The trend of y against x: {"n", "rho", "slope", "direction": "rises" | "falls" | "none" |
    None (too few points)}."""
    rho = spearman(x, y)
    if len(x) < min_points:
        direction = None
    elif rho is None:
        direction = "none"
    else:
        direction = "rises" if rho >= min_rho else "falls" if rho <= -min_rho else "none"
    return {"n": len(x), "rho": rho, "slope": slope(x, y), "direction": direction}


def rises(x: Sequence[float], y: Sequence[float], min_rho: float, min_points: int) -> tuple[bool | None, dict]:
    """The claim "y rises with x": True, False, or None (too few points to decide), and the trend."""
    t = trend(x, y, min_rho, min_points)
    return (None if t["direction"] is None else t["direction"] == "rises"), t


def stride_amplitudes(t: Sequence[float], x: Sequence[float], strikes: Sequence[float]) -> list[tuple[float, float, float]]:
    """(start, end, half the peak-to-peak of x) of every stride between consecutive strikes."""
    ta, xa = np.asarray(t, dtype=float), np.asarray(x, dtype=float)
    out = []
    for a, b in zip(strikes, strikes[1:]):
        sel = (ta >= a) & (ta < b)
        if sel.sum() >= 2:
            out.append((float(a), float(b), float((xa[sel].max() - xa[sel].min()) / 2)))
    return out


def amplitude_after_release(t: Sequence[float], x: Sequence[float], strikes: Sequence[float], start: float,
                            before: int, after: int) -> dict:
    """Thesis 4.4.1's "when released, its amplitude increases": the largest amplitude of x over
    the `after` strides from the one in which a push starts, against the largest of the `before`
    strides that end before it (so that the stride-to-stride scatter does not pass for a rise).
    {"before", "after", "verdict"}; verdict None when either side has no stride."""
    amps = stride_amplitudes(t, x, strikes)
    pre = [a for s, e, a in amps if e <= start][-before:]
    post = [a for s, e, a in amps if e > start][:after]
    if not pre or not post:
        return {"before": max(pre) if pre else None, "after": max(post) if post else None, "verdict": None}
    return {"before": max(pre), "after": max(post), "verdict": max(post) > max(pre)}
