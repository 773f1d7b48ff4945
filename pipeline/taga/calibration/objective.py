"""The calibration objective: one summary.json in, named penalty terms out (all >= 0, lower is better).

Terms (pipeline/README.md, "Calibration"):
  survival   a fall or explosion ends the run early: 100 + 1000 x (1 - progress), where
             progress is the distance covered as a fraction of what a walker at the lowest
             target speed covers in the whole run, but no more than the fraction of the run
             survived: standing until the end, or diving forward, is no better than walking
  stalled    survived without walking forward (outcome stalled): 100 + 1000 x (1 - progress)
  speed      distance of the mean speed from the target band (m/s)
  period     distance of the stride period from the target band (s)
  states     global-state order violations after the start-up (sg1..sg6 each stride)
  upright    mean tilt of the HAT from vertical (rad)
  joints     how far joint angles leave human walking ranges (rad, summed over joints): the
             range must stay inside joint_ranges, and its minimum and maximum must each fall
             in the bands of joint_extremes (so that the joints also reach human flexion)
  torque     mean RMS joint torque, per 100 N m
  flight     fraction of the run after the start-up with neither foot on the ground (walking,
             not running, is the model's gait: thesis 3.7.2)
Each term is multiplied by its weight from the free-parameter file; the objective is the sum.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping

from ..client.trace import survived

TERMS = ["survival", "stalled", "speed", "period", "states", "upright", "joints", "torque", "flight"]


@dataclass
class Targets:
    speed: tuple[float, float] = (1.0, 1.6)
    period: tuple[float, float] = (0.9, 1.3)
    joint_ranges: dict[str, tuple[float, float]] = field(default_factory=dict)
    joint_extremes: dict[str, dict[str, tuple[float, float]]] = field(default_factory=dict)
    weights: dict[str, float] = field(default_factory=lambda: {t: 1.0 for t in TERMS})

    @classmethod
    def from_config(cls, cfg: Mapping[str, Any]) -> "Targets":
        w = {t: 1.0 for t in TERMS}
        w.update({k: float(v) for k, v in (cfg.get("weights") or {}).items()})
        unknown = set(w) - set(TERMS)
        if unknown:
            raise ValueError(f"objective.weights: unknown terms {sorted(unknown)} (known: {TERMS})")
        ext = {j: {k: tuple(b) for k, b in v.items()} for j, v in (cfg.get("joint_extremes") or {}).items()}
        for j, v in ext.items():
            if set(v) - {"min", "max"}:
                raise ValueError(f"objective.joint_extremes.{j}: bands for min and max only")
        return cls(speed=tuple(cfg.get("speed", (1.0, 1.6))), period=tuple(cfg.get("period", (0.9, 1.3))),
                   joint_ranges={k: tuple(v) for k, v in (cfg.get("joint_ranges") or {}).items()},
                   joint_extremes=ext, weights=w)


def band(x: float, lo: float, hi: float) -> float:
    return max(0.0, lo - x) + max(0.0, x - hi)


def terms(summary: Mapping[str, Any], tg: Targets) -> dict[str, float]:
    """Unweighted penalty terms of one run."""
    t = {k: 0.0 for k in TERMS}
    dur = float(summary.get("duration") or 1.0)
    outcome = summary.get("outcome")
    dist = max(0.0, float(summary.get("distance") or 0.0))
    tf = survived(summary)
    progress = min(dist / (tg.speed[0] * dur), tf / dur, 1.0)
    if outcome == "exploded":
        t["survival"] = 1100.0
    elif outcome == "fell":
        t["survival"] = 100.0 + 1000.0 * (1.0 - progress)
    if outcome == "stalled":
        t["stalled"] = 100.0 + 1000.0 * (1.0 - progress)
    v, per = summary.get("mean_speed"), summary.get("stride_period")
    t["speed"] = band(v, *tg.speed) if v is not None else 2.0
    t["period"] = band(per, *tg.period) if per is not None else 1.0
    t["states"] = float(summary.get("state_order_violations") or 0)
    tilt = summary.get("tilt_mean")
    t["upright"] = float(tilt) if tilt is not None else 1.0
    jr = summary.get("joint_angle_range")
    if jr:
        t["joints"] = sum(band(lo, *tg.joint_ranges[j]) + band(hi, *tg.joint_ranges[j])
                          for j, (lo, hi) in jr.items() if j in tg.joint_ranges)
        for j, (lo, hi) in jr.items():
            e = tg.joint_extremes.get(j) or {}
            if "min" in e:
                t["joints"] += band(lo, *e["min"])
            if "max" in e:
                t["joints"] += band(hi, *e["max"])
    else:
        t["joints"] = 1.0
    fl = summary.get("flight_time")
    t["flight"] = float(fl) / dur if fl is not None else 0.0
    jt = summary.get("joint_torque")
    if jt:
        t["torque"] = sum(x["rms"] for x in jt.values()) / len(jt) / 100.0
    else:
        t["torque"] = 1.0
    return t


def score(summary: Mapping[str, Any], tg: Targets) -> tuple[float, dict[str, float]]:
    t = terms(summary, tg)
    return sum(tg.weights[k] * v for k, v in t.items()), t
