"""Build the report (HTML and PDF from the same content) from the pipeline's results.

    .venv/bin/python -m report.build --results results [--model params/models/taga1995-human-card.yaml] [--quick]
        [--parts DIR | --part NAME --out DIR/NAME.json]

The pipeline builds each section whose figures are costly as its own job (--part, as soon as
its runs are done), and the last job merges those parts (--parts) with the other sections;
without --parts every section is built here (pipeline/taga/reportplan.py).

Every number in a table is read from the runs (summary.json, sweeps/*.json); the thesis's and
Taga's values come from report/reference.yaml and, for the robustness groups, params/groups.yaml
(copied, with their citation). The numbers of
every table are also written to <results>/report/numbers.json.
"""
from __future__ import annotations

import argparse
import atexit
import json
import math
import shutil
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import jinja2
import jinja2.meta
import numpy as np
import weasyprint
import yaml

from pipeline.taga import pconfig, reportplan
from pipeline.taga.analysis import sourcekinds
from pipeline.taga.client import atomic, naming, safejson
from pipeline.taga.client.runner import ROOT
from pipeline.taga.client.trace import RunFileError, read_events, read_params, read_trace, survived
from pipeline.taga.run import provenance, validate
from report import (
    adaptability as AD,
    claims as C,
    figures as F,
    gaitcard as G,
    joints as J,
    player as P,
    scorecard as SC,
    stability as ST,
    walkerdiff as WD,
)
from report.stick import stride_plot, strip_plot

HERE = Path(__file__).resolve().parent


# A JSON file of the results, None when there is none; a damaged one stops the report, named.
load = validate.load_json


def pct(f: float | None) -> str:
    if f is None or not math.isfinite(f):
        return "-"
    return f"{(f - 1) * 100:+.0f}%"


def num(x, fmt: str = "{:.3f}") -> str:
    if x is None or isinstance(x, jinja2.Undefined) or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    if isinstance(x, bool):
        return "yes" if x else "no"
    out = fmt.format(x)
    # no "-0.00": a value that rounds to zero is printed as zero (as +0.0 when a sign is asked)
    return fmt.format(0.0) if isinstance(x, float) and out == fmt.format(-0.0) else out


class Results:
    def __init__(self, res: Path, checker: validate.Checker | None = None):
        self.res = res
        self.check = checker
        self.runs: dict[Path, dict] = {}

    def summary(self, path: Path) -> dict | None:
        """A run's summary, checked (pipeline/taga/run/validate.py); None when the run is absent."""
        if not path.exists():
            return None
        if path not in self.runs:
            self.runs[path] = self.check.summary(path) if self.check else validate.read(path)
        return self.runs[path]

    def run(self, scenario: str, key: str = "default") -> dict | None:
        return self.summary(self.dir(scenario, key) / "summary.json")

    def dir(self, scenario: str, key: str = "default") -> Path:
        return self.res / "runs" / scenario / key

    def trace(self, scenario: str, key: str = "default"):
        d = self.dir(scenario, key)
        return read_trace(d) if (d / "trace.csv").exists() else None

    def sweep(self, kind: str, name: str) -> dict | None:
        return load(self.res / "sweeps" / kind / f"{name}.json")


def touchdowns(run_dir: Path) -> list[float]:
    return [float(e["t"]) for e in read_events(run_dir) if e["kind"] == "touchdown" and e["detail"] == "right"]


def resolved(R: "Results", scenario: str, key: str = "default") -> dict:
    """The resolved parameters a run was made with."""
    try:
        return read_params(R.dir(scenario, key))
    except RunFileError:
        return {}


def describe_change(R: "Results", scenario: str, key: str = "default") -> str:
    """The first scheduled change of a run, in words, from its resolved parameters."""
    sch = (resolved(R, scenario, key).get("schedule") or [{}])[0]
    at = sch.get("at") or {}
    when = f"at x = {at['x']:g} m" if "x" in at else f"at t = {at.get('time', 0):g} s"
    act = sch.get("action")
    if act == "force":
        fx = (sch.get("force") or [0, 0])[0]
        return (f"{abs(fx):g} N {'forward' if fx >= 0 else 'backward'} at the {sch.get('segment')} for "
                f"{sch.get('duration', 0):g} s {when}")
    if act == "add_mass":
        return f"+{sch.get('mass', 0):g} kg on the {sch.get('segment')} {when}"
    if act in ("slope", "gravity"):
        ramp = f" over {sch['ramp']:g} s" if sch.get("ramp") else " (sudden)"
        v = sch.get("value")
        to = "" if v is None else f" to {math.degrees(v):.1f} degrees" if act == "slope" else f" to {v:g} m/s^2"
        return f"{act} changed{to} {when}{ramp}"
    return scenario


def fired(summary: dict) -> tuple[float, float] | None:
    for c in summary.get("changes") or []:
        if c.get("fired") is not None:
            return c["fired"], c.get("finished") or c["fired"]
    return None


# ---- helpers of the sections ----------------------------------------------------------------
def sweep_range(R: "Results", kind: str, name: str) -> tuple[dict | None, list | None, list | None]:
    """A sweep, the horizon rule's stable range containing the reference, and the range its 60 s
    confirmations leave (report/stability.py; the horizon rule's while none is recorded)."""
    sw = R.sweep(kind, name)
    iv = (sw or {}).get("containing_reference")
    conf = load(R.res / "sweeps" / kind / f"{name}.confirm.json")
    return sw, iv, ST.confirmed_range(iv, conf)[0] if conf is not None else iv


def robustness(R: Results, ref: dict, cfg_groups: list[str], kind: str = "robustness") -> tuple[list[dict], dict]:
    rows, points = [], {}
    for g in cfg_groups:
        sw, horizon, ours = sweep_range(R, kind, g)
        r = ref["robustness"].get(g, {})
        row = {"group": g, "section": r.get("section", ""), "what": r.get("what", g)}
        if sw is None:
            row.update(ours=None, intervals=[], thesis=r.get("thesis"), taga=r.get("taga"), taga1=r.get("taga1"),
                       crashed=[])
        else:
            vals = [p["value"] for p in sw["points"]]
            row["at_scan_end"] = bool(horizon and vals and (horizon[0] <= min(vals) or horizon[1] >= max(vals)))
            if (R.res / "sweeps" / kind / f"{g}.confirm.json").is_file():  # confirmed at its edges (report/stability.py)
                row["ours_horizon"] = horizon
            row.update(ours=ours, intervals=sw.get("intervals") or [], thesis=r.get("thesis"), taga=r.get("taga"),
                       taga1=r.get("taga1"), crashed=sw.get("crashed") or [])
            points[g] = sw["points"]
        for who in ("thesis", "taga", "taga1"):
            if row["ours"] and row[who]:
                row[f"d_{who}"] = [round((row["ours"][0] - row[who][0]) * 100), round((row["ours"][1] - row[who][1]) * 100)]
            else:
                row[f"d_{who}"] = None
        rows.append(row)
    return rows, points


def limits(R: Results, kind: str, names: list[str], transform) -> list[dict]:
    """The stable interval containing the unchanged value, and the limit on the swept side
    (the upper end for an increase or an upslope, the lower for a decrease or a downslope)."""
    rows: list[dict] = []
    for n in names:
        sw, _, iv = sweep_range(R, kind, n)  # the range the long runs at its edges confirmed
        if sw is None:
            rows.append({"name": n, "interval": None, "limit": None, "points": 0, "all": [], "crashed": []})
            continue
        up = any(w in n for w in ("up", "increase"))
        lim = transform(iv[1] if up else iv[0]) if iv else None
        rows.append({"name": n, "interval": [transform(v) for v in iv] if iv else None, "limit": lim,
                     "points": len(sw["points"]), "all": [[transform(x), transform(y)] for x, y in sw.get("intervals") or []],
                     "crashed": sw.get("crashed") or []})
    return rows


def point_run(R: Results, p: dict) -> dict | None:
    """A sweep point's summary, from its run folder's scenario and key under this results folder."""
    run = Path(p["run"]) if p.get("run") else None
    return R.run(run.parent.name, run.name) if run else None


def fall_time(s: dict | None) -> float | None:
    """When a run fell (summary.json fall.time), None when it did not."""
    fall = (s or {}).get("fall")
    return fall.get("time") if isinstance(fall, dict) else None


def slope_speeds(R: Results) -> dict[str, list[tuple[float, float]]]:
    """The mean speed (m/s, its last measured strides) of every stable run of the sudden slope
    sweeps, against the slope in degrees: {"up": [...], "down": [...]}, for the scorecard."""
    out: dict[str, list[tuple[float, float]]] = {}
    for way in ("up", "down"):
        sw = R.sweep("slopes", f"sudden-{way}")
        pts = []
        for p in (sw or {}).get("points") or []:
            s = point_run(R, p) if p.get("stable") else None
            if s and s.get("mean_speed") is not None:
                pts.append((math.degrees(p["value"]), s["mean_speed"]))
        out[way] = sorted(pts)
    return out


def robustness_edges(R: Results, groups: list[str]) -> dict[str, list[dict]]:
    """Per robustness group, the nearest failing point beyond each end of its range: its factor,
    outcome and the seconds from the change to its fall (the scorecard's word on how it fails)."""
    out: dict[str, list[dict]] = {}
    for g in groups:
        sw, _, iv = sweep_range(R, "robustness", g)
        if not sw or not iv:
            continue
        pts = sorted(sw.get("points") or [], key=lambda p: p["value"])
        below = [p for p in pts if p["value"] < iv[0] and not p.get("stable")][-1:]
        above = [p for p in pts if p["value"] > iv[1] and not p.get("stable")][:1]
        rows = []
        for p in below + above:
            s = point_run(R, p)
            f = fired(s) if s else None
            end = fall_time(s)
            rows.append({"value": p["value"], "outcome": p.get("outcome"),
                         "after": None if end is None or not f else end - f[0]})
        out[g] = rows
    return out


def frequency(tr, col: str, t0: float) -> float | None:
    """Dominant frequency (Hz) of a trace column after t0, from its spectrum."""
    sel = tr.t >= t0
    x = tr[col][sel]
    if len(x) < 64:
        return None
    x = x - x.mean()
    dt_ = float(tr.t[1] - tr.t[0])
    spec = np.abs(np.fft.rfft(x * np.hanning(len(x))))
    freqs = np.fft.rfftfreq(len(x), dt_)
    spec[0] = 0
    return float(freqs[int(np.argmax(spec))])


# ---- the sections of the report -----------------------------------------------------------
# Each section function reads what it needs from the runs and returns a Part: its share of the
# template's context, of numbers.json and of the claims checked (section 8). build() merges the
# parts in the order of the report, which is also the order of numbers.json.
class Figures:
    """The report's figures, drawn into <report>/figures, each named for the template by a key."""

    def __init__(self, out: Path):
        self.out = out
        self.dir = out / "figures"
        self.dir.mkdir(parents=True, exist_ok=True)
        self.paths: dict[str, str] = {}

    def add(self, key: str, path: Path) -> None:
        self.paths[key] = str(path.relative_to(self.out))


@dataclass
class Part:
    """One section's share of the report: template context, numbers.json entries, claims checked."""
    context: dict = field(default_factory=dict)
    numbers: dict = field(default_factory=dict)
    checks: list[dict] = field(default_factory=list)


STEADY_NUMBERS = ("outcome", "mean_speed", "stride_period", "step_length", "cycles", "phi_amplitude", "phi_mean",
                  "dphi_mean", "dphi_amplitude", "states_in_order", "state_order_violations",
                  "params_hash", "distance", "tilt_mean")  # no timing: a run's wall time on a shared machine is no cost


def stick_every(ref: dict) -> float:
    """The thesis's interval between stick figures (s)."""
    return ref["steady"]["stick_every_s"]["thesis"]


def steady_measure(R: Results) -> dict:
    """outcome.measure of the steady run (settle and hold times)."""
    return (resolved(R, "steady").get("outcome") or {}).get("measure") or {}


def steady_figures(R: Results, st_tr, figs: Figures, every: float) -> list[float] | None:
    """Figs. 4.1-4.7 from the steady run's trace; the last stride drawn, None when there is none."""
    d = figs.dir
    figs.add("global_steady", F.global_angle(st_tr, d / "fig4_3_global.png",
                                             "Global angle, its velocity and the global states (Fig. 4.3)"))
    tds = [t for t in touchdowns(R.dir("steady")) if t <= st_tr.t[-1]]
    cyc = F.last_cycle(st_tr, tds)
    if cyc:  # Figs. 4.1-4.2, readable: the last stride large, and its last two strides every `every` s
        figs.add("stride_steady", stride_plot(st_tr, cyc, d / "fig4_1_stride_steady.png",
                                              f"Steady walking: the last stride ({cyc[0]:.2f} to {cyc[1]:.2f} s) "
                                              f"at ten equal fractions from right heel strike (Fig. 4.1)"))
        s0 = tds[-3] if len(tds) >= 3 else cyc[0]
        figs.add("stick_steady", strip_plot(st_tr, s0, cyc[1], every, d / "fig4_2_stick_steady.png",
                                            f"Steady walking, the last {2 if len(tds) >= 3 else 1} strides: a walker "
                                            f"every {every:g} s, the thesis's spacing (Fig. 4.2)"))
        mus = [(f"Tm_{m}", m) for m in st_tr.prefixed("Tm_")]
        figs.add("torques_rhythmic", F.cycle_panels(st_tr, cyc, mus, d / "fig4_4a_rhythmic.png",
                                                    "Rhythmic force controller, per muscle (Fig. 4.4 left)", "N m", ncols=5))
        joints = list(st_tr.prefixed("Ti_"))
        figs.add("torques_impedance", F.cycle_panels(st_tr, cyc, [(f"Ti_{j}", j) for j in joints], d / "fig4_4b_impedance.png",
                                                     "Impedance controller, per joint (Fig. 4.4 right)", "N m"))
        figs.add("torques_joints", F.cycle_panels(st_tr, cyc, [(f"T_{j}", j) for j in joints], d / "fig4_5_joints.png",
                                                  "Torques at the joints (Fig. 4.5)", "N m"))
        segs = list(st_tr.segments())
        figs.add("angles", F.cycle_panels(st_tr, cyc, [(f"{s}_th", s) for s in segs], d / "fig4_6_angles.png",
                                          "Segment angles, pi/2 drawn (Fig. 4.6)", "rad", ncols=5, hline=math.pi / 2))
    figs.add("neurons", F.neurons(st_tr, d / "fig4_7_neurons.png", "Neuron outputs (Fig. 4.7)"))
    return list(cyc) if cyc else None


def steady_claims(st_tr, t0: float, ref: dict) -> Part:
    """The qualitative claims of 4.1, measured on the steady trace after t0 (the start-up)."""
    part = Part()
    lo2, hi2 = ref["claims"]["abdomen_twice"]["ratio"]
    rise_min = ref["claims"]["phi_rises_slowly"]["rising_fraction"]
    names = st_tr.prefixed("y_")
    if "abd_f" in names and "rhip_f" in names:
        fa = frequency(st_tr, "y_abd_f", t0)
        fh = frequency(st_tr, "y_rhip_f", t0)
        ratio = fa / fh if fa and fh else None
        part.numbers["abdomen_to_hip_frequency"] = ratio
        part.checks.append({"claim": "Neurons 1-2 (abdomen) oscillate at twice the frequency of the others", "section": "4.1",
                            "measure": f"frequency ratio abdomen / hip {num(ratio, '{:.2f}')} (twice: {lo2:g} to {hi2:g})",
                            "verdict": ratio is not None and lo2 <= ratio <= hi2})
    # Phi itself (not its rate about the centre of pressure, which jumps with the COP)
    sel = st_tr.t >= t0
    dphi = np.diff(st_tr["phi"][sel])
    rising = float((dphi > 0).mean()) if len(dphi) else None
    part.numbers["phi_rising_fraction"] = rising
    part.checks.append({"claim": "The global angle rises slowly and drops fast", "section": "4.1",
                        "measure": f"Phi rises {num(rising * 100 if rising is not None else None, '{:.0f}')}% of the time "
                                   f"(slowly: more than {rise_min * 100:g}%)",
                        "verdict": rising is not None and rising > rise_min})
    return part


def steady_section(R: Results, ref: dict, figs: Figures) -> Part:
    """Section 1, steady walking (4.1, Figs. 4.1-4.7): its measures, figures and claims."""
    steady = R.run("steady")
    st_tr = R.trace("steady")
    measure = steady_measure(R)
    every = stick_every(ref)
    nums = {k: (steady or {}).get(k) for k in STEADY_NUMBERS}
    corr = resolved(R, "steady").get("corrections") or {}
    startup = {"forces": len(corr.get("forces") or []), "hold": bool((corr.get("stance_hold") or {}).get("enabled"))}
    part = Part(context={"steady_summary": steady or {}, "stick_every": every, "steady_startup": startup},
                numbers={"steady": nums})
    if st_tr is not None and steady:
        cyc = steady_figures(R, st_tr, figs, every)
        if cyc:
            nums["cycle"] = cyc
        claims = steady_claims(st_tr, measure.get("settle_time", 0.0), ref)  # after the start-up, as the outcome's measures
        nums.update(claims.numbers)
        part.checks += claims.checks
    return part


def feedback_speed(R: Results, fb_points: list[dict] | None, figs: Figures, ref: dict | None = None) -> Part:
    """Fig. 4.21's claim: the mean speed after the change against F, within the stable range
    containing 1 (the confirmed one, as the robustness table's), judged by a trend test over
    every stable point (report/claims.py)."""
    part = Part()
    fb_iv = sweep_range(R, "robustness", "feedback")[2]
    if not fb_points or not fb_iv:
        return part
    pts = []
    for p in fb_points:
        if not fb_iv[0] - 1e-9 <= p["value"] <= fb_iv[1] + 1e-9:
            continue
        s = point_run(R, p)
        ch = (s or {}).get("changes") or [{}]
        after = (ch[0].get("after") or {}).get("mean_speed")
        if p["stable"] and after is not None:
            pts.append({"value": p["value"], "speed": after})
    if not pts:
        return part
    sp = sorted(pts, key=lambda x: x["value"])
    rule = ((ref or {}).get("claims") or {}).get("speed_rises_with_F") or {"min_rho": 0.7, "min_points": 5}
    _, tr = C.rises([p["value"] for p in sp], [p["speed"] for p in sp], rule["min_rho"], rule["min_points"])
    sh = SC.shape([p["value"] for p in sp], [p["speed"] for p in sp])
    verdict = SC.rises_to_peak(sh) if len(sp) >= rule["min_points"] else None
    figs.add("feedback_speed", F.speed_vs(pts, figs.dir / "fig4_21_speed_vs_F.png",
                                          "Mean speed after the change against the sensory factor F (4.7.2)", "F",
                                          note=f"speed {sh['text']}; "
                                               f"Spearman rho = {num(tr['rho'], '{:+.2f}')} over {tr['n']} stable points"
                                               + ("" if verdict is not None else f" (fewer than {rule['min_points']}: undecided)")))
    part.numbers["feedback_speed"] = sp
    part.numbers["feedback_speed_trend"] = tr
    part.numbers["feedback_speed_shape"] = sh
    part.checks.append({"claim": "Within the stable range, mean speed increases with F", "section": "4.7.2",
                        "measure": f"over all {tr['n']} stable points, speed {sh['text']} (m/s against F); Spearman rank "
                                   f"correlation rho = {num(tr['rho'], '{:+.2f}')}, least-squares slope "
                                   f"{num(tr['slope'], '{:+.3f}')} m/s per unit F (it rises: no point 1 % below "
                                   "the highest before it up to the peak, the peak 1 % above the first; what it does after is said)",
                        "verdict": verdict})
    return part


def robustness_section(R: Results, ref: dict, cfg: dict, figs: Figures) -> Part:
    """Section 2, robustness (4.7): the stable ranges of every group, and mean speed against F."""
    rows, points = robustness(R, ref, list(cfg["robustness"]["groups"]))
    if points:
        figs.add("robustness", F.stability(points, figs.dir / "fig4_7x_robustness.png",
                                           "Stable gait against the factor of each group (4.7.1-4.7.5)", "factor",
                                           {g: (r["thesis"], r["taga"]) for g in points
                                            if (r := ref["robustness"].get(g) or {}).get("thesis") and r.get("taga")}))
    fb = feedback_speed(R, points.get("feedback"), figs, ref)
    # the stable rule, the edges' long confirmations, the push-phase map, the Floquet margin (report/stability.py)
    st_ctx, st_num, st_checks, st_figs = ST.section(R.res, cfg, figs.dir)
    for k, path in st_figs.items():
        figs.add(k, path)
    return Part(context={"robustness_rows": rows, "fine_step": cfg["robustness"]["fine"], "stability": st_ctx},
                numbers={"robustness": {r["group"]: {"range": r["ours"], "intervals": r["intervals"]} for r in rows},
                         **fb.numbers, "stability": st_num},
                checks=fb.checks + st_checks)


def cvode_robustness_section(R: Results, ref: dict, cfg: dict) -> Part:
    """Section 7's robustness with CVODE: the ranges, and the verdicts at its edges with the dense solver."""
    groups = cfg["integrators"].get("robustness_groups") or []
    rows, _ = robustness(R, ref, groups, "robustness-cvode")
    solver = cfg["integrators"].get("robustness_solver", "dense")
    dense = []  # the sweep's verdicts at its edges, again with the dense solver
    for g in groups:
        d = R.sweep("robustness-cvode", f"{g}.dense")
        if d:
            dense.append({"group": g, "what": next((r["what"] for r in rows if r["group"] == g), g),
                          "points": d["points"], "agree": d["agree"], "compared": d["compared"]})
    grids = {"euler": pconfig.robustness_grid(cfg, "robustness"), "cvode": pconfig.robustness_grid(cfg, "robustness-cvode")}
    return Part(context={"cvode_robustness_rows": rows, "cvode_dense_checks": dense, "cvode_sweep_solver": solver,
                         "cvode_grids": grids, "cvode_rtol": cfg["integrators"].get("robustness_rtol")},
                numbers={"robustness_cvode": {r["group"]: {"range": r["ours"], "intervals": r["intervals"]} for r in rows},
                         "robustness_cvode_solvers": {"sweep_solver": solver, "checks": dense}})


def slopes_gravity_section(R: Results, cfg: dict, figs: Figures) -> Part:
    """Section 3, slopes (4.2) and gravity (4.3): the limits of each sweep and their figures."""
    slope_rows = limits(R, "slopes", list(cfg["slopes"]["sweeps"]), math.degrees)
    grav_rows = limits(R, "gravity", list(cfg["gravity"]["sweeps"]), lambda v: v)
    sl_pts = {n: sw["points"] for n in cfg["slopes"]["sweeps"] if (sw := R.sweep("slopes", n))}
    if sl_pts:
        figs.add("slopes", F.stability(sl_pts, figs.dir / "fig4_9_slopes.png", "Stable gait against the slope (4.2)",
                                       "slope (degrees)", transform=math.degrees))
    gr_pts = {n: sw["points"] for n in cfg["gravity"]["sweeps"] if (sw := R.sweep("gravity", n))}
    if gr_pts:
        figs.add("gravity_sweep", F.stability(gr_pts, figs.dir / "fig4_14x_gravity.png",
                                              "Stable gait against the gravity reached (4.3)", "g (m/s^2)"))
    return Part(context={"slope_rows": slope_rows, "gravity_rows": grav_rows},
                numbers={"slopes_deg": {r["name"]: r["limit"] for r in slope_rows},
                         "gravity": {r["name"]: r["limit"] for r in grav_rows}})


def response_title(R: Results, scen: str, key: str) -> str:
    """The title of a traced run's response figure: the thesis's figure and the change, from the run."""
    ga_from = (resolved(R, scen, key).get("global_angle") or {}).get("per_state_from", 0)
    return {"push-forward": f"{describe_change(R, scen, key)} (Fig. 4.16)",
            "push-backward": f"{describe_change(R, scen, key)} (Fig. 4.16)",
            "added-weight": f"{describe_change(R, scen, key)} (Fig. 4.17)",
            "slope-progressive-up": f"Progressive slope: {describe_change(R, scen, key)} (Figs. 4.8-4.9)",
            "slope-sudden-up": f"Sudden slope: {describe_change(R, scen, key)} (Figs. 4.11-4.13)",
            "gravity-increase": f"Gradual increase of gravity: {describe_change(R, scen, key)} (Fig. 4.14)",
            "gravity-decrease": f"Gradual decrease of gravity: {describe_change(R, scen, key)} (Fig. 4.15)",
            "states-without-phi": "States without the global angle, eq. 4.4 (Fig. 4.18)",
            "no-global-angle": f"No global angle in states or sensory input from t = {ga_from:g} s (Fig. 4.19)"}.get(scen, scen)


def strip_window(s: dict, f: tuple[float, float] | None, end: float) -> tuple[float, float, float]:
    """The strip of a response: from 0.6 s before the change to 2.4 s after it has finished (the
    last 3 s of a run without one), a walker every 0.09 s or, over a longer change, at most 24."""
    t0, t1 = (f[0] - 0.6, f[1] + 2.4) if f else (end - 3.0, end)
    t0, t1 = max(0.0, t0), min(end, t1)
    return t0, t1, max(0.09, round((t1 - t0) / 23, 2))


def response_figures(R: Results, cfg: dict, figs: Figures, every: float) -> Part:
    """The response figures of the traced runs (sections 3 to 5): the change, Phi and dPhi/dt
    over the run, a strip of walkers around the change, and the run's animation (player.py)."""
    scenes, strips, outcomes = {}, {}, {}
    edges: dict[str, list[dict]] = {}
    todo = [(scen, scen, key, "") for scen, keys in cfg["traced"].items() for key in keys if key != "*" and scen != "steady"]
    for kind, name in pconfig.illustrated(cfg):  # a sweep's edge: the last surviving run, the first failure
        final = R.sweep(kind, name)
        runs = pconfig.illustrate_runs(cfg, kind, name, final) if final else []
        scen = cfg[kind]["sweeps"][name]["scenario"]
        edges[scen] = []
        for run, which in zip(runs, ("last", "fail")):
            key = run.split("/")[2]
            label = "the last run that survives" if which == "last" else "the first run that falls"
            todo.append((f"{scen}--{which}", scen, key, label))
            edges[scen].append({"id": f"{scen}--{which}", "label": label})
    for fid, scen, key, label in todo:
        s, tr = R.run(scen, key), R.trace(scen, key)
        if not s or tr is None:
            continue
        f = fired(s)
        extra, ylabel, scale = None, "", 1.0
        if scen.startswith("slope"):
            extra, ylabel, scale = "sched_slope", "slope (degrees)", 180 / math.pi
        elif scen.startswith("gravity"):
            extra, ylabel = "sched_gravity", "g (m/s^2)"
        head = f"{label[0].upper()}{label[1:]}: " if label else ""
        title = f"{head}{response_title(R, scen, key)}: {s.get('outcome')}"
        end = float(tr.t[-1])
        figs.add(f"resp_{fid}", F.response(tr, figs.dir / f"resp_{fid}.png", title, 0.0, end, None, f,
                                           extra if tr.has(extra or "") else None, ylabel, scale))
        t0, t1, step = strip_window(s, f, end)
        if not fid.endswith("--fail"):  # the edge's failure: its response figure and player only
            figs.add(f"strip_{fid}", strip_plot(tr, t0, t1, step, figs.dir / f"strip_{fid}.png",
                                                f"{head}{response_title(R, scen, key)}: a walker every {step:g} s "
                                                f"(times within the change in red)", mark=f))
            strips[fid] = {"from": t0, "to": t1, "every": step}
        scenes[fid] = P.scene(tr, title, f)
        outcomes[fid] = outcome_text(s, f)
        for e in edges.get(scen, []):
            if e["id"] == fid:
                e["change"] = describe_change(R, scen, key)
    return Part(context={"scenes": scenes, "strips": strips, "outcomes": outcomes, "edges": edges})


def outcome_text(s: dict, f: tuple[float, float] | None) -> str:
    """A response figure's last words: whether its run walks on or falls, and when."""
    fall = fall_time(s)
    if s.get("outcome") == "walking":
        return "This run walks to its end" + (" and is stable." if s.get("stable") else ".")
    if fall is not None:
        since = f" ({fall - f[0]:.1f} s after the change began)" if f else ""
        return (f"This run falls at t = {fall:.1f} s{since}: it lies beyond what the walker survives, and its "
                "gait after the change is not a result.")
    return f"This run ends {s.get('outcome')}."


PERTURBATIONS = ("push-forward", "push-backward", "added-weight")


def perturbation_claim(R: Results, ref: dict, r: dict) -> dict:
    """4.4's claim on one perturbation row: a push is survived; the weight lowers Phi's amplitude and mean dPhi/dt."""
    if r["scenario"].startswith("push"):
        return {"claim": f"{describe_change(R, r['scenario'])}: survived", "section": "4.4.1",
                "measure": f"outcome {r['outcome']}, stable {num(r['stable'])}", "verdict": r["stable"] is True}
    a0, a1 = r["phi_amp"]
    d0, d1 = r["dphi_mean"]
    v0, v1 = r["dphi_amp"]
    same = ref["claims"]["weight_dphi_amp_same"]["relative"]
    # undecided (n/a) when a window has no stride to measure
    ok = None if None in (a0, a1, d0, d1, v0, v1) else a1 < a0 and d1 < d0 and abs(v1 - v0) <= same * abs(v0)
    return {"claim": f"{describe_change(R, r['scenario'])}: Phi amplitude and mean dPhi/dt decrease, "
                     "dPhi/dt amplitude about the same",
            "section": "4.4.2", "measure": f"Phi amp {num(a0)} -> {num(a1)}, mean dPhi {num(d0)} -> {num(d1)}, "
                                          f"dPhi amp {num(v0)} -> {num(v1)} (the same: within {same * 100:g}%)",
            "verdict": ok}


def push_release_claim(R: Results, ref: dict, scen: str) -> dict | None:
    """4.4.1's second claim, read from the push run's trace (Fig. 4.16's Phi): the global
    angle's amplitude, once the push has let it go, above any of the strides before it."""
    s, tr = R.run(scen), R.trace(scen)
    f = fired(s) if s else None
    if tr is None or not f:
        return None
    assert s is not None  # f is None without a summary
    rule = ref["claims"].get("push_phi_amplitude_rises") or {"strides_before": 3, "strides_after": 2}
    r = C.amplitude_after_release(tr.t, tr["phi"], touchdowns(R.dir(scen)), f[0], rule["strides_before"], rule["strides_after"])
    fell = s.get("outcome") == "fell"  # a response claim is judged only on a run that survived
    return {"claim": f"{describe_change(R, scen)}: the global angle's amplitude increases when released", "section": "4.4.1",
            "measure": ("not judged: the walker fell " if fell else "") +
                       f"(largest Phi amplitude of the {rule['strides_after']} strides from the push {num(r['after'])} rad, of the "
                       f"{rule['strides_before']} before it {num(r['before'])} rad, strides from right touchdown)",
            "verdict": None if fell else r["verdict"]}


def perturbations_section(R: Results, ref: dict) -> Part:
    """Section 4, pushes and weight (4.4): the gait before and after each change."""
    rows = []
    for scen in PERTURBATIONS:
        s = R.run(scen)
        if not s:
            continue
        ch = (s.get("changes") or [{}])[0]
        b, af = ch.get("before") or {}, ch.get("after") or {}
        rows.append({"scenario": scen, "outcome": s.get("outcome"), "stable": s.get("stable"),
                     "fired": ch.get("fired"), "finished": ch.get("finished"),
                     "strides": [b.get("strides"), af.get("strides")],
                     "phi_amp": [b.get("phi_amplitude"), af.get("phi_amplitude")],
                     "dphi_mean": [b.get("dphi_mean"), af.get("dphi_mean")],
                     "dphi_amp": [b.get("dphi_amplitude"), af.get("dphi_amplitude")],
                     "speed": [b.get("mean_speed"), af.get("mean_speed")]})
    window = ((resolved(R, rows[0]["scenario"]).get("outcome") or {}).get("measure") or {}) if rows else {}
    return Part(context={"perturbation_rows": rows, "change_text": {sc: describe_change(R, sc) for sc in PERTURBATIONS},
                         "window": {k: window.get(k) for k in ("last_cycles", "after_settle")}},
                numbers={"perturbations": rows},
                checks=[perturbation_claim(R, ref, r) for r in rows]
                + [c for c in (push_release_claim(R, ref, r["scenario"]) for r in rows if r["scenario"].startswith("push")) if c])


# What two runs' results are compared on when the report says they are the same (every gait
# measure the summary gives, and the fall).
SAME_KEYS = ("outcome", "fall", "simulated_time", "steps", "distance", "cycles", "mean_speed", "stride_period",
             "step_length", "phi_amplitude", "phi_mean", "dphi_mean", "dphi_amplitude", "state_cycles",
             "state_order_violations", "joint_angle_range", "joint_torque")


def same_results(a: dict | None, b: dict | None) -> bool | None:
    """Whether two runs gave the same results to the bit (SAME_KEYS); None when one is missing."""
    if not a or not b:
        return None
    return all(a.get(k) == b.get(k) for k in SAME_KEYS)


def global_angle_section(R: Results) -> Part:
    """Section 6, the global-angle variants (4.5): does each reach and keep a stable gait? From the
    start as the thesis ran them, and from the converged cycle where the config has it."""
    rows = []
    for scen in ("steady", "states-without-phi", "no-global-angle", "states-without-phi-cycle", "no-global-angle-cycle"):
        s = R.run(scen)
        if s:
            rows.append({"scenario": scen, "outcome": s.get("outcome"), "speed": s.get("mean_speed"),
                         "period": s.get("stride_period"), "in_order": s.get("states_in_order"), "stable": s.get("stable"),
                         "start": "the cycle state" if s.get("state_loaded") else "Appendix K (the thesis's protocol)"})
    # 4.5: "the system is able to reach and maintain stable gait" without the global angle (Fig. 4.18, a 10 s
    # run): the stable rule when it can judge the run; a run shorter than its horizon, by what Fig. 4.18 shows:
    # it walks to the end of the run with its global states in order
    checks = [{"claim": f"{r['scenario']}: the walker reaches and keeps a stable gait", "section": "4.5",
               "measure": f"outcome {r['outcome']}, global states in order {num(r['in_order'])}; stable by the rule of "
                          f"section 2: {num(r['stable']) if r['stable'] is not None else 'not judged (shorter than its horizon)'}",
               "verdict": r["stable"] if r["stable"] is not None else r["outcome"] == "walking" and r["in_order"] is True}
              for r in rows if r["scenario"] != "steady"]
    per_state_from = (resolved(R, "no-global-angle").get("global_angle") or {}).get("per_state_from")
    used = ((resolved(R, "no-global-angle-cycle").get("global_angle") or {}).get("per_state") or {}) \
        if R.run("no-global-angle-cycle") else {}
    measured = ((load(R.res / "cycle" / "cycle.json") or {}).get("per_state") or {}) \
        if (R.res / "cycle" / "cycle.json").exists() else {}
    # the ablation from the cycle uses this walker's own means (thesis 4.5's method), when they match
    own = bool(used and measured) and all(
        measured.get(k) and all(m is not None and abs(float(u) - float(m)) < 5e-4 for u, m in zip(used.get(k) or [], measured[k]))
        for k in ("phi", "dphi"))
    eq44_same = same_results(R.run("steady"), R.run("states-without-phi"))
    return Part(context={"global_angle_rows": rows, "per_state_from": per_state_from, "eq44_same": eq44_same,
                         "per_state_used": used, "per_state_own": own},
                numbers={"global_angle_variants": rows, "eq44_same_as_steady": eq44_same}, checks=checks)


def timestep_claim(rows: list[dict], dts: list[float]) -> tuple[dict, dict]:
    """3.6.1's claim: per-body gravity walks at a step over ten times world gravity's largest.
    Returns the largest walking steps (numbers.json) and the check."""
    def largest_walking(mode: str) -> float | None:
        ok = [r["dt"] for r in rows if r["gravity"] == mode and r["outcome"] == "walking"]
        return max(ok) if ok else None
    lp, lw = largest_walking("per_body"), largest_walking("world")
    check = {"claim": "Per-body gravity allows a time step more than ten times larger than world gravity",
             "section": "3.6.1", "measure": f"largest walking step: per-body {num(lp and lp * 1e3, '{:g}')} ms, "
                                            f"world {num(lw and lw * 1e3, '{:g}')} ms",
             # per-body walking at the largest step swept only bounds its limit from below
             "verdict": True if lp and lw and lp >= 10 * lw
             # nothing walked in either mode, or per-body walking at the largest step swept: undecided
             else None if (lp is None and lw is None) or (lp is not None and lp >= max(dts)) else False}
    return {"per_body": lp, "world": lw}, check


def timestep_rows(R: Results, cfg: dict, scenario: str) -> list[dict]:
    """The time-step sweep's runs of one scenario: per step and gravity mode, what it did. From the
    cycle state, `after` is the seconds it lasted after the state's time and `stable` its verdict."""
    rows = []
    for over in pconfig.timestep_keys(cfg, scenario):
        d, g = over["dt"], over["gravity"]
        key = naming.encode(over)
        s = R.run(scenario, key)
        if s:
            sl = s.get("state_loaded") or {}
            t0 = sl.get("time") or 0.0
            itself = bool(sl) and not sl.get("changed") and not sl.get("added_changes")  # the cycle, unchanged
            mode = ((resolved(R, scenario, key).get("numerics") or {}).get("angular_velocity_filter") or {}).get("mode")
            mode = "off" if mode is False else mode  # YAML 1.1 reads a plain off as false
            rows.append({"dt": d, "gravity": g, "filter": mode, "outcome": s.get("outcome"), "survived": survived(s),
                         "after": None if itself else survived(s) - t0, "stable": s.get("stable"),
                         "distance": s.get("distance") or 0.0, "speed": s.get("mean_speed"), "key": key,
                         "period": s.get("stride_period"), "duration": s.get("duration"),
                         "weight_borne": weight_borne(R, scenario, key, t0)})
    return rows


def weight_borne(R: Results, scenario: str, key: str, t0: float) -> float | None:
    """The mean vertical ground force over the body's weight, from a second after t0 until a fall
    (thesis 4.6's "floating" at small steps would show as well below 1); None without a trace."""
    tr = R.trace(scenario, key)
    if tr is None or not (tr.has("grf_r_y") and tr.has("grf_l_y")):
        return None
    p = resolved(R, scenario, key)
    mass = sum(float(sg.get("mass", 0.0)) for sg in (p.get("segments") or {}).values() if isinstance(sg, dict))
    g = float((p.get("world") or {}).get("g", 9.81))
    s = R.run(scenario, key) or {}
    end = (s.get("fall") or {}).get("time") or math.inf if s.get("outcome") == "fell" else math.inf
    sel = (tr.t >= t0 + 1.0) & (tr.t < end)
    if not sel.any() or mass <= 0 or g <= 0:
        return None
    return float(np.mean(tr["grf_r_y"][sel] + tr["grf_l_y"][sel]) / (mass * g))


def timestep_section(R: Results, cfg: dict, figs: Figures) -> Part:
    """Section 6, time step and gravity mode (4.6, 3.6.1): from Appendix K as the thesis ran it,
    and from the converged cycle (config timestep.cycle_scenario)."""
    tcfg = cfg["timestep"]
    rows = timestep_rows(R, cfg, tcfg["scenario"])
    scenarios = pconfig.timestep_scenarios(cfg)
    all_cycle_rows = timestep_rows(R, cfg, scenarios[1]) if len(scenarios) > 1 else []
    # the walker's own filter mode carries the claims; the table shows every mode of the sweep
    own = ((resolved(R, "steady").get("numerics") or {}).get("angular_velocity_filter") or {}).get("mode")
    cycle_rows = [r for r in all_cycle_rows if r["filter"] == own] or all_cycle_rows
    walking = [r["dt"] for r in cycle_rows if r["stable"] is True]
    cycle_range = {"lo": min(walking), "hi": max(walking)} if walking else None
    ref = next((r for r in cycle_rows if abs(r["dt"] - 1.3e-4) < 1e-12 and r["gravity"] == "per_body"), None)
    by_filter = {m: [r["dt"] for r in all_cycle_rows if r["filter"] == m and r["stable"] is True]
                 for m in dict.fromkeys(r["filter"] for r in all_cycle_rows)}
    for r in all_cycle_rows:  # the gait's change against the thesis's 0.13 ms, from the cycle
        r["speed_change"] = (r["speed"] / ref["speed"] - 1) if ref and ref.get("speed") and r.get("speed") else None
    same_or_none = [same_results(R.run(tcfg["scenario"], naming.encode({"dt": d, "gravity": "per_body"})),
                                 R.run(tcfg["scenario"], naming.encode({"dt": d, "gravity": "world"}))) for d in tcfg["dt"]]
    pairs = [x for x in same_or_none if x is not None]
    same = {"compared": len(pairs), "same": sum(pairs)}  # time steps at which both gravity modes gave the same run
    part = Part(context={"timestep_rows": rows, "gravity_modes_same": same, "timestep_cycle_rows": all_cycle_rows,
                         "timestep_cycle_range": cycle_range, "timestep_cycle_filter": own,
                         "timestep_cycle_by_filter": by_filter},
                numbers={"timestep": rows, "gravity_modes_same": same, "timestep_cycle": all_cycle_rows,
                         "timestep_cycle_stable_range": cycle_range, "timestep_cycle_by_filter": by_filter})
    if cycle_rows:
        largest_c, check_c = timestep_claim([dict(r, outcome="walking" if r["stable"] else r["outcome"]) for r in cycle_rows],
                                            tcfg["dt"])
        part.numbers["timestep_cycle_largest_stable"] = largest_c
        part.checks.append(dict(check_c, claim=check_c["claim"] + " (from the converged cycle, stable 30 s on)"))
        borne = [r["weight_borne"] for r in cycle_rows if r["weight_borne"] is not None]
        if borne:
            part.numbers["timestep_cycle_weight_borne"] = {"min": min(borne), "max": max(borne)}
            part.checks.append({"claim": "At small time steps the robot starts floating (gravity's influence disappears)",
                                "section": "4.6", "measure": f"mean vertical ground force over body weight from the cycle: "
                                f"{min(borne):.3f} to {max(borne):.3f} over the time steps",
                                "verdict": min(borne) < 0.9})
        part.checks.append({"claim": "From its converged cycle the walker keeps walking at every time step of the sweep",
                            "section": "4.6", "measure": f"stable at {len(walking)} of {len(cycle_rows)} (time step, gravity "
                            f"mode) pairs from the cycle state" + (f", {cycle_range['lo'] * 1e3:g} to {cycle_range['hi'] * 1e3:g} ms"
                                                                   if cycle_range else ""),
                            "verdict": len(walking) == len(cycle_rows)})
    if not rows:
        return part
    figs.add("timestep", F.timestep(rows, figs.dir / "fig4_20_timestep.png", "Time step and gravity mode (Figs. 3.6, 4.20)"))
    sticks = []
    for r in rows:
        if r["gravity"] == "per_body":
            tr = R.trace(tcfg["scenario"], r["key"])
            if tr is not None:
                sticks.append((f"dt = {r['dt'] * 1e3:g} ms", tr))
    if sticks:
        pick = sorted({round(k * (len(sticks) - 1) / 5) for k in range(6)}) if len(sticks) > 6 else range(len(sticks))
        figs.add("timestep_sticks", F.stick_rows([sticks[k] for k in pick], figs.dir / "fig4_20_sticks.png", 0.3,
                                                 "Stick figures at several time steps, per-body gravity (Fig. 4.20)"))
    largest, check = timestep_claim(rows, tcfg["dt"])
    part.numbers["timestep_largest_walking"] = largest
    part.checks.append(check)
    return part


def integrators_section(R: Results, cfg: dict, figs: Figures) -> Part:
    """Section 7, Euler against CVODE: Euler's error by sub-steps and the fewest that match CVODE's gait."""
    rows, scen = [], pconfig.integrators_scenario(cfg)
    for n in cfg["integrators"]["substeps"]:
        s = R.run(scen, pconfig.shadow_key(cfg, n))  # the key the plan ran (its solver in it)
        if s and s.get("cpg_shadow"):
            rows.append({"substeps": n, "rms": s["cpg_shadow"]["rms"], "max": s["cpg_shadow"]["max"],
                         "speed": s.get("mean_speed"), "period": s.get("stride_period"), "outcome": s.get("outcome")})
    cv = R.run(scen, naming.encode({"integrator": "cvode"}))
    gait_rtol = cfg["integrators"]["gait_rtol"]
    enough = None  # the fewest sub-steps whose gait is within gait_rtol of CVODE's (speed and stride)
    if cv and cv.get("mean_speed") and cv.get("stride_period"):
        for r in sorted(rows, key=lambda x: x["substeps"]):
            if r["speed"] and r["period"] and abs(r["speed"] / cv["mean_speed"] - 1) < gait_rtol \
                    and abs(r["period"] / cv["stride_period"] - 1) < gait_rtol:
                enough = r["substeps"]
                break
    if rows:
        figs.add("integrators", F.integrators(rows, figs.dir / "integrators.png", "Euler against CVODE on the same inputs (steady walk)"))
    return Part(context={"integrator_rows": rows, "cvode_run": cv, "fewest_substeps": enough, "gait_rtol": gait_rtol,
                         "integrators_from_cycle": scen != "steady"},
                numbers={"integrators_enough": enough, "integrators": {"substeps": rows, "cvode": None if not cv else {
                    "outcome": cv.get("outcome"), "speed": cv.get("mean_speed"), "period": cv.get("stride_period")}}})


def adaptability_section(R: Results, cfg: dict, figs: Figures) -> Part:
    """Section 9, Taga's adaptability (Part II): entrainment by a rhythmic input, and the atlas of
    pushes, slopes, loads and u0 with the causes tested (report/adaptability.py, report/atlas.py)."""
    d = AD.section(R.res, cfg, figs.dir)
    for f in d["figures"]:
        figs.add(f.stem, f)
    return Part(context=d["context"], numbers=d["numbers"])


def provenance_section(R: Results, model: str) -> Part:
    """Section 10, provenance, from the runs' own records (pipeline/taga/run/provenance.py, written
    when each run was made), never from the checkout or the clock of this build: the steady
    run's record, what differs between the runs' records, the model and its sources."""
    steady = R.run("steady") or {}
    dirs = sorted(p.parent for p in R.res.glob("runs/*/*/summary.json"))
    rec = provenance.read(R.dir("steady")) or {}
    prov = {"record": rec, "all": provenance.summarise([provenance.read(d) for d in dirs]), "runs": len(dirs),
            "commit": rec.get("commit") or "not recorded", "dirty": rec.get("dirty"),
            "version": steady.get("version"), "model": model, "model_hash": steady.get("params_hash"),
            "dt": steady.get("dt"), "source_kinds": sourcekinds.source_kinds(ROOT / model)}
    return Part(context={"provenance": prov}, numbers={"provenance": prov})


def walkers_section(R: Results, cfg: dict, figs: Figures) -> Part:
    """The first page: each shipped walker (config `walkers`), its origin, its values by source,
    its function checks and its gait card, from <results>/walkers/<name>/ (rule walker_functions)."""
    rows: list[dict[str, Any]] = []
    shipped = pconfig.walkers(cfg)
    trees = {name: read_params(R.res / "walkers" / name / "baseline")
             for name in shipped if (R.res / "walkers" / name / "baseline" / "params.resolved.yaml").is_file()}
    for name, model in shipped.items():
        d = R.res / "walkers" / name
        fn = validate.load_json(d / "functions.json") if (d / "functions.json").is_file() else None
        params = {}
        if (d / "baseline" / "params.resolved.yaml").is_file():
            params = read_params(d / "baseline")
        kinds = sourcekinds.source_kinds(ROOT / model)
        card = (fn or {}).get("gait_card") or {}
        png = d / "baseline" / "gait.png"
        if card.get("made") and png.is_file():
            dst = figs.dir / f"walker_{name}_gait.png"
            shutil.copy2(png, dst)
            figs.add(f"walker_{name}_gait", dst)
        changes = walker_changes(name, model, shipped, trees)
        rows.append({"name": name, "model": model, "description": (params.get("model") or {}).get("description"),
                     "changes": changes,
                     "trace_every": (params.get("run") or {}).get("trace_every"),
                     "kinds": kinds, "calibrated": kinds.get("calibrated", 0), "nvalues": sum(kinds.values()),
                     "functions": fn, "card": card, "figure": f"walker_{name}_gait"})
    return Part(context={"walker_rows": rows, "walker_cards": G.walkers_side_by_side(rows)}, numbers={"walkers": [
        {k: r[k] for k in ("name", "model", "kinds", "calibrated")} | {
            "baseline": (r["functions"] or {}).get("baseline"), "taga_like": (r["functions"] or {}).get("taga_like"),
            "reasons": (r["functions"] or {}).get("reasons"), "knockouts": (r["functions"] or {}).get("knockouts"),
            "gait_card": r["card"] or None,
            "changes": {k: {"from": v["from"], "n": v["n"], "blocks": [[b["block"], b["n"]] for b in v["groups"]],
                            "words": v["words"]}
                        for k, v in (r["changes"] or {}).items()}} for r in rows]})


# The walker every other one is compared with: Taga 1995 as printed (config `walkers`).
PAPER = "published"


def walker_changes(name: str, model: str, shipped: dict[str, str], trees: dict[str, dict]) -> dict:
    """What a walker changed from the paper and from the shipped walker its file extends
    (report/walkerdiff.py), from the resolved parameters of their baseline runs: {"paper" and
    "parent": {"from", "n", "groups"}} (a key only when both runs exist and differ from the walker)."""
    if name not in trees:
        return {}
    out = {}
    up = WD.parent(ROOT / model, {n: ROOT / m for n, m in shipped.items()})
    for key, other in (("paper", PAPER), ("parent", up)):
        if other and other != name and other in trees and not (key == "parent" and other == PAPER):
            ch = WD.compact(WD.changes(trees[other], trees[name]))
            out[key] = {"from": other, "n": sum(c["n"] for c in ch), "groups": WD.grouped(ch),
                        "words": [WD.words(c) for c in ch]}
    return out


def gait_section(R: Results, cfg: dict, figs: Figures) -> Part:
    """Does it walk like a person? The gait card of the config's gait run (report/gaitcard.py)."""
    d = G.section(R.res, cfg, figs.dir, figs.out)
    figs.paths.update(d["figs"])
    return Part(context=d["context"], numbers=d["numbers"])


def cycle_section(R: Results, cfg: dict, ref: dict) -> Part:
    """The converged cycle chapter 4 starts from (pipeline/taga/run/cycle.py): its time, the phase of
    its stride, the gait there, and the global angle's means per state beside the thesis's."""
    info = load(R.res / "cycle" / "cycle.json") if pconfig.cycle_at(cfg) is not None else None
    per = (info or {}).get("per_state") or {}
    thesis = {k: list(ref["per_state"][k]) * 2 for k in ("phi", "dphi")}  # thesis 4.5 (report/reference.yaml)
    return Part(context={"cycle": info, "cycle_thesis_per_state": thesis},
                numbers={"cycle": None if not info else {k: info.get(k) for k in (
                    "time", "converged_at", "phase", "strike_before", "mean_speed", "stride_period")} | {"per_state": per}})


def section_table(cfg: dict, ref: dict, model: str) -> list[tuple[str, Callable[[Results, Figures], Part]]]:
    """Every section by name, with the function that computes its part, in the order of the
    report and of numbers.json."""
    return [("cycle", lambda R, figs: cycle_section(R, cfg, ref)),
            ("walkers", lambda R, figs: walkers_section(R, cfg, figs)),
            ("steady", lambda R, figs: steady_section(R, ref, figs)),
            ("gait", lambda R, figs: gait_section(R, cfg, figs)),
            ("robustness", lambda R, figs: robustness_section(R, ref, cfg, figs)),
            ("cvode_robustness", lambda R, figs: cvode_robustness_section(R, ref, cfg)),
            ("joints", lambda R, figs: Part(**J.section(R, cfg, lambda gs, kind: robustness(R, ref, gs, kind)))),
            ("slopes_gravity", lambda R, figs: slopes_gravity_section(R, cfg, figs)),
            ("responses", lambda R, figs: response_figures(R, cfg, figs, stick_every(ref))),
            ("perturbations", lambda R, figs: perturbations_section(R, ref)),
            ("global_angle", lambda R, figs: global_angle_section(R)),
            ("timestep", lambda R, figs: timestep_section(R, cfg, figs)),
            ("integrators", lambda R, figs: integrators_section(R, cfg, figs)),
            ("adaptability", lambda R, figs: adaptability_section(R, cfg, figs)),
            ("provenance", lambda R, figs: provenance_section(R, model))]


# The sections whose figures are costly: the pipeline builds each as its own job (--part) as
# soon as its runs are done, in parallel with the other runs; the last job (--parts) merges them.
FIGURE_SECTIONS = reportplan.PARTS


def sections(R: Results, cfg: dict, ref: dict, figs: Figures, model: str, parts: Path | None = None) -> list[Part]:
    """Every section's part, in the order of the report and of numbers.json; a figure
    section built before (`parts`/NAME.json, its figures in `parts`/NAME/figures) is read."""
    out = []
    for name, part in section_table(cfg, ref, model):
        saved = parts / f"{name}.json" if parts is not None and name in FIGURE_SECTIONS else None
        out.append(load_part(saved, figs) if saved is not None and saved.exists() else part(R, figs))
    return out


def save_part(part: Part, figs: Figures, path: Path) -> None:
    """A section's part as JSON (its figures already drawn under figs.out)."""
    atomic.write_text(path, json.dumps({"context": part.context, "numbers": part.numbers, "checks": part.checks,
                                        "figs": figs.paths}, indent=1) + "\n")


def load_part(path: Path, figs: Figures) -> Part:
    """A part save_part wrote; its figures are copied into figs."""
    d = safejson.read_object(path)  # the cache's bounded reader
    src = path.with_suffix("")
    for key, rel in d["figs"].items():
        shutil.copy2(src / rel, figs.out / rel)
        figs.paths[key] = rel
    return Part(context=d["context"], numbers=d["numbers"], checks=d["checks"])


def merge(parts: list[Part]) -> tuple[dict, dict]:
    """The template context and numbers.json of all the parts; the claims checked, in order, as
    numbers.json "checks" and the context's claim_checks (section 8)."""
    context: dict = {}
    numbers: dict = {}
    checks: list[dict] = []
    for p in parts:
        for mine, theirs in ((context, p.context), (numbers, p.numbers)):
            dup = mine.keys() & theirs.keys()
            if dup:
                raise ValueError(f"two sections give {sorted(dup)}")
            mine.update(theirs)
        checks += p.checks
    numbers["checks"] = checks
    context["claim_checks"] = checks
    return context, numbers


def render(context: dict, template: str = "report.html.j2") -> str:
    """The report's HTML; every name the template uses must be in the context (a renamed key
    would otherwise print as empty)."""
    loader = jinja2.FileSystemLoader(HERE / "templates")
    env = jinja2.Environment(loader=loader, autoescape=True)
    used = jinja2.meta.find_undeclared_variables(env.parse(loader.get_source(env, template)[0]))
    missing = used - context.keys()
    if missing:
        raise ValueError(f"{template} uses {sorted(missing)}, which no section gives")
    return env.get_template(template).render(**context)


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--results", type=Path, default=ROOT / "results", help="the results folder (default results/)")
    ap.add_argument("--model", default=None, help="the model the pipeline ran (default: the walker params/walker.yaml names)")
    ap.add_argument("--quick", action="store_true", help="the results are of the quick pipeline (QUICK=1)")
    ap.add_argument("--part", choices=FIGURE_SECTIONS, default=None,
                    help="build only this section into --out (JSON; its figures in the folder of that name)")
    ap.add_argument("--out", type=Path, default=None, help="with --part: the part's file")
    ap.add_argument("--parts", type=Path, default=None,
                    help="the folder of the parts built before (--part); the sections without one are built here")
    a = ap.parse_args(argv)
    if a.part and not a.out:
        ap.error("--part needs --out")
    return a


def main(argv: list[str] | None = None) -> int:
    """build(), naming the file when a result is damaged. The report is built in
    <results>/report.part and replaces <results>/report only when complete."""
    try:
        return build(argv)
    except validate.InvalidSummary as e:
        return validate.fail("report", e)


def reference() -> dict:
    """The published values the report compares with: report/reference.yaml, and each robustness
    group's row from params/groups.yaml (pconfig.robustness_references)."""
    return yaml.safe_load((HERE / "reference.yaml").read_text()) | {"robustness": pconfig.robustness_references()}


def build(argv: list[str] | None = None) -> int:
    """Every section's part (sections()), rendered into index.html, numbers.json and report.pdf."""
    a = parse_args(argv)
    res = a.results if a.results.is_absolute() else ROOT / a.results
    ref = reference()
    over = {"quick": "1" if a.quick else "0", "results": str(a.results)}
    cfg = pconfig.load(over | ({"model": a.model} if a.model else {}))
    a.model = cfg["model"]
    check = validate.Checker(cfg)
    R = Results(res, check)
    if a.part:
        return build_part(R, cfg, ref, a.model, a.part, a.out)
    check.prime(sorted(res.glob("runs/*/*/summary.json")))  # it reads nearly every run: their hashes at once
    final = res / "report"
    atomic.recover_dir(final)
    out = res / "report.part"  # the previous report stays whole until this one is complete
    shutil.rmtree(out, ignore_errors=True)
    atexit.register(shutil.rmtree, out, True)  # a build that fails leaves no half report behind
    figs = Figures(out)
    parts = None if a.parts is None else a.parts if a.parts.is_absolute() else ROOT / a.parts
    context, numbers = merge(sections(R, cfg, ref, figs, a.model, parts))
    card = SC.build(numbers, ref, slope_speeds(R), robustness_edges(R, list((numbers.get("robustness") or {}))),
                    substeps=(resolved(R, "steady").get("numerics") or {}).get("cpg_substeps"),
                    atlas_cause=AD.atlas_cause(numbers.get("atlas") or {}, robust=numbers.get("robust")))
    numbers = {"scorecard": {"rows": card, "tally": SC.tally(card)}} | numbers
    context.update(scorecard=card, scorecard_tally=SC.tally(card))
    dates = (context["provenance"]["all"] or {}).get("dates")  # of the runs, not of this build
    context.update({"title": "Taga's walker on ODE: chapter 4 of the thesis, rerun", "dates": dates,
                    "model": a.model, "quick": a.quick, "figs": figs.paths, "num": num, "pct": pct, "reference": ref,
                    "wfmt": WD.fmt})
    (out / "index.html").write_text(render(context))
    (out / "numbers.json").write_text(json.dumps(numbers, indent=1, default=str))
    weasyprint.HTML(filename=str(out / "index.html"), base_url=str(out)).write_pdf(str(out / "report.pdf"))
    atomic.replace_dir(out, final)  # fsyncs every file, then swaps the folders
    print(f"report: {final / 'index.html'} and {final / 'report.pdf'}")
    return 0


def build_part(R: Results, cfg: dict, ref: dict, model: str, name: str, path: Path) -> int:
    """One figure section into `path` (JSON), its figures into the folder beside it of its name."""
    path = path if path.is_absolute() else ROOT / path
    d = path.with_suffix("")
    shutil.rmtree(d, ignore_errors=True)
    figs = Figures(d)
    save_part(dict(section_table(cfg, ref, model))[name](R, figs), figs, path)
    print(f"report: section {name} in {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
