"""The report's "Does it walk like a person?": the gait card of the config's gait run (the
steady walk traced finely, pipeline/taga/analysis/gait.py via rule gait), its checks with value, band
and verdict, beside the human reference values the bands come from (params/sources/NORMS.md,
as params/sources/gait-checks.yaml quotes them). Every number is read from the run's gait.json.
"""
from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

from pipeline.taga import pconfig
from pipeline.taga.analysis.bands import load_checks
from pipeline.taga.analysis.figure import fmt_band, fmt_value
from pipeline.taga.client import safejson
from report import figures as F


def human(source: str) -> str:
    """The human reference of a check's source (the parts naming NORMS.md or METHODS.md; the
    parts that are the project's own choice of a band, "project choice ...", are left out)."""
    parts = [p.strip() for p in source.split(";")]
    keep = [p for p in parts if not p.lower().startswith("project")]
    return "; ".join(keep) or "-"


def rows(card: dict[str, Any]) -> list[dict[str, Any]]:
    """The checks as the report prints them."""
    return [{"label": c["label"], "value": fmt_value(c["value"], c["band"]), "band": fmt_band(c["band"]),
             "unit": c["unit"], "pass": bool(c["pass"]), "human": human(c.get("source", "")),
             "objective": c.get("objective", "allowed")}
            for c in card.get("checks") or []]


def walkers_side_by_side(walker_rows: list[dict[str, Any]]) -> dict[str, list[dict[str, Any]]]:
    """Each check (in the first card's order) with every shipped walker's value and verdict
    (None where a walker has no card), allowed and held-out checks apart;
    from the walkers' cards as pipeline/taga/analysis/functions.py keeps them."""
    order: list[str] = []
    meta: dict[str, dict[str, Any]] = {}
    cells: dict[str, dict[str, dict[str, Any]]] = {}
    for w in walker_rows:
        for c in ((w.get("card") or {}).get("checks") or []):
            if c["id"] not in meta:
                order.append(c["id"])
                meta[c["id"]] = {k: c.get(k) for k in ("label", "objective", "unit")}
            cells.setdefault(c["id"], {})[w["name"]] = {"value": c["value"], "band": c["band"], "pass": c["pass"]}
    out: dict[str, list[dict[str, Any]]] = {"allowed": [], "held_out": []}
    for cid in order:
        row = {"id": cid, **meta[cid], "cells": [cells[cid].get(w["name"]) for w in walker_rows]}
        out["held_out" if meta[cid]["objective"] == "held_out" else "allowed"].append(row)
    return out


def mean(card: dict[str, Any], *path: str) -> float | None:
    d: Any = card
    for k in path:
        d = d.get(k) if isinstance(d, dict) else None
    return d.get("mean") if isinstance(d, dict) else None


def section(res: Path, cfg: dict, fig_dir: Path, fig_root: Path) -> dict[str, Any]:
    """{"context", "numbers", "figs"} of the section (figs: key -> path relative to fig_root);
    an empty context's gait is None when the config has no gait run or its card is missing."""
    run = pconfig.gait_run(cfg)
    path = res / run / "gait.json" if run else None
    if path is None or not path.exists():
        return {"context": {"gait": None}, "numbers": {"gait": None}, "figs": {}}
    card = safejson.read_object(path)
    figs = {}
    png = path.with_name("gait.png")
    if png.exists():  # the whole card, as make gait draws it (linked at full size)
        dest = fig_dir / "gait_card_steady.png"
        shutil.copyfile(png, dest)
        figs["gait_card"] = str(dest.relative_to(fig_root))
    a = card.get("analysis") or {}
    if card.get("kinematics") and card.get("grf"):  # its curves, at the page's size
        n = len((a.get("strides") or {}).get("right") or [])
        out = F.gait_curves(card, load_checks(), fig_dir / "gait_curves_steady.png",
                            f"The steady walk against human walking: mean and SD of {n} strides per foot")
        figs["gait_curves"] = str(out.relative_to(fig_root))
    st = {k: mean(card, "spatiotemporal", k) for k in ("speed", "cadence", "stride_length", "stride_time",
                                                       "stride_length_per_height", "double_support_pct")}
    g = {"run": run, "duration": (cfg.get("gait") or {}).get("duration"), "trace_every": a.get("trace_every"),
         "force_window": a.get("force_average_window"),
         "strides": len((a.get("strides") or {}).get("right") or []), "from": a.get("from"), "outcome": card.get("outcome"),
         "passed": card.get("checks_passed"), "total": card.get("checks_total"), "rows": rows(card),
         "spatiotemporal": st, "body": card.get("body"), "warnings": card.get("warnings") or [],
         "failed": [r["label"] for r in rows(card) if not r["pass"]],
         "verdict": card.get("verdict"), "verdict_line": card.get("verdict_line")}
    numbers = {"gait": {"passed": g["passed"], "total": g["total"], "spatiotemporal": st,
                        "checks": [{k: c.get(k) for k in ("id", "value", "band", "pass")} for c in card.get("checks") or []]}}
    return {"context": {"gait": g}, "numbers": numbers, "figs": figs}
