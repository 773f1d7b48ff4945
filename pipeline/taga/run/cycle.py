"""The walker's converged cycle, once per model (config `cycle`): the start of chapter 4.

The unchanged walk (the steady scenario with every run's settings, pconfig.cycle_sets) runs to
`cycle.at` seconds and saves its whole state there (`taga run --save-state`). Its gait must have
converged by then (summary `converged_at`, the limit-cycle rule of c/README.md), else the step
fails: an experiment that starts from a walker still in its start-up measures the start-up. A
second run, the same walk traced MEASURE_S seconds further, gives what the report says of the
cycle: the phase of the state within its stride (from the right heel strike before it), the gait
over the converged strides, and the mean global angle and its rate per global state over the
converged strides from `converged_at` to the run's end (thesis 4.5's method, symmetric states
averaged), beside the thesis's constants. The outputs are the state
and `cycle.json`; the rule's params are the runs' hashes, so a changed model makes both again.

    python -m pipeline.taga.run.cycle --out DIR [--quick 0|1] [--model M]
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from .. import pconfig
from ..client import atomic
from ..client.runner import TagaError, run
from ..client.trace import RunFileError, read_trace
from . import validate

MEASURE_S = pconfig.CYCLE_MEASURE_S


def per_state_means(t: np.ndarray, state: np.ndarray, values: np.ndarray, since: float) -> list[float | None]:
    """The mean of `values` in each global state 1..6 over the rows at or after `since`, and
    the symmetric states (1 and 4, 2 and 5, 3 and 6) averaged, as thesis 4.5 did."""
    sel = t >= since
    raw = []
    for k in range(1, 7):
        m = sel & (state == k)
        raw.append(float(values[m].mean()) if m.any() else None)
    out: list[float | None] = []
    for k in range(6):
        a, b = raw[k % 3], raw[k % 3 + 3]
        out.append(None if a is None or b is None else round(0.5 * (a + b), 4))
    return out


def describe(summary: dict, trace_dir: Path, at: float, saved: float) -> dict:
    """What cycle.json says of the cycle saved at `saved` s: its phase, the gait, the per-state means."""
    strikes = [x for x in (summary.get("return_map") or {}).get("times") or [] if isinstance(x, (int, float))]
    before = [x for x in strikes if x <= at]
    period = summary.get("stride_period")
    before = [x for x in strikes if x <= saved]
    phase = (saved - before[-1]) / period if before and period else None
    tr = read_trace(trace_dir)
    since = float(summary.get("converged_at") or at)
    t, st = tr.t, tr["state"].astype(int)
    return {"time": saved, "at": at,
            "converged_at": summary.get("converged_at"), "strike_before": before[-1] if before else None,
            "phase": None if phase is None else round(phase, 4), "mean_speed": summary.get("mean_speed"),
            "stride_period": period, "params_hash": summary.get("params_hash"), "version": summary.get("version"),
            "per_state": {"from": since, "phi": per_state_means(t, st, tr["phi"], since),
                          "dphi": per_state_means(t, st, tr["dphi"], since)}}


def make(c: dict, out: Path) -> int:
    at = pconfig.cycle_at(c)
    if at is None:
        print("cycle: the config has no `cycle` block", file=sys.stderr)
        return 2
    files = [c["model"], "params/thesis/steady.yaml"]
    sets = pconfig.cycle_sets(c)
    out.mkdir(parents=True, exist_ok=True)
    state = out / "cycle.state"
    try:
        s = run(files, sets, out=out / "run", extra=["--save-state", str(state) + ".part"])
        longer = [kv for kv in sets if kv[0] != "run.duration"] + [("run.duration", at + MEASURE_S)]
        traced = run(files, longer + [("run.trace_every", "0.005")], out=out / "traced", trace=True)
    except TagaError as e:
        print(f"cycle: {c['model']}: the walk to {at:g} s failed: {e}", file=sys.stderr)
        return 2
    conv = s.get("converged_at")
    if s.get("outcome") != "walking" or conv is None or conv > at:
        print(f"cycle: {c['model']}: its gait has not converged by cycle.at = {at:g} s (outcome {s.get('outcome')}, "
              f"converged_at {conv}): an experiment from there would measure the start-up; raise cycle.at",
              file=sys.stderr)
        return 2
    try:
        info = describe(traced, out / "traced", at, s["state_saved"]["time"])
    except (RunFileError, KeyError) as e:
        print(f"cycle: {c['model']}: the traced walk cannot be read ({e})", file=sys.stderr)
        return 2
    info["state"] = str(state)
    Path(str(state) + ".part").replace(state)
    atomic.write_json(out / "cycle.json", info, indent=1)
    print(f"cycle: {c['model']}: converged at {conv:.2f} s; the state at {info['time']:.3f} s, "
          f"{info['phase']:.2f} of a stride after a right heel strike; {out}/cycle.json", file=sys.stderr)
    return 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, type=Path, help="the folder of cycle.state and cycle.json")
    ap.add_argument("--results", default=None)
    validate.add_config_args(ap)
    a = ap.parse_args(argv)
    return validate.guarded("cycle", lambda: make(validate.config_from_args(a), a.out))


if __name__ == "__main__":
    sys.exit(main())
