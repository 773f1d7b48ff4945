"""The adaptability atlas: where a walker stands against Taga's Part II
claims, measured from its converged cycle, and what moves it.

From the walker's cycle state (the steady walk to `cycle.at` s, saved; its gait must have
converged by then, as pipeline/taga/run/cycle.py requires) every measure is a bisection on one
scheduled change added after the state's time (c/README.md, "State snapshots", "Schedule"):

- push: the smallest fatal push per phase (16 phases of the first stride after the state, from
  its first right heel strike, as pipeline/taga/sweeps/pushmap.py) and direction, 0.1 s at the HAT's
  centre of mass; a coarse grid of `push_coarse` N up to `push_max`, the edge bisected to
  `push_fine` N, and a few forces above the edge run too: a line is `monotone` when every force
  below its smallest fatal one is survived and every one above is not;
- slope: the largest slope (degrees) up and down, sudden and over a `ramp` s ramp, to `slope_fine`;
- mass: the largest mass added at the pelvis's centre of mass (to `mass_fine` kg);
- force: the largest constant downward force on the pelvis (to `force_fine` N). The simulator has
  no constant-force action: this is its `force` action lasting `force_hold` s, to the run's end;
- u0: speed, stride period and step length against u0, set at the state's time, over a grid.

SURVIVED (the one rule, `SURVIVAL_RULE`): the run's summary.json `stable` is true: the project's
stable rule `horizon` (c/README.md, "Outcome"): no fall and no explosion for `horizon` s after
the change has finished, forward speed >= min_speed, the global states in order and no flight
over the last strides; a run stopped early once its gait has converged again is judged stable
then (`stable_early`). For the sustained downward force, whose change never finishes within its
run: summary `outcome` is `walking` (not fallen, stalled or exploded) when the force has lasted
`force_hold` s.

Causes (item 3) and the sensitivity (item 2) change named parameters by scheduled `set`/`scale`
changes from the state's time, ramped in over `change_ramp` s, let the walk settle `settle` s
more on the changed model, save that state and measure the cheap measures from it (a walk that
falls on the way has no measures; `cycle.converged` says whether its gait converged again by
then, the limit-cycle rule): the fatal push at 4 phases (0, 1/4, 1/2, 3/4 of the stride) both ways and
the sudden slope limits up and down. The baseline's cheap measures are made the same way with
no change.

Caveats, measured: a sudden slope fires at the state's time, so its limit depends on the phase
of the stride it meets (the unchanged published walker: 0.75 deg up from the 20 s state, 0.25 from
the baseline's 40 s one): slope effects of a cause below about 0.5 deg are within that. The push
edges are fragmented (lines not monotone in the force), so the 4-phase mean moves by tens of
newtons for small changes; a line past push_max counts as push_max in the mean.

Every run is cached on disk (DIR/cache/<sha256>.json, the hash of the simulator's version, the
model files' bytes, how its state was made and the run's arguments): a rerun costs only the runs
not done. A state given by --state must be the model's steady walk to cycle_at (rule cycle's).

atlas.json (schema `taga-atlas/1`):
  schema, model, walker, survival_rule, settings{...}, cycle{state, time, converged_at,
  mean_speed, stride_period, u0},
  push{phases{strike, period, times[16]}, lines{"forward-00": {phase, time, largest_survived,
    smallest_fatal (null: survived every force to push_max), monotone, points[[N, survived]]}},
    directions{forward|backward: {smallest_fatal, at_phases[], median_fatal, survived_at_verdict,
    phases, verdict_force, monotone}}},
  slope{sudden-up|sudden-down|ramp-up|ramp-down: {limit_deg, smallest_fatal_deg, monotone, points}},
  mass{limit_kg, smallest_fatal_kg, monotone, points, verdict_kg, verdict_survived},
  force{limit_n, smallest_fatal_n, monotone, points, hold_s, verdict_n, verdict_survived, note},
  u0{base, points[{u0, survived, outcome, mean_speed, stride_period, step_length}], walks[lo, hi]},
  causes[{cause, change, sets[], cycle{...} | null, measures{...} | null, effect{...} | null}],
  sensitivity[{parameter, group, factor, measures, effect}], sensitivity_ranked[...],
  leaders{walker: HELD, leaders[{parameter, group, factor, push_mean_change, held_out: HELD}]},
  runs{count, new, cpu_s}
HELD (held_out): {walks, phases, push_200{line: survived}, push_200_survived{forward, backward},
push_200_lines, slope_3deg{sudden-up, ...: survived}, mass_15kg, targets, knockouts_fall{...}}: the
checks of Taga's adaptability the cheap measures leave out, at verdict_force, verdict_slope and
verdict_mass.
A `measures` block: {push{"forward-00": smallest fatal N or null, ...}, push_mean, push_min,
slope_up_deg, slope_down_deg}; an `effect` block: the same keys, the change against the baseline
(a push edge past push_max counts as push_max).

    python -m pipeline.taga.sweeps.atlas --model M --out DIR [--quick] [--state F] [--parts atlas,causes,sensitivity] [--jobs 2]
"""
from __future__ import annotations

import argparse
import hashlib
import json
import math
import os
import re
import statistics
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any, Callable, Iterable, Sequence

import yaml

from .. import pconfig
from ..client import atomic, safejson, yamltext
from ..client.runner import TagaError, resolve, run, version

SCHEMA = "taga-atlas/1"
SURVIVAL_RULE = ("survived = summary.json `stable` is true: the project's stable rule `horizon` (c/README.md "
                 "'Outcome'): no fall, no explosion for `horizon` s after the change has finished, forward speed "
                 ">= min_speed, global states in order and no flight over the last strides (a run stopped early "
                 "once its gait has converged again is judged then, `stable_early`); for the sustained downward "
                 "force (a `force` action lasting `force_hold` s to the run's end, the simulator having no "
                 "constant-force action): summary `outcome` is `walking` when the force has lasted force_hold s")
STEADY = "params/thesis/steady.yaml"


@dataclass(frozen=True)
class Settings:
    """The atlas's grids and rules (the config's `atlas:` block sets them; QUICK for tests)."""
    horizon: float = 30.0          # s after a change finishes (the stable rule's window)
    cycle_at: float = 20.0         # s: the cycle state's time
    phases: int = 16
    push_duration: float = 0.1
    push_max: float = 400.0
    push_coarse: float = 50.0
    push_fine: float = 5.0
    push_checks: int = 3           # forces run above each edge (edge + fine, + 2 fine, + 4 fine, ...)
    verdict_force: float = 200.0   # thesis 4.4.1
    slope_max: float = 10.0        # degrees
    slope_coarse: float = 1.0
    slope_fine: float = 0.25
    ramp: float = 5.0              # s, thesis 4.2.1
    mass_max: float = 40.0
    mass_coarse: float = 5.0
    mass_fine: float = 1.0
    verdict_mass: float = 15.0     # thesis 4.4.2
    force_max: float = 600.0
    force_coarse: float = 50.0
    force_fine: float = 10.0
    force_hold: float = 30.0
    verdict_down_force: float = 147.15  # thesis 4.4.2's "15 kg (147.15 N)" read as a force
    u0_lo: float = 3.0
    u0_hi: float = 9.0
    u0_step: float = 0.25
    settle: float = 15.0           # s a cause's changed walk settles (after its ramp) before its cheap measures
    change_ramp: float = 5.0       # s over which a cause's or a sensitivity's change is ramped in
    cheap_phases: tuple[int, ...] = (0, 4, 8, 12)
    cheap_push_coarse: float = 100.0
    cheap_slope_max: float = 6.0   # degrees: the cheap slope scan's end
    sensitivity_factor: float = 0.1
    start_at: float = 5.0          # s after Appendix K's start: the start-up's measures (a cause), thesis 4.4's 3-5 s
    leaders: int = 3               # the sensitivity's leaders given the held-out checks (held_out) at their better factor
    verdict_slope: float = 3.0     # degrees: the held-out checks' slopes, up and down, sudden and ramped
    run_timeout: float = 600.0


QUICK = Settings(horizon=8.0, phases=4, push_max=400.0, push_coarse=200.0, push_fine=50.0, push_checks=1,
                 slope_max=4.0, slope_coarse=2.0, slope_fine=1.0, mass_max=20.0, mass_coarse=10.0, mass_fine=5.0,
                 force_max=200.0, force_coarse=100.0, force_fine=50.0, force_hold=4.0, u0_lo=5.0, u0_hi=7.0,
                 u0_step=1.0, settle=6.0, change_ramp=1.0, cheap_phases=(0, 2), cheap_push_coarse=200.0, cheap_slope_max=2.0)


# --- the survival rule and the bisection (no simulation: tests/test_atlas.py drives them) -------

def survived(summary: dict) -> bool:
    """The project's stable rule (see SURVIVAL_RULE): summary `stable` is true."""
    return summary.get("stable") is True


def walking(summary: dict) -> bool:
    """The outcome rule for a change still acting at the run's end: outcome `walking`."""
    return summary.get("outcome") == "walking"


def grid(hi: float, step: float) -> list[float]:
    """step, 2 step, ... up to hi (hi included when it is on the grid, else added)."""
    n = int(math.floor(hi / step + 1e-9))
    g = [round(step * i, 6) for i in range(1, n + 1)]
    return g if g and abs(g[-1] - hi) < 1e-9 else g + [round(hi, 6)]


def edge(probe: Callable[[float], bool], hi: float, coarse: float, fine: float, checks: int = 0) -> dict:
    """The edge of survival in a magnitude x > 0 (0 is the unchanged walk, survived by definition):
    the whole coarse grid up to `hi`, the interval below its first fatal point bisected to
    `fine`, then `checks` magnitudes above the smallest fatal one (fine, 2 fine, 4 fine, ... above).

    Returns largest_survived (the largest survived magnitude below the smallest fatal one; 0 when
    even the first is fatal), smallest_fatal (None: every magnitude to `hi` survived), monotone
    (every point below smallest_fatal survived, every one above it fatal) and the points."""
    pts: dict[float, bool] = {}

    def at(x: float) -> bool:
        x = round(x, 6)
        if x not in pts:
            pts[x] = bool(probe(x))
        return pts[x]

    lo, bad = 0.0, None
    for x in grid(hi, coarse):  # the whole grid: a survival above the first fatal point shows
        if at(x) and bad is None:
            lo = x
        elif bad is None:
            bad = x
    if bad is not None:
        a, b = int(round(lo / fine)), int(math.ceil(bad / fine - 1e-9))
        while b - a > 1:
            m = (a + b) // 2
            if at(m * fine):
                a = m
            else:
                b = m
        lo, bad = round(a * fine, 6), round(b * fine, 6)
        for k in range(checks):
            x = bad + fine * (2 ** k)
            if x <= hi + 1e-9:
                at(x)
    points = sorted(pts.items())
    mono = all(s for x, s in points if bad is None or x < bad) and not any(s for x, s in points if bad is not None and x > bad)
    return {"largest_survived": lo, "smallest_fatal": bad, "monotone": mono, "points": [[x, s] for x, s in points]}


def capped(v: float | None, cap: float) -> float:
    """A fatal magnitude for averaging: one past the scan (None) counts as the scan's end."""
    return cap if v is None else float(v)


# --- runs from a state, cached ----------------------------------------------------------------

def _flow(value: Any) -> str:
    """A value as YAML flow text both readers read (numbers by yamltext.number)."""
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {_flow(v)}" for k, v in value.items()) + "}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_flow(v) for v in value) + "]"
    return yamltext.text(value)


def _sha(path: str | Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def group_paths(path: Path) -> dict[str, Any] | str:
    """What a groups file changes in a run: each group's paths (its comments, meanings and
    reference ranges change no run, so no cached run is redone for them). A file that does not
    read as groups: its SHA-256, or why it cannot be read (the simulator refuses it, naming its
    line, on the first run). Read by the bounded reader: a FIFO in its place does not block."""
    try:
        data = safejson.read_bytes(path, 1 << 20)  # the simulator's own limit of a parameter file
    except safejson.JsonFileError as e:
        return f"unreadable: {e.reason}"
    try:
        groups = yamltext.load(data.decode()).get("groups")
        return {str(k): v["paths"] for k, v in groups.items()}
    except (yaml.YAMLError, AttributeError, KeyError, TypeError, UnicodeDecodeError):
        return hashlib.sha256(data).hexdigest()


KEEP = ("outcome", "fall", "stable", "stable_early", "mean_speed", "stride_period", "step_length", "converged",
        "converged_at", "simulated_time", "phi_amplitude", "dphi_mean", "state_saved")


def record(summary: dict) -> dict:
    """What the cache keeps of a run's summary."""
    rec = {k: summary.get(k) for k in KEEP}
    rec["strikes"] = [t for t in (summary.get("return_map") or {}).get("times") or [] if isinstance(t, (int, float))]
    ch = summary.get("changes") or []
    rec["failed_after"] = [c.get("failed_after") for c in ch]
    return rec


@dataclass
class Counter:
    count: int = 0
    new: int = 0
    cpu_s: float = 0.0
    lock: threading.Lock = field(default_factory=threading.Lock, repr=False)

    def add(self, new: bool, cpu: float = 0.0) -> None:
        with self.lock:
            self.count += 1
            self.new += int(new)
            self.cpu_s += cpu


class Sim:
    """Runs of one walker from one saved state (time `t0`), each a list of scheduled changes added
    to the state's own (`base`, e.g. a cause's), cached by its arguments."""

    def __init__(self, model: str, state: Path, t0: float, cache: Path, st: Settings,
                 base: Sequence[dict] = (), counter: Counter | None = None, origin: Sequence[Any] = ()):
        """`origin`: how the state was made, its cache identity (a saved state's bytes differ from
        run to run, its timing fields: the state is keyed by what made it, not by its bytes). The
        first is the model's steady walk to t0 (the cycle state, made here or by rule cycle)."""
        self.model, self.state, self.t0, self.cache, self.st = model, Path(state), float(t0), Path(cache), st
        self.base = list(base)
        self.counter = counter or Counter()
        self.cache.mkdir(parents=True, exist_ok=True)
        files = pconfig.extends_chain(model)
        self.origin = list(origin) or [["steady walk to", self.t0]]
        # the groups file a `group:` change scales by (groups.yaml in the folder above the model's,
        # as the simulator finds it) is no layer of the model's files: its groups' paths are in the key
        groups = Path(model).resolve().parent.parent / "groups.yaml"
        self._ident = {"version": version(), "model": [_sha(f) for f in files], "origin": self.origin,
                       "groups": group_paths(groups) if groups.exists() else None}

    def key(self, changes: Sequence[dict], duration: float, stop_early: bool, save: bool = False) -> str:
        text = json.dumps({**self._ident, "schedule": self.base + list(changes), "duration": round(duration, 6),
                           "stop": stop_early, "horizon": self.st.horizon, "save": save}, sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()

    def run(self, changes: Sequence[dict], duration: float, stop_early: bool = True,
            save: Path | None = None) -> dict:
        """The cached record of the run with these changes to `duration` s (a save: also the state)."""
        k = self.key(changes, duration, stop_early, save is not None)
        f = self.cache / f"{k}.json"
        if f.exists() and (save is None or save.exists()):
            self.counter.add(False)
            return safejson.read_object(f)
        sched = self.base + list(changes)
        sets: list[tuple[str, Any]] = [("run.duration", round(duration, 6)),
                                       ("outcome.measure.horizon", self.st.horizon),
                                       ("outcome.stop_when_converged", "true" if stop_early else "false")]
        if sched:
            sets.append(("schedule", _flow(sched)))
        extra = ["--load-state", str(self.state)]
        if save is not None:
            extra += ["--save-state", str(save) + ".part"]
        try:
            s = run([self.model, STEADY], sets, timeout=self.st.run_timeout, extra=extra)
            rec = record(s)
        except TagaError as e:
            rec = {"outcome": "crashed", "error": str(e)[-400:], "stable": None}
        self.counter.add(True)
        if save is not None and Path(str(save) + ".part").exists():
            Path(str(save) + ".part").replace(save)
        atomic.write_json(f, rec)
        return rec

    def start_run(self, changes: Sequence[dict], duration: float, save: Path | None = None) -> dict:
        """The cached record of the walker's run from Taga's initial state (Appendix K) to
        `duration` s, with `changes` at their own times; its state saved at the end to `save`."""
        text = json.dumps({**self._ident, "origin": [["from Appendix K", 0.0]], "schedule": list(changes),
                           "duration": round(duration, 6), "save": save is not None}, sort_keys=True)
        f = self.cache / f"{hashlib.sha256(text.encode()).hexdigest()}.json"
        if f.exists() and (save is None or save.exists()):
            self.counter.add(False)
            return safejson.read_object(f)
        sets: list[tuple[str, Any]] = [("run.duration", round(duration, 6))]
        if changes:
            sets.append(("schedule", _flow(list(changes))))
        extra = []
        if save is not None:
            save.parent.mkdir(parents=True, exist_ok=True)
            extra = ["--save-state", str(save) + ".part"]
        try:
            rec = record(run([self.model, STEADY], sets, timeout=self.st.run_timeout, extra=extra))
            if save is not None:
                Path(str(save) + ".part").replace(save)
        except TagaError as e:
            rec = {"outcome": "crashed", "error": str(e)[-400:]}
        self.counter.add(True)
        atomic.write_json(f, rec)
        return rec

    def derive(self, changes: Sequence[dict], settle: float, where: Path, ramp: float = 0.0) -> tuple["Sim | None", dict]:
        """The walk with `changes` from t0 (each ramped over `ramp` s), settled `settle` s after the
        ramp and saved: a Sim from there (None when it fell, stalled or exploded), and what its
        settle run said (`converged`: whether its gait converged again, the limit-cycle rule)."""
        where.parent.mkdir(parents=True, exist_ok=True)
        ramped = [{**c, "ramp": ramp} if ramp > 0 and c.get("action") in ("set", "scale") else c for c in changes]
        rec = self.run(ramped, self.t0 + ramp + settle, stop_early=False, save=where)
        ok = rec.get("outcome") == "walking" and where.exists()
        info = {k: rec.get(k) for k in ("outcome", "converged", "converged_at", "mean_speed", "stride_period", "fall")}
        info["ramp"] = ramp
        if not ok:
            return None, info
        t1 = self.t0 + ramp + settle
        return Sim(self.model, where, t1, self.cache, self.st, self.base + ramped, self.counter,
                   self.origin + [["then", ramped, "to", t1]]), info


# --- the measures -------------------------------------------------------------------------------

def push_change(t: float, fx: float, st: Settings) -> dict:
    return {"name": "push", "at": {"time": round(t, 4)}, "action": "force", "segment": "hat", "at_point": "com",
            "force": [round(fx, 6), 0.0], "duration": st.push_duration}


def phase_times(sim: Sim) -> dict:
    """The first right heel strike after the state and the stride: the push times (pushmap.py)."""
    rec = sim.run([], sim.t0 + 4.0, stop_early=False)
    later = [t for t in rec.get("strikes") or [] if t >= sim.t0]
    if len(later) < 2:
        return {"strike": None, "period": None, "times": [], "why": "no whole stride after the state"}
    a, b = later[0], later[1]
    n = sim.st.phases
    return {"strike": a, "period": round(b - a, 6), "times": [round(a + i * (b - a) / n, 4) for i in range(n)]}


def push_probe(sim: Sim, t: float, sign: int) -> Callable[[float], bool]:
    st = sim.st
    return lambda f: survived(sim.run([push_change(t, sign * f, st)], t + st.push_duration + st.horizon + 1.0))


def slope_probe(sim: Sim, sign: int, ramp: float, extra: Callable[[float], list[dict]] | None = None
                ) -> Callable[[float], bool]:
    st = sim.st

    def probe(deg: float) -> bool:
        rad = sign * math.radians(deg)
        ch: dict[str, Any] = {"name": "slope", "at": {"time": sim.t0}, "action": "slope", "value": round(rad, 8)}
        if ramp > 0:
            ch["ramp"] = ramp
        more = extra(rad) if extra else []
        return survived(sim.run([ch, *more], sim.t0 + ramp + st.horizon + 1.0))
    return probe


def mass_probe(sim: Sim) -> Callable[[float], bool]:
    def probe(m: float) -> bool:
        ch = {"name": "weight", "at": {"time": sim.t0}, "action": "add_mass", "segment": "pelvis", "mass": m}
        return survived(sim.run([ch], sim.t0 + sim.st.horizon + 1.0))
    return probe


def force_probe(sim: Sim) -> Callable[[float], bool]:
    hold = sim.st.force_hold

    def probe(f: float) -> bool:
        ch = {"name": "load", "at": {"time": sim.t0}, "action": "force", "segment": "pelvis", "at_point": "com",
              "force": [0.0, -f], "duration": hold}
        return walking(sim.run([ch], sim.t0 + hold, stop_early=False))
    return probe


def parallel(jobs: int, tasks: dict[str, Callable[[], Any]]) -> dict[str, Any]:
    """Each task run (threads: each blocks on its own simulator process), results by name."""
    with ThreadPoolExecutor(max_workers=max(1, jobs)) as ex:
        futs = {n: ex.submit(f) for n, f in tasks.items()}
        return {n: f.result() for n, f in futs.items()}


def push_map(sim: Sim, ph: dict, jobs: int, phases: Iterable[int] | None = None, coarse: float | None = None,
             checks: int | None = None) -> dict:
    st = sim.st
    idx = list(phases) if phases is not None else list(range(st.phases))
    # (the ignores: a lambda with default arguments, each task's values, is one mypy cannot type)
    tasks: dict[str, Callable[[], Any]] = {f"{d}-{i:02d}": (lambda t=ph["times"][i], s=sgn: edge(push_probe(sim, t, s), st.push_max,  # type: ignore[misc]
                                                                   coarse or st.push_coarse, st.push_fine,
                                                                   st.push_checks if checks is None else checks))
             for d, sgn in (("forward", 1), ("backward", -1)) for i in idx}
    res = parallel(jobs, tasks)
    for n, r in res.items():
        i = int(n.rsplit("-", 1)[1])
        r.update(phase=round(i / st.phases, 4), time=ph["times"][i], verdict_survived=verdict(r, st.verdict_force))
    return dict(sorted(res.items()))


def verdict(line: dict, force: float) -> bool:
    """Whether a line survived `force`: its point there when it was run, else by its edge."""
    for x, ok in line.get("points") or []:
        if abs(x - force) < 1e-9:
            return bool(ok)
    return line["smallest_fatal"] is None or line["largest_survived"] >= force


def directions(lines: dict, st: Settings) -> dict:
    out = {}
    for d in ("forward", "backward"):
        mine = {n: v for n, v in lines.items() if n.startswith(d)}
        fat = [v["smallest_fatal"] for v in mine.values() if v["smallest_fatal"] is not None]
        least = min(fat) if fat else None
        surv = [verdict(v, st.verdict_force) for v in mine.values()]
        out[d] = {"smallest_fatal": least,
                  "at_phases": sorted(int(n.rsplit("-", 1)[1]) for n, v in mine.items() if least is not None and v["smallest_fatal"] == least),
                  "median_fatal": statistics.median(capped(v["smallest_fatal"], st.push_max) for v in mine.values()) if mine else None,
                  "verdict_force": st.verdict_force, "survived_at_verdict": sum(surv), "phases": len(mine),
                  "monotone": all(v["monotone"] for v in mine.values())}
    return out


def slopes(sim: Sim, jobs: int, kinds: Sequence[str] = ("sudden-up", "sudden-down", "ramp-up", "ramp-down"),
           extra: Callable[[float], list[dict]] | None = None, hi: float | None = None) -> dict:
    st = sim.st

    def task(kind: str) -> Callable[[], dict]:
        sign = 1 if kind.endswith("up") else -1
        ramp = st.ramp if kind.startswith("ramp") else 0.0
        ex = (lambda r: [{**c, "ramp": ramp} if ramp > 0 else c for c in extra(r)]) if extra else None
        def go() -> dict:
            e = edge(slope_probe(sim, sign, ramp, ex), hi or st.slope_max, st.slope_coarse, st.slope_fine)
            return {"limit_deg": e["largest_survived"], "smallest_fatal_deg": e["smallest_fatal"],
                    "monotone": e["monotone"], "points": e["points"]}
        return go
    return parallel(jobs, {k: task(k) for k in kinds})


def u0_curve(sim: Sim, base: float, jobs: int) -> dict:
    st = sim.st
    n = int(round((st.u0_hi - st.u0_lo) / st.u0_step))
    values = [round(st.u0_lo + i * st.u0_step, 4) for i in range(n + 1)]

    def one(u: float) -> dict:
        rec = sim.run([{"name": "u0", "at": {"time": sim.t0}, "action": "set", "path": "neurons.u0", "value": u}],
                      sim.t0 + st.horizon + 1.0)
        ok = survived(rec)
        return {"u0": u, "survived": ok, "outcome": rec.get("outcome"),
                "mean_speed": rec.get("mean_speed") if ok else None,
                "stride_period": rec.get("stride_period") if ok else None,
                "step_length": rec.get("step_length") if ok else None}
    pts = list(parallel(jobs, {str(u): (lambda u=u: one(u)) for u in values}).values())  # type: ignore[misc]
    pts.sort(key=lambda p: p["u0"])
    return {"base": base, "points": pts, "walks": walks_range(pts, base)}


def walks_range(points: list[dict], base: float) -> list[float] | None:
    """The contiguous range of survived u0 around the base (its nearest grid point)."""
    if not points:
        return None
    i = min(range(len(points)), key=lambda k: abs(points[k]["u0"] - base))
    if not points[i]["survived"]:
        return None
    lo = hi = i
    while lo > 0 and points[lo - 1]["survived"]:
        lo -= 1
    while hi < len(points) - 1 and points[hi + 1]["survived"]:
        hi += 1
    return [points[lo]["u0"], points[hi]["u0"]]


def cheap(sim: Sim, jobs: int, slope_extra: Callable[[float], list[dict]] | None = None) -> dict:
    """The cheap measures: the fatal push at `cheap_phases` both ways, the sudden slope limits."""
    st = sim.st
    ph = phase_times(sim)
    if not ph["times"]:
        return {"error": ph.get("why")}
    lines = push_map(sim, ph, jobs, st.cheap_phases, coarse=st.cheap_push_coarse, checks=0)
    sl = slopes(sim, jobs, ("sudden-up", "sudden-down"), extra=slope_extra, hi=st.cheap_slope_max)
    push = {n: v["smallest_fatal"] for n, v in lines.items()}
    vals = [capped(v, st.push_max) for v in push.values()]
    return {"push": push, "push_mean": round(statistics.mean(vals), 3), "push_min": min(vals),
            "slope_up_deg": sl["sudden-up"]["limit_deg"], "slope_down_deg": sl["sudden-down"]["limit_deg"]}


def held_out(d: Sim, jobs: int, knockouts: bool = True) -> dict:
    """Taga's adaptability as verdicts from a walk's state: `verdict_force` both ways at every one
    of `phases` phases, `verdict_slope` degrees up and down, sudden and over `ramp` s, `verdict_mass`
    kg at the pelvis, and (knockouts) connections x0, sensory x0 and tau x0.01, each of which a
    walker whose gait is Taga's does not survive."""
    st = d.st
    ph = phase_times(d)
    tasks: dict[str, Callable[[], Any]] = {}
    for i, t in enumerate(ph["times"]):
        for dname, sgn in (("forward", 1), ("backward", -1)):
            tasks[f"{dname}-{i:02d}"] = (lambda t=t, sgn=sgn: push_probe(d, t, sgn)(st.verdict_force))  # type: ignore[misc]
    for kind, sign, ramp in (("sudden-up", 1, 0.0), ("sudden-down", -1, 0.0), ("ramp-up", 1, st.ramp), ("ramp-down", -1, st.ramp)):
        tasks[kind] = (lambda sign=sign, ramp=ramp: slope_probe(d, sign, ramp)(st.verdict_slope))  # type: ignore[misc]
    tasks["mass"] = lambda: mass_probe(d)(st.verdict_mass)
    kos = {"connections x0": ("weights", 0.0), "sensory x0": ("feedback", 0.0), "tau x0.01": ("time_constants", 0.01)}
    for ko, (grp, f) in (kos.items() if knockouts else ()):
        tasks[ko] = (lambda grp=grp, f=f: survived(d.run([group_change("ko", d.t0, grp, f)], d.t0 + st.horizon + 1.0)))  # type: ignore[misc]
    r = parallel(jobs, tasks)
    push = {k: v for k, v in r.items() if k.startswith(("forward", "backward"))}
    out = {"walks": True, "phases": ph, "push_200": push,
           "push_200_survived": {dn: sum(v for k, v in push.items() if k.startswith(dn)) for dn in ("forward", "backward")},
           "push_200_lines": len(ph["times"]),
           "slope_3deg": {k: r[k] for k in ("sudden-up", "sudden-down", "ramp-up", "ramp-down")},
           "mass_15kg": r["mass"], "targets": {"push_n": st.verdict_force, "slope_deg": st.verdict_slope, "mass_kg": st.verdict_mass}}
    if knockouts:
        out["knockouts_fall"] = {k: not r[k] for k in kos}
    return out


def effect(m: dict | None, base: dict, st: Settings) -> dict | None:
    if not m or "push" not in m or "push" not in base:
        return None
    return {"push": {n: round(capped(m["push"].get(n), st.push_max) - capped(v, st.push_max), 3) for n, v in base["push"].items()},
            "push_mean": round(m["push_mean"] - base["push_mean"], 3), "push_min": round(m["push_min"] - base["push_min"], 3),
            "slope_up_deg": round(m["slope_up_deg"] - base["slope_up_deg"], 3),
            "slope_down_deg": round(m["slope_down_deg"] - base["slope_down_deg"], 3)}


# --- the causes and the parameters they move ----------------------------------------------------

def change(name: str, t: float, path: str, value: Any = None, factor: float | None = None) -> dict:
    ch: dict[str, Any] = {"name": name, "at": {"time": t}, "path": path}
    if factor is not None:
        ch.update(action="scale", factor=factor)
    else:
        ch.update(action="set", value=value)
    return ch


def group_change(name: str, t: float, group: str, factor: float) -> dict:
    return {"name": name, "at": {"time": t}, "action": "scale", "group": group, "factor": factor}


def q_rows(params: dict) -> dict[str, list[int]]:
    """Feedback rows by Taga's sensory symbol q1..q8 (their sources: `App. J (e) qN`)."""
    out: dict[str, list[int]] = {}
    for i, row in enumerate(params.get("feedback") or []):
        m = re.search(r"\bq([1-8])\b", str(row.get("source", "")))
        if m:
            out.setdefault(f"q{m.group(1)}", []).append(i)
    return dict(sorted(out.items()))


def rows_where(params: dict, pred: Callable[[dict], bool]) -> list[int]:
    return [i for i, r in enumerate(params.get("feedback") or []) if pred(r)]


def impedance_paths(params: dict) -> dict[str, list[str]]:
    """Taga's pi1..pi7 (App. J (f)) as the impedance rows' k and b: trunk k, b; hips k, b; knees k, b; ankles b."""
    rows = list(enumerate(params.get("impedance") or []))

    def by(j: str) -> list[int]:
        return [i for i, r in rows if r["joint"].endswith(j)]
    return {"pi1": [f"impedance.{i}.k" for i in by("abdomen")], "pi2": [f"impedance.{i}.b" for i in by("abdomen")],
            "pi3": [f"impedance.{i}.k" for i in by("hip")], "pi4": [f"impedance.{i}.b" for i in by("hip")],
            "pi5": [f"impedance.{i}.k" for i in by("knee")], "pi6": [f"impedance.{i}.b" for i in by("knee")],
            "pi7": [f"impedance.{i}.b" for i in by("ankle")]}


def passive_paths(params: dict) -> list[str]:
    out = []
    for j, d in (params.get("joints") or {}).items():
        if "viscosity" in d:
            out.append(f"joints.{j}.viscosity")
        for k in ("k", "b", "k_upper", "b_upper"):
            if k in (d.get("limit") or {}):
                out.append(f"joints.{j}.limit.{k}")
    return out


MAX_CHANGES = 32  # the simulator's limit of scheduled changes in one run (include/params.h TG_MAX_SCHED)


def slope_refs(params: dict, t: float, which: str = "phi") -> Callable[[float], list[dict]]:
    """The slope measured against gravity: the references moved with the slope (the gravity
    vertical lies at pi/2 + slope in the ground's angles), set when the slope changes. `which`:
    `phi`, the global angle's (the q5 rows' refs and the state threshold), or `segments`, the
    segment angles' (the q1, q3, q4, q6 rows' refs); both move the hip impedance's pelvis
    reference. Both at once would be more changes than a run may schedule (MAX_CHANGES)."""
    fb = params.get("feedback") or []
    feat = {"phi": ("phi",), "segments": ("angle",)}[which]
    refs = [(f"feedback.{i}.ref", float(r["ref"])) for i, r in enumerate(fb) if r.get("feature") in feat and "ref" in r]
    refs += [(f"impedance.{i}.set", float(r["set"])) for i, r in enumerate(params.get("impedance") or [])
             if r.get("angle") == "segment"]
    if which == "phi":
        refs.append(("global_states.phi_threshold", float(params["global_states"]["phi_threshold"])))

    def extra(rad: float) -> list[dict]:
        return [{"name": f"ref{k}", "at": {"time": t}, "action": "set", "path": p, "value": round(v + rad, 10)}
                for k, (p, v) in enumerate(refs)]
    return extra


def causes(params: dict, t: float) -> list[dict]:
    """The candidate causes of the fragility that are numbers the model has: each {cause, change,
    changes (scheduled at t)}; the slope's entry is measured by the slope alone (`slope_refs`)."""
    g = params["world"]["ground"]
    out: list[dict] = []
    for f in (0.5, 0.75, 1.5, 2.0):
        out.append({"cause": "ground stiffness k_g", "change": f"k x{f:g} ({g['k'] * f:g} N/m)",
                    "changes": [change("kg", t, "world.ground.k", g["k"] * f)]})
    for f in (0.5, 0.75, 1.25, 1.5, 2.0, 4.0):
        out.append({"cause": "ground damping b_g", "change": f"b x{f:g} ({g['b'] * f:g} N s/m)",
                    "changes": [change("bg", t, "world.ground.b", g["b"] * f)]})
    if g.get("model") == "spring" and float(g.get("ramp", 0)) > 0:
        for r in (0.002, 0.005, 0.02, 0.04):
            out.append({"cause": "ground gate (1 cm ramp)", "change": f"ramp {r * 100:g} cm",
                        "changes": [change("gate", t, "world.ground.ramp", r)]})
    hips = [i for i, r in enumerate(params["impedance"]) if r["joint"].endswith("hip") and r.get("angle") == "segment"]
    for frac in (0.5, 0.525, 0.575, 0.6):
        out.append({"cause": "hip impedance reference (0.55 pi)", "change": f"set {frac:g} pi",
                    "changes": [change(f"hipset{i}", t, f"impedance.{i}.set", round(frac * math.pi, 10)) for i in hips]})
    rect = rows_where(params, lambda r: r.get("rectify") not in (None, "none"))
    for f in (0.0, 0.5, 1.5):
        out.append({"cause": "rectified sensory terms (q5 f(pi/2 - phi))", "change": f"their gains x{f:g} ({len(rect)} rows)",
                    "changes": [change(f"rect{i}", t, f"feedback.{i}.gain", factor=f) for i in rect]})
    tau, taup = params["neurons"]["tau"], params["neurons"]["tau_prime"]
    ratios = {round(a / b, 9) for a, b in zip(tau, taup)}
    if len(ratios) == 1:  # tau / tau' is one number for every neuron (32/2.656 = 18/1.494): a scale of tau'
        r = ratios.pop()
        out.append({"cause": "misprint: tau' printed as tau (PUBLISHED.md 1.4)",
                    "change": f"adaptation with tau (tau' := tau, tau' x{r:.4g})",
                    "changes": [change("taup", t, "neurons.tau_prime", factor=r)]})
    trunk = [i for i, r in enumerate(params["impedance"]) if r["joint"] == "abdomen"]
    out.append({"cause": "reading: trunk damping pi2 doubled (MATLAB, PUBLISHED.md 1.10)", "change": "pi2 x2",
                "changes": [change("pi2", t, f"impedance.{i}.b", factor=2.0) for i in trunk]})
    return out


NOT_TESTABLE = [
    {"cause": "misprint: right-knee flexion spring printed -k1 (PUBLISHED.md 1.3 a)",
     "why": "a negative limit spring is refused by the reader (joints.r_knee.limit.k >= 0): not a --set value"},
    {"cause": "misprint: left-ankle argument '- theta6 - theta8' (PUBLISHED.md 1.3 b)",
     "why": "an equation's form, not a parameter"},
    {"cause": "misprint: 'T_a5' printed twice (PUBLISHED.md 1.7)", "why": "the muscle-to-joint map's key, not a number"},
    {"cause": "hip impedance gate (own foot on)", "why": "a gate is a structure, not a number; set/scale changes only numbers"},
    {"cause": "rectified terms unrectified", "why": "`rectify` is text; only their gains can be moved (x0, x0.5, x1.5 tested)"},
]


GROUPS = ("weights", "feedback", "impedance", "rhythmic", "time_constants")


@dataclass(frozen=True)
class Named:
    """One of Taga's groups or named parameters as scheduled changes: make(factor, time, prefix)
    scales it by the factor at that time, each change named the prefix and its own tag."""
    name: str
    group: str  # group, sensory, impedance, passive or ground
    make: Callable[[float, float, str], list[dict]]


def named_items(params: dict) -> list[Named]:
    """Taga's groups and named parameters of a walker: the sensitivity's items and the search's
    (pipeline/taga/sweeps/robust.py)."""
    out = [Named(g, "group", lambda f, t, p, g=g: [group_change(f"{p}g", t, g, f)]) for g in GROUPS]  # type: ignore[misc]
    rows_of = dict(q_rows(params))
    # the global-angle terms are q5 (phi) and q7, q8 (its rate): all 32 rows at once would leave no
    # room for the push (MAX_CHANGES); the rate terms together here, q5 alone
    rows_of["global-angle rate terms (q7 + q8)"] = rows_where(params, lambda r: r.get("feature") == "dphi")
    for q, rows in rows_of.items():
        out.append(Named(q, "sensory", lambda f, t, p, rows=rows: [  # type: ignore[misc]
            change(f"{p}s{i}", t, f"feedback.{i}.gain", factor=f) for i in rows]))
    for pi, paths in impedance_paths(params).items():
        if paths:
            out.append(Named(pi, "impedance", lambda f, t, p, paths=paths: [  # type: ignore[misc]
                change(f"{p}i{k}", t, x, factor=f) for k, x in enumerate(paths)]))
    pp = passive_paths(params)
    out.append(Named("passive torques", "passive", lambda f, t, p: [
        change(f"{p}p{k}", t, x, factor=f) for k, x in enumerate(pp)]))
    ground = [(f"ground {x}", f"world.ground.{x}") for x in ("k", "b")]
    g = params["world"]["ground"]
    if g.get("model") == "spring" and float(g.get("ramp", 0)) > 0:
        ground.append(("ground gate (ramp)", "world.ground.ramp"))
    for name, path in ground:
        out.append(Named(name, "ground", lambda f, t, p, path=path: [change(f"{p}gr", t, path, factor=f)]))  # type: ignore[misc]
    return out


def sensitivity_specs(params: dict, t: float, factor: float) -> list[dict]:
    """Each of Taga's groups and named parameters scaled by 1 +- factor at t."""
    return [{"parameter": n.name, "group": n.group, "factor": round(f, 4), "changes": n.make(round(f, 4), t, "")}
            for n in named_items(params) for f in (1 - factor, 1 + factor)]


# --- the whole atlas ----------------------------------------------------------------------------

def make_cycle(model: str, out: Path, st: Settings) -> tuple[Path, dict]:
    """The steady walk to cycle_at s, saved (the pipeline's rule cycle does the same)."""
    state = out / "cycle.state"
    s = run([model, STEADY], [("run.duration", st.cycle_at)], out=out / "cycle-run",
            extra=["--save-state", str(state) + ".part"], timeout=st.run_timeout)
    Path(str(state) + ".part").replace(state)
    return state, s


def check_cycle(summary: dict, at: float) -> str | None:
    conv = summary.get("converged_at")
    if summary.get("outcome") != "walking" or conv is None or conv > at:
        return f"its gait has not converged by {at:g} s (outcome {summary.get('outcome')}, converged_at {conv})"
    return None


def measure_causes(sim: Sim, params: dict, out: Path, jobs: int, base: dict) -> list[dict]:
    res = []
    for k, c in enumerate(causes(params, sim.t0)):
        d, info = sim.derive(c["changes"], sim.st.settle, out / "states" / f"cause-{k:02d}.state", sim.st.change_ramp)
        m = cheap(d, jobs) if d else None
        res.append({"cause": c["cause"], "change": c["change"], "sets": [_flow(x) for x in c["changes"]],
                    "cycle": info, "measures": m, "effect": effect(m, base, sim.st) if d else None,
                    "note": ("the changed walk fell during its ramp or settle" if not d else
                             None if info.get("converged") else "walking but not converged again after settle s")})
        print(f"atlas: cause {c['cause']} {c['change']}: {json.dumps(res[-1]['effect'])}", file=sys.stderr)
    # how the slope enters: gravity rotated (the model) against references measured from gravity
    d0, _ = sim.derive([], sim.st.settle, out / "states" / "baseline.state", sim.st.change_ramp)
    for which, what in (("phi", "the global angle's references (q5 rows) and the state threshold"),
                        ("segments", "the segment angles' references (q1, q3, q4, q6 rows)")):
        sl = slopes(d0, jobs, ("sudden-up", "sudden-down"), extra=slope_refs(params, d0.t0, which),
                    hi=sim.st.cheap_slope_max) if d0 else None
        m = None if sl is None else {"slope_up_deg": sl["sudden-up"]["limit_deg"], "slope_down_deg": sl["sudden-down"]["limit_deg"]}
        res.append({"cause": "how the slope enters", "change": f"{what} and the hip impedance's pelvis reference measured "
                    "from gravity's vertical (ref + slope, set with the slope) instead of from the slope's normal",
                    "sets": [_flow(slope_refs(params, d0.t0 if d0 else sim.t0, which)(0.0))], "cycle": None, "measures": m,
                    "effect": None if m is None else {k: round(m[k] - base[k], 3) for k in m}, "note": "slope measures only"})
    res.append(start_cause(sim, out, jobs, base))
    for nt in NOT_TESTABLE:
        res.append({"cause": nt["cause"], "change": None, "sets": [], "cycle": None, "measures": None, "effect": None,
                    "note": "not tested: " + nt["why"]})
    return res


def start_cause(sim: Sim, out: Path, jobs: int, base: dict) -> dict:
    """The start (Appendix K) against the cycle: the cheap measures from the walk's state at
    `start_at` s after Taga's initial state, where the thesis's experiments changed it, beside the
    cycle's (the baseline). The start-up is still gathering speed then, so its own run to that time
    may be `stalled` (below min_speed so far): that is a state to measure from, not a failure."""
    st = sim.st
    where = out / "states" / f"start-{st.start_at:g}.state"
    info = sim.start_run([], st.start_at, save=where)
    d = Sim(sim.model, where, st.start_at, sim.cache, st, counter=sim.counter,
            origin=[["steady walk to", st.start_at]]) if info.get("outcome") in ("walking", "stalled") and where.exists() else None
    m = cheap(d, jobs) if d else None
    return {"cause": "the start (Appendix K) against the cycle",
            "change": f"the same measures {st.start_at:g} s after Taga's initial state (App. K), the start-up, "
                      "instead of from the converged cycle",
            "sets": [], "cycle": {k: info.get(k) for k in ("outcome", "converged", "converged_at", "mean_speed")},
            "measures": m, "effect": effect(m, base, st) if d else None,
            "note": "the start-up's measures; the walk has not converged by then" if d else "it does not walk to that time"}


def measure_sensitivity(sim: Sim, params: dict, out: Path, jobs: int, base: dict) -> list[dict]:
    res = []
    for k, sp in enumerate(sensitivity_specs(params, sim.t0, sim.st.sensitivity_factor)):
        d, info = sim.derive(sp["changes"], sim.st.settle, out / "states" / f"sens-{k:03d}.state", sim.st.change_ramp)
        m = cheap(d, jobs) if d else None
        res.append({"parameter": sp["parameter"], "group": sp["group"], "factor": sp["factor"], "cycle": info,
                    "measures": m, "effect": effect(m, base, sim.st) if d else None})
        print(f"atlas: sensitivity {sp['parameter']} x{sp['factor']}: {json.dumps(res[-1]['effect'])}", file=sys.stderr)
    return res


def measure_leaders(sim: Sim, params: dict, out: Path, jobs: int, ranked: list[dict], d0: "Sim | None") -> dict:
    """The held-out checks (held_out) of the walker itself and of the sensitivity's first `leaders`
    parameters whose changed walk kept a cycle, each at the factor that raised its mean fatal push
    more: whether the cheap measures' gains carry over to every phase, the slopes and the load."""
    st = sim.st
    specs = {(sp["parameter"], sp["factor"]): (k, sp) for k, sp in enumerate(sensitivity_specs(params, sim.t0, st.sensitivity_factor))}
    rows: list[dict] = []
    for r in ranked:
        if len(rows) >= st.leaders:
            break
        bf = r.get("by_factor") or {}
        if not bf:
            continue
        best = max(bf, key=lambda x: bf[x]["push_mean"])
        k, sp = specs[(r["parameter"], round(float(best), 4))]
        d, _ = sim.derive(sp["changes"], st.settle, out / "states" / f"sens-{k:03d}.state", st.change_ramp)
        rows.append({"parameter": r["parameter"], "group": r["group"], "factor": float(best),
                     "push_mean_change": bf[best]["push_mean"],
                     "held_out": held_out(d, jobs, knockouts=False) if d else {"walks": False}})
    return {"walker": held_out(d0, jobs, knockouts=False) if d0 else {"walks": False}, "leaders": rows}


def rank(sens: list[dict], st: Settings) -> list[dict]:
    """Each parameter's largest |change| of the mean fatal push and of the slope limits over +-factor
    (a lost cycle counts as the whole scan), largest first."""
    by: dict[str, dict] = {}
    for r in sens:
        e = r["effect"]
        b = by.setdefault(r["parameter"], {"parameter": r["parameter"], "group": r["group"], "push_mean": 0.0,
                                            "slope_deg": 0.0, "lost_cycle": []})
        if e is None:
            b["lost_cycle"].append(r["factor"])
            b["push_mean"] = max(b["push_mean"], st.push_max)
            continue
        b["push_mean"] = max(b["push_mean"], abs(e["push_mean"]))
        b["slope_deg"] = max(b["slope_deg"], abs(e["slope_up_deg"]), abs(e["slope_down_deg"]))
        b.setdefault("by_factor", {})[str(r["factor"])] = {"push_mean": e["push_mean"], "slope_up_deg": e["slope_up_deg"],
                                                           "slope_down_deg": e["slope_down_deg"]}
    return sorted(by.values(), key=lambda b: (-b["push_mean"], -b["slope_deg"]))


def build(model: str, out: Path, st: Settings, jobs: int = 2, state: Path | None = None,
          parts: Sequence[str] = ("atlas",), walker: str | None = None) -> dict:
    out.mkdir(parents=True, exist_ok=True)
    counter = Counter()
    if state is None:
        state, cyc = make_cycle(model, out, st)
    else:
        cyc = run([model, STEADY], [("run.duration", st.cycle_at)], timeout=st.run_timeout)
    why = check_cycle(cyc, st.cycle_at)
    if why:
        raise SystemExit(f"atlas: {model}: {why}: an atlas from there would measure the start-up")
    sim = Sim(model, state, st.cycle_at, out / "cache", st, counter=counter)
    params = resolve([model])
    u0 = float(params["neurons"]["u0"])
    res: dict[str, Any] = {"schema": SCHEMA, "model": model, "walker": walker or Path(model).stem,
                           "survival_rule": SURVIVAL_RULE, "settings": asdict(st),
                           "cycle": {"state": str(state), "time": st.cycle_at, "converged_at": cyc.get("converged_at"),
                                     "mean_speed": cyc.get("mean_speed"), "stride_period": cyc.get("stride_period"), "u0": u0}}
    c0, cpu0 = time.time(), os.times()
    if "atlas" in parts:
        ph = phase_times(sim)
        lines = push_map(sim, ph, jobs) if ph["times"] else {}
        res["push"] = {"phases": ph, "lines": lines, "directions": directions(lines, st)}
        res["slope"] = slopes(sim, jobs)
        ms = parallel(jobs, {"mass": lambda: edge(mass_probe(sim), st.mass_max, st.mass_coarse, st.mass_fine),
                             "force": lambda: edge(force_probe(sim), st.force_max, st.force_coarse, st.force_fine)})
        m, f = ms["mass"], ms["force"]
        res["mass"] = {"limit_kg": m["largest_survived"], "smallest_fatal_kg": m["smallest_fatal"], "monotone": m["monotone"],
                       "points": m["points"], "verdict_kg": st.verdict_mass,
                       "verdict_survived": mass_probe(sim)(st.verdict_mass)}
        res["force"] = {"limit_n": f["largest_survived"], "smallest_fatal_n": f["smallest_fatal"], "monotone": f["monotone"],
                        "points": f["points"], "hold_s": st.force_hold, "verdict_n": st.verdict_down_force,
                        "verdict_survived": force_probe(sim)(st.verdict_down_force),
                        "note": "the simulator has no constant-force action: a `force` action lasting hold_s s, the run "
                                "ending with it; survived = outcome walking then"}
        res["u0"] = u0_curve(sim, u0, jobs)
    if "causes" in parts or "sensitivity" in parts:
        d0, info0 = sim.derive([], st.settle, out / "states" / "baseline.state", st.change_ramp)
        base = cheap(d0, jobs) if d0 else {}
        res["baseline"] = {"cycle": info0, "measures": base}
        if "causes" in parts:
            res["causes"] = measure_causes(sim, params, out, jobs, base)
        if "sensitivity" in parts:
            sens = measure_sensitivity(sim, params, out, jobs, base)
            res["sensitivity"] = sens
            res["sensitivity_ranked"] = rank(sens, st)
            if st.leaders > 0:
                res["leaders"] = measure_leaders(sim, params, out, jobs, res["sensitivity_ranked"], d0)
    cpu1 = os.times()
    cpu = (cpu1.children_user - cpu0.children_user) + (cpu1.children_system - cpu0.children_system)
    res["runs"] = {"count": counter.count, "new": counter.new, "cpu_s": round(cpu, 1),
                   "wall_s": round(time.time() - c0, 1)}
    return res


def settings_from(cfg: dict | None, quick: bool) -> Settings:
    """QUICK or the defaults, with the config's `atlas` values on top (unknown keys refused)."""
    st = QUICK if quick else Settings()
    if cfg:
        known = set(asdict(st))
        bad = set(cfg) - known - {"enabled", "walkers", "parts"}
        if bad:
            raise SystemExit(f"atlas: unknown settings {sorted(bad)}")
        vals: dict[str, Any] = {k: (tuple(v) if isinstance(v, list) else v) for k, v in cfg.items() if k in known}
        st = replace(st, **vals)
    return st


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", required=True)
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--state", type=Path, help="the walker's cycle state (else made here)")
    ap.add_argument("--parts", default="atlas", help="comma-separated: atlas, causes, sensitivity")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--settings", default=None, help="JSON of Settings values on top (the config's atlas block)")
    ap.add_argument("--walker", default=None)
    a = ap.parse_args(argv)
    st = settings_from(json.loads(a.settings) if a.settings else None, a.quick)
    res = build(a.model, a.out, st, a.jobs, a.state, [p.strip() for p in a.parts.split(",") if p.strip()], a.walker)
    atomic.write_json(a.out / "atlas.json", res)
    print(f"atlas: {a.model}: {res['runs']['count']} runs ({res['runs']['new']} new, {res['runs']['cpu_s']} s CPU); "
          f"{a.out / 'atlas.json'}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
