"""Function checks: is a walker Taga's model in what it does?

    .venv/bin/python -m pipeline.taga.analysis.functions MODEL.yaml [--at 10] [--after 30] [--out DIR] [--jobs 2]

From steady walking at --at seconds, each knockout alone, then --after seconds more:
all neural connection weights x0 (w0 and every w^k), all sensory inputs x0, tau and tau' x0.01,
tau and tau' x2, the rhythmic coefficients x0. A walker whose gait is Taga's (a gait that emerges
from neural oscillators entrained with the body) loses its gait without its weights, its sensory
inputs or its neural dynamics, and its cadence follows tau (x2: slower, if it survives). Each
knockout's verdict: `falls` (with the time after the change) or `walks` (with cadence and speed
over its last strides against the baseline's). The walker is `Taga-like` when weights x0,
sensory x0 and tau x0.01 each make it fall and tau x2 does not keep (or raise) the cadence.

Contributions (Taga 1995 Fig. 12: the rhythmic torques bear the weight with hip and knee
extensors in early stance and propel with the ankle extensors in late stance; the impedance
torques keep the trunk and hips upright): from the baseline run's trace, per joint, the share of
its stance extensor torque (early and late halves of its own foot's stance) and of its positive
joint work that the rhythmic (Tr), impedance (Ti) and passive (Tp) terms give. Shares are sums of
each term over the samples where the total is extensor (or the power positive), divided by the
total's sum there: they add to 1, and a term working against the total has a negative share.
Extension is +T at hips, knees and ankles and -T at the trunk (the project's joints turn body1,
the thigh, the thigh, the foot and the HAT, clockwise by +T: c/README.md "Conventions").

Writes DIR/functions.json and prints a table; the runs go to DIR/<name>/. With --gait, the gait
card of the baseline's strides after the knockout time (pipeline/taga/analysis/gait.py, DIR/baseline/
gait.json and gait.png) when the baseline walks; its counts go into functions.json.
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

from ..client import atomic, yamltext
from ..client.runner import TagaError, run, taga_bin
from ..client.trace import Trace, read_trace
from . import bands, card as gaitcard, figure, gait

KNOCKOUTS: dict[str, tuple[str, float]] = {
    "weights_x0": ("weights", 0.0),
    "sensory_x0": ("feedback", 0.0),
    "tau_x0.01": ("time_constants", 0.01),
    "tau_x2": ("time_constants", 2.0),
    "rhythmic_x0": ("rhythmic", 0.0),
}
MUST_FALL = ("weights_x0", "sensory_x0", "tau_x0.01")


class FunctionsError(Exception):
    """A run could not be made or read: the CLI prints it and exits 2."""


def scenario_text(group: str, factor: float, at: float) -> str:
    return (f'source: "choice: a function check (pipeline/taga/analysis/functions.py)"\n'
            f"schedule:\n  - {{name: knockout, at: {{time: {yamltext.number(at)}}}, action: scale, group: {group}, "
            f"factor: {yamltext.number(factor)}}}\n")


def run_taga(taga: Path, model: Path, out: Path, duration: float, scenario: Path | None, trace: bool) -> dict:
    files = [model] + ([scenario] if scenario else [])
    try:
        return run(files, out=out, trace=trace, timeout=3600, binary=taga,
                   extra=["--duration", yamltext.number(duration), "--no-sync"])
    except TagaError as e:
        raise FunctionsError(f"taga run {' '.join(map(str, files))}: {e}") from e


def fall_time(summary: dict) -> float | None:
    f = summary.get("fall")
    if isinstance(f, dict):
        t = f.get("time", f.get("t"))
        return float(t) if t is not None else None
    return None


def cadence(summary: dict) -> float | None:
    per = summary.get("stride_period")
    return 120.0 / per if per else None


def verdict(base: dict, ko: dict, at: float) -> dict[str, Any]:
    """One knockout's verdict against the baseline's summary."""
    walks = ko.get("outcome") == "walking"
    out: dict[str, Any] = {"walks": walks, "outcome": ko.get("outcome")}
    if not walks:
        t = fall_time(ko)
        out["falls_after_s"] = None if t is None else round(t - at, 3)
        return out
    cb, ck = cadence(base), cadence(ko)
    sb, sk = base.get("mean_speed"), ko.get("mean_speed")
    out.update(cadence=ck, speed=sk,
               cadence_ratio=(ck / cb) if ck and cb else None,
               speed_ratio=(sk / sb) if sk and sb else None)
    return out


def taga_like(base: dict, verdicts: dict[str, dict]) -> dict[str, Any]:
    """Whether the gait needs its weights, sensory inputs and neural dynamics, and follows tau."""
    reasons = [f"{k} does not make it fall" for k in MUST_FALL if verdicts[k]["walks"] is True]
    slow = verdicts["tau_x2"]
    if slow["walks"] and slow.get("cadence_ratio") is not None and slow["cadence_ratio"] >= 1.0:
        reasons.append("tau x2 does not lower the cadence")
    walking = base.get("outcome") == "walking"
    if not walking:
        reasons.insert(0, "the baseline does not walk")
    return {"taga_like": walking and not reasons, "reasons": reasons}


def extension_sign(joint: str) -> float:
    return -1.0 if joint == "abdomen" else 1.0


def leg_of(joint: str) -> str | None:
    return "r" if joint.startswith("r_") else "l" if joint.startswith("l_") else None


TERMS = (("rhythmic", "Tr"), ("impedance", "Ti"), ("passive", "Tp"))


def shares(tr: Trace, joint: str, mask: np.ndarray, factor: np.ndarray | float) -> dict[str, float | None]:
    """Each term's share of sum(factor x T) over the samples of mask where factor x T > 0:
    factor = the extension sign (extensor torque) or the joint rate (positive power)."""
    total = factor * tr[f"T_{joint}"]
    sel = mask & (total > 0)
    den = float(total[sel].sum())
    if not sel.any() or den <= 0:
        return {name: None for name, _ in TERMS}
    return {name: float((factor * tr[f"{k}_{joint}"])[sel].sum()) / den for name, k in TERMS}


def stance_halves(tr: Trace, leg: str, window: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Samples of the leg's stance (its foot on) in window, split in each stance's first and second half."""
    on = tr[f"{leg}_on"] > 0
    early = np.zeros_like(on)
    late = np.zeros_like(on)
    i, n = 0, len(on)
    while i < n:
        if not on[i]:
            i += 1
            continue
        j = i
        while j < n and on[j]:
            j += 1
        mid = (i + j) // 2
        early[i:mid] = True
        late[mid:j] = True
        i = j
    return early & window, late & window


def contributions(tr: Trace, joints: list[str], t_from: float) -> dict[str, Any]:
    window = tr.t >= t_from
    out: dict[str, Any] = {}
    for j in joints:
        if not tr.has(f"T_{j}"):
            continue
        sign, leg = extension_sign(j), leg_of(j)
        early, late = stance_halves(tr, leg, window) if leg else (window, window)
        out[j] = {"stance_extensor": shares(tr, j, early | late, sign),
                  "early_stance_extensor": shares(tr, j, early, sign) if leg else None,
                  "late_stance_extensor": shares(tr, j, late, sign) if leg else None,
                  # positive work: P = T x d(angle)/dt > 0, each term's T_c x omega there
                  "positive_work": shares(tr, j, window, np.gradient(tr[f"th_{j}"], tr.t))}
    return out


def torque_joints(tr: Trace) -> list[str]:
    """The joints with torque columns that ever carry a torque (not a fixed joint's zeros)."""
    return [c[2:] for c in tr.columns if c.startswith("T_") and tr.has(f"Tr_{c[2:]}") and np.any(tr[c] != 0)]


def gait_card(run: Path, t_from: float) -> dict[str, Any]:
    """The gait card of a run's strides from t_from: its counts and failed checks."""
    try:
        card = gait.write_card(run, None, t_from, bands.CHECKS_FILE, png=True)
    except gaitcard.GaitInputError as e:
        return {"made": False, "why": str(e)}
    return {"made": True, "passed": card["checks_passed"], "total": card["checks_total"],
            "failed": [c["label"] for c in card["checks"] if not c["pass"]],
            "verdict": card.get("verdict"), "verdict_line": card.get("verdict_line"),
            # each check's value and verdict, for the report's side-by-side card of the walkers
            "checks": [{"id": c["id"], "label": c["label"], "objective": c.get("objective"), "pass": c["pass"],
                        "value": figure.fmt_value(c["value"], c["band"]), "band": figure.fmt_band(c["band"]), "unit": c["unit"]}
                       for c in card["checks"]]}


def check(taga: Path, model: Path, out: Path, at: float, after: float, jobs: int,
          gait: bool = False) -> dict[str, Any]:
    out.mkdir(parents=True, exist_ok=True)
    duration = at + after
    with tempfile.TemporaryDirectory() as tmp:
        scen = {}
        for name, (group, factor) in KNOCKOUTS.items():
            f = Path(tmp) / f"{name}.yaml"
            f.write_text(scenario_text(group, factor, at))
            scen[name] = f
        base = run_taga(taga, model, out / "baseline", duration, None, True)
        t_fall = fall_time(base)
        if t_fall is not None and t_fall <= at:  # nothing to knock out
            verdicts = {k: {"walks": None, "outcome": f"not run: the baseline fell at {t_fall:g} s"} for k in scen}
        else:
            with ThreadPoolExecutor(max_workers=max(1, jobs)) as ex:
                ko_f = {k: ex.submit(run_taga, taga, model, out / k, duration, f, False) for k, f in scen.items()}
                verdicts = {k: verdict(base, f.result(), at) for k, f in ko_f.items()}
    tr = read_trace(out / "baseline")
    result = {"model": str(model), "at": at, "after": after,
              "baseline": {"outcome": base.get("outcome"), "cadence": cadence(base), "speed": base.get("mean_speed")},
              "knockouts": verdicts, **taga_like(base, verdicts),
              "contributions": contributions(tr, torque_joints(tr), at)}
    if gait:
        result["gait_card"] = (gait_card(out / "baseline", at) if base.get("outcome") == "walking"
                               else {"made": False, "why": f"the baseline did not walk ({base.get('outcome')})"})
    atomic.write_text(out / "functions.json", json.dumps(result, indent=1) + "\n")
    return result


def fmt_share(d: dict | None) -> str:
    if not d:
        return " " * 17 + "-"
    if d.get("rhythmic") is None:
        return " " * 14 + "none"  # no extensor torque (no positive work) there
    return " ".join(f"{d[k]:+.2f}" for k in ("rhythmic", "impedance", "passive"))


def report(r: dict) -> str:
    b = r["baseline"]
    lines = [f"{r['model']}: baseline {b['outcome']}, cadence {b['cadence'] or float('nan'):.1f}/min, "
             f"speed {b['speed'] or float('nan'):.3f} m/s; knockouts at {r['at']} s, judged {r['after']} s later"]
    for k, v in r["knockouts"].items():
        if v["walks"] is None:
            lines.append(f"  {k:12s} {v['outcome']}")
        elif v["walks"]:
            lines.append(f"  {k:12s} walks: cadence x{v['cadence_ratio'] or float('nan'):.2f}, "
                         f"speed x{v['speed_ratio'] or float('nan'):.2f}")
        else:
            fa = v.get("falls_after_s")
            lines.append(f"  {k:12s} {v['outcome']}" + (f" {fa:.2f} s after the change" if fa is not None else ""))
    lines.append(f"  Taga-like: {'yes' if r['taga_like'] else 'no: ' + '; '.join(r['reasons'])}")
    g = r.get("gait_card")
    if g:
        lines.append(f"  gait card: {g['passed']} of {g['total']} checks pass" if g["made"] else f"  gait card: none ({g['why']})")
    lines.append("  shares (rhythmic impedance passive) of the extensor torque in early / late / all own stance "
                 "(none: no extensor torque there) and of positive work:")
    for j, c in r["contributions"].items():
        lines.append(f"  {j:9s} early {fmt_share(c['early_stance_extensor'])}   late {fmt_share(c['late_stance_extensor'])}"
                     f"   stance {fmt_share(c['stance_extensor'])}   work {fmt_share(c['positive_work'])}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("model", type=Path)
    ap.add_argument("--at", type=float, default=10.0, help="time of the knockout (s, default 10: steady walking)")
    ap.add_argument("--after", type=float, default=30.0, help="seconds after it to judge (default 30)")
    ap.add_argument("--out", type=Path, default=None, help="folder for the runs and functions.json "
                    "(default runs/functions/<model name>)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--gait", action="store_true", help="also the baseline's gait card (strides after --at)")
    ap.add_argument("--taga", type=Path, default=None, help="the simulator (default $TAGA_BIN, else build/taga)")
    a = ap.parse_args(argv)
    if not a.model.is_file():
        print(f"functions: {a.model}: no such file", file=sys.stderr)
        return 2
    if not (a.at > 0 and a.after > 0 and a.jobs >= 1):
        print("functions: --at and --after are > 0 s, --jobs >= 1", file=sys.stderr)
        return 2
    out = a.out or Path("runs") / "functions" / a.model.stem
    try:
        r = check(a.taga or taga_bin(), a.model, out, a.at, a.after, a.jobs, a.gait)
    except FunctionsError as e:
        print(f"functions: {e}", file=sys.stderr)
        return 2
    print(report(r))
    print(f"wrote {out / 'functions.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
