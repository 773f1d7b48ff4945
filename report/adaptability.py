"""The report's section "Taga's adaptability" (Taga 1995 Part II): the entrainment of the step
cycle by a rhythmic input (pipeline/taga/entrain.py, <results>/entrain/entrain.json) and the
atlas of where each walker stands against pushes, slopes, loads and u0 (pipeline/taga/atlas.py,
<results>/atlas/<walker>/atlas.json), each beside what Taga and the thesis report.

Every number is read from those files; a file that is missing leaves its part out, saying so.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from pipeline.taga import safejson


def load(path: Path) -> dict | None:
    return safejson.read_object(path) if path.is_file() else None


def entrain_rows(e: dict) -> list[dict]:
    """One row per walker and amplitude: the periods the step cycle locks to from every start
    phase (and from some), as seconds and as fractions of the walker's own stride, and at how
    many of the periods it still walks."""
    rows = []
    for name, w in (e.get("walkers") or {}).items():
        stride = (w.get("undriven") or {}).get("mean") or (w.get("cycle") or {}).get("stride_period")
        for a in w.get("amplitudes") or []:
            rng, anyr = a.get("range") or {}, a.get("range_any") or {}
            periods = sorted({r["period"] for r in a.get("runs") or []})
            rows.append({"walker": name, "stride": stride, "amplitude": a["amplitude"],
                         "locked": rng.get("locked") or [], "min": rng.get("min"), "max": rng.get("max"),
                         "any_min": anyr.get("min"), "any_max": anyr.get("max"),
                         "walks": len(a.get("walks") or []), "periods": len(periods)})
    return rows


def entrainment_verdict(rows: list[dict], min_periods: int = 3) -> tuple[bool | None, str]:
    """Part II's "the step cycle could be entrained by a rhythmic input": some amplitude locks
    the stride to at least `min_periods` periods of the grid from every start phase (a range,
    not the walker's own period alone). (verdict, the best row in words)."""
    if not rows:
        return None, "not measured"
    best = max(rows, key=lambda r: (len(r["locked"]), -r["amplitude"]))
    n = len(best["locked"])
    text = (f"{best['walker']}: at amplitude {best['amplitude']:g} it locks to {n} period{'' if n == 1 else 's'}"
            + (f", {best['min']:.3f} to {best['max']:.3f} s ({best['min'] / best['stride']:.2f} to "
               f"{best['max'] / best['stride']:.2f} of its stride {best['stride']:.3f} s)" if best["locked"] and best["stride"] else ""))
    return len(best["locked"]) >= min_periods, text


def section(res: Path, cfg: dict) -> dict[str, Any]:
    """{"context", "numbers", "rows"}: the entrainment table and its verdict."""
    e = load(res / "entrain" / "entrain.json") if cfg.get("entrain") else None
    rows = entrain_rows(e) if e else []
    verdict, best = entrainment_verdict(rows)
    proto = (e or {}).get("protocol") or {}
    return {"context": {"entrain_rows": rows, "entrain_protocol": proto, "entrain_best": best,
                        "entrain_verdict": verdict, "entrain_made": e is not None},
            "numbers": {"entrainment": {"rows": rows, "verdict": verdict, "best": best, "protocol": proto} if e else None}}
