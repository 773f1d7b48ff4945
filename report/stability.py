"""The report's stability block: the stable rule the report judges by, the long
confirmations of every range's edges, the push-phase map and the gait's Floquet multipliers.

Everything here is read from the pipeline's results: sweeps/KIND/NAME.json and NAME.confirm.json
(pipeline/taga/sweeps/search.py), sweeps/pushmap/map.json (pipeline/taga/sweeps/pushmap.py) and
floquet/eps=E/floquet.json (`taga floquet`). `section()` returns the block's template context
(report/templates/stability.html.j2), its numbers and its claims, which report/build.py's
robustness section adds to its own.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Callable

import matplotlib.pyplot as plt

from pipeline.taga import regress
from pipeline.taga.client import naming
from pipeline.taga.run import validate
from pipeline.taga.sweeps import pushmap
from report import figures as F

plt.switch_backend("Agg")  # files only, whatever display the machine has


# A results file, None when missing; a damaged one stops the report, named (as report/build.py's).
_load = validate.load_json


# ---- the confirmations ---------------------------------------------------------------------
def confirmed_range(horizon_range: list | None, conf: dict | None) -> tuple[list | None, bool | None]:
    """The range the long runs leave, and whether both edges held without moving (None: not
    confirmed yet). An edge with nothing beyond it (the scan's end or the declared limit) keeps
    the horizon rule's end."""
    if not horizon_range or conf is None:
        return None, None
    out = regress.confirmed_range(conf, horizon_range)  # the one reading of the confirmations
    if out is None:
        return None, False
    held = all(abs(e["confirmed"] - e["edge"][0]) < 1e-9 and bool(e.get("outside") and e["outside"][1] is False)
               for e in conf.get("edges") or [] if e["edge"][1] is not None)
    return out, held


def confirmation_rows(res: Path, kind: str, names: list[str],
                      transform: Callable[[float], float] = lambda v: v) -> list[dict]:
    """One row per sweep: the horizon rule's range containing the reference, how each end of the
    scan was passed, the long runs at each edge, and the confirmed range (in `transform`'s units)."""
    rows = []

    def t(v: float | None) -> float | None:
        return None if v is None else transform(v)

    for n in names:
        sw = _load(res / "sweeps" / kind / f"{n}.json")
        conf = _load(res / "sweeps" / kind / f"{n}.confirm.json")
        if sw is None:
            continue
        iv = sw.get("containing_reference")
        rng, held = confirmed_range(iv, conf)
        edges: dict[str, dict] = {}
        for e in (conf or {}).get("edges") or []:
            edges[e["side"]] = {"edge": [t(v) for v in e["edge"]] if e.get("edge") else None,
                                "inside": [[t(v), s] for v, s in e.get("inside") or []],
                                "outside": [t(e["outside"][0]), e["outside"][1]] if e.get("outside") else None,
                                "confirmed": t(e.get("confirmed")), "why": e.get("why")}
        ends = {}
        for side, en in (sw.get("ends") or {}).items():
            ends[side] = {"reached": en.get("reached"), "scan_end": t(en.get("scan_end")), "limit": t(en.get("limit")),
                          "extended": en.get("extended"), "to": t(en.get("to"))}
        lo_hi = sorted([transform(v) for v in rng]) if rng else None  # a range's ends are numbers
        hz = sorted([transform(v) for v in iv]) if iv else None
        outside_survived = any(e["outside"] and e["outside"][1] for e in edges.values())
        rows.append({"kind": kind, "name": n, "horizon_range": hz, "moved": bool(lo_hi and hz and lo_hi != hz),
                     "outside_survived": outside_survived,
                     "range": lo_hi, "held": held, "edges": edges, "ends": ends,
                     "runs": len(sw.get("points") or []), "search_runs": (sw.get("searched") or {}).get("runs"),
                     "long_runs": len((conf or {}).get("runs") or [])})
    return rows


# ---- the push-phase map --------------------------------------------------------------------
def push_duration(res: Path, cfg: dict) -> float | None:
    """How long the map's pushes lasted, from a push run's summary (its change's fired to
    finished, rounded to the ms), None when no push run has one."""
    for f in sorted((res / "runs" / cfg["pushmap"]["scenario"]).glob("*/summary.json")):
        ch = ((_load(f) or {}).get("changes") or [{}])[0]
        if isinstance(ch.get("fired"), (int, float)) and isinstance(ch.get("finished"), (int, float)):
            return round(ch["finished"] - ch["fired"], 3)
    return None


def pushmap_figure(pm: dict, path: Path, duration: float | None) -> Path:
    """Survived (filled) or not (cross) against the phase of the stride and the magnitude, one
    panel per direction, with the first fatal magnitude at each phase and the thesis's 200 N."""
    ph = pm["phases"]
    k = ph["phases"]
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.2), sharey=True)
    for ax, d in zip(axes, ("forward", "backward")):
        firsts = []
        for n, line in sorted(pm["lines"].items()):
            if not n.startswith(d):
                continue
            i = int(n.rsplit("-", 1)[1])
            x = 100.0 * i / k
            pts = [(0.0, True)] + [tuple(p) for p in line["points"]]
            ax.scatter([x for m, s in pts if s], [m for m, s in pts if s], s=14, color="C2",
                       label="survived" if i == 0 else None)
            ax.scatter([x for m, s in pts if not s], [m for m, s in pts if not s], s=18, marker="x", color="C3",
                       label="not stable" if i == 0 else None)
            firsts.append((x, line["first_fatal"]))
        fx = [x for x, f in firsts if f is not None]
        ax.plot(fx, [f for _, f in firsts if f is not None], "-", color="C3", lw=0.8, alpha=0.6,
                label="smallest fatal found")
        v = pm["directions"][d]["verdict_force"]
        ax.axhline(v, color="0.3", ls="--", lw=0.8, label=f"verdict force {v:g} N (thesis 4.4.1: 200 N)")
        ax.set_xlim(-100.0 / k, 100.0)
        ax.set_ylim(-20, max(m for line in pm["lines"].values() for m, _ in line["points"]) * 1.08)
        ax.set_xlabel("push start (% of the stride from right heel strike)")
        ax.set_title(f"{d} push{f', {duration:g} s' if duration else ''} at the HAT")
    axes[0].set_ylabel("force (N)")
    fig.legend(*axes[0].get_legend_handles_labels(), loc="lower center", ncol=4, fontsize=7, frameon=False)
    fig.suptitle(f"Pushes at {k} phases of a stride from t = {ph['strike']:.2f} s (stride {ph['period']:.3f} s)",
                 fontsize=9)
    return F.save(fig, path, rect=(0, 0.07, 1, 1))


def pushmap_context(res: Path, cfg: dict, figdir: Path) -> tuple[dict | None, Path | None, list[dict]]:
    pm = _load(res / "sweeps" / "pushmap" / "map.json")
    if not pm or not (pm.get("phases") or {}).get("times"):
        return ({"why": (pm or {}).get("phases", {}).get("why", "not run")} if pm else None), None, []
    dur = push_duration(res, cfg)
    fig = pushmap_figure(pm, figdir / "pushmap.png", dur)
    dirs = pm["directions"]
    checks = []
    v = cfg["pushmap"]["verdict"]
    meas = "; ".join(f"{d}: survived at {dirs[d]['verdict_survived']} of {dirs[d]['verdict_phases']} phases" for d in dirs)
    checks.append({"claim": f"A {v:g} N push{f' for {dur:g} s' if dur else ''} at the HAT, forward and backward, is "
                            "survived, at every phase of the stride", "section": "4.4.1", "measure": meas,
                   "verdict": all(dirs[d]["verdict_survived"] == dirs[d]["verdict_phases"] for d in dirs)})
    return {"directions": dirs, "phases": pm["phases"], "fine": cfg["pushmap"]["fine"], "step": cfg["pushmap"]["step"],
            "max": cfg["pushmap"]["max"], "duration": dur}, fig, checks


# ---- the Floquet multipliers ----------------------------------------------------------------
def floquet_context(res: Path, cfg: dict) -> dict | None:
    """The estimates at each perturbation, and the margin only when they agree (config floquet.agree)."""
    fc = cfg.get("floquet") or {}
    ests = []
    for e in fc.get("eps") or []:
        f = _load(res / "floquet" / f"eps={e:g}" / "floquet.json")
        if f is None:
            continue
        m = f.get("multipliers") or []
        ests.append({"eps": e, "max_abs": f.get("max_abs_multiplier"), "converged": (f.get("section") or {}).get("converged"),
                     "top": [[round(x["re"], 3), round(x["im"], 3), round(x["abs"], 3)] for x in m[:4]],
                     "strides": f.get("strides_simulated"), "n": len(m), "section_time": (f.get("section") or {}).get("time")})
    if not ests:
        return None
    vals = [x["max_abs"] for x in ests if isinstance(x["max_abs"], (int, float))]
    spread = (max(vals) - min(vals)) / max(vals) if len(vals) >= 2 and max(vals) > 0 else None
    reliable = (len(vals) >= 2 and spread is not None and spread <= fc["agree"]
                and all(x["converged"] for x in ests))
    margin = max(vals) if reliable else None
    return {"estimates": ests, "spread": spread, "agree": fc["agree"], "reliable": reliable, "margin": margin,
            "stable": (margin < 1) if margin is not None else None}


def decay_rate(distances: list[float], floor: float, least: int = 3) -> float | None:
    """The factor by which the return-map distance shrinks per stride after a perturbation: the
    least-squares slope of log(distance) over the strides from the largest of the first three
    while the distance stays above twice `floor` (the unperturbed gait's own scatter); None with
    fewer than `least` such strides. On a return map x -> A x it is the largest |eigenvalue| that
    the perturbation excites."""
    d = [x for x in distances if isinstance(x, (int, float)) and math.isfinite(x) and x > 0]
    if not d:
        return None
    k0 = max(range(min(3, len(d))), key=lambda i: d[i])
    run = []
    for x in d[k0:]:
        if x <= 2 * floor:
            break
        run.append(math.log(x))
    if len(run) < least:
        return None
    n = len(run)
    mk, my = (n - 1) / 2, sum(run) / n
    slope = sum((k - mk) * (y - my) for k, y in enumerate(run)) / sum((k - mk) ** 2 for k in range(n))
    return math.exp(slope)


def push_decay(res: Path, cfg: dict) -> dict | None:
    """The contraction per stride after every survived push of the map (decay_rate), against
    the floor of the unpushed walk's distances after it converged: the runs' own measure of the
    limit cycle's attraction, beside the Floquet estimate."""
    pm = cfg.get("pushmap")
    if not pm:
        return None
    base = _load(res / pushmap.base_run(cfg) / "summary.json")
    if not base or not base.get("converged_at"):
        return None
    rm = base.get("return_map") or {}
    after = [d for t, d in zip(rm.get("times") or [], rm.get("distances") or []) if t is not None and t >= base["converged_at"]]
    if not after:
        return None
    floor = sorted(after)[len(after) // 2]
    rates = []
    for f in sorted((res / "runs" / pm["scenario"]).glob("*/summary.json")):
        k = naming.decode(f.parent.name)
        s = _load(f)
        if not s or s.get("stable") is not True or "at" not in k:
            continue
        t_end = float(k["at"]) + 0.1
        srm = s.get("return_map") or {}
        ds = [d for t, d in zip(srm.get("times") or [], srm.get("distances") or []) if t is not None and t > t_end]
        r = decay_rate(ds, floor)
        if r is not None:
            rates.append(r)
    if not rates:
        return {"floor": floor, "pushes": 0, "median": None}
    rates.sort()
    return {"floor": floor, "pushes": len(rates), "median": rates[len(rates) // 2], "low": rates[len(rates) // 10],
            "high": rates[(9 * len(rates)) // 10]}


def section(res: Path, cfg: dict, figdir: Path) -> tuple[dict, dict, list[dict], dict[str, Path]]:
    """(context, numbers, checks, figures) of the stability block."""
    st = cfg["stable"]
    rows = confirmation_rows(res, "robustness", list(cfg["robustness"]["groups"]))
    rows += confirmation_rows(res, "slopes", list(cfg["slopes"]["sweeps"]), lambda v: abs(math.degrees(v)))
    rows += confirmation_rows(res, "gravity", list(cfg["gravity"]["sweeps"]))
    push, fig, checks = pushmap_context(res, cfg, figdir)
    flq = floquet_context(res, cfg)
    if flq is not None:
        flq["decay"] = push_decay(res, cfg)
    ctx = {"stable_rule": {"rule": st["rule"], "horizon": st["horizon"], "confirm": st["confirm"],
                           "confirm_steps": st["confirm_steps"], "stop_early": st["stop_early"]},
           "confirm_rows": rows, "pushmap": push, "floquet": flq}
    numbers = {"stable_rule": ctx["stable_rule"],
               "confirmed_ranges": {f"{r['kind']}.{r['name']}": {"horizon": r["horizon_range"], "confirmed": r["range"],
                                                                 "held": r["held"]} for r in rows},
               "pushmap": {d: {k: v[k] for k in ("smallest_fatal", "at_phases", "verdict_survived", "verdict_phases")}
                           for d, v in (push or {}).get("directions", {}).items()},
               "floquet": {k: flq[k] for k in ("spread", "reliable", "margin", "decay")} | {
                   "estimates": {f"{x['eps']:g}": x["max_abs"] for x in flq["estimates"]}} if flq else None}
    return ctx, numbers, checks, ({"pushmap": fig} if fig else {})
