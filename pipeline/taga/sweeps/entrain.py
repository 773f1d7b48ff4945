"""Part II's entrainment: the periods of a rhythmic input the step cycle locks to.

Taga 1995 Part II: "the step cycle could be entrained by a rhythmic input to the neural
oscillators". For each walker (config `entrain.walkers`, names of `walkers:`), from its converged
cycle (the steady scenario to `entrain.at` s, saved there, as pipeline/taga/run/cycle.py makes it),
the rhythmic input of params/inputs/rhythmic-input.yaml (neurons.rhythmic_input: u0 + w_i A
sin(2 pi t / T + phase) on the hip oscillators, left and right in antiphase) is ramped from 0
to the amplitude A over `ramp` s from the cycle's time, with its period T set there, and the walk
runs `duration` s further. T runs over `ratios` times the walker's own stride period (the
cycle run's, summary `stride_period`); the input's phase puts the drive at each of `onsets`
(cycles of its period) at the cycle's time, the same for every T, so that the grid's periods
start alike (a period is locked when it locks from every onset).

A run's strides are the intervals between its right heel strikes (summary `return_map.times`,
the Poincare section) after the ramp. The step cycle is **locked** to T (`locked`) when the
walker still walks at the end (outcome `walking`) and, over its last `last` strides (10), the
mean stride is within `tol` (1 %) of T, their standard deviation within `spread` (1 %) of T, and
the drive's phase at each of those strikes (t / T modulo 1) within `phase_tol` (0.02) of a cycle
of their circular mean: frequency and phase both held. The phase test is what tells a locked
walk from one that merely has a stride near T: a walk with no drive drifts 9 |T0 - T| / T of a
cycle over the last 10 strikes, so it passes a phase_tol of 0.02 only within 0.44 % of its own
stride T0, less than the grid's 1 % step (with 0.05 it would pass at 1 %, the grid's neighbours).

    python -m pipeline.taga.sweeps.entrain --out results/entrain/entrain.json [--quick 0|1] [--jobs N]
    python -m pipeline.taga.sweeps.entrain --out F --walker thesis-uncalibrated --amplitudes 0.1 0.2 --ratios 0.95 1 1.05
    python -m pipeline.taga.sweeps.entrain --out F --rejudge OLD.json     # the config's tolerances on OLD's numbers

entrain.json: {source, input, protocol: {at, duration, ramp, amplitudes, ratios, onsets, last,
tol, spread, phase_tol}, walkers: {NAME: {model, cycle: {at, state_time, converged_at,
stride_period, mean_speed}, undriven: {outcome, mean, sd, mean_speed}, amplitudes: [{amplitude,
walks: [T...] (walking at the end from every onset), range and range_any (locked from every
onset, from some onset): {min, max, contiguous, locked: [T...]}, runs: [{period, onset, outcome,
walks, strides, mean, sd, phase, phase_spread, locked, fell_at, mean_speed}]}]}}}; periods and
strides in s, mean_speed in m/s, amplitude in the
units of u0, phase (the drive's phase sin(2 pi t / T) at the right heel strikes, their circular
mean, 0..1) and phase_spread in cycles; `range.min`/`max` null when no period locked.
"""
from __future__ import annotations

import argparse
import math
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any, Sequence

from .. import pconfig
from ..client import atomic, safejson
from ..client.runner import ROOT, TagaError, run

LAYER = "params/inputs/rhythmic-input.yaml"
STEADY = str(ROOT / "params/thesis/steady.yaml")
AMP = "neurons.rhythmic_input.amplitude"
PERIOD = "neurons.rhythmic_input.period"
PHASE = "neurons.rhythmic_input.phase"

# What `entrain:` of the config holds (pipeline/config/config.yaml); these are its values there.
DEFAULTS: dict[str, Any] = {
    "walkers": ["thesis-uncalibrated", "published-corrected"],
    "at": 20.0, "duration": 40.0, "ramp": 5.0,
    "amplitudes": [0.025, 0.05, 0.1, 0.2, 0.4],
    "ratios": [round(0.94 + 0.01 * k, 2) for k in range(15)],
    "onsets": [0.0, 0.5],
    "last": 10, "tol": 0.01, "spread": 0.01, "phase_tol": 0.02,
}


def strides_after(strikes: Sequence[float | None], since: float) -> list[float]:
    """The intervals between consecutive right heel strikes at or after `since`."""
    t = [float(x) for x in strikes if isinstance(x, (int, float)) and x >= since]
    return [b - a for a, b in zip(t, t[1:])]


def mean_phase(times: Sequence[float], period: float) -> float | None:
    """The circular mean (cycles, 0..1) of the drive's phase t / T mod 1 at `times`: where in the
    drive's period the right heel strikes; None without a mean."""
    ang = [2 * math.pi * ((t / period) % 1.0) for t in times]
    c, s = sum(map(math.cos, ang)), sum(map(math.sin, ang))
    if not ang or math.hypot(c, s) < 1e-12 * len(ang):
        return None
    return (math.atan2(s, c) / (2 * math.pi)) % 1.0


def phase_spread(times: Sequence[float], period: float) -> float:
    """The largest distance (in cycles, 0..0.5) of the drive's phase t / T mod 1 at `times` from
    their circular mean."""
    if not times:
        return math.inf
    ang = [2 * math.pi * ((t / period) % 1.0) for t in times]
    c, s = sum(map(math.cos, ang)), sum(map(math.sin, ang))
    if math.hypot(c, s) < 1e-12 * len(ang):
        return 0.5
    mean = math.atan2(s, c)
    return max(abs(math.remainder(a - mean, 2 * math.pi)) for a in ang) / (2 * math.pi)


def judge(strikes: Sequence[float | None], period: float, outcome: str, since: float, rule: dict) -> dict:
    """The locking rule on one run's right heel strikes: the last `rule['last']` strides after
    `since`, their mean and SD, the drive's phase spread at their strikes, and `locked`."""
    last = int(rule["last"])
    t = [float(x) for x in strikes if isinstance(x, (int, float)) and x >= since]
    t = t[-(last + 1):]
    d = [b - a for a, b in zip(t, t[1:])]
    out: dict[str, Any] = {"period": period, "outcome": outcome, "strides": len(d), "mean": None, "sd": None,
                           "phase": None, "phase_spread": None, "walks": outcome == "walking", "locked": False}
    if len(d) < last:
        return out
    mean = sum(d) / len(d)
    sd = math.sqrt(sum((x - mean) ** 2 for x in d) / len(d))
    spread = phase_spread(t[1:], period)
    ph = mean_phase(t[1:], period)
    out.update(mean=round(mean, 6), sd=round(sd, 6), phase=None if ph is None else round(ph, 4),
               phase_spread=round(spread, 4))
    out["locked"] = holds(out, rule)
    return out


def holds(r: dict, rule: dict) -> bool:
    """The locking rule on a judged run's numbers (judge's row): walking at the end, the mean
    stride within tol of the period, the SD within spread of it, the phase spread within phase_tol."""
    if r.get("mean") is None or r.get("sd") is None or r.get("phase_spread") is None:
        return False
    T = float(r["period"])
    return bool(r["walks"] and abs(r["mean"] - T) <= rule["tol"] * T and r["sd"] <= rule["spread"] * T
                and r["phase_spread"] <= rule["phase_tol"])


def rejudge(res: dict, rule: dict) -> dict:
    """entrain.json judged again by another rule (its tolerances) from the numbers it holds: no
    simulation; its protocol records the rule."""
    out = {**res, "protocol": {**res["protocol"], **rule}, "walkers": {}}
    for n, w in res["walkers"].items():
        amps = []
        for a in w["amplitudes"]:
            rows = [{**r, "locked": holds(r, rule)} for r in a["runs"]]
            amps.append(summarise(a["amplitude"], rows))
        out["walkers"][n] = {**w, "amplitudes": amps}
    return out


def locked_range(rows: Sequence[dict]) -> dict:
    """The periods locked among a grid's rows (sorted by period): the smallest and largest, and
    whether every grid period between them locked too (contiguous)."""
    rows = sorted(rows, key=lambda r: r["period"])
    idx = [i for i, r in enumerate(rows) if r["locked"]]
    if not idx:
        return {"min": None, "max": None, "contiguous": None, "locked": []}
    return {"min": rows[idx[0]]["period"], "max": rows[idx[-1]]["period"],
            "contiguous": idx == list(range(idx[0], idx[-1] + 1)), "locked": [rows[i]["period"] for i in idx]}


def schedule(at: float, amplitude: float, ramp: float) -> str:
    return ("[{name: drive, source: 'choice: the entrainment measure (pipeline/taga/sweeps/entrain.py)', "
            f"at: {{time: {at!r}}}, action: set, path: {AMP}, value: {amplitude!r}, ramp: {ramp!r}}}]")


def base_sets(c: dict, model: str) -> list[tuple[str, Any]]:
    """The cycle run's settings (pconfig.cycle_sets: the steady scenario as every run has it)."""
    cc = dict(c, model=model, cycle={**(c.get("cycle") or {"load": []}), "at": c["entrain"]["at"]})
    return pconfig.cycle_sets(cc)


def make_cycle(model: str, sets: list[tuple[str, Any]], state: Path) -> dict:
    s = run([model, STEADY], sets, extra=["--save-state", str(state)])
    if s.get("outcome") != "walking" or s.get("converged_at") is None:
        raise TagaError(f"{model}: the walk to the cycle did not converge (outcome {s.get('outcome')}, "
                        f"converged_at {s.get('converged_at')})")
    return s


def measure_walker(name: str, model: str, c: dict, jobs: int, work: Path) -> dict:
    e = c["entrain"]
    at, dur, ramp = float(e["at"]), float(e["duration"]), float(e["ramp"])
    sets = base_sets(c, model)
    state = work / f"{name}.state"
    cyc = make_cycle(model, sets, state)
    natural = float(cyc["stride_period"])
    periods = [round(r * natural, 4) for r in e["ratios"]]
    amps = sorted({0.0, *map(float, e["amplitudes"])})
    since = at + ramp
    rule = {k: e[k] for k in ("last", "tol", "spread", "phase_tol")}
    run_sets = [kv for kv in sets if kv[0] != "run.duration"] + [("run.duration", at + dur)]

    onsets = [float(x) for x in e["onsets"]]

    def one(a: float, T: float, onset: float) -> dict:
        extra = ["--load-state", str(state)]
        more: list[tuple[str, float | str]] = [(PERIOD, T), (PHASE, drive_phase(at, T, onset))]
        if a > 0:
            more.append(("schedule", schedule(at, a, ramp)))
        try:
            s = run([model, STEADY, str(ROOT / LAYER)], run_sets + more, extra=extra)
        except TagaError as err:
            return {**judge([], T, "error", since, rule), "onset": onset, "error": str(err)}
        r = judge((s.get("return_map") or {}).get("times") or [], T, str(s.get("outcome")), since, rule)
        fall = s.get("fall")
        r["onset"] = onset
        r["fell_at"] = fall.get("time") if isinstance(fall, dict) else None
        r["mean_speed"] = s.get("mean_speed")
        return r

    grid = [(0.0, periods[0], onsets[0])] + [(a, T, o) for a in amps if a > 0 for T in periods for o in onsets]
    with ThreadPoolExecutor(max_workers=max(1, jobs)) as ex:
        results = list(ex.map(lambda p: one(*p), grid))
    baseline = results[0]
    by_amp: dict[float, list[dict]] = {}
    for (a, _, _), r in zip(grid[1:], results[1:]):
        by_amp.setdefault(a, []).append(r)
    return {"model": model, "cycle": {"at": at, "state_time": (cyc.get("state_saved") or {}).get("time"),
                                      "converged_at": cyc.get("converged_at"), "stride_period": natural,
                                      "mean_speed": cyc.get("mean_speed")},
            "undriven": {k: baseline[k] for k in ("outcome", "mean", "sd", "mean_speed")},
            "amplitudes": [summarise(a, rows) for a, rows in sorted(by_amp.items())]}


def drive_phase(at: float, period: float, onset: float) -> float:
    """The input's `phase` (rad, within +-pi) that puts the drive at `onset` cycles of its period
    at t = at: sin(2 pi at / T + phase) = sin(2 pi onset), whatever T."""
    return round(math.remainder(2 * math.pi * (onset - at / period), 2 * math.pi), 12)


def summarise(amplitude: float, rows: Sequence[dict]) -> dict:
    """One amplitude's runs, and per period over its onsets: locked at every onset (`range`), at
    some onset (`range_any`), walking at every onset (`walks`)."""
    per: dict[float, list[dict]] = {}
    for r in rows:
        per.setdefault(r["period"], []).append(r)
    every = [{"period": T, "locked": all(r["locked"] for r in rs)} for T, rs in per.items()]
    some = [{"period": T, "locked": any(r["locked"] for r in rs)} for T, rs in per.items()]
    return {"amplitude": amplitude, "runs": list(rows), "range": locked_range(every), "range_any": locked_range(some),
            "walks": sorted(T for T, rs in per.items() if all(r["walks"] for r in rs))}


def measure(c: dict, jobs: int = 1, walkers: Sequence[str] | None = None) -> dict:
    """The entrainment of each walker: the dict entrain.json holds."""
    e = c["entrain"]
    names = list(walkers or e["walkers"])
    unknown = [n for n in names if n not in (c.get("walkers") or {})]
    if unknown:
        raise TagaError(f"entrain.walkers: {', '.join(unknown)} not among the config's walkers "
                        f"({', '.join(c.get('walkers') or {})})")
    out: dict[str, Any] = {"source": "Taga 1995 Part II (abstract): the step cycle entrained by a rhythmic input",
                           "input": LAYER, "protocol": {k: e[k] for k in DEFAULTS if k != "walkers"},
                           "walkers": {}}
    with tempfile.TemporaryDirectory(prefix="entrain-") as tmp:
        for n in names:
            model = str(ROOT / c["walkers"][n])
            out["walkers"][n] = measure_walker(n, model, c, jobs, Path(tmp))
    return out


def config(quick: bool, over: dict) -> dict:
    c = pconfig.load({"quick": "1" if quick else "0"})
    c["entrain"] = {**DEFAULTS, **(c.get("entrain") or {}), **{k: v for k, v in over.items() if v is not None}}
    return c


def table(res: dict) -> str:
    lines = []
    for n, w in res["walkers"].items():
        lines.append(f"{n}: natural stride {w['cycle']['stride_period']:.4f} s")
        for a in w["amplitudes"]:
            def span(r: dict) -> str:
                return "none" if r["min"] is None else f"{r['min']:.4f}-{r['max']:.4f} s" + \
                    ("" if r["contiguous"] else f" (not contiguous: {r['locked']})")
            n = len({r["period"] for r in a["runs"]})
            lines.append(f"  A={a['amplitude']:g}: locks {span(a['range'])} (from some onset: {span(a['range_any'])}); "
                         f"walks at {len(a['walks'])} of {n} periods")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, type=Path, help="entrain.json")
    ap.add_argument("--quick", default="0")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--walker", nargs="+", default=None, help="names of the config's walkers (default entrain.walkers)")
    ap.add_argument("--amplitudes", nargs="+", type=float, default=None)
    ap.add_argument("--ratios", nargs="+", type=float, default=None)
    ap.add_argument("--duration", type=float, default=None)
    ap.add_argument("--rejudge", type=Path, default=None,
                    help="an entrain.json judged again by the config's rule (last, tol, spread, phase_tol); no runs")
    a = ap.parse_args(argv)
    c = config(a.quick not in ("0", "", "false", "False"),
               {"amplitudes": a.amplitudes, "ratios": a.ratios, "duration": a.duration})
    try:
        if a.rejudge:
            old = safejson.read(a.rejudge)
            if int(old["protocol"]["last"]) != int(c["entrain"]["last"]):
                raise TagaError(f"{a.rejudge}: judged over {old['protocol']['last']} strides, the config "
                                f"{c['entrain']['last']}: rerun it")
            res = rejudge(old, {k: c["entrain"][k] for k in ("tol", "spread", "phase_tol")})
        else:
            res = measure(c, a.jobs, a.walker)
    except TagaError as err:
        print(f"entrain: {err}", file=sys.stderr)
        return 2
    a.out.parent.mkdir(parents=True, exist_ok=True)
    atomic.write_json(a.out, res, indent=1)
    print(table(res), file=sys.stderr)
    print(f"entrain: {a.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
