"""CMA-ES calibration of a walker's free coefficients (`make calibrate`).

    .venv/bin/python -m pipeline.taga.calibration.calibrate params/archive/calibration/taga1995.free.yaml
        [--out DIR] [--generations N] [--population N] [--jobs N] [--duration S] [--restart]
        [--until GEN] [--apply MODEL.yaml]

The free-parameter file names the model, each free coefficient (one or more parameter paths
that share a value, bounds, log scale or not), the objective's targets and weights, the
conditions every candidate is run under, the seed and the budget. Candidates run as
`build/taga run` in parallel. Each generation is logged (DIR/generations.csv, every
candidate's terms in DIR/evaluations.csv) and the search's state saved (DIR/state.json), so an
interrupted calibration continues from its last generation, exactly as if it had not stopped:
the state is JSON (no pickle: reading it runs no code) holding, for the stage in progress, its
starting point and every generation's objective values, from which the CMA-ES optimiser is
rebuilt by replaying ask/tell from its seed (each generation's candidates are checked against
their recorded SHA-256). A resume refuses other settings (--population, --duration, the
--generations of finished stages) naming them, and rewrites the logs to the saved generations
first, so that a generation interrupted between its log rows and its state is logged once. DIR/best.yaml is the best
candidate of the last stage run as a parameter file (DIR/best-<stage>.yaml, of each stage);
every candidate's point in the unit cube is in evaluations.csv (column x). After the last
stage (or at global generation GEN with --until) the file's `finish` steps run on the best
candidate: a scan of one vector's direction at a fixed magnitude (the thesis's 1118 N start-up
force, whose direction the thesis does not give), scored by the conditions of the stage reached.
A stage whose objective is `kind: gait` scores each candidate by its gait card instead
(pipeline/taga/calibration/gaitobjective.py; a fall skips the stage's other conditions).
--apply writes the best of DIR (--out) as the model file that ships. A damaged state stops
with exit 2 naming the file. Every file is written through pipeline/taga/client/atomic.py (fsync,
rename); the logs are fsynced before the state that counts their rows.
"""
from __future__ import annotations

import argparse
import csv
import hashlib
import io
import json
import math
import os
import statistics
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import cma
import numpy as np
import yaml

from ..analysis import bands
from ..analysis.sourcekinds import overridden_sources
from ..analysis.sweep import grid
from ..client import atomic, yamltext
from ..client.runner import ROOT, TagaError, resolve, run
from ..client.trace import survived
from . import gaitobjective, objective


@dataclass
class Free:
    """One searched coefficient; it sets every path, times that path's factor."""
    name: str
    paths: list[str]
    lower: float
    upper: float
    log: bool
    factors: list[float] | None = None
    start: float | None = None  # where the search starts (default: the model's value)

    def to_unit(self, x: float) -> float:
        if self.log:
            z = (math.log(x) - math.log(self.lower)) / (math.log(self.upper) - math.log(self.lower))
        else:
            z = (x - self.lower) / (self.upper - self.lower)
        return min(1.0, max(0.0, z))

    def from_unit(self, z: float) -> float:
        z = min(1.0, max(0.0, float(z)))
        if self.log:
            return math.exp(math.log(self.lower) + z * (math.log(self.upper) - math.log(self.lower)))
        return self.lower + z * (self.upper - self.lower)


@dataclass
class GaitSpec:
    """A stage objective of `kind: gait`: the gait card's checks (pipeline/taga/calibration/gaitobjective.py),
    with the stage's `weights`, `scales` and `target_speed` over gaitobjective's defaults."""
    weights: dict[str, float]
    scales: dict[str, float]
    target_speed: float
    checks: dict

    @classmethod
    def from_config(cls, cfg: dict) -> "GaitSpec":
        extra = set(cfg) - {"kind", "weights", "scales", "target_speed"}
        if extra:
            raise ValueError(f"objective (kind gait): unknown keys {sorted(extra)} (allowed: kind, weights, scales, target_speed)")
        w, sc = dict(cfg.get("weights") or {}), dict(cfg.get("scales") or {})
        checks = bands.load_checks()
        held = sorted(set(w) & bands.held_out_ids(checks)) + sorted(set(sc) & bands.held_out_ids(checks))
        if held:
            raise ValueError(f"objective (kind gait) names held-out checks {held}: a calibration may not score them "
                             f"(objective: held_out in {bands.CHECKS_FILE.relative_to(ROOT)}: a test, never a target)")
        bad = sorted(set(w) - set(gaitobjective.WEIGHTS)) or sorted(set(sc) - set(gaitobjective.SCALES))
        if bad:
            raise ValueError(f"objective (kind gait): unknown terms or checks {bad} (weights: {sorted(gaitobjective.WEIGHTS)}; "
                             f"scales: {sorted(gaitobjective.SCALES)})")
        return cls({**gaitobjective.WEIGHTS, **{k: float(v) for k, v in w.items()}},
                   {**gaitobjective.SCALES, **{k: float(v) for k, v in sc.items()}},
                   float(cfg.get("target_speed", gaitobjective.TARGET_SPEED)), checks)


@dataclass
class Stage:
    """One stage of the search: its run length, conditions, budget and starting step; scored by
    `targets` (pipeline/taga/calibration/objective.py, `kind: walk`, the default) or by the gait card (`gait`)."""
    name: str
    duration: float
    generations: int
    sigma0: float
    conditions: list[dict]
    targets: objective.Targets | None
    raw: dict
    gait: GaitSpec | None = None


@dataclass
class Finish:
    """A scan after the search: `vector` at `magnitude` for each angle (degrees from +x towards +y)."""
    name: str
    vector: str
    magnitude: float
    angles: list[float]
    replaces: list[str]  # free parameters whose paths the vector overrides

    def sets(self, angle: float) -> dict[str, Any]:
        a = math.radians(angle)
        return {self.vector: [round(self.magnitude * math.cos(a), 9), round(self.magnitude * math.sin(a), 9)]}


@dataclass
class Config:
    path: Path
    raw: dict
    model: Path
    free: list[Free]
    seed: int
    population: int
    stages: list[Stage]
    finish: list[Finish]

    def digest(self, stage: int) -> str:
        """What a saved state must match: everything up to and including this stage, except the
        budget of this stage itself (a stage in progress may be lengthened or shortened and resumed;
        the earlier stages' budgets decided where they ended, so they count)."""
        keep = {k: v for k, v in self.raw.items() if k not in ("stages", "source", "finish")}
        keep["stages"] = [st.raw for st in self.stages[:stage]]
        keep["stages"].append({k: v for k, v in self.stages[stage].raw.items() if k != "generations"})
        return hashlib.sha256(json.dumps(keep, sort_keys=True).encode()).hexdigest()[:16]


class ConfigError(ValueError):
    pass


def load_config(path: Path) -> Config:
    try:
        raw = yamltext.load(path.read_text())
    except (OSError, yaml.YAMLError) as e:
        raise ConfigError(f"{path}: {e}") from e
    if not isinstance(raw, dict):
        raise ConfigError(f"{path}: expected a mapping")
    allowed = {"source", "model", "parameters", "objective", "seed", "population", "stages", "finish"}
    extra = set(raw) - allowed
    if extra:
        raise ConfigError(f"{path}: unknown keys {sorted(extra)} (allowed: {sorted(allowed)})")
    free = []
    for i, p in enumerate(raw.get("parameters") or []):
        try:
            entries = p["paths"] if "paths" in p else [p["path"]]
            paths = [e["path"] if isinstance(e, dict) else e for e in entries]
            factors = [float(e.get("factor", 1.0)) if isinstance(e, dict) else 1.0 for e in entries]
            f = Free(p["name"], paths, float(p["lower"]), float(p["upper"]), bool(p.get("log", False)), factors,
                     float(p["start"]) if "start" in p else None)
        except (KeyError, TypeError, ValueError) as e:
            raise ConfigError(f"{path}: parameters.{i}: needs name, path(s), lower, upper ({e})") from e
        if not f.lower < f.upper or (f.log and f.lower <= 0):
            raise ConfigError(f"{path}: parameters.{i} ({f.name}): need lower < upper (and lower > 0 on a log scale)")
        free.append(f)
    if not free:
        raise ConfigError(f"{path}: no free parameters")
    model = (path.parent / raw["model"]).resolve()
    if not model.exists():
        raise ConfigError(f"{path}: model {model} not found")
    stages = []
    for i, st in enumerate(raw.get("stages") or []):
        extra = set(st) - {"name", "duration", "generations", "sigma0", "conditions", "objective"}
        if extra:
            raise ConfigError(f"{path}: stages.{i}: unknown keys {sorted(extra)}")
        obj = dict(raw.get("objective") or {})
        obj.update(st.get("objective") or {})
        kind = obj.get("kind", "walk")
        if kind not in ("walk", "gait"):
            raise ConfigError(f"{path}: stages.{i}: objective kind {kind!r} (allowed: walk, gait)")
        try:
            gspec = GaitSpec.from_config(obj) if kind == "gait" else None
            targets = None if gspec else objective.Targets.from_config({k: v for k, v in obj.items() if k != "kind"})
            stages.append(Stage(str(st.get("name", f"stage{i + 1}")), float(st["duration"]), int(st["generations"]),
                                float(st["sigma0"]), list(st.get("conditions") or [{"name": "nominal"}]),
                                targets, st, gspec))
        except (KeyError, TypeError, ValueError) as e:
            raise ConfigError(f"{path}: stages.{i}: needs duration, generations, sigma0 ({e})") from e
        check_conditions(path, i, stages[-1])
    if not stages:
        raise ConfigError(f"{path}: no stages")
    names = {f.name for f in free}
    finish = []
    for i, fs in enumerate(raw.get("finish") or []):
        try:
            ang = fs["angles"]
            angles = grid(float(ang["from"]), float(ang["to"]), float(ang["step"]))
            fin = Finish(str(fs["name"]), str(fs["vector"]), float(fs["magnitude"]), angles,
                         [str(r) for r in fs.get("replaces") or []])
        except (KeyError, TypeError, ValueError, ZeroDivisionError) as e:
            raise ConfigError(f"{path}: finish.{i}: needs name, vector, magnitude, angles {{from, to, step}} ({e})") from e
        unknown = set(fin.replaces) - names
        if unknown or not angles:
            raise ConfigError(f"{path}: finish.{i} ({fin.name}): replaces unknown parameters {sorted(unknown)}"
                              if unknown else f"{path}: finish.{i} ({fin.name}): no angles")
        finish.append(fin)
    return Config(path, raw, model, free, int(raw.get("seed", 1)), int(raw.get("population", 16)), stages, finish)


def resolved_model(model: Path) -> dict:
    try:
        return resolve([model])
    except TagaError as e:
        raise ConfigError(str(e)) from e


def get_path(tree: Any, path: str) -> Any:
    cur = tree
    for part in path.split("."):
        cur = cur[int(part)] if isinstance(cur, list) else cur[part]
    return cur


def candidate_sets(cfg: Config, x: Sequence[float], skip: Sequence[str] = ()) -> dict[str, float]:
    sets: dict[str, float] = {}
    for f, z in zip(cfg.free, x):
        if f.name in skip:
            continue
        v = f.from_unit(z)
        for p, k in zip(f.paths, f.factors or [1.0] * len(f.paths)):
            sets[p] = v * k
    return sets


COND_KEYS = {"name", "set", "scale", "files", "target_speed"}


def check_conditions(path: Path, i: int, st: "Stage") -> None:
    """A condition names its run's changes; `target_speed` (m/s, gait stages only) replaces the
    stage's target speed for that condition, so that a stage can ask for speed to follow u0."""
    for j, cond in enumerate(st.conditions):
        where = f"{path}: stages.{i}.conditions.{j}"
        if not isinstance(cond, dict):
            raise ConfigError(f"{where}: a mapping expected")
        extra = set(cond) - COND_KEYS
        if extra:
            raise ConfigError(f"{where}: unknown keys {sorted(extra)} (allowed: {', '.join(sorted(COND_KEYS))})")
        if "target_speed" in cond:
            v = cond["target_speed"]
            if st.gait is None:
                raise ConfigError(f"{where}: target_speed needs a stage objective of kind gait")
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0.0 < float(v) < 10.0:
                raise ConfigError(f"{where}: target_speed {v!r}: a speed in m/s, 0 < v < 10")


def condition_sets(cond: dict, base: dict[str, float], model_tree: dict) -> dict[str, Any]:
    """A condition sets values, or scales them (of the candidate, else of the model)."""
    sets = dict(base)
    for p, v in (cond.get("set") or {}).items():
        sets[p] = v
    for p, k in (cond.get("scale") or {}).items():
        sets[p] = float(sets.get(p, get_path(model_tree, p))) * float(k)
    return sets


def evaluate(cfg: Config, st: Stage, x: Sequence[float], model_tree: dict, cal_dir: Path) -> tuple[float, dict]:
    """Objective of one candidate: the mean over the stage's conditions."""
    return evaluate_sets(cfg, st, candidate_sets(cfg, x), model_tree, cal_dir)


def finished_sets(cfg: Config, x: Sequence[float], finish: dict | None) -> dict[str, Any]:
    """The candidate's values, with the finish steps' vectors in place of what they replace."""
    if not finish:
        return candidate_sets(cfg, x)
    skip = [r for f in cfg.finish for r in f.replaces]
    return {**candidate_sets(cfg, x, skip), **finish["sets"]}


def evaluate_sets(cfg: Config, st: Stage, base: dict[str, Any], model_tree: dict,
                  cal_dir: Path) -> tuple[float, dict]:
    total, detail = 0.0, {}
    for ci, cond in enumerate(st.conditions):
        sets = condition_sets(cond, base, model_tree)
        files = [cfg.model] + [(cal_dir / f).resolve() for f in cond.get("files") or []]
        if st.gait:
            g = st.gait
            f, t, _ = gaitobjective.evaluate(files, sets, st.duration, g.checks, weights=g.weights, scales=g.scales,
                                             target_speed=float(cond.get("target_speed", g.target_speed)))
            total += f
            detail[cond.get("name", "?")] = {"f": f, **t}
            rest = len(st.conditions) - ci - 1
            if f >= 1000.0 and rest:  # fell: the remaining conditions count as falls at t = 0, unrun
                total += 2000.0 * rest
                break
            continue
        sets["run.duration"] = st.duration
        assert st.targets is not None  # a stage without a gait objective has targets (load)
        try:
            s = run(files, sets)
            f, t = objective.score(s, st.targets)
            t["walked_s"] = survived(s)
        except TagaError as e:
            f, t = 1e4, {"error": str(e)[:200]}
        total += f
        detail[cond.get("name", "?")] = {"f": f, **t}
    return total / len(st.conditions), detail


def write_overlay(cfg: Config, x: Sequence[float], gen: int, dest: Path, f: float, finish: dict | None = None) -> None:
    """The candidate as a parameter file: the model it calibrates plus a set block."""
    rel = os.path.relpath(cfg.model, dest.parent.resolve())
    try:
        cal = cfg.path.resolve().relative_to(ROOT)
    except ValueError:
        cal = cfg.path
    lines = [
        f"# Calibrated by `make calibrate` ({cal}, seed {cfg.seed}, generation {gen},",
        f"# objective {f:.4f}). Regenerate with: make calibrate; every value below is calibrated.",
    ]
    tag = f"calibrated: {cal}, seed {cfg.seed}, generation {gen}"
    if finish:
        lines.append(f"# Then the finish steps: {finish['note']} (objective {finish['f']:.4f}).")
        tag += f"; {finish['note']}"
    lines += [f"extends: {rel}", "set:", f'  source: "{tag}"']
    sets = finished_sets(cfg, x, finish)
    for p, v in sets.items():
        lines.append(f"  {p}: {yamltext.text(v)}")
    # the source texts of the model that these values override say so (a text
    # such as "Taga 1991 (p_hf = 15)" must not stand beside a calibrated gain)
    for sp, text in overridden_sources(resolved_model(cfg.model), list(sets), tag).items():
        lines.append(f"  {sp}: {json.dumps(text)}")
    atomic.write_text(dest, "\n".join(lines) + "\n")


# ---- the saved state: JSON, rebuilt by replay --------------------------------------------
STATE_FORMAT = 1
GEN_HEADER = ["stage", "generation", "evaluations", "best", "median", "best_so_far", "wall_s", "evals_per_s"]
EVAL_HEADER = ["stage", "generation", "candidate", "f", "terms", "x"]


class StateError(ValueError):
    pass


def settings_of(cfg: Config) -> dict:
    """What the command line may change and a resume must keep (see changed_settings)."""
    return {"population": cfg.population,
            "stages": [{"name": st.name, "duration": st.duration, "generations": st.generations} for st in cfg.stages]}


def changed_settings(saved: dict, now: dict, stage: int) -> list[str]:
    """The settings a saved state was searched with that differ now, up to its stage: the
    population, each stage's duration, and the budget of the stages already finished (the
    stage in progress may be lengthened or shortened)."""
    out = []
    if saved.get("population") != now["population"]:
        out.append(f"--population: saved {saved.get('population')}, now {now['population']}")
    old = saved.get("stages") or []
    for k in range(min(stage + 1, len(now["stages"]))):
        a, b = (old[k] if k < len(old) else {}), now["stages"][k]
        if a.get("duration") != b["duration"]:
            out.append(f"--duration of stage {k + 1} ({b['name']}): saved {a.get('duration')} s, now {b['duration']:g} s")
        if k < stage and a.get("generations") != b["generations"]:
            out.append(f"--generations of the finished stage {k + 1} ({b['name']}): saved {a.get('generations')}, "
                       f"now {b['generations']}")
    return out


def xs_digest(xs: Sequence[Sequence[float]]) -> str:

    return hashlib.sha256(np.asarray(xs, dtype=float).tobytes()).hexdigest()


def save_state(path: Path, state: dict) -> None:
    """Everything but the optimiser itself (rebuilt by replay); Python's json keeps every float
    exactly (an infinite objective is written Infinity)."""
    atomic.write_text(path, json.dumps({k: v for k, v in state.items() if k != "es"}, indent=1) + "\n")


STATE_KEYS: dict[str, type | tuple[type, ...]] = {
    "format": int, "digest": str, "settings": dict, "stage": int, "stage_gen": int, "gen": int, "evals": int,
    "wall": (int, float), "best_f": (int, float), "best_x": list, "best_gen": int, "stage_start": list, "history": list}


def load_state(path: Path, cfg: Config) -> dict:
    """A saved state, checked; StateError names the file and what is wrong."""
    try:
        st = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise StateError(f"{path}: damaged: not readable JSON ({e})") from e
    if not isinstance(st, dict):
        raise StateError(f"{path}: damaged: expected a JSON object")
    for k, t in STATE_KEYS.items():
        if k not in st or not isinstance(st[k], t) or isinstance(st[k], bool):
            raise StateError(f"{path}: damaged: '{k}' missing or not {getattr(t, '__name__', t)}")
    if st["format"] != STATE_FORMAT:
        raise StateError(f"{path}: format {st['format']}, this program reads format {STATE_FORMAT}")
    if not 0 <= st["stage"] < len(cfg.stages):
        raise StateError(f"{path}: damaged: stage {st['stage']} (the file has {len(cfg.stages)} stages)")
    n = len(cfg.free)
    for name in ("best_x", "stage_start"):
        if len(st[name]) != n or not all(isinstance(z, (int, float)) for z in st[name]):
            raise StateError(f"{path}: damaged: '{name}' is not {n} numbers")
    if len(st["history"]) != st["stage_gen"] or not all(
            isinstance(h, dict) and isinstance(h.get("fs"), list) and isinstance(h.get("xs"), str) for h in st["history"]):
        raise StateError(f"{path}: damaged: 'history' does not hold the {st['stage_gen']} generations of the stage")
    return st


def rebuild_es(state: dict, make_es, path: Path):
    """The stage's optimiser, exactly: a new one from its seed and start, then every saved
    generation's ask (checked against the recorded candidates) and tell (the recorded values)."""
    es = make_es(state["stage_start"], state["stage"])
    for g, rec in enumerate(state["history"], 1):
        es.stop()  # as the search loop calls it before each ask
        xs = es.ask()
        if xs_digest(xs) != rec["xs"]:
            raise StateError(f"{path}: generation {g} of stage {state['stage'] + 1} does not replay to the candidates "
                             "it recorded (another cma version, or a damaged state); use --restart")
        es.tell(xs, [float(f) for f in rec["fs"]])
    return es


def trim_log(path: Path, header: list[str], last_gen: int) -> None:
    """Keep the log rows of generations up to the saved state's (a generation logged but not
    saved is run again, and logged again)."""
    rows = []
    if path.exists():
        with path.open(newline="") as f:
            for row in csv.reader(f):
                try:
                    if row != header and int(row[1]) <= last_gen:
                        rows.append(row)
                except (IndexError, ValueError):
                    continue

    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(header)
    w.writerows(rows)
    atomic.write_text(path, buf.getvalue())


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("config", type=Path)
    ap.add_argument("--out", type=Path, default=None, help="default results/calibration/<config name>")
    ap.add_argument("--generations", type=int, default=None, help="per stage")
    ap.add_argument("--population", type=int, default=None)
    ap.add_argument("--duration", type=float, default=None, help="seconds simulated per candidate (every stage)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--restart", action="store_true", help="discard a saved state and start again")
    ap.add_argument("--until", type=int, default=None, metavar="GEN",
                    help="end the search after global generation GEN (counted over all stages), then finish")
    ap.add_argument("--apply", type=Path, default=None, help="write the best candidate to this model file and stop")
    a = ap.parse_args(argv)
    try:
        cfg = load_config(a.config)
    except ConfigError as e:
        print(f"calibrate: {e}", file=sys.stderr)
        return 2
    if a.population:
        cfg.population = a.population
    for st in cfg.stages:
        if a.generations is not None:
            st.generations = a.generations
        if a.duration:
            st.duration = a.duration
    out = a.out or ROOT / "results" / "calibration" / a.config.name.split(".")[0]
    out.mkdir(parents=True, exist_ok=True)
    state_file = out / "state.json"
    old_pickle = out / "state.pkl"  # the format before: never read (loading a pickle can run code)

    if a.apply:
        if not state_file.exists():
            print(f"calibrate: no calibration in {out} to apply (no {state_file.name}"
                  f"{'; state.pkl is of the old format, which is not read' if old_pickle.exists() else ''})",
                  file=sys.stderr)
            return 2
        try:
            saved = load_state(state_file, cfg)
        except StateError as e:
            print(f"calibrate: {e}", file=sys.stderr)
            return 2
        fin = saved.get("finish")
        write_overlay(cfg, saved["best_x"], saved["best_gen"], a.apply, saved["best_f"],
                      fin if fin and fin.get("gen") == saved["best_gen"] else None)
        print(f"calibrate: wrote {a.apply} (generation {saved['best_gen']}, objective {saved['best_f']:.4f})")
        return 0


    try:
        tree = resolved_model(cfg.model)
        x0 = [f.to_unit(f.start if f.start is not None else float(get_path(tree, f.paths[0])) / (f.factors or [1.0])[0])
              for f in cfg.free]
    except (ConfigError, KeyError, IndexError, TypeError) as e:
        print(f"calibrate: {cfg.model}: a free parameter path does not resolve: {e}", file=sys.stderr)
        return 2

    def make_es(start: list[float], k: int):
        return cma.CMAEvolutionStrategy(start, cfg.stages[k].sigma0, {"bounds": [0, 1], "seed": cfg.seed + k,
                                                                      "popsize": cfg.population, "verbose": -9})

    def new_stage(k: int, start: list[float], prev: dict | None) -> dict:
        base = prev or {"evals": 0, "wall": 0.0, "gen": 0}
        return {"format": STATE_FORMAT, "digest": cfg.digest(k), "settings": settings_of(cfg), "stage": k,
                "stage_gen": 0, "gen": base["gen"], "evals": base["evals"], "wall": base["wall"], "best_f": math.inf,
                "best_x": list(start), "best_gen": base["gen"], "stage_start": list(start), "history": [],
                "es": make_es(start, k)}

    gen_log, eval_log = out / "generations.csv", out / "evaluations.csv"
    if a.restart:
        state_file.unlink(missing_ok=True)
        old_pickle.unlink(missing_ok=True)
    if state_file.exists():
        try:
            state = load_state(state_file, cfg)
            changed = changed_settings(state["settings"], settings_of(cfg), state["stage"])
            if changed:
                raise StateError(f"{state_file} was searched with other settings: {'; '.join(changed)}. Resume with "
                                 "the same ones, or start again with --restart")
            if state["digest"] != cfg.digest(state["stage"]):
                raise StateError(f"{state_file} belongs to another configuration; use --restart")
            state["es"] = rebuild_es(state, make_es, state_file)
        except StateError as e:
            print(f"calibrate: {e}", file=sys.stderr)
            return 2
        state["settings"] = settings_of(cfg)  # the stage in progress may have another budget now
        trim_log(gen_log, GEN_HEADER, state["gen"])
        trim_log(eval_log, EVAL_HEADER, state["gen"])
        print(f"calibrate: resuming {out}: stage {state['stage'] + 1} ({cfg.stages[state['stage']].name}), "
              f"generation {state['gen'] + 1}", file=sys.stderr)
    elif old_pickle.exists():
        print(f"calibrate: {old_pickle} is a state of the old pickle format, which is not read (loading a pickle "
              "can run code); use --restart to start again", file=sys.stderr)
        return 2
    else:
        state = new_stage(0, x0, None)
        trim_log(gen_log, GEN_HEADER, 0)
        trim_log(eval_log, EVAL_HEADER, 0)
    with gen_log.open("a", newline="") as gf, eval_log.open("a", newline="") as ef, ThreadPoolExecutor(a.jobs) as pool:
        gw, ew = csv.writer(gf), csv.writer(ef)
        while True:
            k = state["stage"]
            st, es = cfg.stages[k], state["es"]
            if a.until is not None and state["gen"] >= a.until:
                print(f"calibrate: --until {a.until}: the search ends at generation {state['gen']} "
                      f"(stage {k + 1}, {st.name})", file=sys.stderr)
                break
            if state["stage_gen"] >= st.generations or es.stop():
                if k + 1 >= len(cfg.stages):
                    break
                print(f"calibrate: stage {k + 1} ({st.name}) done; stage {k + 2} ({cfg.stages[k + 1].name}) starts "
                      f"from its best", file=sys.stderr)
                # rounded, so that a rerun starts the next stage from the same point to the bit
                state = new_stage(k + 1, [round(float(z), 12) for z in state["best_x"]], state)
                continue
            t0 = time.monotonic()
            xs = es.ask()
            results = list(pool.map(lambda x: evaluate(cfg, st, x, tree, a.config.parent), xs))
            fs = [r[0] for r in results]
            errors = [d.get("error") for r in results for d in r[1].values() if d.get("error")]
            if len(errors) == len(xs) * len(st.conditions):
                print(f"calibrate: every candidate was refused by build/taga: {errors[0]}", file=sys.stderr)
                return 2
            es.tell(xs, fs)
            state["history"].append({"fs": [float(f) for f in fs], "xs": xs_digest(xs)})
            state["gen"] += 1
            state["stage_gen"] += 1
            state["evals"] += len(xs) * len(st.conditions)
            dt = time.monotonic() - t0
            state["wall"] += dt
            i = min(range(len(fs)), key=fs.__getitem__)
            if fs[i] < state["best_f"]:
                state.update(best_f=fs[i], best_x=[float(z) for z in xs[i]], best_gen=state["gen"], best_terms=results[i][1])
                write_overlay(cfg, xs[i], state["gen"], out / "best.yaml", fs[i])
                write_overlay(cfg, xs[i], state["gen"], out / f"best-{st.name}.yaml", fs[i])
            for c, (x, r) in enumerate(zip(xs, results)):
                ew.writerow([k + 1, state["gen"], c, f"{r[0]:.6g}", json.dumps(r[1]),
                             json.dumps([round(float(z), 12) for z in x])])
            med = statistics.median(fs)
            rate = len(xs) * len(st.conditions) / dt
            gw.writerow([k + 1, state["gen"], state["evals"], f"{fs[i]:.6g}", f"{med:.6g}", f"{state['best_f']:.6g}",
                         f"{state['wall']:.1f}", f"{rate:.2f}"])
            for f in (gf, ef):  # the rows are on disk before the state that counts them
                f.flush()
                os.fsync(f.fileno())
            save_state(state_file, state)
            print(f"calibrate: stage {k + 1}/{len(cfg.stages)} ({st.name}) generation {state['stage_gen']}/"
                  f"{st.generations}  best {fs[i]:.4f}  median {med:.4f}  best of the stage {state['best_f']:.4f} "
                  f"(gen {state['best_gen']})  {rate:.2f} evals/s", file=sys.stderr)
        if cfg.finish and state.get("finish", {}).get("gen") != state["best_gen"]:
            state["finish"] = run_finish(cfg, state, tree, a.config.parent, pool)
            state["evals"] += state["finish"]["evals"]
            state["wall"] += state["finish"]["wall"]
            save_state(state_file, state)
        if state.get("finish"):
            write_overlay(cfg, state["best_x"], state["best_gen"], out / "best.yaml", state["best_f"], state["finish"])
    print(f"calibrate: done: {state['evals']} evaluations in {state['wall']:.0f} s; best {state['best_f']:.4f} "
          f"at generation {state['best_gen']} of the last stage; {out / 'best.yaml'}", file=sys.stderr)
    print(json.dumps(state.get("best_terms", {}), indent=1))
    return 0


def run_finish(cfg: Config, state: dict, tree: dict, cal_dir: Path, pool: ThreadPoolExecutor) -> dict:
    """The finish steps on the best candidate, scored by the conditions of the stage reached."""
    st = cfg.stages[state["stage"]]
    t0 = time.monotonic()
    chosen: dict[str, Any] = {}
    notes, evals, f_best = [], 0, math.inf
    for fin in cfg.finish:
        base = finished_sets(cfg, state["best_x"], {"sets": chosen})
        scored = list(pool.map(lambda ang: (ang, evaluate_sets(cfg, st, {**base, **fin.sets(ang)}, tree, cal_dir)),
                               fin.angles))
        evals += len(fin.angles) * len(st.conditions)
        for ang, (f, _d) in scored:
            print(f"calibrate: finish {fin.name}: {fin.magnitude:g} at {ang:g} deg: objective {f:.4f}",
                  file=sys.stderr)
        ang, (f_best, detail) = min(scored, key=lambda r: (r[1][0], r[0]))
        chosen.update(fin.sets(ang))
        notes.append(f"{fin.name} {fin.magnitude:g} at {ang:g} deg (scan of {len(fin.angles)} directions, "
                     f"stage {st.name})")
        state["best_terms"] = detail
    return {"gen": state["best_gen"], "sets": chosen, "f": f_best, "note": "; ".join(notes), "evals": evals,
            "wall": time.monotonic() - t0}


if __name__ == "__main__":
    sys.exit(main())
