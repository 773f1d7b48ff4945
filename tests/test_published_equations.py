"""A second, independent reading of Taga's 1995 walking model, row by row against the simulator.

`build/taga run params/models/taga1995-published.yaml --dump FILE` writes, for the first steps and
then every trace row, the quantities the simulator sensed (segment and joint angles and rates,
foot contact, which heel is ahead, the global angle and its rate), the neuron states and outputs,
and what it computed from them in that step. This test recomputes, for every row, from the row's
sensed quantities and the neuron outputs y alone:

* y = f(u) and the project's joint angles/rates jth = th(body1) - th(body2);
* the six global states sg1..sg6 (eq. 25) from on_r, on_l, front_r and phi;
* the 14 sensory inputs S_i (eq. 28) and the 14 state-dependent couplings Q_i (the 28-term table);
* the 20 rhythmic muscle torques T_mr (eq. 29), each joint's rhythmic torque (eq. 15 with its
  epsilons), impedance torque (eq. 30), passive torque (eq. 12, misprints corrected) and total;

and compares each with the dumped value to 1e-9 relative (|a - b| <= 1e-9 max(1, |b|)).

It is written from params/sources/PUBLISHED.md (a copy of shared/taga1995/PUBLISHED.md; sections 1.1-1.8 and 3) and the numbers of
params/sources/published.json (copied verbatim from shared/), NOT from the C
sources nor from the model files: it is a second transcription of the paper, so that a
transcription error in either shows up as a disagreement. The model file is used only as the
simulator's input; only `--set` paths were taken from it (`taga resolve --numbers`), never values.

The runs: (1) the printed model from Appendix K for 1 s (it falls at about 1.3 s), at least 20 rows
and each foot on the ground in some; (2) tau and tau' x1.04 (PUBLISHED 5's correction; the time
constants enter nothing checked here) for 6 s of walking, which passes through all six global
states and both heels ahead, which (1) does not; (3) two postures in the air past every one of the
14 passive-limit branches, which neither walk reaches; (4) the negative test: p5 moved +10 % with
`--set`, which must be caught in, and only in, the quantities p5 enters.

Conventions of the project taken as given (not Taga's): segment, joint, neuron and muscle names;
jth_J = th(body1) - th(body2); a joint torque T_J acts +T_J on body1 (clockwise, increasing its
th) and -T_J on body2; 1(.) a hard step (x > 0); on_r/on_l = s_ron/s_lon, front_r = s_r, s_l = 1 - s_r.

Taga's extension-positive torques in the project's sign (derived from PUBLISHED 1.1, "How torques
enter"): the trunk torque acts -T1 on the HAT (body1 of the abdomen) and +T1 on the pelvis, so
T_abdomen = -T1; the hip acts +T on the thigh (body1), the knee +T on the thigh (body1), the ankle
+T on the foot (body1): T_J = +T for hips, knees and ankles.
"""
from __future__ import annotations

import csv
import json
import math
import re
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
MODEL = ROOT / "params" / "models" / "taga1995-published.yaml"
PUBLISHED = Path(__file__).resolve().parents[1] / "params" / "sources" / "published.json"

DURATION = "1.0"
TRACE_EVERY = "0.04"
RTOL = 1e-9
TIMEOUT_S = 900  # hang guard only: a 1 s run takes far less
HALF_PI = 0.5 * math.pi

Columns = dict[str, np.ndarray]

# Taga's segments 1..8, joints, neurons 1..14 and muscles 1..20 by the project's names
SEGMENTS = ("hat", "pelvis", "r_thigh", "l_thigh", "r_shank", "l_shank", "r_foot", "l_foot")
JOINT_BODIES = {
    "abdomen": ("hat", "pelvis"),
    "r_hip": ("r_thigh", "pelvis"),
    "l_hip": ("l_thigh", "pelvis"),
    "r_knee": ("r_thigh", "r_shank"),
    "l_knee": ("l_thigh", "l_shank"),
    "r_ankle": ("r_foot", "r_shank"),
    "l_ankle": ("l_foot", "l_shank"),
}
JOINTS = tuple(JOINT_BODIES)
# Taga's extension-positive joint torque -> the project's T_J (see the module docstring)
PROJECT_SIGN = {"abdomen": -1.0, "r_hip": 1.0, "l_hip": 1.0, "r_knee": 1.0, "l_knee": 1.0,
                "r_ankle": 1.0, "l_ankle": 1.0}
NEURONS = ("abd_f", "abd_e", "rhip_f", "rhip_e", "lhip_f", "lhip_e", "rknee_f", "rknee_e",
           "lknee_f", "lknee_e", "rank_f", "rank_e", "lank_f", "lank_e")
MUSCLES = {
    1: "m01_rectus_abdominis", 2: "m02_erector_spinae",
    3: "m03_r_hip_flexor", 4: "m04_r_hip_extensor", 5: "m05_l_hip_flexor", 6: "m06_l_hip_extensor",
    7: "m15_r_rectus_femoris", 8: "m17_r_hamstrings", 9: "m16_l_rectus_femoris", 10: "m18_l_hamstrings",
    11: "m07_r_knee_flexor", 12: "m08_r_knee_extensor", 13: "m09_l_knee_flexor", 14: "m10_l_knee_extensor",
    15: "m11_r_ankle_flexor", 16: "m12_r_ankle_extensor", 17: "m13_l_ankle_flexor", 18: "m14_l_ankle_extensor",
    19: "m19_r_gastrocnemius", 20: "m20_l_gastrocnemius",
}

# The negative test: one coefficient moved off its published value through --set, and the
# dumped quantities it enters (per row, everything else is computed from the row itself).
# p5 (right gluteus maximus with its foot on the ground, PUBLISHED 1.7) from 15 to 16.5 (+10 %):
# the path is the only thing taken from the model file.
OFF_SET = "muscles.m04_r_hip_extensor.terms.0.gain=16.5"
OFF_EXPECTED = "Tm_m04_r_hip_extensor"
OFF_ALLOWED = {"Tm_m04_r_hip_extensor", "Tr_r_hip", "T_r_hip"}


# ---------------------------------------------------------------------------------------------
# the published numbers
# ---------------------------------------------------------------------------------------------

def number(v: float | int | str) -> float:
    """A number of published.json: a float, or an expression such as "7*pi/18", "1/32"."""
    if isinstance(v, (int, float)):
        return float(v)
    if not re.fullmatch(r"[0-9.+\-*/() ]*(pi)?[0-9.+\-*/() ]*", v):
        raise ValueError(f"not a number expression: {v!r}")
    return float(eval(v, {"__builtins__": {}}, {"pi": math.pi}))  # noqa: S307 (checked above)


@dataclass(frozen=True)
class Published:
    p: dict[int, float]      # rhythmic p1..p18 (App. J d)
    q: dict[int, float]      # sensory q1..q8 (App. J e)
    pi: dict[int, float]     # impedance pi1..pi7 (App. J f)
    eps: dict[int, float]    # eps1..eps3 (eq. 15)
    w1: float
    w2: float
    trunk_ref: float         # 0.55 pi (S1)
    foot_ref: float          # 0.9948 (S11, S13)
    pelvis_ref: float        # 0.55 pi (hip impedance)
    k1: float
    k2: float
    b1: float
    b2: float
    b3: float
    b4: float
    trunk_flex_lim: float
    trunk_ext_lim: float
    hip_flex_lim: float
    hip_ext_lim: float
    knee_hyper_lim: float
    knee_flex_lim: float
    ankle_neutral: float
    ankle_dorsi_lim: float
    ankle_plantar_lim: float


def load_published(path: Path = PUBLISHED) -> Published:
    j = json.loads(path.read_text())
    ps, sq, im = j["passive"], j["sensory_q"], j["impedance_pi"]
    pa = ps
    return Published(
        p={i: number(j["rhythmic_p"][f"p{i}"]) for i in range(1, 19)},
        q={i: number(sq[f"q{i}"]) for i in range(1, 9)},
        pi={i: number(im[f"pi{i}"]) for i in range(1, 8)},
        eps={i: number(j["muscle_proportions"][f"eps_{i}"]) for i in range(1, 4)},
        w1=number(j["neural"]["w_1"]), w2=number(j["neural"]["w_2"]),
        trunk_ref=number(sq["trunk_reference"]), foot_ref=number(sq["foot_reference"]),
        pelvis_ref=number(im["pelvis_reference"]),
        k1=number(ps["k_1"]), k2=number(ps["k_2"]), b1=number(ps["b_1"]), b2=number(ps["b_2"]),
        b3=number(ps["b_3"]), b4=number(ps["b_4"]),
        trunk_flex_lim=number(pa["trunk_flexion_limit"]), trunk_ext_lim=number(pa["trunk_extension_limit"]),
        hip_flex_lim=number(pa["hip_flexion_limit"]), hip_ext_lim=number(pa["hip_extension_limit"]),
        knee_hyper_lim=number(pa["knee_hyperextension_limit"]), knee_flex_lim=number(pa["knee_flexion_limit"]),
        ankle_neutral=number(pa["ankle_neutral_offset"]),
        ankle_dorsi_lim=number(pa["ankle_dorsiflexion_limit"]),
        ankle_plantar_lim=number(pa["ankle_plantarflexion_limit"]),
    )


# ---------------------------------------------------------------------------------------------
# helpers
# ---------------------------------------------------------------------------------------------

def f(x: np.ndarray) -> np.ndarray:
    """Taga's f(x) = max(0, x)."""
    return np.maximum(0.0, x)


def step(x: np.ndarray) -> np.ndarray:
    """The step 1(x), read as a hard step: 1 for x > 0, else 0."""
    return (x > 0.0).astype(float)


def th(d: Columns, k: int) -> np.ndarray:
    """Taga's theta_k (k = 1..8)."""
    return d[f"th_{SEGMENTS[k - 1]}"]


def w(d: Columns, k: int) -> np.ndarray:
    """Taga's d(theta_k)/dt."""
    return d[f"w_{SEGMENTS[k - 1]}"]


def yn(d: Columns, i: int) -> np.ndarray:
    """f(u_i) of Taga's neuron i (1..14), as dumped."""
    return d[f"y_{NEURONS[i - 1]}"]


# ---------------------------------------------------------------------------------------------
# PUBLISHED 1.5: global states
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Gates:
    ron: np.ndarray
    lon: np.ndarray
    roff: np.ndarray
    loff: np.ndarray
    sg: dict[int, np.ndarray]   # sg1..sg6
    rst: np.ndarray             # s_rst = sg1 + sg2 + sg3
    lst: np.ndarray             # s_lst = sg4 + sg5 + sg6


def gates(d: Columns) -> Gates:
    ron, lon, s_r = d["on_r"], d["on_l"], d["front_r"]
    roff, loff, s_l = 1.0 - ron, 1.0 - lon, 1.0 - s_r
    phi = d["phi"]
    before, after = step(HALF_PI - phi), step(phi - HALF_PI)
    sg = {1: ron * lon * s_r, 2: ron * loff * before, 3: ron * loff * after,
          4: lon * ron * s_l, 5: lon * roff * before, 6: lon * roff * after}
    return Gates(ron, lon, roff, loff, sg, sg[1] + sg[2] + sg[3], sg[4] + sg[5] + sg[6])


# ---------------------------------------------------------------------------------------------
# PUBLISHED 1.6: sensory inputs S (eq. 28); extensors get the negative of their flexor
# ---------------------------------------------------------------------------------------------

def sensory(d: Columns, g: Gates, P: Published) -> dict[int, np.ndarray]:
    q, phi, dphi, sg = P.q, d["phi"], d["dphi"], g.sg
    s = {
        1: -q[1] * (th(d, 1) - P.trunk_ref) - q[2] * w(d, 1),
        3: q[3] * (th(d, 3) - HALF_PI) + g.lst * q[4] * (th(d, 5) - HALF_PI)
           + (g.rst - g.lst) * q[5] * (phi - HALF_PI),
        5: q[3] * (th(d, 4) - HALF_PI) + g.rst * q[4] * (th(d, 6) - HALF_PI)
           + (g.lst - g.rst) * q[5] * (phi - HALF_PI),
        7: q[4] * (th(d, 5) - HALF_PI) + (g.lst - g.rst) * q[5] * f(HALF_PI - phi),
        9: q[4] * (th(d, 6) - HALF_PI) + (g.rst - g.lst) * q[5] * f(HALF_PI - phi),
        11: g.roff * q[6] * (th(d, 7) - P.foot_ref) - g.rst * q[4] * (th(d, 5) - HALF_PI)
            - (g.rst + sg[5] + sg[6]) * q[5] * (phi - HALF_PI) - sg[4] * q[5] * f(HALF_PI - phi)
            - (sg[1] * q[7] + sg[3] * q[8]) * dphi,
        13: g.loff * q[6] * (th(d, 8) - P.foot_ref) - g.lst * q[4] * (th(d, 6) - HALF_PI)
            - (g.lst + sg[2] + sg[3]) * q[5] * (phi - HALF_PI) - sg[1] * q[5] * f(HALF_PI - phi)
            - (sg[4] * q[7] + sg[6] * q[8]) * dphi,
    }
    for i in (1, 3, 5, 7, 9, 11, 13):
        s[i + 1] = -s[i]
    return s


# ---------------------------------------------------------------------------------------------
# PUBLISHED 1.4: state-dependent coupling Q (28 terms; w1 = 0.1, w2 = 0.2)
# ---------------------------------------------------------------------------------------------

def coupling(d: Columns, g: Gates, P: Published) -> dict[int, np.ndarray]:
    s, w1, w2 = g.sg, P.w1, P.w2
    y = {i: yn(d, i) for i in range(1, 15)}
    Q = {
        1: w1 * (s[2] * y[4] + s[5] * y[6]),
        2: w1 * (s[3] * y[3] + s[6] * y[5]),
        3: w1 * ((s[4] + s[5] - s[6]) * y[7] + (-s[1] - s[2] + s[3]) * y[8]
                 + (-s[1] - s[2] + s[5]) * y[11] + (s[3] + s[4] - s[6]) * y[12]),
        5: w1 * ((s[1] + s[2] - s[3]) * y[9] + (-s[4] - s[5] + s[6]) * y[10]
                 + (-s[4] - s[5] + s[2]) * y[13] + (s[6] + s[1] - s[3]) * y[14]),
        7: w2 * ((-s[3] + s[4] + s[5]) * y[3] + (-s[1] - s[2] + s[6]) * y[4])
           + w1 * ((-s[1] - s[2] + s[5]) * y[11] + (-s[3] + s[4] + s[6]) * y[12]),
        9: w2 * ((-s[6] + s[1] + s[2]) * y[5] + (-s[4] - s[5] + s[3]) * y[6])
           + w1 * ((-s[4] - s[5] + s[2]) * y[13] + (-s[6] + s[1] + s[3]) * y[14]),
        11: w2 * ((-s[3] - s[4] + s[5]) * y[3] + (s[1] + s[2] - s[6]) * y[4])
            + w1 * ((-s[4] + s[5] - s[6]) * y[7] + (s[1] + s[2] - s[3]) * y[8]),
        13: w2 * ((-s[6] - s[1] + s[2]) * y[5] + (s[4] + s[5] - s[3]) * y[6])
            + w1 * ((-s[1] + s[2] - s[3]) * y[9] + (s[4] + s[5] - s[6]) * y[10]),
    }
    for i in (3, 5, 7, 9, 11, 13):  # the trunk pair has its own two inputs
        Q[i + 1] = -Q[i]
    return Q


# ---------------------------------------------------------------------------------------------
# PUBLISHED 1.7: rhythmic muscle torques (eq. 29), Taga's muscle numbers 1..20
# ---------------------------------------------------------------------------------------------

def rhythmic_muscles(d: Columns, g: Gates, P: Published) -> dict[int, np.ndarray]:
    p, y = P.p, {i: yn(d, i) for i in range(1, 15)}

    def leg(on: np.ndarray, off: np.ndarray, other_st: np.ndarray, hf: int, he: int, kf: int,
            ke: int, af: int, ae: int) -> tuple[np.ndarray, ...]:
        return ((on * p[3] + off * p[4]) * y[hf],     # iliopsoas
                (on * p[5] + off * p[6]) * y[he],     # gluteus maximus
                (on * p[7] + off * p[8]) * y[hf],     # rectus femoris: hip flexor neuron
                (on * p[9] + off * p[10]) * y[he],    # hamstrings: hip extensor neuron
                other_st * p[11] * y[kf],             # biceps femoris short: other leg's stance half
                (on * p[12] + off * p[13]) * y[ke],   # vastus
                (on * p[14] + off * p[15]) * y[af],   # tibialis anterior
                (on * p[16] + off * p[17]) * y[ae],   # soleus
                on * p[18] * y[ae])                   # gastrocnemius: ankle extensor neuron, stance

    r = leg(g.ron, g.roff, g.lst, 3, 4, 7, 8, 11, 12)
    lf = leg(g.lon, g.loff, g.rst, 5, 6, 9, 10, 13, 14)
    return {1: p[1] * y[1], 2: p[2] * y[2],
            3: r[0], 4: r[1], 5: lf[0], 6: lf[1], 7: r[2], 8: r[3], 9: lf[2], 10: lf[3],
            11: r[4], 12: r[5], 13: lf[4], 14: lf[5], 15: r[6], 16: r[7], 17: lf[6], 18: lf[7],
            19: r[8], 20: lf[8]}


def joint_rhythmic(m: dict[int, np.ndarray], P: Published) -> dict[str, np.ndarray]:
    """Eq. 15 (extension-positive), routing the rhythmic muscle torques to the joints."""
    e1, e2, e3 = P.eps[1], P.eps[2], P.eps[3]
    return {
        "abdomen": m[2] - m[1],
        "r_hip": m[4] - m[3] + m[8] - m[7],
        "l_hip": m[6] - m[5] + m[10] - m[9],
        "r_knee": m[12] - m[11] + e1 * m[7] - e2 * m[8] - e3 * m[19],
        "l_knee": m[14] - m[13] + e1 * m[9] - e2 * m[10] - e3 * m[20],
        "r_ankle": m[16] - m[15] + m[19],
        "l_ankle": m[18] - m[17] + m[20],
    }


# ---------------------------------------------------------------------------------------------
# PUBLISHED 1.1 joint variables (flexion / dorsiflexion positive) and their rates
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class JointVars:
    trunk: tuple[np.ndarray, np.ndarray]          # phi_T, its rate
    hip: dict[str, tuple[np.ndarray, np.ndarray]]  # "r"/"l": phi_H, rate
    knee: dict[str, tuple[np.ndarray, np.ndarray]]
    ankle: dict[str, tuple[np.ndarray, np.ndarray]]


def joint_vars(d: Columns, P: Published) -> JointVars:
    def rel(a: int, b: int, off: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        return th(d, a) - th(d, b) - off, w(d, a) - w(d, b)
    return JointVars(trunk=rel(1, 2),
                     hip={"r": rel(2, 3), "l": rel(2, 4)},
                     knee={"r": rel(5, 3), "l": rel(6, 4)},
                     ankle={"r": rel(5, 7, P.ankle_neutral), "l": rel(6, 8, P.ankle_neutral)})


# ---------------------------------------------------------------------------------------------
# PUBLISHED 1.7: impedance (eq. 30, net per joint, extension-positive)
# ---------------------------------------------------------------------------------------------

def impedance(d: Columns, g: Gates, J: JointVars, P: Published) -> dict[str, np.ndarray]:
    pi = P.pi
    hip = pi[3] * (th(d, 2) - P.pelvis_ref) + pi[4] * w(d, 2)
    out = {"abdomen": pi[1] * J.trunk[0] + pi[2] * J.trunk[1],  # = f-split over muscles 1/2
           "r_hip": g.ron * hip, "l_hip": g.lon * hip}
    for side, st in (("r", g.rst), ("l", g.lst)):
        phi_k, dphi_k = J.knee[side]
        out[f"{side}_knee"] = st * (pi[5] * f(phi_k) + pi[6] * f(dphi_k))
        out[f"{side}_ankle"] = st * pi[7] * J.ankle[side][1]
    return out


# ---------------------------------------------------------------------------------------------
# PUBLISHED 1.3: passive torques (eq. 12, misprints corrected), extension-positive
# ---------------------------------------------------------------------------------------------

def limits(x: np.ndarray, dx: np.ndarray, flex_lim: float, ext_lim: float, k: float,
           b3: float) -> np.ndarray:
    """Spring k and damper b3*excess beyond a flexion of flex_lim and an extension of ext_lim
    (x flexion-positive, result extension-positive, restoring)."""
    e = f(x - flex_lim)
    e2 = f(-x - ext_lim)
    return (b3 * e * dx + k * e) + (b3 * e2 * dx - k * e2)


def passive(J: JointVars, P: Published) -> dict[str, np.ndarray]:
    x, dx = J.trunk
    out = {"abdomen": P.b1 * dx + limits(x, dx, P.trunk_flex_lim, P.trunk_ext_lim, P.k1, P.b3)}
    for side in ("r", "l"):
        x, dx = J.hip[side]
        out[f"{side}_hip"] = P.b2 * dx + limits(x, dx, P.hip_flex_lim, P.hip_ext_lim, P.k2, P.b3)
        x, dx = J.knee[side]
        hyper = f(-x - P.knee_hyper_lim)
        flex = f(x - P.knee_flex_lim)
        out[f"{side}_knee"] = (P.b2 * dx + (P.b4 * hyper * dx - P.k1 * hyper)
                               + (P.b3 * flex * dx + P.k1 * flex))  # +k1: misprint (a) corrected
        x, dx = J.ankle[side]
        out[f"{side}_ankle"] = P.b2 * dx + limits(x, dx, P.ankle_dorsi_lim, P.ankle_plantar_lim, P.k1, P.b3)
    return out


# ---------------------------------------------------------------------------------------------
# every dumped quantity, recomputed
# ---------------------------------------------------------------------------------------------

def expected(d: Columns, P: Published) -> dict[str, np.ndarray]:
    """Column name -> this reading's value for every row."""
    out: dict[str, np.ndarray] = {}
    for n in NEURONS:
        out[f"y_{n}"] = f(d[f"u_{n}"])
    for j, (b1, b2) in JOINT_BODIES.items():
        out[f"jth_{j}"] = d[f"th_{b1}"] - d[f"th_{b2}"]
        out[f"jw_{j}"] = d[f"w_{b1}"] - d[f"w_{b2}"]
    g = gates(d)
    out.update({f"sg{k}": v for k, v in g.sg.items()})
    S, Q = sensory(d, g, P), coupling(d, g, P)
    for i, n in enumerate(NEURONS, start=1):
        out[f"S_{n}"] = S[i]
        out[f"Q_{n}"] = Q[i]
    m = rhythmic_muscles(d, g, P)
    out.update({f"Tm_{MUSCLES[i]}": v for i, v in m.items()})
    J = joint_vars(d, P)
    parts = {"Tr": joint_rhythmic(m, P), "Ti": impedance(d, g, J, P), "Tp": passive(J, P)}
    for j in JOINTS:
        sign = PROJECT_SIGN[j]
        for name, part in parts.items():
            out[f"{name}_{j}"] = sign * part[j]
        out[f"T_{j}"] = sign * (parts["Tr"][j] + parts["Ti"][j] + parts["Tp"][j])
    return out


@dataclass(frozen=True)
class Mismatch:
    t: float
    quantity: str
    mine: float
    theirs: float

    def __str__(self) -> str:
        return f"t={self.t:.6f}  {self.quantity:28s} mine={self.mine:+.17g}  simulator={self.theirs:+.17g}"


def relative_error(mine: np.ndarray, theirs: np.ndarray) -> np.ndarray:
    return np.abs(mine - theirs) / np.maximum(1.0, np.abs(theirs))


def compare(d: Columns, P: Published) -> tuple[list[Mismatch], dict[str, float]]:
    """Every mismatch (row order, then column order) and the largest relative error per column."""
    exp = expected(d, P)
    worst: dict[str, float] = {}
    bad: list[tuple[int, int, Mismatch]] = []
    for c, (name, mine) in enumerate(exp.items()):
        theirs = d[name]
        err = relative_error(mine, theirs)
        worst[name] = float(np.max(err))
        for r in np.flatnonzero(~(err <= RTOL)):  # NaN counts as a mismatch
            bad.append((int(r), c, Mismatch(float(d["t"][r]), name, float(mine[r]), float(theirs[r]))))
    bad.sort(key=lambda x: (x[0], x[1]))
    return [m for _, _, m in bad], worst


def group_of(column: str) -> str:
    return column.split("_", 1)[0] if "_" in column else re.sub(r"\d+$", "", column)


def worst_by_group(worst: dict[str, float]) -> dict[str, float]:
    groups: dict[str, float] = {}
    for name, e in worst.items():
        g = group_of(name)
        groups[g] = max(groups.get(g, 0.0), e)
    return groups


def report(bad: list[Mismatch], worst: dict[str, float], first: int = 30) -> str:
    lines = [f"{len(bad)} mismatches in {len({m.quantity for m in bad})} quantities "
             f"(|mine - simulator| > {RTOL:g} max(1, |simulator|)); first {min(first, len(bad))}:"]
    lines += [f"  {m}" for m in bad[:first]]
    lines.append("first mismatch of each quantity:")
    seen: set[str] = set()
    for m in bad:
        if m.quantity not in seen:
            seen.add(m.quantity)
            lines.append(f"  {m}   (max rel err {worst[m.quantity]:.3g})")
    return "\n".join(lines)


# ---------------------------------------------------------------------------------------------
# the simulator's dump
# ---------------------------------------------------------------------------------------------

def run_dump(taga: Path, tmp_path: Path, *sets: str, duration: str = DURATION,
             trace_every: str = TRACE_EVERY) -> Path:
    assert MODEL.exists(), f"{MODEL} is missing"
    dump = tmp_path / "published_dump.csv"
    cmd = [str(taga), "run", str(MODEL), "--dump", str(dump), "--duration", duration,
           "--trace-every", trace_every, "--out", str(tmp_path / "run"), "--quiet", "--no-sync"]
    for s in sets:
        cmd += ["--set", s]
    proc = subprocess.run(cmd, capture_output=True, text=True, errors="backslashreplace",
                          timeout=TIMEOUT_S, cwd=ROOT)
    assert proc.returncode == 0, f"{' '.join(cmd)}\nexit {proc.returncode}\n{proc.stderr[-3000:]}"
    assert dump.exists(), f"{dump} not written"
    return dump


def required_columns() -> list[str]:
    cols = ["t", "on_r", "on_l", "front_r", "phi", "dphi", *(f"sg{k}" for k in range(1, 7))]
    for s in SEGMENTS:
        cols += [f"th_{s}", f"w_{s}"]
    for j in JOINTS:
        cols += [f"jth_{j}", f"jw_{j}", f"Tr_{j}", f"Ti_{j}", f"Tp_{j}", f"T_{j}"]
    for n in NEURONS:
        cols += [f"u_{n}", f"v_{n}", f"y_{n}", f"S_{n}", f"Q_{n}"]
    cols += [f"Tm_{m}" for m in MUSCLES.values()]
    return cols


def read_dump(path: Path) -> Columns:
    with path.open(newline="") as fh:
        rows = list(csv.reader(fh))
    header, body = rows[0], [r for r in rows[1:] if r]
    missing = [c for c in required_columns() if c not in header]
    assert not missing, f"dump lacks columns: {missing}\nheader: {header}"
    assert all(len(r) == len(header) for r in body), "ragged dump rows"
    data = np.array(body, dtype=float).reshape(len(body), len(header))
    return {name: data[:, i] for i, name in enumerate(header)}


def assert_not_vacuous(d: Columns) -> None:
    n = len(d["t"])
    assert n >= 20, f"only {n} dump rows"
    for flag in ("on_r", "on_l", "front_r"):
        assert set(np.unique(d[flag])) <= {0.0, 1.0}, f"{flag} is not 0/1: {np.unique(d[flag])}"
    assert np.any(d["on_r"] == 1.0), "no row with the right foot on the ground"
    assert np.any(d["on_l"] == 1.0), "no row with the left foot on the ground"


def assert_matches(d: Columns, P: Published) -> None:
    bad, worst = compare(d, P)
    print(f"\n{len(d['t'])} rows; right foot on in {int(d['on_r'].sum())}, left in {int(d['on_l'].sum())}")
    for g, e in worst_by_group(worst).items():
        print(f"  max relative error {g:5s} {e:.3g}")
    assert not bad, report(bad, worst)


def scaled_time_constants(factor: float, path: Path = PUBLISHED) -> list[str]:
    """--set texts for Taga's tau and tau' (neurons 1..14) times `factor`."""
    nj = json.loads(path.read_text())["neural"]
    tau = [number(nj["tau_1"]), number(nj["tau_2"])] + [number(nj["tau_3_14"])] * 12
    taup = [number(nj["tau_prime_1"]), number(nj["tau_prime_2"])] + [number(nj["tau_prime_3_14"])] * 12

    def yaml_list(xs: list[float]) -> str:
        return "[" + ", ".join(repr(factor * x) for x in xs) + "]"
    return [f"neurons.tau={yaml_list(tau)}", f"neurons.tau_prime={yaml_list(taup)}"]


@pytest.fixture(scope="module")
def published() -> Published:
    return load_published()


def test_dump_follows_the_published_equations(taga: Path, tmp_path: Path, published: Published) -> None:
    """The printed model from Appendix K, its first second (it falls at about 1.3 s)."""
    d = read_dump(run_dump(taga, tmp_path))
    assert_not_vacuous(d)
    assert_matches(d, published)


def test_dump_follows_the_published_equations_over_a_walk(taga: Path, tmp_path: Path,
                                                          published: Published) -> None:
    """The printed run never reaches sg4/sg5 nor the left heel ahead; tau and tau' x1.04 (the
    correction of PUBLISHED 5, inside Taga's +-10 %) walk and pass through all six states. The
    time constants enter none of the quantities checked, so the equations checked are the same."""
    d = read_dump(run_dump(taga, tmp_path, *scaled_time_constants(1.04), duration="6.0"))
    assert_not_vacuous(d)
    seen = [k for k in range(1, 7) if np.any(d[f"sg{k}"] == 1.0)]
    assert seen == [1, 2, 3, 4, 5, 6], f"only the global states {seen} occur: the walk is not covered"
    assert set(np.unique(d["front_r"])) == {0.0, 1.0}, "one heel stays ahead throughout"
    assert_matches(d, published)


# Postures (Taga's theta, the body lifted 1 m into the air) past every passive limit: A flexes the
# trunk past 70 deg, the right hip past 90, the right knee past 150 and the right ankle past 40 deg
# of dorsiflexion, and extends the left hip past 20 deg, the left knee past 0 and plantarflexes the
# left ankle past 50 deg; B is the other branch of each joint. Rates non-zero so that the
# excess-proportional dampers count.
LIMIT_POSTURES = {
    "A": dict(hat=2.938, pelvis=1.588, r_thigh=-0.162, l_thigh=2.088, r_shank=2.538, l_shank=1.988,
              r_foot=1.188, l_foot=2.388),
    "B": dict(hat=1.138, pelvis=1.588, r_thigh=2.088, l_thigh=-0.162, r_shank=1.988, l_shank=2.538,
              r_foot=2.388, l_foot=1.188),
}
LIMIT_RATES = dict(hat=1.5, pelvis=-0.5, r_thigh=2.0, l_thigh=-1.0, r_shank=-3.0, l_shank=2.5,
                   r_foot=4.0, l_foot=-2.0)


def limit_excesses(d: Columns, P: Published) -> dict[str, np.ndarray]:
    """Each of the 14 passive-limit branches' excess (> 0 when past the limit)."""
    J = joint_vars(d, P)
    ex = {"trunk flexion": J.trunk[0] - P.trunk_flex_lim, "trunk extension": -J.trunk[0] - P.trunk_ext_lim}
    for side in ("r", "l"):
        ex[f"{side} hip flexion"] = J.hip[side][0] - P.hip_flex_lim
        ex[f"{side} hip extension"] = -J.hip[side][0] - P.hip_ext_lim
        ex[f"{side} knee hyperextension"] = -J.knee[side][0] - P.knee_hyper_lim
        ex[f"{side} knee flexion"] = J.knee[side][0] - P.knee_flex_lim
        ex[f"{side} ankle dorsiflexion"] = J.ankle[side][0] - P.ankle_dorsi_lim
        ex[f"{side} ankle plantarflexion"] = -J.ankle[side][0] - P.ankle_plantar_lim
    return ex


def test_passive_limits_follow_the_published_equations(taga: Path, tmp_path: Path,
                                                       published: Published) -> None:
    """Neither run above reaches most passive limits (PUBLISHED 1.3): postures that do."""
    reached: set[str] = set()
    for name, angles in LIMIT_POSTURES.items():
        sets = [f"initial.angles.{k}={v!r}" for k, v in angles.items()]
        sets += [f"initial.angular_velocities.{k}={v!r}" for k, v in LIMIT_RATES.items()]
        sets += ["initial.root.position=[1.0, 2.0]"]
        sub = tmp_path / name
        sub.mkdir()
        d = read_dump(run_dump(taga, sub, *sets, duration="0.02", trace_every="0.005"))
        reached |= {b for b, e in limit_excesses(d, published).items() if np.any(e > 0.0)}
        assert_matches(d, published)
    missing = set(limit_excesses(d, published)) - reached
    assert not missing, f"limit branches never reached: {sorted(missing)}"


def test_a_coefficient_off_its_published_value_is_caught(taga: Path, tmp_path: Path,
                                                         published: Published) -> None:
    d = read_dump(run_dump(taga, tmp_path, OFF_SET))
    assert_not_vacuous(d)
    bad, worst = compare(d, published)
    hit = {m.quantity for m in bad}
    assert OFF_EXPECTED in hit, f"--set {OFF_SET} went unnoticed: mismatches only in {sorted(hit)}"
    assert hit <= OFF_ALLOWED, f"--set {OFF_SET} should change only {sorted(OFF_ALLOWED)}:\n" + report(bad, worst)
