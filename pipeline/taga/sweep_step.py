"""Sweep steps the pipeline calls: `coarse` (what to refine) and `final` (the stable intervals).

    python -m pipeline.taga.sweep_step coarse --axis factor --fine 0.01 --out X.json [--quick 0|1 --model M] SUMMARY...
    python -m pipeline.taga.sweep_step final --axis factor --reference 1.0 --out Y.json [--quick 0|1 --model M] SUMMARY...
    python -m pipeline.taga.sweep_step solvers --axis factor --final Y.json --out Z.json [...] SUMMARY...

`solvers` puts the verdicts of the runs given (the same points with another CVODE linear
solver) beside those of the sweep in --final, point by point.

Every summary is checked first (pipeline/taga/validate.py, against the config --quick and
--model name): an invalid one stops the step with exit 2, naming the file.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from . import atomic, naming, sweep, validate


def value_of(path: str, axis: str) -> float:
    key = Path(path).parent.name
    return float(naming.decode(key)[axis])


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("step", choices=["coarse", "final", "solvers"])
    ap.add_argument("--final", type=Path, default=None, help="solvers: the sweep whose verdicts are checked")
    ap.add_argument("--axis", required=True)
    ap.add_argument("--fine", type=float, default=None)
    ap.add_argument("--reference", type=float, default=None, help="the unchanged value (1.0 for a factor)")
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("summaries", nargs="*")
    validate.add_config_args(ap)
    a = ap.parse_intermixed_args(argv)  # the summaries may be none (a sweep without an edge)
    try:
        checker = validate.checker_from_args(a)
        pts = sweep.read_points(a.summaries, lambda f: value_of(f, a.axis), checker.summaries)
    except validate.InvalidSummary as e:
        return validate.fail("sweep_step", e)
    if a.step == "solvers":
        try:
            final = json.loads(a.final.read_text())
        except (OSError, json.JSONDecodeError) as e:
            return validate.fail("sweep_step", validate.InvalidSummary(a.final, f"not a sweep result ({e})"))
        by_value = {p["value"]: p for p in final["points"]}
        rows = [{"value": x, "sweep": by_value.get(x, {}).get("stable"), "check": st, "outcome": s.get("outcome"),
                 "agree": by_value.get(x, {}).get("stable") == st} for x, st, s in sorted(pts, key=lambda t: t[0])]
        atomic.write_json(a.out, {"axis": a.axis, "points": rows, "agree": sum(r["agree"] for r in rows),
                                  "compared": len(rows)})
        return 0
    flags = [(x, st) for x, st, _ in pts]
    res: dict = {"axis": a.axis, "points": [
        {"value": x, "stable": st, "outcome": s.get("outcome"), "run": str(Path(f).parent)}
        for (x, st, s), f in sorted(zip(pts, a.summaries), key=lambda t: t[0][0])]}
    if a.step == "coarse":
        res["refine"] = sweep.refinement(flags, a.fine)
    else:
        ivs = sweep.intervals(flags)
        res["intervals"] = [list(i) for i in ivs]
        res["reference"] = a.reference
        hit = sweep.containing(ivs, a.reference) if a.reference is not None else None
        res["containing_reference"] = list(hit) if hit else None
        res["crashed"] = [p["run"] for p in res["points"] if p["outcome"] in ("crashed", "exploded", "killed", "timeout")]
    atomic.write_json(a.out, res)
    return 0


if __name__ == "__main__":
    sys.exit(main())
