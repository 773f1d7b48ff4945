"""Searches that find a sweep's ends, and the confirmations of its edges.

A sweep's values lie on a fine grid: value(n) for whole n (`Line`: the anchor, the fine step,
the sign and whether the grid is in degrees of a value in radians). After the coarse grid:

- **bisect**: between two neighbouring coarse points of different stability, the fine point
  nearest their middle is run, and the half whose ends differ is kept, until the two are one
  fine step apart: ceil(log2(coarse / fine)) runs per edge (4 for 0.1 / 0.01) instead of the
  coarse / fine - 1 of a refinement at every fine step (9). Each edge between coarse
  neighbours is found; every point run is kept, so every stable interval among them is
  reported (an interval that lies wholly between two coarse points of the same verdict is
  missed, as by the refinement before).
- **extend**: when the last coarse point of a side is stable and the declared limit lies beyond
  it, the scan goes on by its coarse steps on that side until a point is not stable (and that edge
  is then bisected) or the limit is reached (then marked: the range reaches the limit).

Each edge of the range that contains the reference is then **confirmed**: the last stable point
inside it and the first point outside it are run again for `confirm` seconds (60), without the
early stop, judged by the same rule with the horizon reaching the end of that run. When the
inside point does not survive, the edge moves inward by fine steps until a point does (at most
`confirm_steps`): the range reported is the confirmed one.

Every function of the logic takes the runs as an oracle (n -> stable), so that the tests drive
it on synthetic stabilities (tests/test_sweep_logic.py). The pipeline's jobs:

    python -m pipeline.taga.sweeps.search bisect|extend --kind K --name N --task J --out F [--results DIR] [--quick 0|1 --model M]
    python -m pipeline.taga.sweeps.search confirm --kind K --name N --side lo|hi --out F [...]
    python -m pipeline.taga.sweeps.search merge --out F EDGE.json...
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Sequence

from .. import pconfig
from ..analysis.sweep import intervals  # maximal stable runs, here of grid indices
from ..client import atomic, naming, safejson
from ..client.runner import ROOT, TagaError, resolve_hash
from ..run import stamps, validate
from . import batch, pushmap

Oracle = Callable[[int], bool]


@dataclass(frozen=True)
class Line:
    """One swept axis: value(n) = sign * (anchor + n * fine), in radians of degrees when
    `degrees`. `step` is the coarse step in fine steps; lo and hi the declared limits (indices)."""
    anchor: float
    fine: float
    step: int
    lo: int
    hi: int
    sign: int = 1
    degrees: bool = False

    def value(self, n: int) -> float:
        v = self.anchor + n * self.fine
        return round(self.sign * math.radians(v), 7) if self.degrees else round(self.sign * v, 10)

    def index(self, value: float) -> int:
        v = self.sign * value
        if self.degrees:
            v = math.degrees(v)
        return int(round((v - self.anchor) / self.fine))


# ---- the logic ---------------------------------------------------------------------------
def tasks(points: Sequence[tuple[int, bool]], line: Line) -> list[dict]:
    """What follows a coarse grid (points as (index, stable)): a bisection between every two
    neighbours of different verdict more than one fine step apart, and an extension past each
    end whose last point is stable and short of its limit."""
    pts = sorted(points)
    out: list[dict] = []
    for (a, sa), (b, sb) in zip(pts, pts[1:]):
        if sa != sb and b - a > 1:
            out.append({"task": "bisect", "a": a, "b": b, "stable_a": sa})
    if pts and pts[-1][1] and pts[-1][0] < line.hi:
        out.append({"task": "extend", "from": pts[-1][0], "dir": 1})
    if pts and pts[0][1] and pts[0][0] > line.lo:
        out.append({"task": "extend", "from": pts[0][0], "dir": -1})
    return out


def bisect(a: int, b: int, stable_a: bool, stable: Oracle) -> list[tuple[int, bool]]:
    """The points run to narrow [a, b] (a stable, b not, or the reverse) to one fine step."""
    probes = []
    while abs(b - a) > 1:
        m = (a + b) // 2
        s = stable(m)
        probes.append((m, s))
        if s == stable_a:
            a = m
        else:
            b = m
    return probes


def extend(start: int, direction: int, line: Line, stable: Oracle) -> tuple[list[tuple[int, bool]], str]:
    """Coarse steps past `start` (stable) until a point is not stable, then its edge bisected;
    or until the declared limit. Returns the points run and how it ended ("failure" or "limit")."""
    probes: list[tuple[int, bool]] = []
    limit = line.hi if direction > 0 else line.lo
    last = start
    while last != limit:
        n = last + direction * line.step
        n = min(n, limit) if direction > 0 else max(n, limit)
        s = stable(n)
        probes.append((n, s))
        if not s:
            return probes + bisect(last, n, True, stable), "failure"
        last = n
    return probes, "limit"


def edge(points: Sequence[tuple[int, bool]], reference: int, side: str) -> tuple[int, int | None] | None:
    """The edge of the stable interval containing `reference` on one side: (the last stable
    index, the first index beyond it that is not, or None when none was run: the scan's or the
    limit's end). None when the reference is not in a stable interval."""
    ivs = intervals(points)
    iv = next((i for i in ivs if i[0] <= reference <= i[1]), None)
    if iv is None:
        return None
    run = sorted(n for n, _ in points)
    if side == "hi":
        beyond = [n for n in run if n > iv[1]]
        return iv[1], (beyond[0] if beyond else None)
    beyond = [n for n in run if n < iv[0]]
    return iv[0], (beyond[-1] if beyond else None)


def confirm(inside: int, outside: int | None, reference: int, steps: int,
            stable_long: Oracle) -> dict:
    """The long runs at an edge: the inside point, moved toward the reference by one fine step
    while it does not survive (at most `steps` times, never past the reference), and the
    outside point. `confirmed` is the last index that survived the long run, or None."""
    direction = 1 if inside < reference else -1
    tried: list[tuple[int, bool]] = []
    n = inside
    confirmed = None
    for _ in range(steps + 1):
        s = stable_long(n)
        tried.append((n, s))
        if s:
            confirmed = n
            break
        if n == reference:
            break
        n += direction
    out = (outside, stable_long(outside)) if outside is not None else None
    return {"inside": tried, "outside": out, "confirmed": confirmed}


# ---- the config ---------------------------------------------------------------------------
def line_of(c: dict, kind: str, name: str) -> Line:
    """The fine grid of a sweep's values and its declared limits."""
    def steps(x: float, fine: float) -> int:
        return int(round(x / fine))
    if kind.startswith("robustness"):
        # every robustness kind on the same fine grid and limits; each extended by its own
        # coarse step (the CVODE sweep's and the thesis joints' may be coarser than ours)

        rb = c["robustness"]
        lo, f = rb["coarse"]["lo"], rb["fine"]
        step = pconfig.robustness_grid(c, kind)["step"]
        return Line(lo, f, steps(step, f), steps(rb["limit"]["lo"] - lo, f), steps(rb["limit"]["hi"] - lo, f))
    if kind == "slopes":
        sl = c["slopes"]
        lo, f = sl["coarse"]["lo"], sl["fine"]
        return Line(lo, f, steps(sl["coarse"]["step"], f), 0, steps(sl["limit"] - lo, f),
                    sign=sl["sweeps"][name]["sign"], degrees=True)
    if kind == "gravity":
        sw, f = c["gravity"]["sweeps"][name], c["gravity"]["fine"]
        lo = sw["coarse"]["lo"]
        return Line(lo, f, steps(sw["coarse"]["step"], f), steps(sw["limit"]["lo"] - lo, f), steps(sw["limit"]["hi"] - lo, f))
    if kind == "pushmap":
        pm = c["pushmap"]
        return Line(0.0, pm["fine"], steps(pm["step"], pm["fine"]), 0, steps(pm["max"], pm["fine"]),
                    sign=1 if name.startswith("forward") else -1)
    raise ValueError(f"no sweep kind {kind!r}")


def confirm_run(c: dict, kind: str, name: str, value: float, since: float) -> str:
    """The long run that confirms a sweep's verdict at `value`: `stable.confirm` seconds (but at
    least the change's end, `since`, plus the horizon and 1 s) without the early stop, the
    horizon from the change's end to the end of the run (rounded down to 0.01 s, so that the
    run's last step lies past it)."""

    d = max(float(c["stable"]["confirm"]), math.ceil(since + float(c["stable"]["horizon"]) + 1.0))
    horizon = math.floor((d - since) * 100) / 100
    return pconfig.sweep_runs(c, kind, name, [value], duration=d, horizon=horizon, stop="false")[0]


# ---- what the rules give the jobs ----------------------------------------------------------
def first_run(c: dict, kind: str, name: str, read) -> str | None:
    """A coarse run of the sweep (its shared prefix and parameters stand for the search's)."""

    runs = pushmap.coarse_runs(c, read("pushmap", name, "phases")) if kind == "pushmap" else batch.coarse_runs(c, kind, name)
    return runs[0] if runs else None


def prefix_inputs(c: dict, kind: str, name: str, read) -> list[str]:
    """The shared prefix a search's runs continue from (that of the sweep's coarse runs)."""

    r = first_run(c, kind, name, read)
    return pconfig.prefix_state(c, *batch.scenario_and_key(r)) if r else []


def content(c: dict, kind: str, name: str, what: str, read) -> str:
    """A search or confirmation job's params: the task (or the sweep's result), the settings,
    and the parameter hash of a coarse run of the sweep (the model, the version)."""

    r = first_run(c, kind, name, read)
    stamp = stamps.content(c, *batch.scenario_and_key(r)) if r else "-"
    return json.dumps({"what": what, "stable": c["stable"], "line": str(line_of(c, kind, name if kind != "pushmap" else "forward")),
                       "run": stamp}, sort_keys=True)


def floquet_content(c: dict, eps: str) -> str:
    """rule floquet's params: the model's parameter hash and version, and the settings."""


    try:
        h = resolve_hash([c["model"]], cwd=ROOT)
    except TagaError as e:
        raise pconfig.ConfigError(f"floquet: {c['model']}: {e}") from e
    return f"{h} eps={eps} {json.dumps(c.get('floquet'), sort_keys=True)}"


# ---- the pipeline's jobs -----------------------------------------------------------------
@dataclass
class Runner:
    """Runs the points of one sweep (each its own cached run, as a batch runs them) and answers
    whether each is stable; `ran` lists every run folder it used."""
    cfg: dict
    run_of: Callable[[int], str]
    ran: list[str] = field(default_factory=list)

    def __call__(self, n: int) -> bool:

        run = self.run_of(n)
        checker = validate.Checker(self.cfg)
        batch.ensure(self.cfg, checker, run, batch.run_argv(self.cfg, run), lambda m: print(f"search: {m}", file=sys.stderr, flush=True))
        s = checker.summary(batch.results_dir(self.cfg) / run / "summary.json")
        self.ran.append(run)
        return s.get("stable") is True


def _step(a: argparse.Namespace) -> int:
    """The step `a.step` of main() (its errors reported by validate.guarded)."""

    cfg = validate.config_from_args(a)
    read = batch.file_reader(cfg["results"])
    if a.step == "task":
        coarse = read(a.kind, a.name, "coarse")
        tasks_ = coarse["tasks"]
        if a.task >= len(tasks_):
            atomic.write_json(a.out, {"task": None, "probes": [], "runs": []})
            return 0
        t = tasks_[a.task]
        if a.kind == "pushmap":  # one line of the map: a direction at a phase

            line = line_of(cfg, a.kind, t["line"])
            oracle = Runner(cfg, lambda n: pushmap.push_runs(cfg, coarse["phases"], t["line"], [line.value(n)])[0])
        else:
            line = line_of(cfg, a.kind, a.name)
            oracle = Runner(cfg, lambda n: pconfig.sweep_runs(cfg, a.kind, a.name, [line.value(n)])[0])
        if t["task"] == "bisect":
            probes, ended = bisect(t["a"], t["b"], t["stable_a"], oracle), None
        else:
            probes, ended = extend(t["from"], t["dir"], line, oracle)
        atomic.write_json(a.out, {"task": t, "probes": [[line.value(n), s] for n, s in probes],
                                  "ended": ended, "runs": oracle.ran})
        return 0
    # confirm: one edge of the range containing the reference, from the sweep's result
    line = line_of(cfg, a.kind, a.name)
    final = read(a.kind, a.name, "range")
    pts = [(line.index(p["value"]), bool(p["stable"])) for p in final["points"]]
    ref = line.index(final["reference"])
    e = edge(pts, ref, a.side)
    res: dict = {"side": a.side, "runs": []}
    if e is None:
        res.update(edge=None, why="the reference is not stable")
    elif e[1] is None:
        res.update(edge=[line.value(e[0]), None], why="no point beyond it: the end of the scan or the declared limit",
                   confirmed=line.value(e[0]) if e[0] == ref else None, inside=[], outside=None)
    else:
        since = _since(cfg, a.kind, a.name, line.value(e[0]))
        # each long run goes on from where its sweep run ended, else from the prefix (pconfig.confirm_states)
        long = Runner(cfg, lambda n: confirm_run(cfg, a.kind, a.name, line.value(n), since))
        c = confirm(e[0], e[1], ref, int(cfg["stable"]["confirm_steps"]), long)
        res.update(edge=[line.value(e[0]), line.value(e[1])],
                   inside=[[line.value(n), s] for n, s in c["inside"]],
                   outside=[line.value(c["outside"][0]), c["outside"][1]] if c["outside"] else None,
                   confirmed=line.value(c["confirmed"]) if c["confirmed"] is not None else None,
                   duration=float(naming_duration(long.ran)), runs=long.ran)
    atomic.write_json(a.out, res)
    return 0


def main(argv: list[str] | None = None) -> int:

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("step", choices=["task", "confirm", "merge"])
    ap.add_argument("--kind")
    ap.add_argument("--name")
    ap.add_argument("--task", type=int)
    ap.add_argument("--side", choices=["lo", "hi"])
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--results", default=None)
    ap.add_argument("files", nargs="*", type=Path)
    validate.add_config_args(ap)
    a = ap.parse_intermixed_args(argv)
    if a.step == "merge":
        try:
            edges = [safejson.read_object(f) for f in a.files]
        except safejson.JsonFileError as e:
            return validate.fail("search", validate.InvalidSummary(e.path, e.reason))
        atomic.write_json(a.out, {"edges": edges, "runs": [r for e in edges for r in e.get("runs", [])]})
        return 0
    return validate.guarded("search", lambda: _step(a))


def naming_duration(runs: list[str]) -> float:
    """The duration of the long runs (their key's `duration`)."""

    return float(naming.decode(runs[0].split("/")[2])["duration"]) if runs else 0.0


def _since(cfg: dict, kind: str, name: str, value: float) -> float:
    """When the change of a sweep's run at `value` had finished (its summary's stable_since):
    the long run's horizon reaches from there to its end."""

    run = pconfig.sweep_runs(cfg, kind, name, [value])[0]
    s = validate.read(batch.results_dir(cfg) / run / "summary.json")
    t = s.get("stable_since")
    return float(t) if isinstance(t, (int, float)) and t >= 0 else 0.0


if __name__ == "__main__":
    sys.exit(main())
