"""The gait card of a run: does it walk like a person?

    python -m pipeline.taga.analysis.gait RUN_DIR [--last N] [--from T] [--checks FILE]
    make gait RUN=DIR

Reads RUN_DIR/trace.csv, events.csv, params.resolved.yaml (and summary.json when present, for
the fall time) and writes RUN_DIR/gait.json and RUN_DIR/gait.png: per stride (right heel strike
to right heel strike; each foot's own measures over its own strides) and as mean and SD over
the last N strides that begin at or after T (default N: the run's outcome.measure.last_cycles,
else 10; default T: outcome.measure.settle_time, else 0) and end before a fall. The checks and
the human bands are data: params/sources/gait-checks.yaml (the bands, key points
of params/sources/NORMS.md).

Conventions: from the project's to the human ones of NORMS.md
-------------------------------------------------------------
The project's segment angles are Taga's (c/README.md "Conventions"): from the forward horizontal,
clockwise, along the segment from its top to its bottom end, so a segment pointing straight
down is pi/2, a thigh swung forward is below pi/2 and a shank whose knee is ahead of its ankle
is above pi/2. A joint's angle is th = angle(body1) - angle(body2) (trace column th_<joint>).
In the 1995 model (params/archive/models/taga1995-uncalibrated.yaml):

- hip: body1 thigh, body2 pelvis. A thigh ahead of the pelvis axis has a smaller angle than the
  pelvis, so th_hip < 0 is flexion: **hip flexion = -th_hip** (the limit range [-1.3, 0.35] rad
  is 74 deg of flexion to 20 deg of extension).
- knee: body1 thigh, body2 shank. A flexed knee puts the ankle behind the knee, the shank's
  angle above the thigh's, so th_knee < 0 is flexion: **knee flexion = -th_knee**; the
  extension stop is the limit's upper bound (0: straight).
- ankle: body1 the rear part of the foot (ankle to heel), body2 the shank. Toes toward the shank
  turn the foot anticlockwise (its angle falls) or the shank clockwise over the foot (its angle
  rises): both lower th_ankle, so **ankle dorsiflexion = th0 - th_ankle**, th0 being the joint
  angle at which the foot is perpendicular to the shank. The foot's reference angle is the
  model's choice (a segment from the ankle to the heel), so th0 is derived from the foot's
  geometry: the foot is the rigid body of the heel and toe contact points (the rear and front
  parts glued by their fixed joint, their relative angle from `initial.angles`), and
  "perpendicular to the shank" is read as the sole, the line from the heel to the toe contact
  point, perpendicular to the shank. Then standing upright with the foot flat (shank vertical,
  heel and toe at the same height) is 0, as NORMS.md's "0 in upright standing" asks; for the
  1995 body th0 = 0.662 rad, the neutral the model file states for its ankle limits, which then
  read 20.2 deg of dorsiflexion (0.31 rad) to 28.5 deg of plantarflexion (1.16 rad). The line
  from the ankle to the toe alone (the front part of the foot) points 17.8 deg below the sole
  (the ankle sits above it), so that reading would put upright standing at 17.8 deg of
  plantarflexion; its neutral is also written to gait.json (`conventions.ankle_neutral_toe_line`)
  and shifts the ankle curve only, not its range.
- trunk (HAT) pitch: the HAT's angle; its range per stride.

Other definitions
-----------------
- Strides and stance: touchdowns and lift-offs of events.csv (debounced by the simulator,
  `measure.debounce`). A stride runs from a heel strike to the next of the same foot, and a
  heel strike is a touchdown of a foot that lands ahead of the other foot (it has swung past
  it since it was last down); a touchdown behind the other foot (a trailing foot that came down
  again after its toe off, before swinging) is a re-contact, not a step, listed per foot and
  counted per stride (`steps`, so that a re-contact is no stride). Stance is every contact, re-contacts
  included; toe off is the first lift-off. Cadence = 2 steps per stride, 120 / stride time (steps/min). Speed and
  stride length: the centre of gravity's forward travel over the stride. Double support: the
  share of the stride with both feet down (both periods together); flight: seconds with none.
- Body: mass = sum of the segment masses (a scheduled `add_mass` is not counted); BW = m g;
  height = the lengths of the segments from the foot up to `outcome.fall.height_segment` (the
  HAT) along the joints, plus the ankle height, the distance from the ankle to the heel-toe line
  (the 1 cm contact spheres not counted): 1.70 m for the 1995 body.
- Roll-over: a contact point is loaded while its vertical force (F_<point>_y) exceeds
  LOAD_BW x BW. At each touchdown the first point loaded touched first (both in the same trace
  sample: the larger force); foot flat = first sample with heel and toe loaded, heel off = last
  sample with the heel loaded before lift-off, toe off = the lift-off, all in % of that foot's
  cycle. Heel loaded = share of stance with the heel point loaded.
- Timing of a joint's peaks (`max_timing`, `min_timing`): % of the cycle of each stride's
  maximum and minimum, averaged round the cycle (a circular mean: 99 % and 1 % give 0 %).
- Thigh in space (`thigh_space`): hip flexion read with the pelvis upright, 90 deg - angle(thigh),
  its peaks, and the share of the cycle in which angle(thigh) - pi/2, read as a hip joint angle,
  is outside the hip's passive limit range: a pelvis tilted so that the hip joint stays inside
  its limit does not hide a thigh swung behind it.
- Swing-foot clearance: the least height above the ground of the foot's lowest contact point
  (its sphere's bottom with ODE contacts) over the middle half of each swing (25-75 % of the time
  from toe off to the next heel strike).
- Penetration: the contact points' positions from their segment's end points in the trace and
  the contact's `at`; penetration as the ground model measures it: with `ode_contact`
  radius - y (the contact sphere's overlap with y = 0, the depth ODE's contact joint acts on),
  with Taga's `spring` ground -y; and the point's own depth below 0 (`max_below_ground`, -y).
  The check uses the first (gait-checks.yaml names the path).
- Ground force per foot (grf_<r|l>_x, _y) in BW: raw peaks and the peaks of a centred moving
  average over AVG_WINDOW_S (rounded to whole trace samples, the window used is in gait.json).
  Its shape over each stance (`stance_shape`, % of stance from heel strike to toe off, the
  averaged force): the first hump (the highest of the first half of stance), the second (of the
  second half), the trough (the lowest between them), the braking (most negative fore-aft) and
  propulsive (most positive) peaks, with when each falls. A single hump puts both humps and the
  trough at mid stance; an impact spike puts the first hump at the start of stance.
- Checks (params/sources/gait-checks.yaml): every band has both ends; a speed-dependent band is
  interpolated at the card's speed. Each check is `allowed` (a calibration may score it) or
  `held_out` (none may); the verdict line counts the two apart.
- Torques per joint with a T_<joint> column (fixed joints excluded): RMS of the total T and of
  its rhythmic Tr, impedance Ti and passive-limit Tp terms over the analysed strides; each
  term's share = its RMS / RMS of T (terms can cancel, so these need not add to 1; `share_of_terms`
  divides by the sum of the three RMS instead and adds to 1); time in
  a limit = share of samples with a passive-limit torque (Tp less the always-on viscosity Tv of
  a joint that has one) != 0; in the knee's extension stop = the same with the knee past the
  middle of its limit range. Peak |T| per kg of body mass.
- Positive joint work per stride: sum over joints of the integral of max(0, P), P = T x d th/dt
  (T turns body1 by +T and body2 by -T; with `reaction: false` P = T x d angle(body1)/dt).
  Mechanical cost of transport = positive work / (m g stride length).
- The filter's unreacted torque (numerics.angular_velocity_filter) is not in trace.csv; read
  from columns Tf_<segment> when a run has them, else null with a note.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from pipeline.taga.analysis import gaitinput
from pipeline.taga.client.trace import RunFileError, Trace, read_events, read_params, read_summary, read_trace

NPCT = 101                 # samples of a normalised cycle, 0..100 %
LOAD_BW = 0.01             # a contact point is loaded above 1 % of body weight
AVG_WINDOW_S = 0.020       # moving average of the ground forces
FINE_TRACE_S = 0.001       # a trace coarser than this gets a warning (force peaks, averages)
SIDES = {"right": "r", "left": "l"}


class GaitInputError(Exception):
    """Missing or unusable input: the CLI prints it and exits 2."""


@dataclass
class Run:
    path: Path
    trace: Trace
    events: list[dict]
    params: dict
    summary: dict | None


# ---- reading ---------------------------------------------------------------------------------

def load_run(path: str | Path) -> Run:
    d = Path(path)
    if not d.is_dir():
        raise GaitInputError(f"{d}: not a run folder")
    for name in ("trace.csv", "events.csv", "params.resolved.yaml"):
        if not (d / name).is_file():
            raise GaitInputError(f"{d / name}: missing (a run folder written by `taga run` with its trace)")
    try:
        trace = read_trace(d)
        events = read_events(d)
        params = read_params(d)
        summary = read_summary(d) if os.path.lexists(d / "summary.json") else None  # a FIFO there: refused, never read
    except RunFileError as e:
        raise GaitInputError(str(e)) from e
    if trace.data.shape[0] < 3:
        raise GaitInputError(f"{d / 'trace.csv'}: fewer than 3 rows")
    if events and not {"t", "kind", "detail"} <= set(events[0]):
        raise GaitInputError(f"{d / 'events.csv'}: needs the columns t, kind, detail")
    why = (gaitinput.trace_problem(trace, d / "trace.csv") or gaitinput.events_problem(events, d / "events.csv")
           or gaitinput.params_problem(params, d / "params.resolved.yaml"))
    if why:
        raise GaitInputError(why)
    run = Run(d, trace, events, params, summary)
    missing = [c for c in required_columns(run) if not trace.has(c)]
    if missing:
        raise GaitInputError(f"{d / 'trace.csv'}: missing columns {', '.join(missing)}")
    return run


def entries(block: dict) -> dict[str, dict]:
    """The named entries of a params block, without its `source`."""
    return {k: v for k, v in block.items() if k != "source" and isinstance(v, dict)}


def torque_joints(params: dict) -> dict[str, dict]:
    return {k: v for k, v in entries(params["joints"]).items() if v.get("type") != "fixed"}


def required_columns(run: Run) -> list[str]:
    return columns_needed(run.params)


def columns_needed(p: dict) -> list[str]:
    """The trace columns the card reads, from a run's resolved parameters."""
    cols = ["t", "cog_x", "cog_y", "grf_r_x", "grf_r_y", "grf_l_x", "grf_l_y"]
    for j, spec in torque_joints(p).items():
        cols += [f"{x}_{j}" for x in ("T", "Tr", "Ti", "Tp", "th")]
        if spec.get("viscosity"):
            cols.append(f"Tv_{j}")
        if not spec.get("reaction", True) and spec.get("body1") in p["segments"]:
            cols.append(f"{spec['body1']}_th")
    for side in SIDES:
        thigh = hip_thigh(p, side)
        if thigh:
            cols.append(f"{thigh}_th")
    for c, spec in entries(p["contacts"]).items():
        seg = spec["segment"]
        cols += [f"F_{c}_y", f"{seg}_top_x", f"{seg}_top_y", f"{seg}_bot_x", f"{seg}_bot_y"]
    trunk = trunk_segment(p)
    if trunk:
        cols.append(f"{trunk}_th")
    return list(dict.fromkeys(cols))


def hip_thigh(params: dict, side: str) -> str | None:
    """The thigh of a side's hinge hip (its body1), None without one."""
    j = entries(params["joints"]).get(f"{SIDES[side]}_hip") or {}
    return j.get("body1") if j.get("type") == "hinge" and j.get("body1") in entries(params["segments"]) else None


def trunk_segment(params: dict) -> str | None:
    seg = (params.get("outcome") or {}).get("fall", {}).get("tilt_segment")
    segs = entries(params["segments"])
    return seg if seg in segs else ("hat" if "hat" in segs else None)


# ---- body -----------------------------------------------------------------------------------

def point_fraction(at: Any, seg: dict) -> float:
    if at == "top":
        return 0.0
    if at == "bottom":
        return 1.0
    if at == "com":
        return float(seg.get("com", 0.5))
    return float(at)


def off_axis(c: dict, u: Any) -> Any:
    """A point's offset past its `at` point: `along` m along the axis u, `across` m along u
    turned a quarter turn counter-clockwise (Taga 1995's heel and toe, off the foot's axis)."""
    along, across = float(c.get("along", 0.0)), float(c.get("across", 0.0))
    return (along * u[0] - across * u[1], along * u[1] + across * u[0])


def direction(theta: float) -> np.ndarray:
    """Unit vector from a segment's top to its bottom end (Taga's angle)."""
    return np.array([math.cos(theta), -math.sin(theta)])


def taga_angle(v: np.ndarray) -> float:
    return math.atan2(-v[1], v[0])


def body_mass(params: dict) -> float:
    return float(sum(s["mass"] for s in entries(params["segments"]).values()))


def gravity(params: dict) -> float:
    return float((params.get("world") or {}).get("g", 9.81))


def foot_contacts(params: dict, side: str) -> dict[str, str]:
    """{'heel': name, 'toe': name} of a foot's contact points (by name), those present."""
    out: dict[str, str] = {}
    for name, c in entries(params["contacts"]).items():
        if c.get("foot") != side:
            continue
        for part in ("heel", "toe"):
            if part in name:
                out[part] = name
    return out


def foot_pose(params: dict, side: str) -> dict[str, np.ndarray] | None:
    """Ankle, heel and toe points of a foot in the pose of `initial.angles`, ankle at the origin.

    None when the foot has no hinge ankle, no heel and toe, or is not one rigid body."""
    ankle = entries(params["joints"]).get(f"{SIDES[side]}_ankle")
    pts = foot_contacts(params, side)
    if not ankle or ankle.get("type") != "hinge" or set(pts) != {"heel", "toe"}:
        return None
    segs = entries(params["segments"])
    angles = (params.get("initial") or {}).get("angles") or {}
    contacts = entries(params["contacts"])
    foot = ankle["body1"]
    if foot not in angles:
        return None
    # place the ankle's body1 with its ankle point at the origin, then the segments glued to it
    top: dict[str, np.ndarray] = {}
    f_a = point_fraction(ankle["at1"], segs[foot])
    top[foot] = -f_a * segs[foot]["length"] * direction(angles[foot])
    for j in entries(params["joints"]).values():
        if j.get("type") != "fixed" or foot not in (j["body1"], j["body2"]):
            continue
        a, b = (j["body1"], j["body2"]) if j["body1"] == foot else (j["body2"], j["body1"])
        fa, fb = (j["at1"], j["at2"]) if j["body1"] == foot else (j["at2"], j["at1"])
        if b not in angles or b not in segs:
            continue
        p = top[a] + point_fraction(fa, segs[a]) * segs[a]["length"] * direction(angles[a])
        top[b] = p - point_fraction(fb, segs[b]) * segs[b]["length"] * direction(angles[b])
    out = {"ankle": np.zeros(2), "foot_angle": np.array(float(angles[foot]))}
    for part, name in pts.items():
        s = contacts[name]["segment"]
        if s not in top:
            return None
        u = direction(angles[s])
        out[part] = (top[s] + point_fraction(contacts[name]["at"], segs[s]) * segs[s]["length"] * u
                     + np.array(off_axis(contacts[name], u)))
    return out


def ankle_neutral(params: dict, side: str) -> dict[str, float] | None:
    """Joint angle (rad) at which the sole (heel to toe) and, for comparison, the ankle-to-toe
    line are perpendicular to the shank."""
    pose = foot_pose(params, side)
    if pose is None:
        return None
    theta_foot = float(pose["foot_angle"])
    sole = taga_angle(pose["toe"] - pose["heel"])
    toe_line = taga_angle(pose["toe"] - pose["ankle"])
    return {"sole": theta_foot - sole - math.pi / 2, "toe_line": theta_foot - toe_line - math.pi / 2}


def ankle_height(params: dict, side: str = "right") -> float:
    """Distance from the ankle to the heel-toe line (the foot flat); 0 without a foot."""
    pose = foot_pose(params, side)
    if pose is None:
        return 0.0
    s = pose["toe"] - pose["heel"]
    a = pose["ankle"] - pose["heel"]
    return float(abs(s[0] * a[1] - s[1] * a[0]) / np.linalg.norm(s))


def body_height(params: dict) -> tuple[float | None, str]:
    """Standing height: segments from the right foot up to the HAT along the joints, plus the
    ankle height. Returns (height, how)."""
    segs = entries(params["segments"])
    joints = [j for j in entries(params["joints"]).values() if j.get("body1") in segs and j.get("body2") in segs]
    pts = foot_contacts(params, "right")
    start = entries(params["contacts"])[pts["heel"]]["segment"] if "heel" in pts else None
    if start is None:
        cs = [c for c in entries(params["contacts"]).values() if c.get("foot") == "right"]
        start = cs[0]["segment"] if cs else None
    goal = trunk_segment(params)
    if start is None or goal is None:
        return None, "no right foot contact or no trunk segment"
    prev: dict[str, str | None] = {start: None}
    queue = [start]
    while queue:
        s = queue.pop(0)
        for j in joints:
            for a, b in ((j["body1"], j["body2"]), (j["body2"], j["body1"])):
                if a == s and b not in prev:
                    prev[b] = s
                    queue.append(b)
    if goal not in prev:
        return None, f"no chain of joints from {start} to {goal}"
    path = []
    node: str | None = goal
    while node is not None:
        path.append(node)
        node = prev[node]
    foot = set()
    for side in ("right",):
        for name in foot_contacts(params, side).values():
            foot.add(entries(params["contacts"])[name]["segment"])
    ankle = entries(params["joints"]).get("r_ankle")
    if ankle and ankle.get("body1") in segs:
        foot.add(ankle["body1"])
    chain = [p for p in reversed(path) if p not in foot]
    h = sum(float(segs[p]["length"]) for p in chain) + ankle_height(params)
    how = " + ".join(chain) + f" lengths + ankle height {ankle_height(params):.4f} m (ankle to heel-toe line)"
    return h, how


# ---- events and strides ---------------------------------------------------------------------

def contact_intervals(events: list[dict], side: str, t_end: float, t_start: float = 0.0) -> list[tuple[float, float]]:
    """The foot's ground contacts (touchdown, lift-off) from events.csv. A foot whose first event
    is a lift-off was down from t_start."""
    evs = [(float(e["t"]), e["kind"]) for e in events
           if e["kind"] in ("touchdown", "liftoff") and e["detail"] == side]
    out: list[tuple[float, float]] = []
    on: float | None = None
    if evs and evs[0][1] == "liftoff":
        on = t_start
    for t, kind in evs:
        if kind == "touchdown" and on is None:
            on = t
        elif kind == "liftoff" and on is not None:
            out.append((on, t))
            on = None
    if on is not None:
        out.append((on, t_end))
    return out


def heel_strikes(events: list[dict], side: str) -> np.ndarray:
    """Every touchdown of a foot (steps and re-contacts alike): see steps()."""
    return np.array([float(e["t"]) for e in events if e["kind"] == "touchdown" and e["detail"] == side])


def foot_x(run: Run, pos: dict[str, tuple[np.ndarray, np.ndarray, float]], side: str) -> np.ndarray | None:
    """The forward position of a foot: the mean x of its contact points, per trace sample."""
    xs = [pos[n][0] for n, c in entries(run.params["contacts"]).items() if c.get("foot") == side and n in pos]
    return np.mean(xs, axis=0) if xs else None


def steps(run: Run, pos: dict[str, tuple[np.ndarray, np.ndarray, float]]) -> dict[str, dict[str, np.ndarray]]:
    """Each foot's touchdowns split into steps and re-contacts. A touchdown is a
    step (a heel strike, the start of a stride) when the foot lands ahead of the other foot, that
    is, it has swung past it since it was last on the ground; a touchdown behind the other foot
    (a trailing foot that lifted off and came down again before swinging) is a re-contact.
    Without contact points for both feet every touchdown is a step."""
    t = run.trace.t
    x = {side: foot_x(run, pos, side) for side in SIDES}
    out = {}
    for side in SIDES:
        other = "left" if side == "right" else "right"
        td = heel_strikes(run.events, side)
        xs, xo = x[side], x[other]
        if xs is None or xo is None or td.size == 0:
            out[side] = {"steps": td, "recontacts": np.array([])}
            continue
        ahead = np.interp(td, t, xs) > np.interp(td, t, xo)
        out[side] = {"steps": td[ahead], "recontacts": td[~ahead]}
    return out


def end_time(run: Run) -> float:
    t_end = float(run.trace.t[-1])
    fall = (run.summary or {}).get("fall")
    if fall and fall.get("time") is not None:
        t_end = min(t_end, float(fall["time"]))
    for e in run.events:
        if e["kind"] in ("fall", "explosion"):
            t_end = min(t_end, float(e["t"]))
    return t_end


def select_strides(strikes: np.ndarray, t_from: float, t_end: float, last: int) -> list[tuple[float, float]]:
    s = strikes[strikes >= t_from - 1e-12]
    pairs = [(float(a), float(b)) for a, b in zip(s[:-1], s[1:]) if b <= t_end + 1e-12]
    return pairs[-last:] if last > 0 else pairs


def overlap(intervals: list[tuple[float, float]], a: float, b: float) -> float:
    return float(sum(max(0.0, min(b, y) - max(a, x)) for x, y in intervals))


def intersect(p: list[tuple[float, float]], q: list[tuple[float, float]]) -> list[tuple[float, float]]:
    out = []
    for a, b in p:
        for c, d in q:
            lo, hi = max(a, c), min(b, d)
            if hi > lo:
                out.append((lo, hi))
    return out


def liftoff_in(intervals: list[tuple[float, float]], t0: float, t1: float) -> float | None:
    """End of the contact that starts at t0 (the stance), if it ends before t1."""
    for a, b in intervals:
        if a <= t0 + 1e-9 and b > t0:
            return b if b < t1 - 1e-9 else None
    return None


# ---- numbers --------------------------------------------------------------------------------

def clean(x: Any) -> Any:
    """JSON-safe: numpy to Python, NaN and inf to None."""
    if isinstance(x, dict):
        return {k: clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [clean(v) for v in x]
    if isinstance(x, np.ndarray):
        return clean(x.tolist())
    if isinstance(x, (np.floating, float)):
        return float(x) if math.isfinite(float(x)) else None
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    return x


def stat(values: Sequence[float | None]) -> dict[str, Any]:
    v = np.array([x for x in values if x is not None and math.isfinite(x)], dtype=float)
    if v.size == 0:
        return {"mean": None, "sd": None, "min": None, "max": None, "per_stride": list(values)}
    return {"mean": float(v.mean()), "sd": float(v.std(ddof=1)) if v.size > 1 else 0.0,
            "min": float(v.min()), "max": float(v.max()), "per_stride": list(values)}


def timing_stat(values: Sequence[float | None]) -> dict[str, Any]:
    """stat() of times within the cycle (%), as a circular mean: 99 % and 1 % average to 0 %,
    not to 50 % (the mean in [0, 100), the SD of the differences from it wrapped to +-50 %)."""
    v = np.array([x for x in values if x is not None and math.isfinite(x)], dtype=float)
    if v.size == 0:
        return stat(values)
    a = 2 * np.pi * v / 100.0
    mu = float(np.mod(100.0 * math.atan2(np.sin(a).mean(), np.cos(a).mean()) / (2 * np.pi), 100.0))
    d = np.mod(v - mu + 50.0, 100.0) - 50.0
    return {"mean": mu, "sd": float(d.std(ddof=1)) if v.size > 1 else 0.0,
            "min": float(v.min()), "max": float(v.max()), "per_stride": list(values), "circular": True}


def normalise(t: np.ndarray, y: np.ndarray, t0: float, t1: float, n: int = NPCT) -> np.ndarray:
    return np.interp(np.linspace(t0, t1, n), t, y)


def curve_stat(curves: list[np.ndarray]) -> dict[str, list[float]]:
    c = np.vstack(curves)
    return {"mean": c.mean(axis=0).tolist(), "sd": (c.std(axis=0, ddof=1) if len(curves) > 1 else 0 * c[0]).tolist()}


def moving_average(x: np.ndarray, n: int) -> np.ndarray:
    """Centred moving mean over n samples (the ends over the samples available)."""
    if n <= 1:
        return x.copy()
    k = np.ones(n)
    return np.convolve(x, k, mode="same") / np.convolve(np.ones_like(x), k, mode="same")


def rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(x * x))) if x.size else float("nan")


def in_stride(t: np.ndarray, t0: float, t1: float) -> np.ndarray:
    return (t >= t0) & (t < t1)


def pct(t: float | None, t0: float, t1: float) -> float | None:
    return None if t is None else 100.0 * (t - t0) / (t1 - t0)


# ---- the card's blocks ----------------------------------------------------------------------

def human_angles(run: Run, side: str) -> dict[str, np.ndarray]:
    """Hip flexion, knee flexion and ankle dorsiflexion (deg) of one leg, per trace sample."""
    tr, s = run.trace, SIDES[side]
    joints = entries(run.params["joints"])
    out: dict[str, np.ndarray] = {}
    if joints.get(f"{s}_hip", {}).get("type") == "hinge":
        out["hip"] = -np.degrees(tr[f"th_{s}_hip"])
    if joints.get(f"{s}_knee", {}).get("type") == "hinge":
        out["knee"] = -np.degrees(tr[f"th_{s}_knee"])
    neutral = ankle_neutral(run.params, side)
    if neutral is not None:
        out["ankle"] = np.degrees(neutral["sole"] - tr[f"th_{s}_ankle"])
    return out


def knee_stop_mask(run: Run, side: str) -> np.ndarray:
    s = SIDES[side]
    tr = run.trace
    lim = entries(run.params["joints"]).get(f"{s}_knee", {}).get("limit")
    if not lim:
        return np.zeros(len(tr.t), dtype=bool)
    lo, hi = lim.get("lower"), lim.get("upper")
    if hi is None:
        return np.zeros(len(tr.t), dtype=bool)
    mid = hi - 0.5 if lo is None else 0.5 * (lo + hi)
    return (limit_torque(tr, f"{s}_knee") != 0) & (tr[f"th_{s}_knee"] > mid)


def limit_torque(tr: Trace, j: str) -> np.ndarray:
    """The passive-limit part of Tp: without the always-on viscosity (Tv, Taga 1995 b1, b2),
    which acts at every angle."""
    return tr[f"Tp_{j}"] - tr[f"Tv_{j}"] if tr.has(f"Tv_{j}") else tr[f"Tp_{j}"]


def kinematics(run: Run, side: str, strides: list[tuple[float, float]],
               contacts: list[tuple[float, float]]) -> dict[str, Any]:
    t = run.trace.t
    ang = human_angles(run, side)
    stop = knee_stop_mask(run, side)
    out: dict[str, Any] = {}
    for joint, y in ang.items():
        curves = [normalise(t, y, a, b) for a, b in strides]
        block: dict[str, Any] = {
            "at_heel_strike": stat([c[0] for c in curves]),
            "max": stat([float(c.max()) for c in curves]),
            "max_at_pct": stat([float(np.argmax(c)) for c in curves]),
            "min": stat([float(c.min()) for c in curves]),
            "min_at_pct": stat([float(np.argmin(c)) for c in curves]),
            "range": stat([float(c.max() - c.min()) for c in curves]),
            # when the peaks fall, 0-100 % read round the cycle (the 100 % sample is the next 0 %)
            "max_timing": timing_stat([float(np.argmax(c[:-1])) for c in curves]),
            "min_timing": timing_stat([float(np.argmin(c[:-1])) for c in curves]),
            "curve": curve_stat(curves),
        }
        if joint == "knee":
            stance_pk: list[float | None] = []
            swing_pk: list[float | None] = []
            swing_at: list[float | None] = []
            in_stop: list[float | None] = []
            for (a, b), c in zip(strides, curves):
                off = pct(liftoff_in(contacts, a, b), a, b)
                if off is None:
                    stance_pk.append(None)
                    swing_pk.append(None)
                    swing_at.append(None)
                else:
                    stance_pk.append(float(c[: int(off / 2) + 1].max()))   # first half of stance
                    i0 = int(math.ceil(off))
                    swing_pk.append(float(c[i0:].max()))
                    swing_at.append(float(i0 + np.argmax(c[i0:])))
                m = in_stride(t, a, b)
                in_stop.append(100.0 * float(stop[m].mean()) if m.any() else None)
            block["stance_peak"] = stat(stance_pk)
            block["swing_peak"] = stat(swing_pk)
            block["swing_peak_at_pct"] = stat(swing_at)
            block["in_extension_stop_pct"] = stat(in_stop)
        out[joint] = block
    return out


def stance_block(side_strides: list[tuple[float, float]], contacts: list[tuple[float, float]]) -> dict[str, Any]:
    st = [100.0 * overlap(contacts, a, b) / (b - a) for a, b in side_strides]
    return {"stance_pct": stat(st), "swing_pct": stat([100.0 - x for x in st]),
            "toe_off_pct": stat([pct(liftoff_in(contacts, a, b), a, b) for a, b in side_strides])}


def spatiotemporal(run: Run, strides: list[tuple[float, float]], right: list[tuple[float, float]],
                   left: list[tuple[float, float]], height: float | None) -> dict[str, Any]:
    t, x = run.trace.t, run.trace["cog_x"]
    T = [b - a for a, b in strides]
    L = [float(np.interp(b, t, x) - np.interp(a, t, x)) for a, b in strides]
    both = intersect(right, left)
    ds = [100.0 * overlap(both, a, b) / (b - a) for a, b in strides]
    flight = [(b - a) - overlap(right, a, b) - overlap(left, a, b) + overlap(both, a, b) for a, b in strides]
    return {
        "speed": stat([length / d for length, d in zip(L, T)]),
        "cadence": stat([120.0 / d for d in T]),
        "stride_time": stat(T),
        "stride_length": stat(L),
        "stride_length_per_height": stat([length / height for length in L] if height else [None] * len(L)),
        "double_support_pct": stat(ds),
        "flight_time": stat([max(0.0, f) for f in flight]),
    }


def loaded_masks(run: Run, side: str) -> dict[str, np.ndarray]:
    bw = body_mass(run.params) * gravity(run.params)
    return {part: run.trace[f"F_{name}_y"] > LOAD_BW * bw for part, name in foot_contacts(run.params, side).items()}


def rollover_side(run: Run, side: str, strides: list[tuple[float, float]],
                  contacts: list[tuple[float, float]]) -> tuple[dict[str, Any] | None, list[str]]:
    """Roll-over per stride of one foot, and which point touched first at each touchdown."""
    pts = foot_contacts(run.params, side)
    if set(pts) != {"heel", "toe"}:
        return None, []
    t = run.trace.t
    L = loaded_masks(run, side)
    F = {p: run.trace[f"F_{n}_y"] for p, n in pts.items()}
    first: list[str] = []
    flat: list[float | None] = []
    heel_off: list[float | None] = []
    toe_off: list[float | None] = []
    heel_share: list[float | None] = []
    for a, b in strides:
        lo = liftoff_in(contacts, a, b)
        end = lo if lo is not None else b
        m = np.nonzero((t >= a - 1e-9) & (t <= end))[0]
        any_l = L["heel"][m] | L["toe"][m]
        if not any_l.any():
            first.append("none")
            flat.append(None)
            heel_off.append(None)
        else:
            i = m[np.argmax(any_l)]
            if L["heel"][i] and L["toe"][i]:
                first.append("heel" if F["heel"][i] >= F["toe"][i] else "toe")
            else:
                first.append("heel" if L["heel"][i] else "toe")
            bothm = L["heel"][m] & L["toe"][m]
            flat.append(pct(float(t[m[np.argmax(bothm)]]), a, b) if bothm.any() else None)
            hl = np.nonzero(L["heel"][m])[0]
            heel_off.append(pct(float(t[m[hl[-1]]]), a, b) if hl.size else None)
        toe_off.append(pct(lo, a, b))
        dt = np.diff(t).mean()
        heel_share.append(100.0 * float(L["heel"][m].sum()) * dt / (end - a) if end > a else None)
    return ({"first_contact": first,
             "heel_strike_first_pct": 100.0 * first.count("heel") / len(first) if first else None,
             "foot_flat_pct": stat(flat), "heel_off_pct": stat(heel_off), "toe_off_pct": stat(toe_off),
             "heel_loaded_pct_of_stance": stat(heel_share)}, first)


def contact_positions(run: Run) -> dict[str, tuple[np.ndarray, np.ndarray, float]]:
    """(x, y, radius) of every contact point over the trace."""
    tr = run.trace
    segs = entries(run.params["segments"])
    out = {}
    for name, c in entries(run.params["contacts"]).items():
        s = c["segment"]
        f = point_fraction(c["at"], segs[s])
        dx, dy = tr[f"{s}_bot_x"] - tr[f"{s}_top_x"], tr[f"{s}_bot_y"] - tr[f"{s}_top_y"]
        x = tr[f"{s}_top_x"] + f * dx
        y = tr[f"{s}_top_y"] + f * dy
        if c.get("along") or c.get("across"):
            length = float(segs[s]["length"])
            ox, oy = off_axis(c, (dx / length, dy / length))
            x, y = x + ox, y + oy
        out[name] = (x, y, float(c.get("radius", 0.0)))
    return out


def penetration(run: Run, window: np.ndarray, strides: list[tuple[float, float]]) -> dict[str, Any]:
    """How deep each contact point sinks, as the ground model measures it: with ODE contacts
    (`ode_contact`) the contact sphere's overlap with the ground, radius - y; with Taga's spring
    ground (`spring`) the point's own depth, -y. `max_below_ground` is -y for either."""
    t = run.trace.t
    model = ((run.params.get("world") or {}).get("ground") or {}).get("model", "ode_contact")
    pts: dict[str, dict[str, Any]] = {}
    for name, (_, y, r) in contact_positions(run).items():
        depth = (r if model == "ode_contact" else 0.0) - y
        pts[name] = {"radius": r, "max_depth": max(0.0, float(depth[window].max())),
                     "max_below_ground": max(0.0, float(-y[window].min())),
                     "depth_per_stride": stat([max(0.0, float(depth[in_stride(t, a, b)].max())) for a, b in strides])}
    worst = max(pts, key=lambda k: pts[k]["max_depth"])
    return {"points": pts, "max_depth": pts[worst]["max_depth"], "worst_point": worst,
            "max_below_ground": max(v["max_below_ground"] for v in pts.values()), "ground_model": model,
            "definition": ("radius - y of the contact sphere's centre" if model == "ode_contact" else "-y of the point")
                          + " (m), the deepest sample of the analysed strides; max_below_ground: -y"}


def stance_shape(t: np.ndarray, fy: np.ndarray, fx: np.ndarray, strides: list[tuple[float, float]],
                 contacts: list[tuple[float, float]]) -> dict[str, Any]:
    """The force's shape over each stance (heel strike to the first lift-off, 0-100 % of stance),
    from the averaged forces (BW): the first hump (the highest of the first half of stance), the
    second (of the second half), the trough (the lowest between the two humps), the braking
    (most negative fore-aft) and propulsive (most positive) peaks, each with its % of stance. A
    single hump puts both humps and the trough at once at mid stance; an impact spike, the first
    hump at the start of stance."""
    keys = ("first_peak", "second_peak", "trough", "braking_peak", "propulsive_peak")
    vals: dict[str, list[float | None]] = {k: [] for k in keys}
    at: dict[str, list[float | None]] = {k: [] for k in keys}
    for a, b in strides:
        lo = liftoff_in(contacts, a, b)
        if lo is None or lo <= a:
            for k in keys:
                vals[k].append(None)
                at[k].append(None)
            continue
        ts = np.linspace(a, lo, NPCT)
        cy, cx = np.interp(ts, t, fy), np.interp(ts, t, fx)
        h = NPCT // 2
        i1 = int(np.argmax(cy[: h + 1]))
        i2 = h + int(np.argmax(cy[h:]))
        i3 = i1 + int(np.argmin(cy[i1: i2 + 1]))
        i4, i5 = int(np.argmin(cx)), int(np.argmax(cx))
        for k, i, c in (("first_peak", i1, cy), ("second_peak", i2, cy), ("trough", i3, cy),
                        ("braking_peak", i4, cx), ("propulsive_peak", i5, cx)):
            vals[k].append(float(c[i]))
            at[k].append(float(i) * 100.0 / (NPCT - 1))
    out: dict[str, Any] = {}
    for k in keys:
        out[k] = stat(vals[k])
        out[f"{k}_at_pct"] = stat(at[k])
    out["definition"] = ("% of stance (heel strike to lift-off), the averaged forces in BW; humps: highest of each "
                         "half of stance, trough: lowest between them; braking: most negative, propulsive: most "
                         "positive fore-aft force")
    return out


def ground_forces(run: Run, side: str, strides: list[tuple[float, float]], n_avg: int,
                  contacts: list[tuple[float, float]] | None = None) -> dict[str, Any]:
    t = run.trace.t
    bw = body_mass(run.params) * gravity(run.params)
    s = SIDES[side]
    fy, fx = run.trace[f"grf_{s}_y"] / bw, run.trace[f"grf_{s}_x"] / bw
    ay, ax = moving_average(fy, n_avg), moving_average(fx, n_avg)
    out: dict[str, Any] = {}
    for key, series, fn in (("vertical_peak_raw", fy, np.max), ("vertical_peak_avg", ay, np.max),
                            ("braking_peak_raw", fx, np.min), ("braking_peak_avg", ax, np.min),
                            ("propulsive_peak_raw", fx, np.max), ("propulsive_peak_avg", ax, np.max)):
        out[key] = stat([float(fn(series[in_stride(t, a, b)])) for a, b in strides])
    out["vertical_curve_avg"] = curve_stat([normalise(t, ay, a, b) for a, b in strides])
    out["horizontal_curve_avg"] = curve_stat([normalise(t, ax, a, b) for a, b in strides])
    if contacts is not None:
        out["stance_shape"] = stance_shape(t, ay, ax, strides, contacts)
    return out


def thigh_space(run: Run, side: str, strides: list[tuple[float, float]]) -> dict[str, Any] | None:
    """The thigh's angle in space: hip flexion (+) read with the pelvis upright,
    -(angle(thigh) - 90 deg), so that a pelvis tilted to put the hip inside its limit does not
    hide a thigh swung far behind the vertical; and the share of the cycle in which that angle,
    as a joint angle (angle(thigh) - pi/2), lies outside the hip's passive limit range."""
    thigh = hip_thigh(run.params, side)
    if not thigh:
        return None
    t = run.trace.t
    x = np.mod(run.trace[f"{thigh}_th"] - math.pi / 2 + math.pi, 2 * math.pi) - math.pi   # rad, + = behind
    lim = entries(run.params["joints"])[f"{SIDES[side]}_hip"].get("limit") or {}
    lo, hi = lim.get("lower"), lim.get("upper")
    beyond = np.zeros(len(t), dtype=bool)
    margin = np.full(len(t), np.inf)
    if hi is not None:
        beyond |= x > hi
        margin = np.minimum(margin, hi - x)
    if lo is not None:
        beyond |= x < lo
        margin = np.minimum(margin, x - lo)
    flex = -np.degrees(x)
    curves = [normalise(t, flex, a, b) for a, b in strides]
    share, least = [], []
    for a, b in strides:
        m = in_stride(t, a, b)
        share.append(100.0 * float(beyond[m].mean()) if m.any() else None)
        least.append(float(np.degrees(margin[m].min())) if m.any() and (lo is not None or hi is not None) else None)
    return {"segment": thigh, "peak_flexion": stat([float(c.max()) for c in curves]),
            "peak_extension": stat([float(c.min()) for c in curves]),
            "range": stat([float(c.max() - c.min()) for c in curves]),
            "beyond_limit_pct": stat(share), "limit_margin_deg": stat(least),
            "hip_limit_deg": {"extension": None if hi is None else -math.degrees(hi),
                              "flexion": None if lo is None else -math.degrees(lo)},
            "curve": curve_stat(curves),
            "definition": "flexion + = 90 deg - angle(thigh) (deg): the hip angle with the pelvis upright"}


def clearance(run: Run, side: str, strides: list[tuple[float, float]], contacts: list[tuple[float, float]],
              pos: dict[str, tuple[np.ndarray, np.ndarray, float]]) -> dict[str, Any]:
    """Swing-foot clearance: the height of the foot's lowest contact point above the ground (less
    its radius with ODE contacts, the sphere's lowest point) over the middle half of each swing
    (from 25 % to 75 % of the time from lift-off to the next heel strike), its least value."""
    t = run.trace.t
    model = ((run.params.get("world") or {}).get("ground") or {}).get("model", "ode_contact")
    ys = [pos[n][1] - (pos[n][2] if model == "ode_contact" else 0.0)
          for n, c in entries(run.params["contacts"]).items() if c.get("foot") == side and n in pos]
    if not ys:
        return {"mid_swing_min": stat([None] * len(strides))}
    low = np.min(ys, axis=0)
    out: list[float | None] = []
    for a, b in strides:
        lo = liftoff_in(contacts, a, b)
        if lo is None:
            out.append(None)
            continue
        m = (t >= lo + 0.25 * (b - lo)) & (t <= lo + 0.75 * (b - lo))
        out.append(float(low[m].min()) if m.any() else None)
    return {"mid_swing_min": stat(out),
            "definition": "m above the ground of the foot's lowest contact point (sphere bottom), 25-75 % of swing"}


def steps_block(found: dict[str, np.ndarray], strides: list[tuple[float, float]]) -> dict[str, Any]:
    rc = found["recontacts"]
    return {"steps": int(found["steps"].size), "recontacts": [float(x) for x in rc],
            "recontacts_per_stride": stat([float(np.sum((rc > a) & (rc < b))) for a, b in strides])}


def torques(run: Run, window: np.ndarray) -> tuple[dict[str, Any], dict[str, Any]]:
    tr = run.trace
    m = body_mass(run.params)
    out: dict[str, Any] = {}
    for j in torque_joints(run.params):
        T = tr[f"T_{j}"][window]
        if not np.any(T) and not np.any(tr[f"th_{j}"][window] - tr[f"th_{j}"][window][0]):
            continue       # a joint that never moves nor acts (e.g. a glued one)
        r = {k: rms(tr[f"{k}_{j}"][window]) for k in ("T", "Tr", "Ti")}
        r["Tp"] = rms(limit_torque(tr, j)[window])

        def share(v, r=r):
            return v / r["T"] if r["T"] > 0 else None
        out[j] = {"rms": r["T"], "rhythmic_rms": r["Tr"], "impedance_rms": r["Ti"], "passive_rms": r["Tp"],
                  "rhythmic_share": share(r["Tr"]), "impedance_share": share(r["Ti"]),
                  "passive_share": share(r["Tp"]),
                  "share_of_terms": {k: (r[k] / (r["Tr"] + r["Ti"] + r["Tp"]) if r["Tr"] + r["Ti"] + r["Tp"] > 0 else None)
                                     for k in ("Tr", "Ti", "Tp")},
                  "viscosity_rms": rms(tr[f"Tv_{j}"][window]) if tr.has(f"Tv_{j}") else 0.0,
                  "time_in_limit_pct": 100.0 * float(np.mean(limit_torque(tr, j)[window] != 0)),
                  "peak": float(np.abs(T).max()), "peak_per_kg": float(np.abs(T).max()) / m}
    worst = max(out, key=lambda k: out[k]["peak"]) if out else None
    return out, {"peak_per_kg": out[worst]["peak_per_kg"] if worst else None, "peak_joint": worst,
                 "body_mass": m}


def joint_power(run: Run, j: str, spec: dict) -> np.ndarray:
    tr = run.trace
    if spec.get("reaction", True) or spec.get("body1") not in entries(run.params["segments"]):
        angle = tr[f"th_{j}"]
    else:
        angle = np.unwrap(tr[f"{spec['body1']}_th"])
    return tr[f"T_{j}"] * np.gradient(angle, tr.t)


def energetics(run: Run, strides: list[tuple[float, float]]) -> dict[str, Any]:
    t, x = run.trace.t, run.trace["cog_x"]
    mg = body_mass(run.params) * gravity(run.params)
    per_joint: dict[str, list[float]] = {}
    for j, spec in torque_joints(run.params).items():
        p = np.maximum(joint_power(run, j, spec), 0.0)
        per_joint[j] = [float(np.trapezoid(p[in_stride(t, a, b)], t[in_stride(t, a, b)])) for a, b in strides]
    total = [float(sum(v[i] for v in per_joint.values())) for i in range(len(strides))]
    dist = [float(np.interp(b, t, x) - np.interp(a, t, x)) for a, b in strides]
    cot = [w / (mg * d) if d > 0 else None for w, d in zip(total, dist)]
    return {"positive_work": stat(total), "positive_work_per_joint": {j: stat(v) for j, v in per_joint.items()},
            "cost_of_transport": stat(cot)}


def trunk_and_com(run: Run, strides: list[tuple[float, float]]) -> dict[str, Any]:
    t = run.trace.t
    out: dict[str, Any] = {}
    seg = trunk_segment(run.params)
    if seg:
        th = np.degrees(np.unwrap(run.trace[f"{seg}_th"]))
        out["trunk"] = {"segment": seg, "pitch_range": stat([float(np.ptp(th[in_stride(t, a, b)])) for a, b in strides]),
                        "pitch_mean_from_vertical": stat([float(np.mean(th[in_stride(t, a, b)]) - 90.0) for a, b in strides])}
    y = run.trace["cog_y"]
    out["com"] = {"vertical_excursion": stat([float(np.ptp(y[in_stride(t, a, b)])) for a, b in strides])}
    return out


def filter_torque(run: Run, window: np.ndarray) -> dict[str, Any]:
    cols = run.trace.prefixed("Tf_")
    if not cols:
        mode = ((run.params.get("numerics") or {}).get("angular_velocity_filter") or {}).get("mode")
        return {"rms": None, "mode": mode, "note": "needs trace column Tf_<segment>"}
    return {"rms": {s: rms(run.trace[f"Tf_{s}"][window]) for s in cols}, "note": "from trace columns Tf_<segment>"}


# ---- the card -------------------------------------------------------------------------------

def default_last(params: dict) -> int:
    return int(((params.get("outcome") or {}).get("measure") or {}).get("last_cycles") or 10)


def default_from(params: dict) -> float:
    return float(((params.get("outcome") or {}).get("measure") or {}).get("settle_time") or 0.0)


def gait_card(run: Run, last: int | None = None, t_from: float | None = None) -> dict[str, Any]:
    p = run.params
    last = default_last(p) if last is None else last
    t_from = default_from(p) if t_from is None else t_from
    t = run.trace.t
    t_end = end_time(run)
    contacts = {side: contact_intervals(run.events, side, t_end, float(t[0])) for side in SIDES}
    pos = contact_positions(run)
    found = steps(run, pos)
    strides = {side: select_strides(found[side]["steps"], t_from, t_end, last) for side in SIDES}
    for side in SIDES:
        if len(strides[side]) < 1:
            raise GaitInputError(f"{run.path}: no complete {side} stride (heel strike to heel strike) "
                                 f"between t = {t_from:g} s and t = {t_end:g} s (events.csv)")
    right = strides["right"]
    window = (t >= right[0][0]) & (t < right[-1][1])
    dt = float(np.median(np.diff(t)))
    n_avg = max(1, int(round(AVG_WINDOW_S / dt)))
    height, how = body_height(p)
    m = body_mass(p)
    neutral = {side: ankle_neutral(p, side) for side in SIDES}
    card: dict[str, Any] = {
        "run": str(run.path),
        "model": (p.get("model") or {}).get("name"),
        "outcome": (run.summary or {}).get("outcome"),
        "analysis": {"from": t_from, "last": last, "end": t_end,
                     "strides": {side: [list(x) for x in v] for side, v in strides.items()},
                     "trace_every": dt, "force_average_window": n_avg * dt, "force_average_samples": n_avg,
                     "load_threshold_bw": LOAD_BW},
        "body": {"mass": m, "weight": m * gravity(p), "height": height, "height_from": how},
        "conventions": {
            "hip": "flexion + = -th_hip (deg)", "knee": "flexion + = -th_knee (deg)",
            "ankle": "dorsiflexion + = neutral - th_ankle (deg), neutral: the sole (heel-toe line) perpendicular to the shank",
            "ankle_neutral_sole": {s: (v or {}).get("sole") for s, v in neutral.items()},
            "ankle_neutral_toe_line": {s: (v or {}).get("toe_line") for s, v in neutral.items()},
            "cycle": "0-100 % from each foot's heel strike (a touchdown of events.csv ahead of the other foot; "
                     "one behind it is a re-contact, not a step)"},
    }
    card["steps"] = {side: steps_block(found[side], strides[side]) for side in SIDES}
    card["spatiotemporal"] = spatiotemporal(run, right, contacts["right"], contacts["left"], height)
    card["stance"] = {side: stance_block(strides[side], contacts[side]) for side in SIDES}
    card["kinematics"] = {side: kinematics(run, side, strides[side], contacts[side]) for side in SIDES}
    roll: dict[str, Any] = {}
    firsts: list[str] = []
    for side in SIDES:
        block, first = rollover_side(run, side, strides[side], contacts[side])
        roll[side] = block
        firsts += first
    roll["heel_strike_first_pct"] = 100.0 * firsts.count("heel") / len(firsts) if firsts else None
    roll["touchdowns"] = len(firsts)
    card["rollover"] = roll
    card["penetration"] = penetration(run, window, right)
    card["grf"] = {side: ground_forces(run, side, strides[side], n_avg, contacts[side]) for side in SIDES}
    card["thigh_space"] = {side: thigh_space(run, side, strides[side]) for side in SIDES}
    card["clearance"] = {side: clearance(run, side, strides[side], contacts[side], pos) for side in SIDES}
    card["torques"], card["torques_summary"] = torques(run, window)
    card["energetics"] = energetics(run, right)
    card.update(trunk_and_com(run, right))
    card["filter_torque"] = filter_torque(run, window)
    card["warnings"] = warnings(card)
    return card


def warnings(card: dict[str, Any]) -> list[str]:
    out = []
    dt = card["analysis"]["trace_every"]
    if dt > FINE_TRACE_S + 1e-9:
        out.append(f"trace every {dt * 1000:.2f} ms: force peaks and {AVG_WINDOW_S * 1000:.0f} ms averages are "
                   f"under-resolved; run with --trace-every 0.0005")
    for side, v in card["analysis"]["strides"].items():
        if len(v) < card["analysis"]["last"]:
            out.append(f"only {len(v)} {side} strides (asked for {card['analysis']['last']})")
    return out
