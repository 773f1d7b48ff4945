"""A calibration objective built on the gait card: does the candidate walk like a person?

    .venv/bin/python -m pipeline.taga.calibration.gaitobjective FILE... [--set PATH=VALUE]... [--duration S]
        [--out DIR] [--last N] [--from T] [--png]

runs one candidate (`taga run`, trace every 1 ms), computes its gait card in-process
(pipeline/taga/analysis/gait.py, the checks of params/sources/gait-checks.yaml) and prints the card's
checks and the objective's terms. `evaluate()` is what a search calls.

Terms (all >= 0, lower is better):
  survival  a fall or explosion: 1000 + 1000 x (1 - survived / duration); no other term counts
  nocard    survived but not walking forward (no complete stride to judge, or a card speed below
            MIN_SPEED): 300 + 300 x (1 - distance / (MIN_SPEED x duration)), clipped to [300, 600];
            the checks are not counted, so that a backward or standing shuffle never pays
  checks    for every check of the card marked `objective: allowed` in gait-checks.yaml (the
            held-out ones are never scored: they are a test), the distance of its value outside
            the band (at the card's speed for a speed-dependent band) divided by a scale (the
            band's width when it has one, else SCALES[id]); a check that matches several values
            (each foot, each joint) counts their mean violation
  failed    the number of allowed checks that fail (a small step on top of the smooth distances)
  speed     |speed - target| / 0.3 (target speed 1.2 m/s)
  cot       mechanical cost of transport / 0.25
  passive   mean over joints of the passive-limit torque share (RMS Tp / RMS T)
  track     mean over the human key points of the joint angles (gait-checks.yaml `keypoints`, NORMS.md)
            of the mean curve's distance from the key point's band inside its window, over 10 deg
            (a tracking term on the normalised joint curves, sources/METHODS.md); weight 0 unless set
Weights: WEIGHTS below, scales: SCALES below; a calibration stage of `kind: gait`
(pipeline/taga/calibration/calibrate.py) overrides either with its `weights:` and `scales:`.
"""
from __future__ import annotations

import argparse
import functools
import json
import math
import shutil
import sys
import tempfile
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np
import yaml

from ..analysis import bands, card as gaitcard, figure
from ..client.runner import TagaError, resolve, run, taga_bin
from ..client.trace import read_events, read_params, read_summary, read_trace, survived

# scales of the open-ended checks (the unit of the value; one scale = one unit of penalty)
SCALES: dict[str, float] = {
    "speed": 0.5, "cadence": 35.0, "stride_length": 0.1, "flight": 0.02, "stance": 10.0, "double_support": 16.0,
    "hip_flexion_heel_strike": 10.0, "hip_range": 10.0, "knee_swing_peak": 15.0, "knee_stance_peak": 20.0,
    "knee_extension_stop": 20.0, "ankle_range": 20.0, "heel_strike_first": 30.0, "heel_loaded": 20.0,
    "vertical_force": 0.5, "penetration": 0.01, "passive_limit_share": 0.2, "peak_joint_torque": 2.0,
    "cost_of_transport": 0.25,
}
WEIGHTS: dict[str, float] = {"survival": 1.0, "nocard": 1.0, "checks": 1.0, "failed": 0.3, "speed": 1.0,
                             "cot": 0.5, "passive": 1.0, "track": 0.0}
TRACK_SCALE_DEG = 10.0
TARGET_SPEED = 1.2
MIN_SPEED = 0.6
TRACE_EVERY = 0.001


def load_run(d: Path) -> gaitcard.Run:
    """A candidate's run as the card reads it, however short (trace.py's readers)."""
    summary = read_summary(d) if (d / "summary.json").is_file() else None
    return gaitcard.Run(d, read_trace(d), read_events(d), read_params(d), summary)


@functools.lru_cache(maxsize=32)
def model_columns(files: tuple[str, ...], binary: str) -> tuple[str, ...]:
    """The card's trace columns for a model and its scenario files (`taga resolve`, once per
    files): what a candidate's run writes (`taga run --trace-columns`). A candidate's sets change
    numbers, not which joints and contacts there are; `evaluate` checks the run's own columns."""
    return tuple(gaitcard.columns_needed(resolve(files, binary=Path(binary))))


def violation(v: Any, band: list, scale: float) -> float:
    if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v):
        return 3.0
    lo, hi = band
    if lo is not None and hi is not None and hi > lo:
        scale = hi - lo
    d = 0.0
    if lo is not None and v < lo:
        d = lo - v
    if hi is not None and v > hi:
        d = v - hi
    return min(d / scale, 20.0)


def check_terms(card: dict, checks: dict, scales: Mapping[str, float] = SCALES) -> tuple[float, int, dict[str, float]]:
    """The allowed checks' violations (the held-out ones are not read)."""
    total, failed, per = 0.0, 0, {}
    speed = bands.card_speed(card)
    for c in bands.allowed_checks(checks):
        vals = bands.lookup(card, c["value"])
        band = bands.band_at(c, speed)
        if not vals:
            x = 3.0
        else:
            x = float(np.mean([violation(v, band, scales.get(c["id"], 1.0)) for v in vals.values()]))
        ok = bool(vals) and all(bands.in_band(v, band) for v in vals.values())
        failed += not ok
        per[c["id"]] = round(x, 4)
        total += x
    return total, failed, per


def track_term(card: dict, checks: dict) -> float:
    """Mean distance (over TRACK_SCALE_DEG) of the joint curves from the human key points."""
    kin = card.get("kinematics") or {}
    ds: list[float] = []
    for joint, points in (checks.get("keypoints") or {}).items():
        if joint == "source":
            continue
        curves = [np.asarray(kin[side][joint]["curve"]["mean"], dtype=float)
                  for side in kin if isinstance(kin.get(side), dict) and (kin[side].get(joint) or {}).get("curve")]
        if not curves:
            ds += [3.0] * len(points)
            continue
        c = np.mean(curves, axis=0)
        pct = np.linspace(0.0, 100.0, len(c))
        for k in points:
            (p0, p1), (lo, hi) = k["pct"], k["deg"]
            w = c[(pct >= p0 - 1.0) & (pct <= p1 + 1.0)]
            d = np.maximum(lo - w, 0.0) + np.maximum(w - hi, 0.0)
            ds.append(float(np.mean(d)) / TRACK_SCALE_DEG)
    return float(np.mean(ds)) if ds else 3.0


def score(summary: Mapping[str, Any], card: dict | None, checks: dict, duration: float,
          weights: Mapping[str, float] = WEIGHTS, target_speed: float = TARGET_SPEED,
          scales: Mapping[str, float] = SCALES) -> tuple[float, dict]:
    t: dict[str, Any] = {k: 0.0 for k in WEIGHTS}
    outcome = summary.get("outcome")
    if outcome in ("fell", "exploded"):
        t["survival"] = 1000.0 + 1000.0 * (1.0 - min(1.0, survived(summary) / duration))
    elif card is None or not (((card.get("spatiotemporal") or {}).get("speed") or {}).get("mean") or 0.0) >= MIN_SPEED:
        prog = max(0.0, min(1.0, float(summary.get("distance") or 0.0) / (MIN_SPEED * duration)))
        t["nocard"] = 300.0 + 300.0 * (1.0 - prog)
    else:
        t["checks"], t["failed"], t["per_check"] = check_terms(card, checks, scales)
        v = ((card.get("spatiotemporal") or {}).get("speed") or {}).get("mean")
        t["speed"] = abs(v - target_speed) / 0.3 if v is not None else 3.0
        cot = ((card.get("energetics") or {}).get("cost_of_transport") or {}).get("mean")
        t["cot"] = cot / 0.25 if cot is not None and math.isfinite(cot) else 3.0
        sh = [x.get("passive_share") for x in (card.get("torques") or {}).values() if isinstance(x, dict)]
        shares = [float(x) for x in sh if isinstance(x, (int, float)) and math.isfinite(x)]
        t["passive"] = float(np.mean(shares)) if shares else 1.0
        t["track"] = track_term(card, checks) if weights.get("track", 0.0) else 0.0
        t["passed"] = len(bands.allowed_checks(checks)) - t["failed"]
    f = sum(weights.get(k, 0.0) * float(t[k]) for k in WEIGHTS)
    return f, t


def run_candidate(files: Sequence[str | Path], sets: Mapping[str, Any], out: Path, duration: float,
                  timeout: float = 600.0, sync: bool = True, columns: Sequence[str] | None = None) -> dict:
    """One candidate through runner.run, traced every TRACE_EVERY s, a fall ending the run at once;
    only the trace `columns` when given (else all)."""
    sets = {**sets, "run.duration": duration, "run.trace_every": TRACE_EVERY, "outcome.stop_after_fall": 0.0}
    extra = ([] if sync else ["--no-sync"]) + (["--trace-columns", ",".join(columns)] if columns else [])
    return run(files, sets, out=out, trace=True, timeout=timeout, extra=extra)


def card_columns(files: Sequence[str | Path]) -> tuple[str, ...] | None:
    """The columns a temporary candidate's trace needs (model_columns); None (the whole trace)
    when `taga resolve` refuses the files, so that the run itself reports why."""
    try:
        return model_columns(tuple(map(str, files)), str(taga_bin()))
    except TagaError:
        return None


def missing_columns(r: gaitcard.Run) -> list[str]:
    return [c for c in gaitcard.required_columns(r) if not r.trace.has(c)]


def evaluate(files: Sequence[str | Path], sets: Mapping[str, Any], duration: float, checks: dict,
             keep: Path | None = None, weights: Mapping[str, float] = WEIGHTS, last: int | None = None,
             t_from: float | None = None, scales: Mapping[str, float] = SCALES,
             target_speed: float = TARGET_SPEED) -> tuple[float, dict, dict | None]:
    """Run one candidate and score it; keep the run folder at `keep` (else a temporary one)."""
    tmp = Path(tempfile.mkdtemp(prefix="gaitobj-")) if keep is None else keep
    tmp.mkdir(parents=True, exist_ok=True)
    # a kept run has the whole trace and its fsyncs; a temporary one (a search's candidate) is
    # unsynced and traces only the columns the card reads (63 of 187 on the human walkers: a
    # third of the text to write and to read back), or all, should its own parameters need
    # more than the model's
    cols = card_columns(files) if keep is None else None
    try:
        try:
            s = run_candidate(files, sets, tmp, duration, sync=keep is not None, columns=cols)
        except TagaError as e:
            return 5000.0, {"error": str(e)[:200]}, None
        card = None
        if s.get("outcome") not in ("fell", "exploded"):
            try:
                r = load_run(tmp)
                if cols and missing_columns(r):
                    s = run_candidate(files, sets, tmp, duration, sync=False)
                    r = load_run(tmp)
                card = gaitcard.clean(gaitcard.gait_card(r, last, t_from))
            except (gaitcard.GaitInputError, ValueError, IndexError, KeyError, ZeroDivisionError) as e:
                card = None
                s = {**s, "card_error": str(e)[:200]}
        f, t = score(s, card, checks, duration, weights, target_speed, scales)
        t["walked_s"] = survived(s)
        return f, t, card
    finally:
        if keep is None:
            shutil.rmtree(tmp, ignore_errors=True)


def brief(card: dict | None, checks: dict) -> str:
    if card is None:
        return "(no card)"
    rows = bands.evaluate_checks(card, checks)
    return "\n".join(f"{'pass' if r['pass'] else 'FAIL'}  {r['id']:24s} {figure.fmt_value(r['value'], r['band']):>26s}"
                     f"  band {figure.fmt_band(r['band'])}" for r in rows)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m pipeline.taga.calibration.gaitobjective", description=__doc__.split("\n\n")[0])
    ap.add_argument("files", nargs="+")
    ap.add_argument("--set", dest="sets", action="append", default=[], metavar="PATH=VALUE")
    ap.add_argument("--duration", type=float, default=20.0)
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument("--last", type=int, default=None)
    ap.add_argument("--from", dest="t_from", type=float, default=None)
    a = ap.parse_args(argv)
    sets = {}
    for s in a.sets:
        p, _, v = s.partition("=")
        sets[p] = yaml.safe_load(v)
    checks = bands.load_checks()
    f, t, card = evaluate(a.files, sets, a.duration, checks, keep=a.out, last=a.last, t_from=a.t_from)
    print(brief(card, checks))
    print(json.dumps({"f": round(f, 3), **{k: (round(v, 3) if isinstance(v, float) else v) for k, v in t.items()}}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
