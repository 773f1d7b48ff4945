"""The gait card (pipeline/taga/analysis/gait.py): a posed synthetic walker with known answers, its
command line, and the card of a short real run of the 1995 walker."""
from __future__ import annotations

import csv
import functools
import json
import math
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from helpers import MODEL95, ROOT, SANITIZED

from pipeline.taga.analysis import bands, card as gaitcard, gait
from pipeline.taga.calibration import gaitobjective

# ---- the posed walker ---------------------------------------------------------------------
T = 1.0                    # stride time (s)
V = 1.2                    # forward speed (m/s)
DT = 0.001                 # trace interval (s)
DURATION = 7.2
STANCE = 0.62              # stance fraction of each foot
HEEL_OFF, FOOT_FLAT = 0.30, 0.08
BW_PEAK, SPIKE = 1.2, 2.0  # half-sine vertical force peak, 4 ms impact spike (BW)
HIP_MEAN, HIP_AMP = 10.0, 20.0        # hip flexion 10 + 20 cos(2 pi phase): 30 at heel strike, range 40
KNEE_PEAK_PCT = 72.0                   # knee flexion 30 + 30 cos(2 pi (phase - 0.72)): 60 at 72 %, 0 at 22 %
ANKLE_AMP = 15.0                       # dorsiflexion 15 sin(2 pi phase): range 30
TRUNK_AMP, COM_AMP = 2.0, 0.02         # deg, m: ranges 4 deg and 4 cm
TOE_FIRST_LEFT = 4.5                   # the one touchdown that lands toe first
HIP_TR, KNEE_TP = 30.0, -150.0         # hip rhythmic amplitude (N m); knee limit pulse (N m)
KNEE_STOP = 0.04                       # ... over 4 % of the cycle, the knee straight
SEGS = {"hat": (34.0, 0.70), "pelvis": (9.0, 0.10), "r_thigh": (6.5, 0.42), "l_thigh": (6.5, 0.42),
        "r_shank": (3.0, 0.42), "l_shank": (3.0, 0.42), "r_foot_rear": (0.3, 0.1), "l_foot_rear": (0.3, 0.1),
        "r_foot_front": (0.7, 0.2), "l_foot_front": (0.7, 0.2)}
MASS = sum(m for m, _ in SEGS.values())
G = 9.81
BW = MASS * G
REAR_ANGLE = 3 * math.pi / 4                     # the heel 45 deg behind and below the ankle
FRONT_ANGLE = math.asin(0.1 * math.sin(REAR_ANGLE) / 0.2)   # toe at the heel's height: sole flat
NEUTRAL = REAR_ANGLE - math.pi / 2               # sole flat with the shank vertical: pi/4
ANKLE_HEIGHT = 0.1 * math.sin(REAR_ANGLE)
HEIGHT = 0.70 + 0.10 + 0.42 + 0.42 + ANKLE_HEIGHT


# The variants of the posed walker: `human` moves the hip and ankle peaks to NORMS.md's
# points of the cycle, gives the vertical force two humps, lifts the swing foot and keeps the
# feet out of the ground; `tilt` tilts the pelvis forward by that many degrees (the hip's joint
# angle unchanged, the thigh in space further back); `recontact` puts each right foot down again,
# behind the left, soon after its toe off; `spike` gives the vertical force a single hump after an
# impact spike and a dip (the one-hump force).
PELVIS_TILT = 15.0                      # deg, forward
RECONTACT = (0.03, 0.10)                # the right foot down again from 3 to 10 % of the cycle after toe off
HUMAN_HIP = (52.0, -10.0, 88.0, 30.0)   # (% at peak extension, deg, % at peak flexion, deg)
HUMAN_ANKLE = (62.0, -17.5, 48.0, 10.0)  # (% at peak plantarflexion, deg, % at peak dorsiflexion, deg)
HUMPS = (1.18, 0.40)                    # vertical force A sin(pi s) + B sin(3 pi s) over stance s: trough A - B
LIFT = 0.02                             # swing foot lift (m), a half sine over swing
SPIKE_HUMP = (1.11, 1.2, 0.015, 0.012)  # one hump of 1.11 BW; impact of 1.2 BW at 15 ms, 12 ms wide
FOOT_AHEAD = 0.3                        # where a foot lands, ahead of the centre of gravity (m)


def phase(t: np.ndarray, side: str) -> np.ndarray:
    return np.mod(t / T - (0.5 if side == "l" else 0.0), 1.0)


def peaks(ph, p_min, v_min, p_max, v_max):
    """A periodic curve with one minimum v_min at p_min % and one maximum v_max at p_max %, half
    cosines between them."""
    a, b = p_min / 100, p_max / 100
    up = np.mod(ph - a, 1.0)                 # from the minimum on
    span = np.mod(b - a, 1.0)
    rise = 0.5 - 0.5 * np.cos(np.pi * np.clip(up / span, 0, 1))
    fall = 0.5 + 0.5 * np.cos(np.pi * np.clip((up - span) / (1 - span), 0, 1))
    return v_min + (v_max - v_min) * np.where(up <= span, rise, fall)


def hip_flex(ph, human=False):
    return peaks(ph, *HUMAN_HIP) if human else HIP_MEAN + HIP_AMP * np.cos(2 * np.pi * ph)


def knee_flex(ph): return 30.0 + 30.0 * np.cos(2 * np.pi * (ph - KNEE_PEAK_PCT / 100))


def ankle_dorsi(ph, human=False):
    return peaks(ph, *HUMAN_ANKLE) if human else ANKLE_AMP * np.sin(2 * np.pi * ph)


def torque_terms(t: np.ndarray, side: str, joint: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    ph = phase(t, side)
    if joint == "hip":
        return HIP_TR * np.sin(2 * np.pi * ph), 0 * t, 0 * t
    if joint == "knee":
        return 20 * np.sin(2 * np.pi * ph), 10 * np.cos(2 * np.pi * ph), np.where((ph >= 0.20) & (ph < 0.20 + KNEE_STOP), KNEE_TP, 0.0)
    return 40 * np.cos(2 * np.pi * ph), 15 * np.sin(2 * np.pi * ph), 0 * t


def joint_angle(t: np.ndarray, side: str, joint: str, human: bool = False) -> np.ndarray:
    ph = phase(t, side)
    return {"hip": -np.radians(hip_flex(ph, human)), "knee": -np.radians(knee_flex(ph)),
            "ankle": NEUTRAL - np.radians(ankle_dorsi(ph, human))}[joint]


def joint_rate(t: np.ndarray, side: str, joint: str) -> np.ndarray:
    """d th/dt of joint_angle, by hand."""
    ph, w = phase(t, side), 2 * np.pi / T
    return {"hip": np.radians(HIP_AMP) * w * np.sin(2 * np.pi * ph),
            "knee": np.radians(30.0) * w * np.sin(2 * np.pi * (ph - KNEE_PEAK_PCT / 100)),
            "ankle": -np.radians(ANKLE_AMP) * w * np.cos(2 * np.pi * ph)}[joint]


def vertical_shape(s: np.ndarray, shape: str = "sine") -> np.ndarray:
    """The vertical force (BW) over stance s in [0, 1) (before the default walker's 4 ms spike)."""
    sc = np.clip(s, 0, 1)
    if shape == "humps":
        return HUMPS[0] * np.sin(np.pi * sc) + HUMPS[1] * np.sin(3 * np.pi * sc)
    if shape == "spike":
        hump, imp, at, width = SPIKE_HUMP
        return hump * np.sin(np.pi * sc) ** 2 + imp * np.exp(-(((sc * STANCE * T) - at) / width) ** 2)
    return BW_PEAK * np.sin(np.pi * sc)


def stance_forces(t: np.ndarray, side: str, shape: str = "sine") -> dict[str, np.ndarray]:
    ph = phase(t, side)
    s = ph / STANCE
    on = s < 1
    fy = np.where(on, vertical_shape(s, shape), 0.0)
    fy = fy + np.where((ph >= 0.02) & (ph < 0.024), SPIKE, 0.0)
    fx = np.where(on, -0.2 * np.sin(2 * np.pi * np.clip(s, 0, 1)), 0.0)
    heel = np.where(ph < FOOT_FLAT, 1.0, np.where(ph < HEEL_OFF, 0.5, 0.0))
    if side == "l":   # the touchdown at TOE_FIRST_LEFT lands on the toe
        first = (t >= TOE_FIRST_LEFT - 1e-9) & (t < TOE_FIRST_LEFT + FOOT_FLAT * T)
        heel = np.where(first, 0.0, heel)
    return {"y": fy * BW, "x": fx * BW, "heel": fy * heel * BW, "toe": fy * (1 - heel) * BW}


def foot_x(t: np.ndarray, side: str) -> np.ndarray:
    """A foot's forward position: still in stance where it landed, FOOT_AHEAD ahead of the centre of
    gravity at its heel strike, then carried one stride forward over the swing (smoothly)."""
    ph = phase(t, side)
    landed = V * (t - ph * T) + FOOT_AHEAD
    u = np.clip((ph - STANCE) / (1 - STANCE), 0, 1)
    return landed + V * T * (0.5 - 0.5 * np.cos(np.pi * u))


def swing_lift(t: np.ndarray, side: str) -> np.ndarray:
    ph = phase(t, side)
    u = (ph - STANCE) / (1 - STANCE)
    return np.where(u > 0, LIFT * np.sin(np.pi * np.clip(u, 0, 1)), 0.0)


def contact_y(t: np.ndarray, name: str, human: bool = False) -> np.ndarray:
    if human:
        return 0.01 + swing_lift(t, name[0])
    if name == "r_heel":
        return 0.03 + 0.035 * np.sin(2 * np.pi * t)          # lowest -0.005: 1.5 cm of sphere overlap
    if name == "r_toe":
        ph = phase(t, "r")
        return np.where((ph > 0.3) & (ph < 0.4), -0.01, 0.01)  # -0.01: 2 cm, the deepest
    return 0.01 + 0 * t


def params() -> dict:
    lim = {"k": 100.0, "b": 1.0, "damping": "constant", "spring": "linear"}
    joints = {"abdomen": {"type": "hinge", "body1": "hat", "at1": "bottom", "body2": "pelvis", "at2": "top",
                          "reaction": True, "limit": {"lower": -0.4, "upper": 0.4, **lim}}}
    for s in "rl":
        joints[f"{s}_hip"] = {"type": "hinge", "body1": f"{s}_thigh", "at1": "top", "body2": "pelvis", "at2": "bottom",
                              "reaction": True, "limit": {"lower": -1.3, "upper": 0.35, **lim}}
        joints[f"{s}_knee"] = {"type": "hinge", "body1": f"{s}_thigh", "at1": "bottom", "body2": f"{s}_shank",
                               "at2": "top", "reaction": True, "limit": {"lower": -2.4, "upper": 0.0, **lim}}
        joints[f"{s}_ankle"] = {"type": "hinge", "body1": f"{s}_foot_rear", "at1": "top", "body2": f"{s}_shank",
                                "at2": "bottom", "reaction": True, "limit": {"lower": 0.3, "upper": 1.2, **lim}}
        joints[f"{s}_foot"] = {"type": "fixed", "body1": f"{s}_foot_rear", "at1": "top", "body2": f"{s}_foot_front",
                               "at2": "top", "reaction": True}
    contacts = {f"{s}_{p}": {"segment": f"{s}_foot_{'rear' if p == 'heel' else 'front'}", "at": "bottom",
                             "radius": 0.01, "foot": {"r": "right", "l": "left"}[s]}
                for s in "rl" for p in ("heel", "toe")}
    return {"model": {"name": "posed"}, "world": {"g": G, "ground": {"model": "ode_contact"}},
            "segments": {k: {"mass": m, "length": L, "com": 0.5} for k, (m, L) in SEGS.items()},
            "joints": joints, "contacts": contacts,
            "initial": {"angles": {f"{s}_foot_{p}": (REAR_ANGLE if p == "rear" else FRONT_ANGLE)
                                   for s in "rl" for p in ("rear", "front")}},
            "numerics": {"angular_velocity_filter": {"mode": "bodies", "alpha": 0.9}},
            "outcome": {"fall": {"tilt_segment": "hat"}, "measure": {"settle_time": 1.0, "last_cycles": 4}}}


def write_posed_run(d: Path, human: bool = False, tilt: float = 0.0, recontact: bool = False,
                    spike: bool = False) -> Path:
    """The posed walker's run folder; the options are its variants (above)."""
    d.mkdir(parents=True, exist_ok=True)
    t = np.round(np.arange(0, DURATION + DT / 2, DT), 9)
    cols: dict[str, np.ndarray] = {"t": t}
    ph = phase(t, "r")
    cols["hat_th"] = np.pi / 2 + np.radians(TRUNK_AMP) * np.sin(4 * np.pi * ph)
    cols["pelvis_th"] = np.pi / 2 + np.radians(tilt) + 0 * t      # forward tilt: the pelvis's top ahead
    for s in "rl":   # thigh = pelvis + hip joint angle (th_hip = angle(thigh) - angle(pelvis))
        cols[f"{s}_thigh_th"] = cols["pelvis_th"] + joint_angle(t, s, "hip", human)
    for seg in ("r_foot_rear", "r_foot_front", "l_foot_rear", "l_foot_front"):
        name = seg[0] + ("_heel" if "rear" in seg else "_toe")
        x = foot_x(t, seg[0]) + (0.1 if "front" in seg else -0.05)
        y = contact_y(t, name, human)
        cols |= {f"{seg}_top_x": x - 0.05, f"{seg}_top_y": y + 0.07, f"{seg}_bot_x": x, f"{seg}_bot_y": y}
    cols["cog_x"] = V * t
    cols["cog_y"] = 0.9 + COM_AMP * np.cos(4 * np.pi * ph)
    zero = 0 * t
    cols |= {"T_abdomen": zero, "Tr_abdomen": zero, "Ti_abdomen": zero, "Tp_abdomen": zero, "th_abdomen": zero}
    for s in "rl":
        for j in ("hip", "knee", "ankle"):
            tr, ti, tp = torque_terms(t, s, j)
            cols |= {f"T_{s}_{j}": tr + ti + tp, f"Tr_{s}_{j}": tr, f"Ti_{s}_{j}": ti, f"Tp_{s}_{j}": tp,
                     f"th_{s}_{j}": joint_angle(t, s, j, human)}
        f = stance_forces(t, s, "spike" if spike else "humps" if human else "sine")
        cols |= {f"grf_{s}_x": f["x"], f"grf_{s}_y": f["y"], f"F_{s}_heel_y": f["heel"], f"F_{s}_toe_y": f["toe"]}
    names = list(cols)
    np.savetxt(d / "trace.csv", np.column_stack([cols[n] for n in names]), delimiter=",",
               header=",".join(names), comments="", fmt="%.9g")
    ev = []
    for k in range(8):
        for side, t0 in (("right", k * T), ("left", (k + 0.5) * T)):
            if t0 <= DURATION:
                ev.append((t0, "touchdown", side))
            if t0 + STANCE * T <= DURATION:
                ev.append((t0 + STANCE * T, "liftoff", side))
            if recontact and side == "right" and t0 + (STANCE + RECONTACT[1]) * T <= DURATION:
                ev += [(t0 + (STANCE + RECONTACT[0]) * T, "touchdown", side),
                       (t0 + (STANCE + RECONTACT[1]) * T, "liftoff", side)]
    ev.append(((STANCE - 0.5) * T, "liftoff", "left"))   # the left foot was down at t = 0
    with (d / "events.csv").open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["t", "kind", "detail"])
        for row in sorted(ev):
            w.writerow([f"{row[0]:.6f}", row[1], row[2]])
    (d / "params.resolved.yaml").write_text(yaml.safe_dump(params()))
    (d / "summary.json").write_text(json.dumps({"outcome": "walking", "fall": None}))
    return d


@pytest.fixture(scope="module")
def posed(tmp_path_factory) -> tuple[Path, dict]:
    d = write_posed_run(tmp_path_factory.mktemp("posed") / "run")
    return d, gait.write_card(d, png=False)   # its figure: test_the_posed_card_draws_its_figure (slow)


# ---- the posed walker's card ----------------------------------------------------------------

def test_strides_are_the_last_n_after_the_settle_time(posed):
    _, c = posed
    assert c["analysis"]["strides"]["right"] == [[3.0, 4.0], [4.0, 5.0], [5.0, 6.0], [6.0, 7.0]]
    assert c["analysis"]["strides"]["left"] == [[2.5, 3.5], [3.5, 4.5], [4.5, 5.5], [5.5, 6.5]]
    d, _ = posed
    c2 = gaitcard.gait_card(gaitcard.load_run(d), last=2, t_from=1.0)
    assert c2["analysis"]["strides"]["right"] == [[5.0, 6.0], [6.0, 7.0]]


def test_body_geometry_and_ankle_neutral(posed):
    _, c = posed
    assert c["body"]["mass"] == pytest.approx(MASS)
    assert c["body"]["height"] == pytest.approx(HEIGHT, abs=1e-9)
    assert c["conventions"]["ankle_neutral_sole"]["right"] == pytest.approx(NEUTRAL, abs=1e-9)
    assert c["conventions"]["ankle_neutral_toe_line"]["left"] == pytest.approx(REAR_ANGLE - FRONT_ANGLE - math.pi / 2)


def test_spatiotemporal(posed):
    _, c = posed
    st = c["spatiotemporal"]
    assert st["speed"]["mean"] == pytest.approx(V, rel=1e-6)
    assert st["speed"]["sd"] == pytest.approx(0, abs=1e-6)
    assert st["cadence"]["mean"] == pytest.approx(120.0, rel=1e-6)
    assert st["stride_time"]["mean"] == pytest.approx(T)
    assert st["stride_length"]["mean"] == pytest.approx(V * T, rel=1e-6)
    assert st["stride_length_per_height"]["mean"] == pytest.approx(V * T / HEIGHT, rel=1e-6)
    assert st["double_support_pct"]["mean"] == pytest.approx(2 * (STANCE - 0.5) * 100, abs=1e-6)
    assert st["flight_time"]["max"] == pytest.approx(0, abs=1e-9)
    for side in ("right", "left"):
        assert c["stance"][side]["stance_pct"]["mean"] == pytest.approx(STANCE * 100, abs=1e-6)
        assert c["stance"][side]["swing_pct"]["mean"] == pytest.approx(100 - STANCE * 100, abs=1e-6)


def test_joint_angles_in_human_conventions(posed):
    _, c = posed
    for side in ("right", "left"):
        k = c["kinematics"][side]
        assert k["hip"]["at_heel_strike"]["mean"] == pytest.approx(HIP_MEAN + HIP_AMP, abs=0.01)
        assert k["hip"]["range"]["mean"] == pytest.approx(2 * HIP_AMP, abs=0.05)
        assert k["hip"]["min_at_pct"]["mean"] == pytest.approx(50, abs=1)
        assert k["knee"]["swing_peak"]["mean"] == pytest.approx(60.0, abs=0.05)
        assert k["knee"]["max_at_pct"]["mean"] == pytest.approx(KNEE_PEAK_PCT, abs=1)
        # stance peak: the largest flexion in the first half of stance, here at heel strike
        assert k["knee"]["stance_peak"]["mean"] == pytest.approx(float(knee_flex(np.array(0.0))), abs=0.05)
        assert k["knee"]["in_extension_stop_pct"]["mean"] == pytest.approx(100 * KNEE_STOP, abs=0.15)
        assert k["ankle"]["range"]["mean"] == pytest.approx(2 * ANKLE_AMP, abs=0.05)
        assert k["ankle"]["at_heel_strike"]["mean"] == pytest.approx(0.0, abs=0.01)
        assert k["ankle"]["max_at_pct"]["mean"] == pytest.approx(25, abs=1)
        mean = np.array(k["ankle"]["curve"]["mean"])
        assert mean == pytest.approx(ankle_dorsi(np.linspace(0, 1, 101)), abs=0.01)
        assert max(k["hip"]["curve"]["sd"]) < 1e-6


def test_rollover(posed):
    _, c = posed
    r = c["rollover"]
    assert r["touchdowns"] == 8
    assert r["heel_strike_first_pct"] == pytest.approx(100 * 7 / 8)
    assert r["right"]["first_contact"] == ["heel"] * 4 and r["left"]["first_contact"].count("toe") == 1
    for side in ("right", "left"):
        assert r[side]["foot_flat_pct"]["mean"] == pytest.approx(FOOT_FLAT * 100, abs=0.15)
        assert r[side]["toe_off_pct"]["mean"] == pytest.approx(STANCE * 100, abs=1e-6)
    assert r["right"]["heel_off_pct"]["mean"] == pytest.approx(HEEL_OFF * 100, abs=0.15)
    # the heel carries from heel strike (less the first ms below 1 % BW) to heel off
    assert r["right"]["heel_loaded_pct_of_stance"]["mean"] == pytest.approx(100 * HEEL_OFF / STANCE, abs=0.5)


def test_penetration_of_every_contact_point(posed):
    _, c = posed
    p = c["penetration"]
    assert p["points"]["r_heel"]["max_depth"] == pytest.approx(0.015, abs=2e-4)
    assert p["points"]["r_toe"]["max_depth"] == pytest.approx(0.02, abs=1e-9)
    assert p["points"]["l_heel"]["max_depth"] == pytest.approx(0.0, abs=1e-9)
    assert p["worst_point"] == "r_toe" and p["max_depth"] == pytest.approx(0.02)
    assert p["max_below_ground"] == pytest.approx(0.01)


def test_ground_forces_raw_and_averaged(posed):
    _, c = posed
    assert c["analysis"]["force_average_window"] == pytest.approx(0.020)
    for side in ("right", "left"):
        g = c["grf"][side]
        spike_base = BW_PEAK * math.sin(math.pi * 0.02 / STANCE)
        assert g["vertical_peak_raw"]["max"] == pytest.approx(SPIKE + spike_base, abs=0.03)
        assert g["vertical_peak_avg"]["max"] == pytest.approx(BW_PEAK, abs=0.005)   # the 4 ms spike averaged away
        assert g["braking_peak_avg"]["mean"] == pytest.approx(-0.2, abs=0.002)
        assert g["propulsive_peak_raw"]["mean"] == pytest.approx(0.2, abs=0.001)


def test_torque_terms_limits_work_and_cost_of_transport(posed):
    d, c = posed
    t = np.round(np.arange(3.0, 7.0, DT), 9)
    tq = c["torques"]
    assert "r_foot" not in tq and "abdomen" not in tq            # fixed, and never acting nor moving
    tr, ti, tp = torque_terms(t, "r", "knee")
    total = tr + ti + tp
    rms = lambda x: float(np.sqrt(np.mean(x * x)))                  # noqa: E731
    assert tq["r_knee"]["passive_rms"] == pytest.approx(abs(KNEE_TP) * math.sqrt(KNEE_STOP), rel=0.01)
    assert tq["r_knee"]["passive_share"] == pytest.approx(rms(tp) / rms(total), rel=0.01)
    assert tq["r_knee"]["rhythmic_share"] == pytest.approx((20 / math.sqrt(2)) / rms(total), rel=0.01)
    assert tq["r_knee"]["time_in_limit_pct"] == pytest.approx(100 * KNEE_STOP, abs=0.15)
    assert tq["r_hip"]["time_in_limit_pct"] == 0.0 and tq["r_hip"]["passive_share"] == 0.0
    assert sum(tq["r_ankle"]["share_of_terms"].values()) == pytest.approx(1.0)
    assert c["torques_summary"]["peak_per_kg"] == pytest.approx(float(np.abs(total).max()) / MASS, rel=1e-3)
    assert c["torques_summary"]["peak_joint"] in ("r_knee", "l_knee")
    # positive work: the hip's by hand (T and d th/dt in phase: c A pi per stride), the total
    # against a fine integration of the formulas
    w = c["energetics"]["positive_work_per_joint"]
    assert w["r_hip"]["mean"] == pytest.approx(HIP_TR * math.radians(HIP_AMP) * math.pi, rel=0.005)
    tf = np.linspace(3.0, 4.0, 200001)
    expected = 0.0
    for s in "rl":
        for j in ("hip", "knee", "ankle"):
            p = np.maximum(sum(torque_terms(tf, s, j)) * joint_rate(tf, s, j), 0)
            expected += float(np.trapezoid(p, tf))
    assert c["energetics"]["positive_work"]["mean"] == pytest.approx(expected, rel=0.01)
    assert c["energetics"]["cost_of_transport"]["mean"] == pytest.approx(expected / (BW * V * T), rel=0.01)


def test_trunk_com_and_filter(posed):
    _, c = posed
    assert c["trunk"]["pitch_range"]["mean"] == pytest.approx(2 * TRUNK_AMP, abs=0.01)
    assert c["com"]["vertical_excursion"]["mean"] == pytest.approx(2 * COM_AMP, abs=1e-4)
    assert c["filter_torque"]["rms"] is None and "needs trace column" in c["filter_torque"]["note"]


def test_filter_torque_read_when_the_trace_has_it(tmp_path):
    d = write_posed_run(tmp_path / "run")
    rows = list(csv.reader((d / "trace.csv").open()))
    rows[0].append("Tf_hat")
    for i, r in enumerate(rows[1:]):
        r.append("3.0" if i % 2 else "-3.0")
    with (d / "trace.csv").open("w", newline="") as fh:
        csv.writer(fh).writerows(rows)
    c = gaitcard.gait_card(gaitcard.load_run(d))
    assert c["filter_torque"]["rms"]["hat"] == pytest.approx(3.0)


def test_check_table(posed):
    d, c = posed
    rows = {r["id"]: r for r in c["checks"]}
    spec = yaml.safe_load((ROOT / "params" / "sources" / "gait-checks.yaml").read_text())
    assert list(rows) == [x["id"] for x in spec["checks"]]
    assert all(r["source"] and r["unit"] for r in rows.values())
    # cadence and vertical_force: their bands follow the speed (NORMS.md), and
    # 120 steps/min and a 1.2 BW peak are above them at 1.2 m/s (95.7-113.6, 1.06-1.16)
    expect = {"speed": True, "cadence": False, "stance": True, "double_support": True, "flight": True,
              "hip_flexion_heel_strike": True, "hip_range": True, "knee_swing_peak": True,
              "knee_stance_peak": True,           # 24.4 deg, at heel strike
              "knee_extension_stop": True,        # 4 % <= 5 %
              "ankle_range": True, "heel_strike_first": False, "heel_loaded": True,
              "vertical_force": False, "penetration": False}
    for k, v in expect.items():
        assert rows[k]["pass"] is v, (k, rows[k])
    assert rows["stance"]["value"] == {"right": pytest.approx(62.0), "left": pytest.approx(62.0)}
    assert set(rows["passive_limit_share"]["value"]) == {"r_hip", "l_hip", "r_knee", "l_knee", "r_ankle", "l_ankle"}
    assert rows["passive_limit_share"]["pass"] is False    # the knees' 150 N m pulse
    assert rows["cadence"]["band"] == pytest.approx([90 + 10 * 0.2 / 0.35, 105 + 15 * 0.2 / 0.35])
    assert rows["vertical_force"]["band"] == pytest.approx([1.0 + 0.1 * 0.2 / 0.35, 1.1 + 0.1 * 0.2 / 0.35])
    on_disk = json.loads((d / "gait.json").read_text())
    assert on_disk["checks_total"] == len(rows) and on_disk["checks_passed"] == sum(r["pass"] for r in rows.values())
    v = on_disk["verdict"]
    assert v["allowed"]["total"] + v["held_out"]["total"] == len(rows)
    assert v["allowed"]["passed"] == sum(r["pass"] for r in rows.values() if r["objective"] == "allowed")
    assert on_disk["verdict_line"] == (f"{v['allowed']['passed']} of {v['allowed']['total']} allowed checks pass, "
                                       f"{v['held_out']['passed']} of {v['held_out']['total']} held-out checks pass")
    assert not list(d.glob("*.part"))


@pytest.mark.slow  # the card's figure drawn by matplotlib: 3 s; left out of `make test-fast`
def test_the_posed_card_draws_its_figure(tmp_path, posed):
    """The card written with its figure: the same card as without it, and the figure beside it."""
    d = write_posed_run(tmp_path / "run")
    c = gait.write_card(d)
    assert {k: v for k, v in c.items() if k != "run"} == {k: v for k, v in posed[1].items() if k != "run"}
    assert json.loads((d / "gait.json").read_text())["checks"] == c["checks"]
    assert (d / "gait.png").stat().st_size > 20000
    assert not list(d.glob("*.part"))


# ---- the second revision's checks on a human-like posed walker, and the loopholes ---------------

@pytest.fixture(scope="module")
def human(tmp_path_factory) -> tuple[Path, dict]:
    d = write_posed_run(tmp_path_factory.mktemp("human") / "run", human=True)
    return d, gait.write_card(d, png=False)


def rows_of(card: dict) -> dict[str, dict]:
    return {r["id"]: r for r in card["checks"]}


def fine_max(f, lo: float, hi: float) -> tuple[float, float]:
    """(value, where) of a function's maximum on [lo, hi], on a fine grid."""
    s = np.linspace(lo, hi, 200001)
    y = f(s)
    return float(y.max()), float(s[np.argmax(y)])


def test_every_band_has_both_ends_a_source_and_an_objective():
    checks = bands.load_checks()
    for c in checks["checks"]:
        its_bands = [c["band"]] if "band" in c else c["band_by_speed"]["bands"]
        assert all(lo is not None and hi is not None and lo <= hi for lo, hi in its_bands), c["id"]
        assert c["source"] and c["objective"] in ("allowed", "held_out")
        if "NORMS" not in c["source"]:
            assert "issue" in c["source"] or "choice" in c["source"], c["id"]
    held = bands.held_out_ids(checks)
    assert {"vertical_trough", "trunk_pitch_range", "thigh_peak_extension_in_space", "recontacts",
            "heel_off", "swing_clearance", "braking_peak", "hip_peak_flexion_timing"} <= held
    assert len(bands.allowed_checks(checks)) == 19 and not held & {c["id"] for c in bands.allowed_checks(checks)}


def test_a_speed_dependent_band_follows_the_speed():
    c = {"band_by_speed": {"speeds": [1.0, 1.35], "bands": [[90.0, 105.0], [100.0, 120.0]]}}
    assert bands.band_at(c, 1.0) == [90.0, 105.0] and bands.band_at(c, 1.35) == [100.0, 120.0]
    assert bands.band_at(c, 1.175) == pytest.approx([95.0, 112.5])
    assert bands.band_at(c, 0.7) == [90.0, 105.0] and bands.band_at(c, 2.0) == [100.0, 120.0]
    assert bands.band_at(c, None) == [90.0, 105.0]
    assert bands.band_at({"band": [1, 2]}, 1.2) == [1.0, 2.0]


@pytest.mark.parametrize("change, message", [
    ({"band": [None, 1.0]}, "both ends given"),
    ({"objective": "maybe"}, "objective 'maybe'"),
    ({"band_by_speed": {"speeds": [1.0, 1.35], "bands": [[1, 2], [1, 2]]}}, "one of band, band_by_speed"),
])
def test_a_bad_check_is_refused(tmp_path, change, message):
    doc = yaml.safe_load(bands.CHECKS_FILE.read_text())
    doc["checks"][0].update(change)
    f = tmp_path / "checks.yaml"
    f.write_text(yaml.safe_dump(doc))
    with pytest.raises(gaitcard.GaitInputError, match=re.escape(message)):
        bands.load_checks(f)
    doc["checks"][0].pop("objective")
    f.write_text(yaml.safe_dump(doc))
    with pytest.raises(gaitcard.GaitInputError, match="needs 'objective'"):
        bands.load_checks(f)


def test_peak_timing_is_read_round_the_cycle():
    s = gaitcard.timing_stat([99.0, 1.0, 99.0, 1.0])
    assert s["mean"] == pytest.approx(0.0, abs=1e-9) or s["mean"] == pytest.approx(100.0, abs=1e-9)
    assert s["sd"] == pytest.approx(math.sqrt(4 / 3))
    assert gaitcard.timing_stat([40.0, 50.0])["mean"] == pytest.approx(45.0)


def test_the_human_like_walker_meets_every_held_out_check(human):
    _, c = human
    rows = rows_of(c)
    failed = {k: r["value"] for k, r in rows.items() if r["objective"] == "held_out" and not r["pass"]}
    assert failed == {}
    assert c["verdict"]["held_out"] == {"passed": 26, "total": 26}


def test_joint_peaks_and_their_timing(human, posed):
    _, c = human
    for side in ("right", "left"):
        k = c["kinematics"][side]
        assert k["hip"]["max"]["mean"] == pytest.approx(HUMAN_HIP[3], abs=0.01)
        assert k["hip"]["max_timing"]["mean"] == pytest.approx(HUMAN_HIP[2], abs=1e-6)
        assert k["hip"]["min"]["mean"] == pytest.approx(HUMAN_HIP[1], abs=0.01)
        assert k["hip"]["min_timing"]["mean"] == pytest.approx(HUMAN_HIP[0], abs=1e-6)
        assert k["hip"]["at_heel_strike"]["mean"] == pytest.approx(float(hip_flex(np.array(0.0), True)), abs=0.01)
        assert k["ankle"]["max"]["mean"] == pytest.approx(HUMAN_ANKLE[3], abs=0.01)
        assert k["ankle"]["max_timing"]["mean"] == pytest.approx(HUMAN_ANKLE[2], abs=1e-6)
        assert k["ankle"]["min"]["mean"] == pytest.approx(HUMAN_ANKLE[1], abs=0.01)
        assert k["ankle"]["min_timing"]["mean"] == pytest.approx(HUMAN_ANKLE[0], abs=1e-6)
        assert k["knee"]["swing_peak_at_pct"]["mean"] == pytest.approx(KNEE_PEAK_PCT, abs=1e-6)
    # the default walker's hip peaks at heel strike: 0 % read round the cycle (its strides give 0),
    # outside NORMS's 80-95 %; its ankle's dorsiflexion peaks at 25 %, plantarflexion at 75 %
    _, p = posed
    assert p["kinematics"]["right"]["hip"]["max_timing"]["mean"] == pytest.approx(0.0, abs=1e-6)
    assert p["kinematics"]["right"]["ankle"]["max_timing"]["mean"] == pytest.approx(25.0, abs=1e-6)
    assert p["kinematics"]["right"]["ankle"]["min_timing"]["mean"] == pytest.approx(75.0, abs=1e-6)
    r = rows_of(p)
    assert not r["hip_peak_flexion_timing"]["pass"] and not r["ankle_peak_dorsiflexion_timing"]["pass"]
    assert r["hip_peak_extension_timing"]["pass"] and r["knee_swing_peak_timing"]["pass"]


def test_vertical_force_humps_trough_and_fore_aft_force(human):
    _, c = human
    f = lambda s: vertical_shape(s, "humps")                        # noqa: E731
    first, at1 = fine_max(f, 0.0, 0.5)
    second, at2 = fine_max(f, 0.5, 1.0)
    trough = HUMPS[0] - HUMPS[1]                                      # at mid stance, by symmetry
    for side in ("right", "left"):
        s = c["grf"][side]["stance_shape"]
        assert s["first_peak"]["mean"] == pytest.approx(first, abs=0.005)
        assert s["first_peak_at_pct"]["mean"] == pytest.approx(100 * at1, abs=1.5)
        assert s["second_peak"]["mean"] == pytest.approx(second, abs=0.005)
        assert s["second_peak_at_pct"]["mean"] == pytest.approx(100 * at2, abs=1.5)
        assert s["trough"]["mean"] == pytest.approx(trough, abs=0.005)
        assert s["trough_at_pct"]["mean"] == pytest.approx(50.0, abs=1.0)
        # fore-aft -0.2 sin(2 pi s): braking -0.2 at 25 % of stance, then propulsion 0.2 at 75 %
        assert s["braking_peak"]["mean"] == pytest.approx(-0.2, abs=0.002)
        assert s["braking_peak_at_pct"]["mean"] == pytest.approx(25.0, abs=1.0)
        assert s["propulsive_peak"]["mean"] == pytest.approx(0.2, abs=0.002)
        assert s["propulsive_peak_at_pct"]["mean"] == pytest.approx(75.0, abs=1.0)


def test_trunk_heel_off_clearance_and_the_thigh_in_space(human, posed):
    _, c = human
    r = rows_of(c)
    assert r["trunk_pitch_range"]["value"] == pytest.approx(2 * TRUNK_AMP, abs=0.01) and r["trunk_pitch_range"]["pass"]
    assert r["heel_off"]["value"]["right"] == pytest.approx(HEEL_OFF * 100, abs=0.15)
    # the swing foot: lifted LIFT sin(pi u) over swing u, its spheres' bottoms at 0 in stance:
    # the least over the middle half of swing is at u = 1/4 and 3/4
    for side in ("right", "left"):
        assert c["clearance"][side]["mid_swing_min"]["mean"] == pytest.approx(LIFT * math.sin(math.pi / 4), abs=1e-4)
        th = c["thigh_space"][side]
        assert th["peak_extension"]["mean"] == pytest.approx(HUMAN_HIP[1], abs=0.01)   # pelvis upright
        assert th["beyond_limit_pct"]["mean"] == 0.0
        assert th["hip_limit_deg"]["extension"] == pytest.approx(-math.degrees(0.35))
    assert c["com"]["vertical_excursion"]["mean"] == pytest.approx(2 * COM_AMP, abs=1e-4) and r["com_excursion"]["pass"]
    # the default walker's left foot lies on the ground through its swing: no clearance
    _, p = posed
    assert p["clearance"]["left"]["mid_swing_min"]["mean"] == pytest.approx(0.0, abs=1e-9)
    assert not rows_of(p)["swing_clearance"]["pass"]


def test_loophole_a_tilted_pelvis_hides_the_thigh_behind_its_limit(tmp_path):
    """The hip's joint angle and its passive-limit share pass with a pelvis tilted
    forward, while the thigh in space swings past the limit; the thigh checks catch it."""
    c = gait.write_card(write_posed_run(tmp_path / "run", human=True, tilt=PELVIS_TILT), png=False)
    r = rows_of(c)
    assert r["hip_peak_extension"]["pass"] and r["hip_peak_extension"]["value"]["right"] == pytest.approx(-10.0, abs=0.01)
    # the hips' passive-limit shares are 0 (the knees' pulse fails that check, as on the default walker)
    assert r["passive_limit_share"]["value"]["r_hip"] == 0.0 and r["passive_limit_share"]["value"]["l_hip"] == 0.0
    for side in ("right", "left"):
        th = c["thigh_space"][side]
        assert th["peak_extension"]["mean"] == pytest.approx(HUMAN_HIP[1] - PELVIS_TILT, abs=0.01)
        ph = np.linspace(0, 1, 1_000_001)[:-1]
        beyond = 100 * float(np.mean(np.radians(PELVIS_TILT - hip_flex(ph, True)) > 0.35))
        assert th["beyond_limit_pct"]["mean"] == pytest.approx(beyond, abs=0.2)
        assert beyond > 5
    assert not r["thigh_peak_extension_in_space"]["pass"] and not r["thigh_beyond_hip_limit"]["pass"]


def test_loophole_a_re_contact_is_not_a_step(tmp_path):
    """A trailing foot that comes down again behind the other after its toe off was
    counted as a step (a stride's start); it is now a re-contact, and the check fails on it."""
    d = write_posed_run(tmp_path / "run", human=True, recontact=True)
    run = gaitcard.load_run(d)
    touchdowns = gaitcard.heel_strikes(run.events, "right")
    old = gaitcard.select_strides(touchdowns, 1.0, 7.2, 4)            # every touchdown a stride's start
    assert np.mean([120 / (b - a) for a, b in old]) > 200
    c = gait.write_card(d, png=False)
    assert c["spatiotemporal"]["cadence"]["mean"] == pytest.approx(120.0, rel=1e-6)
    assert c["analysis"]["strides"]["right"] == [[3.0, 4.0], [4.0, 5.0], [5.0, 6.0], [6.0, 7.0]]
    st = c["steps"]
    assert st["right"]["recontacts_per_stride"]["mean"] == 1.0 and st["left"]["recontacts_per_stride"]["mean"] == 0.0
    assert st["right"]["recontacts"][:2] == pytest.approx([STANCE + RECONTACT[0], 1 + STANCE + RECONTACT[0]])
    assert st["right"]["steps"] + len(st["right"]["recontacts"]) == touchdowns.size
    # the foot is down again for 7 % of the cycle: stance counts it, toe off is the first lift-off
    assert c["stance"]["right"]["stance_pct"]["mean"] == pytest.approx(100 * (STANCE + RECONTACT[1] - RECONTACT[0]), abs=1e-6)
    assert c["stance"]["right"]["toe_off_pct"]["mean"] == pytest.approx(100 * STANCE, abs=1e-6)
    r = rows_of(c)
    assert not r["recontacts"]["pass"] and r["recontacts"]["value"] == {"right": 1.0, "left": 0.0}


def test_loophole_a_one_hump_force_with_an_impact_spike(tmp_path, posed):
    """A vertical force of an impact spike, a dip and a single mid-stance hump met the
    card's ceiling; its shape checks catch it (and the plain half-sine's single hump)."""
    c = gait.write_card(write_posed_run(tmp_path / "run", human=True, spike=True), png=False)
    r = rows_of(c)
    for side in ("right", "left"):
        s = c["grf"][side]["stance_shape"]
        assert c["grf"][side]["vertical_peak_avg"]["max"] < 1.6                 # the old card's ceiling
        assert s["first_peak_at_pct"]["mean"] < 10                               # the impact, not a hump
        assert s["trough"]["mean"] < 0.5 and s["trough_at_pct"]["mean"] < 15      # the dip after it
        assert s["second_peak"]["mean"] == pytest.approx(SPIKE_HUMP[0], abs=0.01)
        assert s["second_peak_at_pct"]["mean"] == pytest.approx(50.0, abs=1.0)  # mid stance
    for k in ("vertical_first_hump_timing", "vertical_trough", "vertical_trough_timing", "vertical_second_hump_timing"):
        assert not r[k]["pass"], k
    # the default walker's half sine: one hump of BW_PEAK at mid stance, both humps and the
    # trough there at once
    _, p = posed
    s = p["grf"]["right"]["stance_shape"]
    for k in ("first_peak", "second_peak", "trough"):
        assert s[k]["mean"] == pytest.approx(BW_PEAK, abs=0.002) and s[f"{k}_at_pct"]["mean"] == pytest.approx(50.0)
    pr = rows_of(p)
    assert not pr["vertical_first_hump_timing"]["pass"] and not pr["vertical_trough"]["pass"]


def test_the_objective_scores_the_allowed_checks_only(posed):
    _, c = posed
    checks = bands.load_checks()
    total, failed, per = gaitobjective.check_terms(c, checks)
    allowed = [x["id"] for x in bands.allowed_checks(checks)]
    assert list(per) == allowed
    assert failed == sum(not r["pass"] for r in c["checks"] if r["objective"] == "allowed")
    assert failed < sum(not r["pass"] for r in c["checks"])     # the held-out failures are not counted


# ---- the command line -----------------------------------------------------------------------

def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pipeline.taga.analysis.gait", *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=300)


def in_process(capsys, *args: str) -> subprocess.CompletedProcess:
    """The CLI's main in this process, its exit status and output as a subprocess gives them: the
    bad-input paths without each paying for a Python and matplotlib of their own (0.7 s CPU)."""
    code = gait.main(list(args))
    out = capsys.readouterr()
    return subprocess.CompletedProcess(["gait", *args], code, out.out, out.err)


def test_cli_help_and_bad_input(tmp_path, capsys):
    """main() in this process (the module as a program: the pipeline's rule gait, the manual's
    examples and test_card_of_a_real_run, all slow)."""
    with pytest.raises(SystemExit) as e:
        gait.main(["--help"])
    out = capsys.readouterr().out
    assert e.value.code == 0 and "--last" in out and "--from" in out
    main = functools.partial(in_process, capsys)
    r = main(str(tmp_path / "nowhere"))
    assert r.returncode == 2 and "not a run folder" in r.stderr
    d = write_posed_run(tmp_path / "run")
    (d / "events.csv").rename(d / "events.bak")
    r = main(str(d))
    assert r.returncode == 2 and "events.csv: missing" in r.stderr
    (d / "events.bak").rename(d / "events.csv")
    rows = list(csv.reader((d / "trace.csv").open()))
    i = rows[0].index("Tp_r_knee")
    with (d / "trace.csv").open("w", newline="") as fh:
        csv.writer(fh).writerows([r[:i] + r[i + 1:] for r in rows])
    r = main(str(d))
    assert r.returncode == 2 and "missing columns Tp_r_knee" in r.stderr
    assert not (d / "gait.json").exists() and not (d / "gait.png").exists()


def test_cli_too_few_strides(tmp_path, capsys):
    main = functools.partial(in_process, capsys)
    d = write_posed_run(tmp_path / "run")
    r = main(str(d), "--from", "6.5")
    assert r.returncode == 2 and "no complete" in r.stderr
    r = main(str(d), "--last", "2", "--no-png")
    assert r.returncode == 0, r.stderr
    assert json.loads((d / "gait.json").read_text())["analysis"]["strides"]["right"] == [[5.0, 6.0], [6.0, 7.0]]


# ---- a real run -----------------------------------------------------------------------------

@pytest.mark.slow  # a 10 s traced walk and its card: 3 s; left out of `make test-fast`
def test_card_of_a_real_run(run_taga):
    # 10 s: the shipped walker's stride is 1.29 s, so that at least 3 strides follow the 4 s settle time
    r = run_taga("run", str(MODEL95), "--duration", "10", "--trace-every", "0.002", "--quiet")
    assert r.code == 0, r.stderr
    p = cli(str(r.out))
    assert p.returncode == 0, p.stderr
    c = json.loads((r.out / "gait.json").read_text())
    spec = yaml.safe_load((ROOT / "params" / "sources" / "gait-checks.yaml").read_text())
    assert [x["id"] for x in c["checks"]] == [x["id"] for x in spec["checks"]]
    for row in c["checks"]:
        assert row["value"] is not None, row["id"]
        assert isinstance(row["pass"], bool)
    assert len(c["analysis"]["strides"]["right"]) >= 3
    assert c["body"]["height"] == pytest.approx(1.70, abs=0.005)
    assert 0.5 < c["spatiotemporal"]["speed"]["mean"] < 2.0
    assert (r.out / "gait.png").stat().st_size > 20000


# The checks the shipped walker does not meet yet. None of the first card's since search 7
# (params/HISTORY.md); its second revision gave every band both ends from NORMS.md, made the
# speed-dependent ones follow the speed and added the held-out checks, and the walker calibrated on the old card
# fails these (measured on this 20 s run, 1.19 m/s): its cadence (91/min), stride (0.92 x height),
# stance and double support (58 %, 16 %), hip range (62 deg) and peak flexion (42 deg), heel
# loading (36 % of stance, heel off at 21 %), its one-hump vertical force (a 1.26 BW impact
# peak, a 0.57 trough at 16 % of stance, the second hump at 54 %), propulsion (0.34 BW), cost of
# transport (0.19), the thigh 27.6 deg behind the vertical (14 % of the cycle past the hip's
# limit), its trunk (0.33 deg of pitch), the CoM's 2.9 cm, and its ankle's peak dorsiflexion at
# 81 %. (Its braking peak, 0.152 BW, passes at the band's edge.) Named here so that the test
# fails when any other check fails or one of these passes; the set is to be emptied, not widened.
NOT_MET_YET: set[str] = {
    "cadence", "stride_length", "stance", "double_support", "hip_range", "heel_loaded", "vertical_force",
    "cost_of_transport", "hip_peak_flexion", "thigh_peak_extension_in_space", "thigh_beyond_hip_limit",
    "ankle_peak_dorsiflexion_timing", "trunk_pitch_range", "heel_off", "vertical_first_hump",
    "vertical_first_hump_timing", "vertical_trough", "vertical_trough_timing", "vertical_second_hump_timing",
    "propulsive_peak", "com_excursion"}


@pytest.mark.slow  # the 20 s walk with a fine trace (shared) and its card: 6 s; left out of `make test-fast`
@pytest.mark.skipif(SANITIZED, reason="20 s of the 1995 walker with a fine trace is covered by the plain build")
def test_the_shipped_walker_walks_like_a_person(shipped_walk):
    """The shipped model passes its gait card on a 20 s run (conftest.py: its trace
    every 0.5 ms, simulated once for this and test_calibrate.py)."""
    r = shipped_walk
    assert r.code == 0, r.stderr
    assert r.summary["outcome"] == "walking"
    p = cli(str(r.out))
    assert p.returncode == 0, p.stderr
    c = json.loads((r.out / "gait.json").read_text())
    failed = {x["id"]: x["value"] for x in c["checks"] if not x["pass"]}
    assert set(failed) == NOT_MET_YET, failed
    assert c["checks_passed"] == c["checks_total"] - len(NOT_MET_YET)


# ---- a damaged run is exit 2 with the file, line and why, and no stale card ---------
def _lines(name: str, edit):
    def damage(d: Path) -> None:
        lines = (d / name).read_text().splitlines(True)
        edit(lines)
        (d / name).write_text("".join(lines))
    return damage


def _last_value(line: str, v: str) -> str:
    return line.rsplit(",", 1)[0] + f",{v}\n"


def _params(edit):
    def damage(d: Path) -> None:
        p = yaml.safe_load((d / "params.resolved.yaml").read_text())
        edit(p)
        (d / "params.resolved.yaml").write_text(yaml.safe_dump(p))
    return damage


GAIT_DAMAGE = {
    "repeated row": (_lines("trace.csv", lambda L: L.insert(50, L[50])), "trace.csv:52: t 0.049 is not after the row before's"),
    "reversed rows": (_lines("trace.csv", lambda L: L.insert(50, L.pop(60))), "trace.csv:52: t "),
    "NaN in t": (_lines("trace.csv", lambda L: L.__setitem__(50, "nan" + L[50][L[50].index(","):])),
                 "trace.csv:51: column t: nan is not a finite number"),
    "NaN": (_lines("trace.csv", lambda L: L.__setitem__(50, _last_value(L[50], "nan"))), "trace.csv:51: column F_l_toe_y: nan"),
    "Inf": (_lines("trace.csv", lambda L: L.__setitem__(50, _last_value(L[50], "-inf"))), "trace.csv:51: column F_l_toe_y: -inf"),
    "1e308": (_lines("trace.csv", lambda L: L.__setitem__(50, _last_value(L[50], "1e308"))),
              "trace.csv:51: column F_l_toe_y: 1e+308 is not a finite number within 1e+12"),
    "text in the trace": (_lines("trace.csv", lambda L: L.__setitem__(50, _last_value(L[50], "abc"))),
                          "trace.csv:51: column F_l_toe_y: 'abc' is not a number"),
    "non-numeric event time": (_lines("events.csv", lambda L: L.__setitem__(3, "abc,touchdown,right\n")),
                               "events.csv:4: t 'abc' is not a number"),
    "reversed event time": (_lines("events.csv", lambda L: L.insert(5, "99.0,touchdown,right\n")),
                            "events.csv:7: t 1.0 is before the event above's 99.0"),
    "NaN event time": (_lines("events.csv", lambda L: L.__setitem__(3, "nan,touchdown,right\n")), "events.csv:4: t 'nan'"),
    "empty segments": (_params(lambda p: p.update(segments={})), "params.resolved.yaml: 'segments' is empty"),
    "a segment not a mapping": (_params(lambda p: p["segments"].update(hat=3)), "params.resolved.yaml: segments.hat is not a mapping"),
    "nested summary": (lambda d: (d / "summary.json").write_text("[" * 100_000 + "]" * 100_000),
                       "summary.json: not valid JSON: nested deeper than 64"),
    "summary a FIFO": (lambda d: ((d / "summary.json").unlink(), os.mkfifo(d / "summary.json")),
                       "summary.json: cannot be read: not a regular file"),
}


@pytest.mark.parametrize("damage", list(GAIT_DAMAGE))
def test_a_damaged_run_is_refused_naming_the_file_and_line_and_its_stale_card_removed(posed, tmp_path, capsys, damage):
    """`make gait RUN=DIR` gave a traceback (exit 1) on a repeated trace row (ZeroDivisionError),
    NaN in t, a non-numeric or reversed event time, empty segments, a deeply nested summary.json,
    took NaN/Inf/1e308 silently, and left the previous gait.json in place."""
    d = tmp_path / "run"
    shutil.copytree(posed[0], d)
    (d / "gait.png").write_bytes(b"an earlier card")
    assert (d / "gait.json").is_file()
    edit, says = GAIT_DAMAGE[damage]
    edit(d)
    before = sorted(p.name for p in d.iterdir())
    assert gait.main([str(d), "--no-png"]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"gait: {d}/{says}"), err
    assert err.count("\n") == 1 and "removed the stale gait.json, gait.png" in err
    assert sorted(p.name for p in d.iterdir()) == [n for n in before if n not in ("gait.json", "gait.png")]


@pytest.mark.slow  # make's deps check and a Python start: 2 s; the refusal itself is tested in process above
def test_make_gait_on_a_damaged_run_exits_2_with_one_line(posed, tmp_path):
    d = tmp_path / "run"
    shutil.copytree(posed[0], d)
    GAIT_DAMAGE["repeated row"][0](d)
    env = {k: v for k, v in os.environ.items() if k not in ("MAKELEVEL", "MAKEFLAGS", "MFLAGS", "MAKEOVERRIDES")}
    p = subprocess.run(["make", "-s", "gait", f"RUN={d}"], cwd=ROOT, capture_output=True, text=True, timeout=300, env=env)
    assert p.returncode == 2, p.stdout + p.stderr
    assert f"gait: {d}/trace.csv:52: t 0.049 is not after the row before's 0.049" in p.stderr
    assert "Traceback" not in p.stderr and not (d / "gait.json").exists()
