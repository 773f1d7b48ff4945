"""The smallest change of Taga's own numbers toward his adaptability (Taga 1995 Part II).

Taga reports the walker surviving 200 N pushes, a load and slopes; the printed model, corrected
only in its time constants (taga1995-published-corrected.yaml), falls at a 35-40 N push and a
1 degree slope (the atlas, pipeline/taga/sweeps/atlas.py). This search asks how far the printed model's
own named parameters, each kept inside the robustness range Taga reports for its group (Part I
p. 104: neural connections -50..+100 %, sensory inputs -15..+35 %, impedance -20..+50 %, the
rhythmic controller and the time constants +-10 %), move it toward that adaptability.

Every candidate is a set of factors, one per item: the connections (w0 and every w^k, the group
`weights`), each sensory symbol q1..q8 (its feedback rows' gains), each impedance symbol pi1..pi7
(its rows' k or b), the rhythmic gains (group `rhythmic`) and tau with tau' (group
`time_constants`). The time constants' range is Taga's printed values' +-10 %: the corrected
walker has used +4 % of it already, so its own factor lies in [0.9, 1.1] / 1.04.

A candidate is run from the walker's cycle state, each change ramped in over `change_ramp` s and
settled `settle` s (atlas.Sim.derive), then measured by the atlas's cheap measures (the smallest
fatal push at 4 phases both ways, the sudden slope limits) and by 15 kg added at the pelvis.

Hard constraints (a candidate breaking one is not scored): its gait converges again after the
settle, and its speed and stride period lie within `tolerance` (5 %) of the walker's own.

Objective (the issue's targets, each capped at its target so that no margin on one buys a
shortfall on another; the search never sees the held-out checks below): the mean over the 8 push
lines of min(fatal force, 200 N) / 200 N, plus min(slope limit, 3 deg) / 3 deg up and down, plus
1 when 15 kg is survived: 4 when every cheap target holds. Ties: the larger mean fatal push.

Search, fewest moved first: (1) every item alone on a grid of its range; (2) greedy: from the
best single, add the item whose own best factor raises the score most, while one does; (3) each
chosen item's factor moved to its grid neighbours once. The best is then verified by what the
search never saw: 200 N both ways at all 16 phases, 15 kg, 3 degree slopes sudden and over a 5 s
ramp both ways, and the knockouts (connections x0, sensory x0, tau x0.01: each must fall).

A walker file starts from Taga's initial state (Appendix K), which the search from the cycle does
not ask: when the best does not walk from there, the search is made again (`starting` in
robust.json, at most `starting_evals` candidates) with that as a hard constraint more, the
changes at t = 0 and the gait converged by the cycle's time; its best is the walker file's.

Beyond his ranges, as a separate step labelled so (`beyond` in robust.json, at most
`beyond_evals` candidates): the same search over the numbers Taga gives no range for (the
ground's k, b and 1 cm gate, the passive joint torques, on the causes' grids), from the best
within his ranges, and its best verified the same way.

    python -m pipeline.taga.sweeps.robust --model M --out DIR [--state F] [--jobs 2] [--quick] [--max-evals N] [--beyond-evals N]

Writes DIR/robust.json (schema `taga-robust/1`): model, settings, ranges, baseline, singles[],
steps[], best{factors, record}, verify{...}, beyond{baseline, singles[], steps[], best, verify,
items}, starting{the same as beyond, its records with start{outcome, converged_at, fall}},
runs{count, new, cpu_s}.
"""
from __future__ import annotations

import argparse
import hashlib
import json
import os
import statistics
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, Callable

from ..client import atomic
from ..client.runner import resolve
from . import atlas as A

SCHEMA = "taga-robust/1"

# Taga 1995 Part I p. 104's robustness ranges, as factors of the printed values (the issue's reading)
RANGES: dict[str, tuple[float, float]] = {"connections": (0.5, 2.0), "sensory": (0.85, 1.35),
                                          "impedance": (0.8, 1.5), "rhythmic": (0.9, 1.1), "time": (0.9, 1.1)}
# Beyond his ranges, a separate and labelled step: the numbers of the model for which Taga gives no
# robustness range (the ground, the passive joint torques), on the causes' grids (pipeline/taga/sweeps/atlas.py)
BEYOND: dict[str, tuple[float, ...]] = {"ground": (0.5, 0.75, 1.5, 2.0, 4.0), "passive": (0.9, 1.1, 1.25)}
GRIDS: dict[str, tuple[float, ...]] = {"connections": (0.5, 0.7, 0.85, 1.15, 1.5, 2.0),
                                       "sensory": (0.85, 0.925, 1.1, 1.2, 1.35),
                                       "impedance": (0.8, 0.9, 1.15, 1.3, 1.5),
                                       "rhythmic": (0.9, 0.95, 1.05, 1.1), "time": (0.9, 0.95, 1.0, 1.05, 1.1)}
TARGET_PUSH = 200.0   # N, Taga 1995 Part II and thesis 4.4.1
TARGET_SLOPE = 3.0    # degrees, the "at least 3 degrees"
TARGET_MASS = 15.0    # kg at the pelvis, thesis 4.4.2 read as a mass


@dataclass(frozen=True)
class Item:
    name: str
    kind: str           # a key of RANGES
    base: float         # the walker's own factor against the printed value (1 but for tau: 1.04)
    make: Callable[[float, float, str], list[dict]]  # (factor, time, name prefix) -> scheduled changes

    def bounds(self) -> tuple[float, float]:
        g = BEYOND.get(self.kind)
        lo, hi = (min(g), max(g)) if g else RANGES[self.kind]
        return lo / self.base, hi / self.base

    def grid(self) -> list[float]:
        """The grid of printed-value factors, as the walker's own factors, without the walker itself."""
        return [round(g / self.base, 6) for g in GRIDS.get(self.kind) or BEYOND[self.kind] if abs(g / self.base - 1.0) > 1e-6]


# the search's names of the atlas's groups (atlas.named_items), each with its range's kind
ROLE = {"weights": ("connections (w0, w^k)", "connections"), "rhythmic": ("rhythmic gains", "rhythmic"),
        "time_constants": ("tau and tau'", "time")}


def items(params: dict, printed: dict | None) -> list[Item]:
    """The named published parameters the search may move (see the module's docstring)."""
    tau_base = 1.0
    if printed is not None:
        r = {round(a / b, 9) for a, b in zip(params["neurons"]["tau"], printed["neurons"]["tau"])}
        tau_base = r.pop() if len(r) == 1 else 1.0
    out = []
    for n in A.named_items(params):
        if n.group == "group" and n.name in ROLE:
            name, kind = ROLE[n.name]
            out.append(Item(name, kind, tau_base if kind == "time" else 1.0, n.make))
        elif (n.group == "sensory" and n.name.startswith("q")) or n.group == "impedance":
            out.append(Item(n.name, n.group, 1.0, n.make))
    return out


def beyond_items(params: dict) -> list[Item]:
    """The numbers without a range of Taga's (the labelled step beyond his ranges); the passive
    torques only when their changes leave room for the others'."""
    return [Item(n.name, n.group, 1.0, n.make) for n in A.named_items(params)
            if n.group == "ground" or (n.group == "passive" and 0 < len(n.make(1.0, 0.0, "")) < A.MAX_CHANGES // 2)]


@dataclass(frozen=True)
class Search:
    tolerance: float = 0.05   # speed and stride period against the walker's own
    max_evals: int = 160
    greedy_top: int = 8       # the singles that enter the greedy step
    beyond_evals: int = 40    # the labelled step beyond Taga's ranges, on top
    starting_evals: int = 160  # the search again when the best does not walk from Appendix K, with that as a constraint


def score(rec: dict) -> tuple[float, float]:
    """The objective (module docstring) and its tie-break, of a scored record."""
    m = rec["measures"]
    lines = [A.capped(v, 400.0) for v in m["push"].values()]
    s = statistics.mean(min(v, TARGET_PUSH) / TARGET_PUSH for v in lines)
    s += min(m["slope_up_deg"], TARGET_SLOPE) / TARGET_SLOPE + min(m["slope_down_deg"], TARGET_SLOPE) / TARGET_SLOPE
    s += 1.0 if rec["mass_15kg"] else 0.0
    return round(s, 6), m["push_mean"]


class Evaluator:
    """Each candidate (item name -> factor) run once from the walker's cycle, its record kept."""

    def __init__(self, sim: A.Sim, its: list[Item], out: Path, jobs: int, own: dict, st: Search,
                 starts: bool = False):
        """`starts`: a hard constraint more, that the changed walker walks from Taga's initial state
        (Appendix K): its changes at t = 0, its gait converged by the cycle's time."""
        self.sim, self.items, self.out, self.jobs, self.own, self.st = sim, {i.name: i for i in its}, out, jobs, own, st
        self.starts = starts
        self.memo: dict[str, dict] = {}

    def changes(self, cand: dict[str, float]) -> list[dict]:
        chs: list[dict] = []
        for k, (name, f) in enumerate(sorted(cand.items())):
            chs += self.items[name].make(round(f, 6), self.sim.t0, f"r{k}")
        return chs

    def start(self, cand: dict[str, float]) -> dict:
        """The changed walker from Appendix K to the cycle's time (its changes at t = 0), cached."""
        return self.sim.start_run([{**c, "at": {"time": 0.0}} for c in self.changes(cand)], self.sim.st.cycle_at)

    def _where(self, cand: dict[str, float]) -> tuple[dict[str, float], str, Path]:
        """The candidate without unmoved items, its memo key and where its settled state is saved."""
        cand = {n: round(f, 6) for n, f in cand.items() if abs(f - 1.0) > 1e-9}
        key = json.dumps(sorted(cand.items()))
        name = f"{hashlib.sha256(key.encode()).hexdigest()[:16]}.state" if cand else "baseline.state"
        return cand, key, self.out / "states" / name

    def __call__(self, cand: dict[str, float]) -> dict:
        cand, key, where = self._where(cand)
        if key in self.memo:
            return self.memo[key]
        rec: dict[str, Any] = {"factors": dict(sorted(cand.items())), "moved": len(cand)}
        chs = self.changes(cand)
        if len(chs) > A.MAX_CHANGES - 2:
            rec.update(ok=False, why=f"{len(chs)} scheduled changes: more than a run may hold with a push")
            self.memo[key] = rec
            return rec
        if self.starts:
            s0 = self.start(cand)
            rec["start"] = {k: s0.get(k) for k in ("outcome", "converged_at", "fall")}
            conv = s0.get("converged_at")
            if s0.get("outcome") != "walking" or conv is None or conv > self.sim.st.cycle_at:
                rec.update(ok=False, why=f"does not walk from Appendix K (outcome {s0.get('outcome')}, converged at {conv})")
                self.memo[key] = rec
                print(f"robust: {json.dumps(rec['factors'])}: not scored: {rec['why']}", file=sys.stderr, flush=True)
                return rec
        st = self.sim.st
        d, info = self.sim.derive(chs, st.settle, where, st.change_ramp)
        rec["cycle"] = info
        why = None
        if d is None:
            why = f"fell while the change ramped in or settled ({info.get('outcome')})"
        elif not info.get("converged"):
            why = "its gait did not converge again"
        else:
            for k in ("mean_speed", "stride_period"):
                r = (info.get(k) or 0.0) / self.own[k] - 1.0
                if abs(r) > self.st.tolerance:
                    why = f"{k} {info.get(k):.4g} is {100 * r:+.1f} % from the walker's {self.own[k]:.4g}"
                    break
        if why or d is None:
            rec.update(ok=False, why=why)
        else:
            rec["measures"] = A.cheap(d, self.jobs)
            rec["mass_15kg"] = A.mass_probe(d)(TARGET_MASS)
            rec["ok"] = "push" in rec["measures"]
            if rec["ok"]:
                rec["score"], rec["tie"] = score(rec)
            else:
                rec["why"] = rec["measures"].get("error")
        self.memo[key] = rec
        print(f"robust: {json.dumps(rec['factors'])}: " + (f"score {rec['score']} (push mean {rec['tie']})"
              if rec.get("ok") else f"not scored: {rec.get('why')}"), file=sys.stderr, flush=True)
        return rec

    def sim_of(self, cand: dict[str, float]) -> A.Sim | None:
        """The settled walk of a candidate already evaluated (its state is on disk, its runs cached)."""
        cand, _, where = self._where(cand)
        st = self.sim.st
        return self.sim.derive(self.changes(cand), st.settle, where, st.change_ramp)[0]


def better(a: dict | None, b: dict | None) -> bool:
    """Whether record a beats record b (unscored records lose)."""
    if not a or not a.get("ok"):
        return False
    if not b or not b.get("ok"):
        return True
    return (a["score"], a["tie"]) > (b["score"], b["tie"])


def search(ev: Evaluator, st: Search, names: list[str] | None = None, start: dict[str, float] | None = None,
           budget: int | None = None) -> dict:
    """Fewest moved first over the items `names` (all by default), from `start` (the walker)."""
    first = len(ev.memo)
    cap = budget if budget is not None else st.max_evals
    evals = lambda: len(ev.memo) - first  # noqa: E731
    start = dict(start or {})
    base = ev(start)
    singles = []
    for it in (ev.items[n] for n in (names or list(ev.items))):
        for f in it.grid():
            if evals() >= cap:
                break
            singles.append({"item": it.name, "kind": it.kind, "factor": f, **ev({**start, it.name: f})})
    best_of: dict[str, dict] = {}
    for s in singles:
        if better(s, best_of.get(s["item"])):
            best_of[s["item"]] = s
    ranked = sorted((s for s in best_of.values() if better(s, base)), key=lambda s: (-s["score"], -s["tie"]))
    steps: list[dict] = []
    cur = dict(ranked[0]["factors"]) if ranked else dict(start)
    cur_rec = ev(cur)
    steps.append({"step": "best single" if ranked else "no single beats the start", "factors": dict(cur),
                  "score": cur_rec.get("score"), "tie": cur_rec.get("tie")})
    pool = [s["item"] for s in ranked[1:st.greedy_top]]
    while pool and evals() < cap and (cur_rec.get("score") or 0) < 4.0:
        tries = []
        for name in pool:
            if evals() >= cap:
                break
            tries.append((name, ev({**cur, name: best_of[name]["factor"]})))
        good = [(n, r) for n, r in tries if better(r, cur_rec)]
        if not good:
            break
        n, r = max(good, key=lambda nr: (nr[1]["score"], nr[1]["tie"]))
        cur, cur_rec = dict(r["factors"]), r
        pool.remove(n)
        steps.append({"step": f"add {n}", "factors": dict(cur), "score": r["score"], "tie": r["tie"]})
    for name in [n for n in cur if n not in start]:
        if evals() >= cap or (cur_rec.get("score") or 0) >= 4.0:
            break
        g = sorted(set(ev.items[name].grid()) | {1.0})
        i = min(range(len(g)), key=lambda k: abs(g[k] - cur[name]))
        for j in (i - 1, i + 1):
            if 0 <= j < len(g) and evals() < cap:
                r = ev({**cur, name: g[j]})
                if better(r, cur_rec):
                    cur, cur_rec = dict(r["factors"]), r
                    steps.append({"step": f"move {name} to x{g[j]:g}", "factors": dict(cur), "score": r["score"],
                                  "tie": r["tie"]})
    return {"baseline": base, "singles": singles, "steps": steps, "best": {"factors": cur, "record": cur_rec}}


def verify(ev: Evaluator, cand: dict[str, float], jobs: int) -> dict:
    """The held-out checks of the best candidate (module docstring; atlas.held_out)."""
    d = ev.sim_of(cand)
    return A.held_out(d, jobs) if d is not None else {"walks": False}


def build(model: str, out: Path, jobs: int, state: Path | None, quick: bool, sst: Search,
          printed: str | None) -> dict:
    st = A.QUICK if quick else A.Settings()
    out.mkdir(parents=True, exist_ok=True)
    counter = A.Counter()
    if state is None:
        state, cyc = A.make_cycle(model, out, st)
    else:
        cyc = A.run([model, A.STEADY], [("run.duration", st.cycle_at)], timeout=st.run_timeout)
    why = A.check_cycle(cyc, st.cycle_at)
    if why:
        raise SystemExit(f"robust: {model}: {why}: a search from there would measure the start-up")
    sim = A.Sim(model, state, st.cycle_at, out / "cache", st, counter=counter)
    params = resolve([model])
    its = items(params, resolve([printed]) if printed else None)
    beyond = beyond_items(params)
    c0, cpu0 = time.time(), os.times()
    own0 = sim.derive([], st.settle, out / "states" / "baseline.state", st.change_ramp)[1]
    own = {"mean_speed": own0["mean_speed"], "stride_period": own0["stride_period"]}
    ev = Evaluator(sim, its + beyond, out, jobs, own, sst)
    res: dict[str, Any] = {"schema": SCHEMA, "model": model, "printed": printed, "settings": asdict(st),
                           "search": asdict(sst), "ranges": RANGES, "grids": GRIDS,
                           "targets": {"push_n": TARGET_PUSH, "slope_deg": TARGET_SLOPE, "mass_kg": TARGET_MASS},
                           "items": [{"name": i.name, "kind": i.kind, "base": i.base, "bounds": i.bounds()} for i in its],
                           "own": own}
    res.update(search(ev, sst, [i.name for i in its]))
    res["verify"] = verify(ev, res["best"]["factors"], jobs) if res["best"]["factors"] else None
    if sst.beyond_evals > 0 and beyond:
        # beyond Taga's ranges, labelled apart: the ground's and the passive torques' factors added to the best
        b = search(ev, sst, [i.name for i in beyond], res["best"]["factors"], sst.beyond_evals)
        b["items"] = [{"name": i.name, "kind": i.kind, "base": i.base, "bounds": i.bounds()} for i in beyond]
        b["verify"] = verify(ev, b["best"]["factors"], jobs) if b["best"]["factors"] != res["best"]["factors"] else None
        res["beyond"] = b
    if sst.starting_evals > 0 and res["best"]["factors"]:
        s0 = Evaluator(sim, its, out, jobs, own, sst, starts=True)
        if not s0(res["best"]["factors"]).get("ok"):
            # the best does not walk from Taga's start: the same search, with that as a hard constraint
            sr = search(s0, sst, [i.name for i in its], budget=sst.starting_evals)
            sr["verify"] = verify(s0, sr["best"]["factors"], jobs) if sr["best"]["factors"] else None
            res["starting"] = sr
    cpu1 = os.times()
    res["runs"] = {"count": counter.count, "new": counter.new, "evaluations": len(ev.memo),
                   "cpu_s": round((cpu1.children_user - cpu0.children_user) + (cpu1.children_system - cpu0.children_system), 1),
                   "wall_s": round(time.time() - c0, 1)}
    return res


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", required=True)
    ap.add_argument("--printed", default=None, help="the printed walker the ranges are factors of (its tau)")
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--state", type=Path, help="the walker's cycle state (else made here)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--max-evals", type=int, default=Search.max_evals)
    ap.add_argument("--beyond-evals", type=int, default=Search.beyond_evals,
                    help="candidates of the labelled step beyond Taga's ranges (0: none)")
    ap.add_argument("--starting-evals", type=int, default=Search.starting_evals,
                    help="candidates of the search that must walk from Appendix K, when the best does not (0: none)")
    a = ap.parse_args(argv)
    res = build(a.model, a.out, a.jobs, a.state, a.quick, Search(max_evals=a.max_evals, beyond_evals=a.beyond_evals,
                                                                   starting_evals=a.starting_evals), a.printed)
    atomic.write_json(a.out / "robust.json", res)
    b = res["best"]
    print(f"robust: best {json.dumps(b['factors'])} score {b['record'].get('score')}; {res['runs']}; "
          f"{a.out / 'robust.json'}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
