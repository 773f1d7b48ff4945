"""The report's comparison of the two realisations of the joints (pipeline/taga/joints.py).

Ours (the defaults: ball joints with a projection onto the sagittal plane, merged feet) beside
the thesis's (ODE hinges, a plane-2d joint, ODE fixed joints in the feet): the steady walk's
speed, stride and global states, and every robustness group's stable range containing the
factor 1, side by side, with a sentence computed from them. Every number is read from the runs
and sweeps; `section()` returns the template context (report/templates/joints.html.j2) and the
numbers.json entry.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Callable

from pipeline.taga import joints
from pipeline.taga.client.runner import ROOT
from pipeline.taga.client.trace import RunFileError, read_events, read_params

OURS = "ball joints with a projection, merged feet"
THESIS = "ODE hinges, a plane-2d joint, ODE fixed joints"
STEADY = ("outcome", "stable", "mean_speed", "stride_period", "step_length", "states_in_order",
          "state_order_violations", "converged")


def rel(a: float | None, b: float | None) -> float | None:
    """(b - a) / a, None when either is missing or a is 0."""
    if a is None or b is None or not a or not (math.isfinite(a) and math.isfinite(b)):
        return None
    return (b - a) / a


def edges(a: list[float] | None, b: list[float] | None) -> list[float] | None:
    """b's low and high edge minus a's (factor units), None when either range is missing."""
    if not a or not b:
        return None
    return [round(b[0] - a[0], 6), round(b[1] - a[1], 6)]


def order_breaks(events: list[dict], t0: float = 0.0) -> dict[tuple[str, str], int]:
    """The changes of global state after t0 that do not go to the next state (sg1 -> sg2 ->
    ... -> sg6 -> sg1), counted per (from, to)."""
    states = [e["detail"] for e in events if e["kind"] == "state" and float(e["t"]) >= t0]
    out: dict[tuple[str, str], int] = {}
    for a, b in zip(states, states[1:]):
        if a in NEXT and b != NEXT[a]:
            out[(a, b)] = out.get((a, b), 0) + 1
    return out


NEXT = {f"sg{i}": f"sg{i % 6 + 1}" for i in range(1, 7)}


def compare(steady_ours: dict | None, steady_thesis: dict | None, ours_rows: list[dict],
            thesis_rows: list[dict], breaks: dict[tuple[str, str], int] | None = None,
            at_one: dict[str, dict | None] | None = None) -> dict:
    """The side-by-side numbers: steady measures, and per group both ranges and the edges' shift;
    `breaks` the thesis-joint steady walk's changes of state out of order (order_breaks),
    `at_one` per group the thesis-joint sweep's run at the factor 1 (verdict()), if any."""
    so, st = steady_ours or {}, steady_thesis or {}
    steady = {"ours": {k: so.get(k) for k in STEADY}, "thesis_joints": {k: st.get(k) for k in STEADY},
              "speed_change": rel(so.get("mean_speed"), st.get("mean_speed")),
              "stride_change": rel(so.get("stride_period"), st.get("stride_period")),
              "order_breaks": dict(breaks or {})}
    by_group = {r["group"]: r for r in thesis_rows}
    groups = []
    for r in ours_rows:
        t = by_group.get(r["group"])
        if t is None:
            continue
        groups.append({"group": r["group"], "what": r.get("what", r["group"]), "section": r.get("section", ""),
                       "ours": r.get("ours"), "thesis_joints": t.get("ours"),
                       "ours_scan_end": bool(r.get("at_scan_end")), "thesis_scan_end": bool(t.get("at_scan_end")),
                       "ours_intervals": r.get("intervals") or [], "thesis_intervals": t.get("intervals") or [],
                       "shift": edges(r.get("ours"), t.get("ours")),
                       "thesis_at_one": (at_one or {}).get(r["group"])})
    steady["duration"] = st.get("simulated_time")
    return {"steady": steady, "groups": groups, "summary": summary(steady, groups)}


CLOSE = 0.02  # edges this close (two fine steps of the factor) are said to be "within" rather than listed


def summary(steady: dict, groups: list[dict]) -> str:
    """One or two sentences saying what the comparison shows, from its numbers only."""
    out = []
    sp, so, st = steady["speed_change"], steady["ours"], steady["thesis_joints"]
    if sp is not None:
        stride = steady["stride_change"]
        same_stride = f", at a stride period {abs(stride) * 100:.1f} % {'longer' if stride > 0 else 'shorter'}" \
            if stride is not None else ""
        out.append(f"With the thesis's joints the same walker walks {abs(sp) * 100:.1f} % "
                   f"{'faster' if sp > 0 else 'slower'} ({st['mean_speed']:.3f} against {so['mean_speed']:.3f} m/s)"
                   f"{same_stride}.")
        if st.get("states_in_order") is False and so.get("states_in_order") is not False:
            breaks = ", ".join(f"{x} to {y} {times(n)}" for (x, y), n in sorted((steady.get("order_breaks") or {}).items()))
            out.append(f"Its global states leave their order {times(st.get('state_order_violations'))} "
                       f"(ours {so.get('state_order_violations')}){': ' + breaks if breaks else ''}.")
    elif steady["ours"]["outcome"] or steady["thesis_joints"]["outcome"]:
        out.append(f"The steady walk: ours {so.get('outcome') or 'not run'}, with the thesis's joints "
                   f"{st.get('outcome') or 'not run'}.")
    if groups:
        both = [g for g in groups if g["shift"] is not None]
        same = [g for g in both if g["shift"] == [0, 0]]
        lost = [name(g) for g in groups if g["ours"] and not g["thesis_joints"]]
        gained = [name(g) for g in groups if g["thesis_joints"] and not g["ours"]]
        neither = [name(g) for g in groups if not g["ours"] and not g["thesis_joints"]]
        parts = []
        if both:
            text = f"{len(same)} of the {len(both)} robustness groups with a stable range in both " \
                   f"{'has' if len(same) == 1 else 'have'} the same range"
            moved = [g for g in both if g not in same]
            close = [g for g in moved if max(abs(g["shift"][0]), abs(g["shift"][1])) <= CLOSE + 1e-9]
            far = [g for g in moved if g not in close]
            if close:
                text += (f", {len(close)} {'has both its edges' if len(close) == 1 else 'have both edges'} within "
                         f"{CLOSE * 100:.0f} points of the factor ({', '.join(name(g) for g in close)})")
            if far:
                text += "; the edges move, low / high, for " + ", ".join(
                    f"{name(g)} by {g['shift'][0] * 100:+.0f} / {g['shift'][1] * 100:+.0f} points "
                    f"({fmt_range(g['ours'])} with ours, {fmt_range(g['thesis_joints'])} with the thesis's)" for g in far)
            parts.append(text)
        if lost:
            which = f"any of the {len(lost)} groups" if len(lost) == len(groups) else f"{len(lost)} groups ({', '.join(lost)})"
            text = f"with the thesis's joints no stable range contains the factor 1 in {which}"
            disorder = [g for g in groups if g["ours"] and not g["thesis_joints"] and g.get("thesis_at_one")
                        and g["thesis_at_one"].get("outcome") == "walking" and g["thesis_at_one"].get("states_in_order") is False]
            if disorder:
                text += (f": at 1 itself it walks on to the end of the run in {len(disorder)} of them, but with its global"
                         " states out of order over the last strides, which the stable rule does not allow")
            elsewhere = [f"{name(g)} {' and '.join(fmt_range(iv) for iv in g['thesis_intervals'])}" for g in groups
                         if g["ours"] and not g["thesis_joints"] and g["thesis_intervals"]]
            if elsewhere:
                text += f"; its stable intervals: {'; '.join(elsewhere)}"
            parts.append(text)
        if gained:
            parts.append(f"only with the thesis's joints does a stable range contain the factor 1 for {', '.join(gained)}")
        if neither:
            parts.append(f"neither realisation has a stable range containing the factor 1 for {', '.join(neither)}")
        text = "; ".join(parts)
        out.append(text[0].upper() + text[1:] + ".")
    return " ".join(out)


def name(g: dict) -> str:
    """A group's short name (its config key, e.g. time constants)."""
    return g["group"].replace("_", " ")


def times(n) -> str:
    return "once" if n == 1 else f"{n} times"


def fmt_range(iv: list[float] | None) -> str:
    return f"{iv[0]:.2f}-{iv[1]:.2f}" if iv else "none"


def verdict(summary: dict | None) -> dict | None:
    """What decided a run's verdict: outcome, stable, global states in order, flight."""
    if not summary:
        return None
    return {k: summary.get(k) for k in ("outcome", "stable", "states_in_order", "state_order_violations", "flight_time")}


def at_reference(R, points: list[dict] | None, reference: float) -> dict | None:
    """verdict() of a sweep's run at the reference value, None when it has none."""
    for p in points or []:
        if abs(p["value"] - reference) < 1e-9:
            run = Path(p["run"]) if Path(p["run"]).is_absolute() else ROOT / p["run"]
            return verdict(R.summary(run / "summary.json"))
    return None


def section(R, cfg: dict, rows_of: Callable[[list[str], str], tuple[list[dict], dict]]) -> dict:
    """The report's joints comparison: `rows_of(groups, kind)` gives the robustness rows and
    points of a sweep kind (report/build.py robustness()). {} context entries when the config has none."""
    groups = joints.groups(cfg)
    if not joints.settings(cfg):
        return {"context": {"joints": None}, "numbers": {"joints": None}}
    thesis_key, ours_key = joints.steady_key(cfg, True), joints.steady_key(cfg, False)
    thesis = R.run("steady", thesis_key) if joints.steady_runs(cfg) else None
    ev = R.dir("steady", thesis_key) / "events.csv"
    breaks = order_breaks(read_events(R.dir("steady", thesis_key)), settle_time(R, thesis_key)) \
        if thesis and ev.exists() else {}
    theirs, points = rows_of(groups, joints.KIND)
    ref = float(cfg["robustness"]["reference"])
    at_one = {g: at_reference(R, points.get(g), ref) for g in groups}
    cmp_ = compare(R.run("steady", ours_key) if thesis else None, thesis, rows_of(groups, "robustness")[0], theirs, breaks, at_one)
    cmp_["steady"]["order_breaks"] = [[a, b, n] for (a, b), n in sorted(breaks.items())]  # JSON: no tuple keys
    cmp_["realisations"] = {"ours": OURS, "thesis_joints": THESIS}
    # the coarse grids of the two scans (the thesis joints' may be coarser, config joints.coarse)
    cmp_["grids"] = {"ours": dict(cfg["robustness"]["coarse"]), "thesis_joints": joints.coarse(cfg),
                     "fine": float(cfg["robustness"]["fine"])}
    cmp_["steady"]["runs"] = {"ours": f"runs/steady/{ours_key}", "thesis_joints": f"runs/steady/{thesis_key}"}
    return {"context": {"joints": cmp_}, "numbers": {"joints": cmp_}}


def settle_time(R, key: str) -> float:
    """outcome.measure.settle_time of a steady run (the start-up, whose states are not counted)."""
    try:
        p = read_params(R.dir("steady", key))
    except RunFileError:
        return 0.0
    return float(((p.get("outcome") or {}).get("measure") or {}).get("settle_time") or 0.0)
