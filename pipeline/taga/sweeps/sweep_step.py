"""Sweep steps the pipeline calls: `coarse` (what to search next) and `final` (the stable intervals).

    python -m pipeline.taga.sweeps.sweep_step coarse --axis factor --fine 0.01 --out X.json [--quick 0|1 --model M] SUMMARY...
    python -m pipeline.taga.sweeps.sweep_step final --axis factor --reference 1.0 --out Y.json [--quick 0|1 --model M] SUMMARY...
    python -m pipeline.taga.sweeps.sweep_step solvers --axis factor --final Y.json --out Z.json [...] SUMMARY...

The sweep's kind and name are those of its file (--out sweeps/KIND/NAME[.coarse].json). `coarse`
writes the search's tasks (pipeline/taga/sweeps/search.py: a bisection of every edge between coarse
neighbours, an extension past an end whose last point is stable, toward the declared limit;
--fine is the config's and only checked); `final` takes the points the search jobs ran
(sweeps/KIND/NAME.search.J.json, one per task of the coarse file beside it) with the summaries
given, and marks each end of the scan: `ends` says, per side, whether the range containing the
reference reaches the end of the coarse scan, how the search went on (to a failure, or to the
declared limit, or not at all).

`solvers` puts the verdicts of the runs given (the same points with another CVODE linear
solver) beside those of the sweep in --final, point by point.

Every summary is checked first (pipeline/taga/run/validate.py, against the config --quick and
--model name): an invalid one stops the step with exit 2, naming the file.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from ..analysis import sweep
from ..client import atomic, naming, safejson
from ..run import validate
from . import search


def value_of(path: str, axis: str) -> float:
    key = Path(path).parent.name
    return float(naming.decode(key)[axis])


def kind_name(out: Path) -> tuple[str, str]:
    """(KIND, NAME) of sweeps/KIND/NAME.json or sweeps/KIND/NAME.coarse.json."""
    return out.parent.name, out.name.split(".")[0]


def search_results(out: Path) -> list[dict]:
    """The search jobs' results of the sweep whose final file is `out` (the coarse file beside it
    says how many tasks it had)."""
    f = out.with_name(out.name.split(".")[0] + ".coarse.json")
    if not f.exists():  # a sweep given its points alone (no coarse step before it): no search
        return []
    coarse = validate.load_json(f) or {}
    res = []
    for j in range(len(coarse.get("tasks") or [])):
        f = out.with_name(f"{out.name.split('.')[0]}.search.{j}.json")
        try:
            res.append(safejson.read_object(f))
        except safejson.JsonFileError as e:
            raise validate.InvalidSummary(f, f"not a search result ({e.reason})") from e
    return res


def ends(coarse_values: list[float], points: list[tuple[float, bool]], containing, results: list[dict], line) -> dict:
    """Per side of the range containing the reference: whether it reached the coarse scan's end,
    and how the search beyond went (`failure`, `limit`) with the last value run there."""
    out: dict[str, Any] = {}
    if not coarse_values:
        return out
    idx = sorted(line.index(v) for v in coarse_values)
    for side, d in (("hi", 1), ("lo", -1)):
        end = idx[-1] if d > 0 else idx[0]
        inside = containing is not None and min(map(line.index, containing)) <= end <= max(map(line.index, containing))
        ext = next((r for r in results if (r.get("task") or {}).get("task") == "extend" and r["task"]["dir"] == d), None)
        limit = line.hi if d > 0 else line.lo
        out[side] = {"scan_end": line.value(end), "reached": bool(inside), "limit": line.value(limit),
                     "extended": ext.get("ended") if ext else None,
                     "to": _extended_to(ext, line, d)}
    return out


def _extended_to(ext: dict | None, line, d: int) -> float | None:
    """Where an extension ended: its first point that was not stable, or the declared limit."""
    if not ext:
        return None
    if ext.get("ended") == "limit":
        return line.value(line.hi if d > 0 else line.lo)
    return next((v for v, s in ext["probes"] if not s), None)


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
    results: list[dict] = []
    try:
        checker = validate.checker_from_args(a)
        n_coarse = len(a.summaries)
        if a.step == "final":  # with the points the search jobs ran
            results = search_results(a.out)
            a.summaries = list(a.summaries) + [str(a.out.parent.parent.parent / r / "summary.json")
                                               for res in results for r in res.get("runs") or []]
            a.summaries = list(dict.fromkeys(a.summaries))
        pts = sweep.read_points(a.summaries, lambda f: value_of(f, a.axis), checker.summaries)
    except validate.InvalidSummary as e:
        return validate.fail("sweep_step", e)
    if a.step == "solvers":
        try:
            final = safejson.read_object(a.final)
        except safejson.JsonFileError as e:
            return validate.fail("sweep_step", validate.InvalidSummary(a.final, f"not a sweep result ({e.reason})"))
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
    kind, name = kind_name(a.out)
    line = search.line_of(checker.cfg, kind, name)
    if a.step == "coarse":
        if a.fine is not None and abs(a.fine - (line.fine if not line.degrees else abs(line.value(1)))) > 1e-6:
            print(f"sweep_step: --fine {a.fine} is not the config's fine step of {kind}/{name}", file=sys.stderr)
            return 2
        res["tasks"] = search.tasks([(line.index(x), st) for x, st in flags], line)
        res["refine"] = []  # the every-fine-step refinement of the first sweeps: replaced by the tasks
    else:
        ivs = sweep.intervals(flags)
        res["intervals"] = [list(i) for i in ivs]
        res["reference"] = a.reference
        hit = sweep.containing(ivs, a.reference) if a.reference is not None else None
        res["containing_reference"] = list(hit) if hit else None
        res["crashed"] = [p["run"] for p in res["points"] if p["outcome"] in ("crashed", "exploded", "timeout")]
        # not the model's doing (validate.RETRIED_OUTCOMES): apart, and retried by the next pipeline
        res["infrastructure"] = [p["run"] for p in res["points"] if p["outcome"] in ("killed", "infrastructure")]
        coarse_vals = [x for x, _, _ in pts[:n_coarse]]
        res["ends"] = ends(coarse_vals, flags, res["containing_reference"], results, line)
        res["searched"] = {"tasks": [r.get("task") for r in results], "runs": sum(len(r.get("runs") or []) for r in results),
                           "coarse_runs": n_coarse}
    atomic.write_json(a.out, res)
    return 0


if __name__ == "__main__":
    sys.exit(main())
