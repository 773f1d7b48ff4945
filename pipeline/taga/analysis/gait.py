"""The gait card of a run: does it walk like a person?

    python -m pipeline.taga.analysis.gait RUN_DIR [--last N] [--from T] [--checks FILE]
    make gait RUN=DIR

Writes RUN_DIR/gait.json and RUN_DIR/gait.png: the card (card.py, where its measures are
defined), its checks against the human bands (bands.py) and its figure (figure.py)."""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
from pathlib import Path
from typing import Any

from pipeline.taga.analysis.bands import (
    CHECKS_FILE,
    OBJECTIVE,
    ROOT,
    evaluate_checks,
    load_checks,
    verdict_counts,
    verdict_line,
)
from pipeline.taga.analysis.card import GaitInputError, clean, gait_card, load_run
from pipeline.taga.analysis.figure import fmt_band, fmt_value, plot


def write_json_atomic(path: Path, obj: Any) -> None:
    part = path.with_name(path.name + ".part")
    with part.open("w") as f:
        json.dump(clean(obj), f, indent=1)
        f.write("\n")
    os.replace(part, path)


def write_card(run_dir: str | Path, last: int | None = None, t_from: float | None = None,
               checks_file: Path = CHECKS_FILE, png: bool = True) -> dict[str, Any]:
    """Compute the card of a run and write gait.json (and gait.png); returns the card."""
    run = load_run(run_dir)
    checks = load_checks(checks_file)
    try:
        card = gait_card(run, last, t_from)
    except (ArithmeticError, ValueError, KeyError, IndexError, TypeError) as e:  # what the checks above do not catch
        raise GaitInputError(f"{run.path}: no gait card can be made of its files ({type(e).__name__}: {e})") from e
    rows = evaluate_checks(clean(card), checks)
    card["checks"] = rows
    card["checks_passed"] = sum(r["pass"] for r in rows)
    card["checks_total"] = len(rows)
    card["verdict"] = verdict_counts(rows)
    card["verdict_line"] = verdict_line(rows)
    card["checks_file"] = str(checks_file)
    if png:
        plot(clean(card), checks, rows, run.path / "gait.png")
    write_json_atomic(run.path / "gait.json", card)
    return clean(card)


def remove_card(run_dir: Path) -> list[str]:
    """Remove a run's card (gait.json, gait.png, and what a write left half made): a card that
    could not be made again from the run's files is not that run's card. The names removed."""
    out = []
    if run_dir.is_dir():
        for name in ("gait.json", "gait.png", "gait.json.part", "gait.png.part"):
            f = run_dir / name
            if f.is_file() or f.is_symlink():
                f.unlink()
                out.append(name)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m pipeline.taga.analysis.gait", description=__doc__.split("\n\n")[0],
                                 epilog="Writes RUN_DIR/gait.json and RUN_DIR/gait.png; exit 2 on missing input.")
    ap.add_argument("run", metavar="RUN_DIR", help="a run folder (trace.csv, events.csv, params.resolved.yaml)")
    ap.add_argument("--last", type=int, default=None, metavar="N",
                    help="the last N strides (default: outcome.measure.last_cycles of the run, else 10)")
    ap.add_argument("--from", dest="t_from", type=float, default=None, metavar="T",
                    help="only strides that begin at or after T s (default: outcome.measure.settle_time)")
    ap.add_argument("--checks", type=Path, default=CHECKS_FILE, metavar="FILE", help=f"checks and bands (default {CHECKS_FILE.relative_to(ROOT)})")
    ap.add_argument("--no-png", action="store_true", help="write gait.json only")
    a = ap.parse_args(argv)
    if a.last is not None and a.last < 1:
        ap.error("--last must be 1 or more")
    if a.t_from is not None and not math.isfinite(a.t_from):
        ap.error("--from must be a finite number of seconds")
    try:
        card = write_card(a.run, a.last, a.t_from, a.checks, png=not a.no_png)
    except GaitInputError as e:
        stale = remove_card(Path(a.run))
        print(f"gait: {e}" + (f" (removed the stale {', '.join(stale)})" if stale else ""), file=sys.stderr)
        return 2
    rows = card["checks"]
    for kind in OBJECTIVE:
        print(f"-- {kind.replace('_', '-')} checks" + (" (a calibration may score them)" if kind == "allowed"
                                                       else " (no calibration scores them)"))
        for r in rows:
            if r["objective"] == kind:
                print(f"{'pass' if r['pass'] else 'FAIL'}  {r['label']:48s} {fmt_value(clean(r['value']), r['band']):>28s}  "
                      f"band {fmt_band(r['band'])} {r['unit']}")
    for w in card["warnings"]:
        print(f"warning: {w}", file=sys.stderr)
    print(f"{card['verdict_line']}; wrote {Path(a.run) / 'gait.json'}"
          + ("" if a.no_png else f" and {Path(a.run) / 'gait.png'}"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
