"""Build the report (HTML and PDF from the same content) from the pipeline's results.

    .venv/bin/python report/build.py --results results [--model params/models/taga1995.yaml] [--quick]

Every number in a table is read from the runs (summary.json, sweeps/*.json); the thesis's and
Taga's values come from report/reference.yaml (copied, with their citation). The numbers of
every table are also written to <results>/report/numbers.json.
"""
from __future__ import annotations

import argparse
import atexit
import csv
import datetime as dt
import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(HERE))

import jinja2  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

import figures as F  # noqa: E402
from pipeline.taga import atomic, naming, validate  # noqa: E402
from pipeline.taga.runner import taga_bin  # noqa: E402
from pipeline.taga.trace import read_events, read_trace, survived  # noqa: E402
from stick import stick_plot  # noqa: E402


def load(p: Path) -> dict | None:
    """A JSON file of the results, None when there is none; a damaged one stops the report, named."""
    if not p.exists():
        return None
    try:
        d = json.loads(p.read_text())
    except (OSError, json.JSONDecodeError, UnicodeDecodeError) as e:
        raise validate.InvalidSummary(p, f"not valid JSON ({e})") from e
    if not isinstance(d, dict):
        raise validate.InvalidSummary(p, "expected a JSON object")
    return d


def pct(f: float | None) -> str:
    if f is None or not math.isfinite(f):
        return "-"
    return f"{(f - 1) * 100:+.0f}%"


def num(x, fmt: str = "{:.3f}") -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    if isinstance(x, bool):
        return "yes" if x else "no"
    return fmt.format(x)


class Results:
    def __init__(self, res: Path, checker: validate.Checker | None = None):
        self.res = res
        self.check = checker
        self.runs: dict[Path, dict] = {}

    def summary(self, path: Path) -> dict | None:
        """A run's summary, checked (pipeline/taga/validate.py); None when the run is absent."""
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

    def benchmarks(self) -> tuple[int, float, float]:
        n, wall, cpu = 0, 0.0, 0.0
        for b in self.res.glob("runs/*/*/benchmark.tsv"):
            rows = list(csv.DictReader(b.open(), delimiter="\t"))
            if rows:
                n += 1
                wall += float(rows[-1]["s"])
                cpu += float(rows[-1].get("cpu_time") or 0)
        return n, wall, cpu


def touchdowns(run_dir: Path) -> list[float]:
    return [float(e["t"]) for e in read_events(run_dir) if e["kind"] == "touchdown" and e["detail"] == "right"]


def resolved(R: "Results", scenario: str, key: str = "default") -> dict:
    """The resolved parameters a run was made with."""
    try:
        return yaml.safe_load((R.dir(scenario, key) / "params.resolved.yaml").read_text()) or {}
    except (OSError, yaml.YAMLError):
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
        return f"{act} changed {when}{ramp}"
    return scenario


def fired(summary: dict) -> tuple[float, float] | None:
    for c in summary.get("changes") or []:
        if c.get("fired") is not None:
            return c["fired"], c.get("finished") or c["fired"]
    return None


# ---- sections ---------------------------------------------------------------------------
def robustness(R: Results, ref: dict, cfg_groups: list[str], kind: str = "robustness") -> tuple[list[dict], dict]:
    rows, points = [], {}
    for g in cfg_groups:
        sw = R.sweep(kind, g)
        r = ref["robustness"].get(g, {})
        row = {"group": g, "section": r.get("section", ""), "what": r.get("what", g)}
        if sw is None:
            row.update(ours=None, intervals=[], thesis=r.get("thesis"), taga=r.get("taga"), crashed=[])
        else:
            ours = sw.get("containing_reference")
            vals = [p["value"] for p in sw["points"]]
            row["at_scan_end"] = bool(ours and vals and (ours[0] <= min(vals) or ours[1] >= max(vals)))
            row.update(ours=ours, intervals=sw.get("intervals") or [], thesis=r.get("thesis"), taga=r.get("taga"),
                       crashed=sw.get("crashed") or [])
            points[g] = sw["points"]
        for who in ("thesis", "taga"):
            if row["ours"] and row[who]:
                row[f"d_{who}"] = [round((row["ours"][0] - row[who][0]) * 100), round((row["ours"][1] - row[who][1]) * 100)]
            else:
                row[f"d_{who}"] = None
        rows.append(row)
    return rows, points


def limits(R: Results, kind: str, names: list[str], transform) -> list[dict]:
    """The stable interval containing the unchanged value, and the limit on the swept side
    (the upper end for an increase or an upslope, the lower for a decrease or a downslope)."""
    rows = []
    for n in names:
        sw = R.sweep(kind, n)
        if sw is None:
            rows.append({"name": n, "interval": None, "limit": None, "points": 0, "all": [], "crashed": []})
            continue
        iv = sw.get("containing_reference")
        up = any(w in n for w in ("up", "increase"))
        lim = transform(iv[1] if up else iv[0]) if iv else None
        rows.append({"name": n, "interval": [transform(v) for v in iv] if iv else None, "limit": lim,
                     "points": len(sw["points"]), "all": [[transform(x), transform(y)] for x, y in sw.get("intervals") or []],
                     "crashed": sw.get("crashed") or []})
    return rows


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


def main(argv: list[str] | None = None) -> int:
    """build(), naming the file when a result is damaged. The report is built in
    <results>/report.part and replaces <results>/report only when complete."""
    try:
        return build(argv)
    except validate.InvalidSummary as e:
        return validate.fail("report", e)


def build(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--results", type=Path, default=ROOT / "results")
    ap.add_argument("--model", default="params/models/taga1995.yaml")
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args(argv)
    res = a.results if a.results.is_absolute() else ROOT / a.results
    final = res / "report"
    atomic.recover_dir(final)
    out = res / "report.part"  # the previous report stays whole until this one is complete
    shutil.rmtree(out, ignore_errors=True)
    atexit.register(shutil.rmtree, out, True)  # a build that fails leaves no half report behind
    figdir = out / "figures"
    figdir.mkdir(parents=True, exist_ok=True)
    ref = yaml.safe_load((HERE / "reference.yaml").read_text())
    sys.path.insert(0, str(ROOT))
    from pipeline.taga import pconfig
    cfg = pconfig.load({"quick": "1" if a.quick else "0", "results": str(a.results), "model": a.model})
    R = Results(res, validate.Checker(cfg))
    numbers: dict = {}
    figs: dict[str, str] = {}

    def fig(name: str, path: Path) -> None:
        figs[name] = str(path.relative_to(out))

    # ---- steady walking (4.1, Figs. 4.1-4.7) ----
    steady = R.run("steady")
    st_tr = R.trace("steady")
    numbers["steady"] = {k: (steady or {}).get(k) for k in (
        "outcome", "mean_speed", "stride_period", "step_length", "cycles", "phi_amplitude", "phi_mean", "dphi_mean",
        "dphi_amplitude", "states_in_order", "state_order_violations", "real_time_factor", "step_cost_us", "params_hash",
        "distance", "tilt_mean")}
    checks = []
    every = ref["steady"]["stick_every_s"]["thesis"]
    measure = (resolved(R, "steady").get("outcome") or {}).get("measure") or {}
    settle = measure.get("settle_time", 0.0)
    lo2, hi2 = ref["claims"]["abdomen_twice"]["ratio"]
    rise_min = ref["claims"]["phi_rises_slowly"]["rising_fraction"]
    if st_tr is not None and steady:
        fig("stick_steady", stick_plot(st_tr, figdir / "fig4_2_stick_steady.png", every,
                                       title=f"Steady walking, traced every {every:g} s (Figs. 4.1-4.2)"))
        fig("global_steady", F.global_angle(st_tr, figdir / "fig4_3_global.png", "Global angle, its velocity and the global states (Fig. 4.3)"))
        cyc = F.last_cycle(st_tr, touchdowns(R.dir("steady")))
        if cyc:
            mus = [(f"Tm_{m}", m) for m in st_tr.prefixed("Tm_")]
            fig("torques_rhythmic", F.cycle_panels(st_tr, cyc, mus, figdir / "fig4_4a_rhythmic.png", "Rhythmic force controller, per muscle (Fig. 4.4 left)", "N m", ncols=5))
            joints = [j for j in st_tr.prefixed("Ti_")]
            fig("torques_impedance", F.cycle_panels(st_tr, cyc, [(f"Ti_{j}", j) for j in joints], figdir / "fig4_4b_impedance.png", "Impedance controller, per joint (Fig. 4.4 right)", "N m"))
            fig("torques_joints", F.cycle_panels(st_tr, cyc, [(f"T_{j}", j) for j in joints], figdir / "fig4_5_joints.png", "Torques at the joints (Fig. 4.5)", "N m"))
            segs = [s for s in st_tr.segments()]
            fig("angles", F.cycle_panels(st_tr, cyc, [(f"{s}_th", s) for s in segs], figdir / "fig4_6_angles.png", "Segment angles, pi/2 drawn (Fig. 4.6)", "rad", ncols=5, hline=math.pi / 2))
            numbers["steady"]["cycle"] = list(cyc)
        fig("neurons", F.neurons(st_tr, figdir / "fig4_7_neurons.png", "Neuron outputs (Fig. 4.7)"))
        # qualitative claims of 4.1, measured
        t0 = settle  # after the start-up, as every measure of the outcome
        names = st_tr.prefixed("y_")
        if "abd_f" in names and "rhip_f" in names:
            fa = frequency(st_tr, "y_abd_f", t0)
            fh = frequency(st_tr, "y_rhip_f", t0)
            ratio = fa / fh if fa and fh else None
            numbers["steady"]["abdomen_to_hip_frequency"] = ratio
            checks.append({"claim": "Neurons 1-2 (abdomen) oscillate at twice the frequency of the others", "section": "4.1",
                           "measure": f"frequency ratio abdomen / hip {num(ratio, '{:.2f}')} (twice: {lo2:g} to {hi2:g})",
                           "verdict": ratio is not None and lo2 <= ratio <= hi2})
        # Phi itself (not its rate about the centre of pressure, which jumps with the COP)
        sel = st_tr.t >= t0
        dphi = np.diff(st_tr["phi"][sel])
        rising = float((dphi > 0).mean()) if len(dphi) else None
        numbers["steady"]["phi_rising_fraction"] = rising
        checks.append({"claim": "The global angle rises slowly and drops fast", "section": "4.1",
                       "measure": f"Phi rises {num(rising * 100 if rising is not None else None, '{:.0f}')}% of the time "
                                  f"(slowly: more than {rise_min * 100:g}%)",
                       "verdict": rising is not None and rising > rise_min})

    # ---- robustness (4.7) ----
    groups = list(cfg["robustness"]["groups"])
    rob_rows, rob_points = robustness(R, ref, groups)
    numbers["robustness"] = {r["group"]: {"range": r["ours"], "intervals": r["intervals"]} for r in rob_rows}
    if rob_points:
        fig("robustness", F.stability(rob_points, figdir / "fig4_7x_robustness.png", "Stable gait against the factor of each group (4.7.1-4.7.5)",
                                      "factor", {g: (ref["robustness"][g]["thesis"], ref["robustness"][g]["taga"]) for g in rob_points}))
    fb = rob_points.get("feedback")
    fb_iv = (R.sweep("robustness", "feedback") or {}).get("containing_reference")
    if fb and fb_iv:
        pts = []
        for p in fb:
            if not fb_iv[0] - 1e-9 <= p["value"] <= fb_iv[1] + 1e-9:
                continue
            s = R.summary(Path(p["run"]) / "summary.json" if Path(p["run"]).is_absolute() else ROOT / p["run"] / "summary.json")
            ch = (s or {}).get("changes") or [{}]
            after = (ch[0].get("after") or {}).get("mean_speed")
            if p["stable"] and after is not None:
                pts.append({"value": p["value"], "speed": after})
        if pts:
            fig("feedback_speed", F.speed_vs(pts, figdir / "fig4_21_speed_vs_F.png", "Mean speed against the sensory factor F in the stable range containing 1 (4.7.2)", "F"))
            sp = sorted(pts, key=lambda x: x["value"])
            incr = len(sp) >= 3 and sp[-1]["speed"] > sp[0]["speed"]
            numbers["feedback_speed"] = sp
            checks.append({"claim": "Within the stable range, mean speed increases with F", "section": "4.7.2",
                           "measure": f"{num(sp[0]['speed'])} m/s at F = {sp[0]['value']:g}, {num(sp[-1]['speed'])} m/s at F = {sp[-1]['value']:g}",
                           "verdict": incr})
    cv_groups = cfg["integrators"].get("robustness_groups") or []
    cv_rows, _ = robustness(R, ref, cv_groups, "robustness-cvode")
    numbers["robustness_cvode"] = {r["group"]: {"range": r["ours"], "intervals": r["intervals"]} for r in cv_rows}
    solver = cfg["integrators"].get("robustness_solver", "dense")
    cv_dense = []  # the sweep's verdicts at its edges, again with the dense solver
    for g in cv_groups:
        d = R.sweep("robustness-cvode", f"{g}.dense")
        if d:
            cv_dense.append({"group": g, "what": next((r["what"] for r in cv_rows if r["group"] == g), g),
                             "points": d["points"], "agree": d["agree"], "compared": d["compared"]})
    numbers["robustness_cvode_solvers"] = {"sweep_solver": solver, "checks": cv_dense}

    # ---- slopes (4.2) and gravity (4.3) ----
    slope_rows = limits(R, "slopes", list(cfg["slopes"]["sweeps"]), math.degrees)
    grav_rows = limits(R, "gravity", list(cfg["gravity"]["sweeps"]), lambda v: v)
    numbers["slopes_deg"] = {r["name"]: r["limit"] for r in slope_rows}
    numbers["gravity"] = {r["name"]: r["limit"] for r in grav_rows}
    sl_pts = {n: R.sweep("slopes", n)["points"] for n in cfg["slopes"]["sweeps"] if R.sweep("slopes", n)}
    if sl_pts:
        fig("slopes", F.stability(sl_pts, figdir / "fig4_9_slopes.png", "Stable gait against the slope (4.2)", "slope (degrees)", transform=math.degrees))
    gr_pts = {n: R.sweep("gravity", n)["points"] for n in cfg["gravity"]["sweeps"] if R.sweep("gravity", n)}
    if gr_pts:
        fig("gravity_sweep", F.stability(gr_pts, figdir / "fig4_14x_gravity.png", "Stable gait against the gravity reached (4.3)", "g (m/s^2)"))
    for scen, keys in cfg["traced"].items():
        for key in keys:
            if key == "*":
                continue
            s, tr = R.run(scen, key), R.trace(scen, key)
            if not s or tr is None or scen in ("steady",):
                continue
            f = fired(s)
            extra = None
            label = ""
            if scen.startswith("slope"):
                extra, label = "sched_slope", "slope (rad)"
            elif scen.startswith("gravity"):
                extra, label = "sched_gravity", "g (m/s^2)"
            if scen.startswith(("push", "added")):  # the stick figures from two seconds before the change
                t0, t1, step = max(0.0, f[0] - 2.0) if f else 0.0, s.get("simulated_time", 10), every
            else:
                t0, t1, step = 0.0, s.get("simulated_time", 10), 0.3
            ga_from = (resolved(R, scen, key).get("global_angle") or {}).get("per_state_from", 0)
            title = {"push-forward": f"{describe_change(R, scen, key)} (Fig. 4.16)",
                     "push-backward": f"{describe_change(R, scen, key)} (Fig. 4.16)",
                     "added-weight": f"{describe_change(R, scen, key)} (Fig. 4.17)",
                     "slope-progressive-up": f"Progressive slope, {key} rad: {describe_change(R, scen, key)} (Figs. 4.8-4.9)",
                     "slope-sudden-up": f"Sudden slope, {key} rad: {describe_change(R, scen, key)} (Figs. 4.11-4.13)",
                     "gravity-increase": f"Gradual increase of gravity: {describe_change(R, scen, key)} (Fig. 4.14)",
                     "gravity-decrease": f"Gradual decrease of gravity: {describe_change(R, scen, key)} (Fig. 4.15)",
                     "states-without-phi": "States without the global angle, eq. 4.4 (Fig. 4.18)",
                     "no-global-angle": f"No global angle in states or sensory input from t = {ga_from:g} s (Fig. 4.19)"}.get(scen, scen)
            fig(f"resp_{scen}", F.response(tr, figdir / f"resp_{scen}.png", f"{title}: {s.get('outcome')}", t0, t1, step,
                                           f, extra if tr.has(extra or "") else None, label))

    # pushes and weight (4.4): before and after
    pw = []
    for scen in ("push-forward", "push-backward", "added-weight"):
        s = R.run(scen)
        if not s:
            continue
        ch = (s.get("changes") or [{}])[0]
        b, af = ch.get("before") or {}, ch.get("after") or {}
        pw.append({"scenario": scen, "outcome": s.get("outcome"), "stable": s.get("stable"),
                   "phi_amp": [b.get("phi_amplitude"), af.get("phi_amplitude")],
                   "dphi_mean": [b.get("dphi_mean"), af.get("dphi_mean")],
                   "dphi_amp": [b.get("dphi_amplitude"), af.get("dphi_amplitude")],
                   "speed": [b.get("mean_speed"), af.get("mean_speed")]})
    numbers["perturbations"] = pw
    for r in pw:
        if r["scenario"].startswith("push"):
            checks.append({"claim": f"{describe_change(R, r['scenario'])}: survived", "section": "4.4.1",
                           "measure": f"outcome {r['outcome']}, stable {num(r['stable'])}", "verdict": r["stable"] is True})
        else:
            a0, a1 = r["phi_amp"]
            d0, d1 = r["dphi_mean"]
            v0, v1 = r["dphi_amp"]
            same = ref["claims"]["weight_dphi_amp_same"]["relative"]
            ok = None not in (a0, a1, d0, d1, v0, v1) and a1 < a0 and d1 < d0 and abs(v1 - v0) <= same * abs(v0)
            checks.append({"claim": f"{describe_change(R, r['scenario'])}: Phi amplitude and mean dPhi/dt decrease, "
                                    "dPhi/dt amplitude about the same",
                           "section": "4.4.2", "measure": f"Phi amp {num(a0)} -> {num(a1)}, mean dPhi {num(d0)} -> {num(d1)}, "
                                                         f"dPhi amp {num(v0)} -> {num(v1)} (the same: within {same * 100:g}%)",
                           "verdict": ok})

    # global angle variants (4.5)
    ga = []
    for scen in ("steady", "states-without-phi", "no-global-angle"):
        s = R.run(scen)
        if s:
            ga.append({"scenario": scen, "outcome": s.get("outcome"), "speed": s.get("mean_speed"),
                       "period": s.get("stride_period"), "in_order": s.get("states_in_order")})
    numbers["global_angle_variants"] = ga
    for r in ga[1:]:
        checks.append({"claim": f"{r['scenario']} still walks", "section": "4.5", "measure": f"outcome {r['outcome']}",
                       "verdict": r["outcome"] == "walking"})

    # time step (4.6, 3.6.1)
    ts = []
    for d in cfg["timestep"]["dt"]:
        for g in cfg["timestep"]["gravity"]:
            key = naming.encode({"dt": d, "gravity": g})
            s = R.run(cfg["timestep"]["scenario"], key)
            if not s:
                continue
            ts.append({"dt": d, "gravity": g, "outcome": s.get("outcome"), "survived": survived(s),
                       "distance": s.get("distance") or 0.0, "speed": s.get("mean_speed"), "key": key})
    numbers["timestep"] = ts
    if ts:
        fig("timestep", F.timestep(ts, figdir / "fig4_20_timestep.png", "Time step and gravity mode (Figs. 3.6, 4.20)"))
        tr_rows = []
        for r in ts:
            if r["gravity"] == "per_body":
                tr = R.trace(cfg["timestep"]["scenario"], r["key"])
                if tr is not None:
                    tr_rows.append((f"dt = {r['dt'] * 1e3:g} ms", tr))
        if tr_rows:
            fig("timestep_sticks", F.stick_rows(tr_rows[:6], figdir / "fig4_20_sticks.png", 0.3, "Stick figures at several time steps, per-body gravity (Fig. 4.20)"))

        def largest_walking(mode):
            ok = [r["dt"] for r in ts if r["gravity"] == mode and r["outcome"] == "walking"]
            return max(ok) if ok else None
        lp, lw = largest_walking("per_body"), largest_walking("world")
        numbers["timestep_largest_walking"] = {"per_body": lp, "world": lw}
        checks.append({"claim": "Per-body gravity allows a time step more than ten times larger than world gravity",
                       "section": "3.6.1", "measure": f"largest walking step: per-body {num(lp and lp * 1e3, '{:g}')} ms, world {num(lw and lw * 1e3, '{:g}')} ms",
                       # per-body walking at the largest step swept only bounds its limit from below
                       "verdict": True if lp and lw and lp >= 10 * lw
                       else None if lp is not None and lp >= max(cfg["timestep"]["dt"]) else False})

    # integrators (issue 6)
    integ = []
    for n in cfg["integrators"]["substeps"]:
        s = R.run("steady", naming.encode({"shadow": "cvode", "substeps": n}))
        if s and s.get("cpg_shadow"):
            integ.append({"substeps": n, "rms": s["cpg_shadow"]["rms"], "max": s["cpg_shadow"]["max"],
                          "speed": s.get("mean_speed"), "period": s.get("stride_period"), "outcome": s.get("outcome"),
                          "cost_us": s.get("step_cost_us")})
    cv = R.run("steady", naming.encode({"integrator": "cvode"}))
    gait_rtol = cfg["integrators"]["gait_rtol"]
    enough = None  # the fewest sub-steps whose gait is within gait_rtol of CVODE's (speed and stride)
    if cv and cv.get("mean_speed") and cv.get("stride_period"):
        for r in sorted(integ, key=lambda x: x["substeps"]):
            if r["speed"] and r["period"] and abs(r["speed"] / cv["mean_speed"] - 1) < gait_rtol \
                    and abs(r["period"] / cv["stride_period"] - 1) < gait_rtol:
                enough = r["substeps"]
                break
    numbers["integrators_enough"] = enough
    numbers["integrators"] = {"substeps": integ, "cvode": None if not cv else {
        "outcome": cv.get("outcome"), "speed": cv.get("mean_speed"), "period": cv.get("stride_period"), "cost_us": cv.get("step_cost_us")}}
    if integ:
        fig("integrators", F.integrators(integ, figdir / "integrators.png", "Euler against CVODE on the same inputs (steady walk)"))

    # ---- provenance ----
    def sh(cmd):
        try:
            return subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT).stdout.strip()
        except OSError:
            return ""
    commit = sh(["git", "rev-parse", "HEAD"]) or "unknown"
    dirty = bool(sh(["git", "status", "--porcelain", "--untracked-files=no"]))
    version = sh([str(taga_bin()), "--version"])
    nruns, wall, cpu = R.benchmarks()
    sources = sh([str(taga_bin()), "check", a.model, "--sources"])
    kinds = source_kinds(ROOT / a.model)
    numbers["provenance"] = {"commit": commit, "dirty": dirty, "version": version, "runs": nruns, "wall_s": wall,
                             "cpu_s": cpu, "model": a.model, "model_hash": (steady or {}).get("params_hash"),
                             "dt": (steady or {}).get("dt"), "source_kinds": kinds, "check": sources}
    numbers["checks"] = checks

    ctx = {"title": "Taga's walker on ODE: chapter 4 of the thesis, rerun", "date": dt.date.today().isoformat(),
           "model": a.model, "quick": a.quick, "figs": figs, "n": numbers, "rob": rob_rows, "rob_cv": cv_rows, "cv_dense": cv_dense, "cv_solver": solver,
           "slopes": slope_rows, "gravity": grav_rows, "pw": pw, "ga": ga, "ts": ts, "integ": integ, "cv": cv,
           "checks": checks, "steady": steady or {}, "num": num, "pct": pct, "ref": ref, "enough": enough,
           "gait_rtol": gait_rtol, "fine": cfg["robustness"]["fine"], "hold": measure.get("hold_time"),
           "every": every, "change": {sc: describe_change(R, sc) for sc in ("push-forward", "push-backward", "added-weight")},
           "ga_from": (resolved(R, "no-global-angle").get("global_angle") or {}).get("per_state_from")}
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(HERE / "templates"), autoescape=True)
    html = env.get_template("report.html.j2").render(**ctx)
    (out / "index.html").write_text(html)
    (out / "numbers.json").write_text(json.dumps(numbers, indent=1, default=str))
    import weasyprint  # noqa: PLC0415
    weasyprint.HTML(filename=str(out / "index.html"), base_url=str(out)).write_pdf(str(out / "report.pdf"))
    atomic.replace_dir(out, final)  # fsyncs every file, then swaps the folders
    print(f"report: {final / 'index.html'} and {final / 'report.pdf'}")
    return 0


def source_kinds(model: Path) -> dict[str, int]:
    """How many values of the model (and the files it extends) come from each kind of source."""
    counts: dict[str, int] = {}
    seen = set()

    def walk(node, src, path=""):
        if isinstance(node, dict):
            s = node.get("source")
            here = s if isinstance(s, str) else src
            for k, v in node.items():
                if k in ("source", "extends") or (not path and k == "model"):
                    continue
                sub = s.get(k) if isinstance(s, dict) and k in s else here
                if k == "set" and not path and isinstance(v, dict):
                    for kk in v:
                        if kk != "source":
                            add(v.get("source") or sub)
                    continue
                walk(v, sub, f"{path}.{k}")
        elif isinstance(node, list) and any(isinstance(x, dict) for x in node):
            for x in node:
                walk(x, src, path)
        else:
            add(src)

    def add(src):
        kind = "none"
        for k in ("thesis", "Taga 1991", "anthropometric", "choice", "calibrated"):
            if isinstance(src, str) and src.startswith(k):
                kind = k
        counts[kind] = counts.get(kind, 0) + 1

    f = model
    while f and f not in seen:
        seen.add(f)
        t = yaml.safe_load(f.read_text())
        walk(t, None)
        ext = t.get("extends")
        f = (f.parent / ext).resolve() if ext else None
    return counts


if __name__ == "__main__":
    sys.exit(main())
