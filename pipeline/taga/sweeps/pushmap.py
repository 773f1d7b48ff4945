"""The push-phase map: pushes forward and backward at the HAT's centre of
mass for 0.1 s (params/scenarios/push-phase.yaml), of 0 to `pushmap.max` N by `pushmap.step`,
at `pushmap.phases` phases of one stride of the converged gait; survived means stable by the
pipeline's rule (config `stable`: the horizon after the push).

The phases come from the unpushed walk (`runs/steady/duration=D`, D = `pushmap.base_duration`):
the first right heel strike at or after `pushmap.after` (12 s) and after the gait has converged
(summary `converged_at`), and the next one, the stride; push k of K starts at strike + k/K
stride. Every push run continues from the scenario's prefix saved at 12 s. On each direction's
lines (a phase) whose first fatal magnitude on the grid is the smallest, the edge is bisected to
`pushmap.fine` N (pipeline/taga/sweeps/search.py): the smallest fatal push per direction. The thesis's
200 N (`pushmap.verdict`) is a grid magnitude, so its verdict is read at every phase.

    python -m pipeline.taga.sweeps.pushmap phases --base SUMMARY --out F [--quick 0|1 --model M]
    python -m pipeline.taga.sweeps.pushmap coarse --out F [...] SUMMARY...
    python -m pipeline.taga.sweeps.pushmap final --out F [...] SEARCH.json...
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from ..client import atomic, naming, safejson
from ..run import validate


def base_run(c: dict) -> str:
    return f"runs/steady/{naming.encode({'duration': float(c['pushmap']['base_duration'])})}"


def phases(base: dict, c: dict) -> dict:
    """The push times from the unpushed walk's summary (its right heel strikes)."""
    pm = c["pushmap"]
    t0 = max(float(pm["after"]), float(base.get("converged_at") or math.inf))
    strikes = [t for t in (base.get("return_map") or {}).get("times") or [] if isinstance(t, (int, float))]
    later = [t for t in strikes if t >= t0]
    out = {"after": pm["after"], "converged_at": base.get("converged_at"), "phases": pm["phases"]}
    if len(later) < 2:
        return {**out, "strike": None, "period": None, "times": [],
                "why": "the unpushed walk has no whole stride after it converged and after `pushmap.after`"}
    a, b = later[0], later[1]
    return {**out, "strike": a, "period": b - a, "times": [round(a + i * (b - a) / pm["phases"], 4) for i in range(pm["phases"])]}


def line_names(c: dict) -> list[str]:
    return [f"{d}-{i:02d}" for d in ("forward", "backward") for i in range(c["pushmap"]["phases"])]


def magnitudes(c: dict) -> list[float]:
    pm = c["pushmap"]
    return [round(pm["step"] * i, 6) for i in range(1, int(round(pm["max"] / pm["step"])) + 1)]


def push_runs(c: dict, ph: dict, name: str, values: list[float]) -> list[str]:
    """The push runs of one line of the map (direction and phase `name`), at the forces fx (N)."""
    i = int(name.rsplit("-", 1)[1])
    return [f"runs/{c['pushmap']['scenario']}/{naming.encode({'fx': v, 'at': ph['times'][i]})}" for v in values]


def coarse_runs(c: dict, ph: dict) -> list[str]:
    """Every push of the grid (none when the phases could not be found)."""
    if not ph.get("times"):
        return []
    return [r for name in line_names(c)
            for r in push_runs(c, ph, name, [m if name.startswith("forward") else -m for m in magnitudes(c)])]


def first_fatal(points: list[tuple[float, bool]]) -> float | None:
    """The smallest magnitude that was not survived among a line's points (magnitude, stable)."""
    bad = sorted(m for m, s in points if not s)
    return bad[0] if bad else None


def tasks(lines: dict[str, list[tuple[float, bool]]], fine: float) -> list[dict]:
    """Bisections between the largest survived magnitude below the first fatal one (0: no push)
    and that one, on each direction's lines whose first fatal magnitude is the direction's least."""
    out = []
    for d in ("forward", "backward"):
        firsts = {n: first_fatal(p) for n, p in lines.items() if n.startswith(d)}
        least = min((f for f in firsts.values() if f is not None), default=None)
        for n in sorted(firsts):
            if least is None or firsts[n] != least:
                continue
            below = [m for m, s in lines[n] if s and m < least]
            a = max(below, default=0.0)
            if least - a > fine + 1e-9:
                out.append({"task": "bisect", "line": n, "a": int(round(a / fine)), "b": int(round(least / fine)),
                            "stable_a": True})
    return out


def summarise(c: dict, ph: dict, lines: dict[str, list[tuple[float, bool]]]) -> dict:
    """The map: per line its points, the first fatal magnitude; per direction the smallest fatal
    push and the phases of it, and the verdict of `pushmap.verdict` N at every phase."""
    pm = c["pushmap"]
    res: dict = {"phases": ph, "lines": {}, "directions": {}}
    for n, pts in sorted(lines.items()):
        res["lines"][n] = {"points": [[m, s] for m, s in sorted(pts)], "first_fatal": first_fatal(pts),
                           "monotone": all(s for m, s in pts if m < (first_fatal(pts) or math.inf))
                           and not any(s for m, s in pts if m > (first_fatal(pts) or math.inf))}
    for d in ("forward", "backward"):
        mine = {n: v for n, v in res["lines"].items() if n.startswith(d)}
        ff = [(v["first_fatal"], n) for n, v in mine.items() if v["first_fatal"] is not None]
        least = min(ff)[0] if ff else None
        at_v = {n: next((s for m, s in v["points"] if abs(m - pm["verdict"]) < 1e-9), None) for n, v in mine.items()}
        res["directions"][d] = {
            "smallest_fatal": least, "at_phases": sorted(int(n.rsplit("-", 1)[1]) for f, n in ff if f == least),
            "survived_everywhere": least is None,
            "verdict_force": pm["verdict"], "verdict_survived": sum(1 for s in at_v.values() if s is True),
            "verdict_phases": len(at_v), "verdict": {n: s for n, s in sorted(at_v.items())},
            "monotone": all(v["monotone"] for v in mine.values())}
    return res


def _lines_from(c: dict, ph: dict, summaries: dict[str, dict]) -> dict[str, list[tuple[float, bool]]]:
    """Each line's (magnitude, stable), from the push runs' summaries keyed by run folder."""
    idx = {naming.fmt(t): i for i, t in enumerate(ph["times"])}
    lines: dict[str, list[tuple[float, bool]]] = {n: [] for n in line_names(c)}
    for r, s in summaries.items():
        k = naming.decode(r.split("/")[2])
        fx = float(k["fx"])
        lines[f"{'forward' if fx > 0 else 'backward'}-{idx[k['at']]:02d}"].append((abs(fx), s.get("stable") is True))
    return lines


def _step(a: argparse.Namespace) -> int:
    """The step `a.step` of main() (its errors reported by validate.guarded)."""

    checker = validate.checker_from_args(a)
    c = checker.cfg
    if a.step == "phases":
        atomic.write_json(a.out, phases(checker.summary(a.base), c))
        return 0
    ph = safejson.read_object(a.phases)
    if a.step == "coarse":
        sums = dict(zip(("/".join(Path(f).parts[-4:-1]) for f in a.files), checker.summaries(a.files)))
        lines = _lines_from(c, ph, sums)
        atomic.write_json(a.out, {"phases": ph, "lines": {n: [[m, s] for m, s in sorted(p)] for n, p in lines.items()},
                                  "tasks": tasks(lines, c["pushmap"]["fine"])})
        return 0
    coarse = safejson.read_object(a.coarse)
    lines = {n: [tuple(p) for p in pts] for n, pts in coarse["lines"].items()}
    for f in a.files:
        res = safejson.read_object(f)
        if res.get("task"):
            lines[res["task"]["line"]] += [(abs(v), s) for v, s in res["probes"]]
    atomic.write_json(a.out, summarise(c, ph, lines))
    return 0


def main(argv: list[str] | None = None) -> int:

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("step", choices=["phases", "coarse", "final"])
    ap.add_argument("--base", type=Path)
    ap.add_argument("--phases", type=Path, help="coarse, final: the phases file")
    ap.add_argument("--coarse", type=Path, help="final: the coarse file")
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("files", nargs="*")
    validate.add_config_args(ap)
    a = ap.parse_intermixed_args(argv)
    return validate.guarded("pushmap", lambda: _step(a))


if __name__ == "__main__":
    sys.exit(main())
