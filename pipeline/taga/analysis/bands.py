"""The gait card's checks against human walking: the bands of params/sources/gait-checks.yaml
(the key points of params/sources/NORMS.md), a check's value read from the card and its verdict,
and the human band over the whole cycle the figure draws (corridor). The card itself: card.py."""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Sequence

import numpy as np
import yaml

from pipeline.taga.analysis.card import NPCT, GaitInputError
from pipeline.taga.client import locate, yamltext

ROOT = locate.root()
CHECKS_FILE = ROOT / "params" / "sources" / "gait-checks.yaml"
OBJECTIVE = ("allowed", "held_out")   # a check a calibration may score, or one it may not (a held-out test)


# ---- checks ---------------------------------------------------------------------------------

def load_checks(path: Path = CHECKS_FILE) -> dict[str, Any]:
    try:
        doc = yamltext.load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as e:
        raise GaitInputError(f"{path}: {e}") from e
    if not isinstance(doc, dict) or not isinstance(doc.get("checks"), list):
        raise GaitInputError(f"{path}: needs a list 'checks'")
    seen = set()
    for i, c in enumerate(doc["checks"]):
        for k in ("id", "label", "value", "unit", "source", "objective"):
            if k not in c:
                raise GaitInputError(f"{path}: checks.{i} needs '{k}'")
        if c["id"] in seen:
            raise GaitInputError(f"{path}: checks.{i}: id {c['id']!r} twice")
        seen.add(c["id"])
        if c["objective"] not in OBJECTIVE:
            raise GaitInputError(f"{path}: checks.{i} ({c['id']}): objective {c['objective']!r} (allowed: {', '.join(OBJECTIVE)})")
        if ("band" in c) == ("band_by_speed" in c):
            raise GaitInputError(f"{path}: checks.{i} ({c['id']}): needs one of band, band_by_speed")
        bands = [c["band"]] if "band" in c else (c["band_by_speed"] or {}).get("bands")
        speeds = None if "band" in c else (c["band_by_speed"] or {}).get("speeds")
        if "band_by_speed" in c and not (isinstance(speeds, list) and len(speeds) == 2 and speeds[0] < speeds[1]
                                         and isinstance(bands, list) and len(bands) == 2):
            raise GaitInputError(f"{path}: checks.{i} ({c['id']}): band_by_speed needs speeds: [slow, free] "
                                 "and bands: [[lo, hi], [lo, hi]]")
        assert isinstance(bands, list)  # one band, or band_by_speed's two (checked above)
        for b in bands:
            if not (isinstance(b, list) and len(b) == 2 and all(isinstance(x, (int, float)) for x in b) and b[0] <= b[1]):
                raise GaitInputError(f"{path}: checks.{i} ({c['id']}): a band must be [lo, hi], both ends given, lo <= hi")
    return doc


def band_at(check: dict[str, Any], speed: float | None) -> list[float]:
    """A check's band; a speed-dependent one (band_by_speed) at the measured speed: each end
    interpolated between the slow and the free-speed band, held at the nearer outside them (the
    slow one when the speed is unknown)."""
    if "band" in check:
        return [float(x) for x in check["band"]]
    (v0, v1), (b0, b1) = check["band_by_speed"]["speeds"], check["band_by_speed"]["bands"]
    w = 0.0 if speed is None or not math.isfinite(speed) else min(1.0, max(0.0, (speed - v0) / (v1 - v0)))
    return [float(b0[k] + w * (b1[k] - b0[k])) for k in (0, 1)]


def card_speed(card: dict[str, Any]) -> float | None:
    v = ((card.get("spatiotemporal") or {}).get("speed") or {}).get("mean")
    return float(v) if isinstance(v, (int, float)) and math.isfinite(v) else None


def allowed_checks(checks: dict[str, Any]) -> list[dict[str, Any]]:
    """The checks a calibration may score (objective: allowed)."""
    return [c for c in checks["checks"] if c["objective"] == "allowed"]


def held_out_ids(checks: dict[str, Any]) -> set[str]:
    return {c["id"] for c in checks["checks"] if c["objective"] == "held_out"}


def verdict_counts(rows: list[dict[str, Any]]) -> dict[str, dict[str, int]]:
    return {k: {"passed": sum(r["pass"] for r in rows if r["objective"] == k),
                "total": sum(r["objective"] == k for r in rows)} for k in OBJECTIVE}


def verdict_line(rows: list[dict[str, Any]]) -> str:
    n = verdict_counts(rows)
    return (f"{n['allowed']['passed']} of {n['allowed']['total']} allowed checks pass, "
            f"{n['held_out']['passed']} of {n['held_out']['total']} held-out checks pass")


def lookup(obj: Any, path: str) -> dict[str, Any]:
    """Values at a dotted path; `*` matches every key at its level. Returns {matched keys: value}
    (key '' for a path without `*`), only where the whole path resolves."""
    parts = path.split(".")

    def walk(o: Any, i: int, key: str) -> dict[str, Any]:
        if i == len(parts):
            return {key: o}
        if not isinstance(o, dict):
            return {}
        if parts[i] == "*":
            out: dict[str, Any] = {}
            for k, v in o.items():
                out.update(walk(v, i + 1, f"{key}.{k}" if key else k))
            return out
        return walk(o[parts[i]], i + 1, key) if parts[i] in o else {}
    return walk(obj, 0, "")


def in_band(v: Any, band: list) -> bool:
    if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v):
        return False
    lo, hi = band
    return (lo is None or v >= lo - 1e-12) and (hi is None or v <= hi + 1e-12)


def evaluate_checks(card: dict[str, Any], checks: dict[str, Any]) -> list[dict[str, Any]]:
    rows = []
    speed = card_speed(card)
    for c in checks["checks"]:
        vals = lookup(card, c["value"])
        band = band_at(c, speed)
        ok = bool(vals) and all(in_band(v, band) for v in vals.values())
        rows.append({"id": c["id"], "label": c["label"], "unit": c["unit"], "band": band,
                     "band_by_speed": c.get("band_by_speed"), "objective": c["objective"],
                     "source": c["source"], "path": c["value"],
                     "value": vals.get("") if list(vals) == [""] else (vals or None),
                     "pass": ok})
    return rows


KEYPOINT_SD_DEG = 5.0      # NORMS.md's joint-angle key points are means, "SD about 5 deg"


def corridor(points: list[dict[str, Any]], unit: str, widen: float = 0.0, wrap: bool = True,
             anchors: Sequence[tuple[float, float]] = ()) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """NORMS.md's band over the whole cycle from its key points: at each point's centre (% of the
    cycle) its range widened by `widen` each side, joined linearly between points (round the cycle
    when `wrap`), plus `anchors` (pct, value) where the band is one value (a foot's force in
    swing). The joining is a drawing choice: NORMS.md gives the points only."""
    pts = sorted([(0.5 * (k["pct"][0] + k["pct"][1]), k[unit][0] - widen, k[unit][1] + widen) for k in points]
                 + [(a, v, v) for a, v in anchors])
    if wrap and pts:
        pts = [(p - 100.0, lo, hi) for p, lo, hi in pts[-1:]] + pts + [(p + 100.0, lo, hi) for p, lo, hi in pts[:1]]
    x = np.linspace(0, 100, NPCT)
    px, lo, hi = (np.array(v, dtype=float) for v in zip(*pts))
    return x, np.interp(x, px, lo), np.interp(x, px, hi)
