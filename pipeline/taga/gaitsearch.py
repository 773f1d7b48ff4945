"""CMA-ES for a human-like gait (issue 12 item 2), scored by the gait card (pipeline/taga/gaitobjective.py).

    .venv/bin/python -m pipeline.taga.gaitsearch params/calibration/taga1995-human.free.yaml
        [--out DIR] [--jobs 2] [--stage N] [--from-best FILE.json] [--minutes M] [--generations G]

An exploration beside `make calibrate` (pipeline/taga/calibrate.py, whose free-file format for
`parameters` it shares): each candidate is the free file's model with the searched values as
`--set`, run for the stage's duration with a 1 ms trace, and scored by its gait card; a
candidate that falls scores 1000 + 1000 x (1 - survived fraction) and its further conditions
are not run (a fall ends the simulation at once: outcome.stop_after_fall = 0). CMA-ES works in
the unit cube of the parameters (log scale where `log: true`), from the model's values (or
`start`), one stage after another, each from the best of the one before. Logs:
DIR/generations.csv, DIR/evaluations.csv; the best candidate so far: DIR/best.json (unit
point, values, terms) and DIR/best-<stage>.yaml (a parameter file that extends the model,
every value tagged `calibrated: <free file>, seed, stage, generation`). Runs under nice 10.
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import os
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any, Sequence

import yaml

from . import gait, gaitobjective, yamltext
from .calibrate import Free, get_path, resolved_model
from .runner import ROOT


def load_free(path: Path) -> dict:
    raw = yaml.safe_load(path.read_text())
    gaitobjective.SCALES.update({k: float(v) for k, v in (raw.get("scales") or {}).items()})
    free = []
    for p in raw["parameters"]:
        entries = p["paths"] if "paths" in p else [p["path"]]
        paths = [e["path"] if isinstance(e, dict) else e for e in entries]
        factors = [float(e.get("factor", 1.0)) if isinstance(e, dict) else 1.0 for e in entries]
        free.append(Free(p["name"], paths, float(p["lower"]), float(p["upper"]), bool(p.get("log", False)), factors,
                         float(p["start"]) if "start" in p else None))
    return {"raw": raw, "free": free, "model": (path.parent / raw["model"]).resolve(), "path": path,
            "seed": int(raw.get("seed", 1)), "population": int(raw.get("population", 16)), "stages": raw["stages"],
            "weights": {**gaitobjective.WEIGHTS, **(raw.get("weights") or {})}}


def sets_of(free: Sequence[Free], x: Sequence[float]) -> dict[str, float]:
    out: dict[str, float] = {}
    for f, z in zip(free, x):
        v = f.from_unit(z)
        for p, k in zip(f.paths, f.factors or [1.0] * len(f.paths)):
            out[p] = v * k
    return out


def start_point(free: Sequence[Free], tree: dict) -> list[float]:
    x = []
    for f in free:
        v = f.start if f.start is not None else float(get_path(tree, f.paths[0])) / (f.factors or [1.0])[0]
        x.append(f.to_unit(v))
    return x


def evaluate(cfg: dict, stage: dict, x: Sequence[float], checks: dict) -> tuple[float, dict]:
    base = sets_of(cfg["free"], x)
    total, detail = 0.0, {}
    conds = stage.get("conditions") or [{"name": "nominal"}]
    for i, c in enumerate(conds):
        sets = {**base, **(c.get("set") or {})}
        f, t, _ = gaitobjective.evaluate([cfg["model"]], sets, float(stage["duration"]), checks, weights=cfg["weights"])
        detail[c.get("name", str(i))] = {k: v for k, v in t.items() if k != "per_check"} | {"f": f}
        if "per_check" in t:
            detail[c.get("name", str(i))]["per_check"] = t["per_check"]
        total += f
        if f >= 1000.0 and i + 1 < len(conds):   # fell: the other conditions count as falls at t = 0
            total += 2000.0 * (len(conds) - i - 1)
            break
    return total / len(conds), detail


def write_best(cfg: dict, x: Sequence[float], dest: Path, stage: str, gen: int, f: float, detail: dict) -> None:
    rel = os.path.relpath(cfg["model"], dest.parent.resolve())
    try:
        cal = cfg["path"].resolve().relative_to(ROOT)
    except ValueError:
        cal = cfg["path"]
    tag = f"calibrated: {cal}, seed {cfg['seed']}, stage {stage}, generation {gen}"
    lines = [f"# Best candidate of the human-gait search ({cal}, seed {cfg['seed']}, stage {stage}, generation {gen},",
             f"# objective {f:.4f}: pipeline/taga/gaitobjective.py). Every value below is calibrated.",
             f"extends: {rel}", "set:", f'  source: "{tag}"']
    for p, v in sets_of(cfg["free"], x).items():
        lines.append(f"  {p}: {yamltext.text(v)}")
    part = dest.with_name(dest.name + ".part")
    part.write_text("\n".join(lines) + "\n")
    part.replace(dest)


def main(argv: list[str] | None = None) -> int:
    import cma  # noqa: PLC0415

    ap = argparse.ArgumentParser(prog="python -m pipeline.taga.gaitsearch", description=__doc__.split("\n\n")[0])
    ap.add_argument("free", type=Path)
    ap.add_argument("--out", type=Path, default=ROOT / "results" / "cal-human")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--stage", type=int, default=1, help="first stage to run (1-based)")
    ap.add_argument("--from-best", type=Path, default=None, help="start from this best.json's unit point")
    ap.add_argument("--minutes", type=float, default=60.0, help="wall-time budget of the whole search")
    ap.add_argument("--generations", type=int, default=None, help="override every stage's generations")
    ap.add_argument("--sigma0", type=float, default=None)
    a = ap.parse_args(argv)
    cfg = load_free(a.free)
    checks = gait.load_checks()
    a.out.mkdir(parents=True, exist_ok=True)
    tree = resolved_model(cfg["model"])
    x0 = start_point(cfg["free"], tree)
    if a.from_best:
        x0 = json.loads(a.from_best.read_text())["x"]
    t_start = time.time()
    genlog = (a.out / "generations.csv").open("a", newline="")
    evlog = (a.out / "evaluations.csv").open("a", newline="")
    gw, ew = csv.writer(genlog), csv.writer(evlog)
    pool = ThreadPoolExecutor(max_workers=a.jobs)
    for si in range(a.stage - 1, len(cfg["stages"])):
        st = cfg["stages"][si]
        name = st["name"]
        sigma = a.sigma0 if a.sigma0 is not None else float(st["sigma0"])
        es = cma.CMAEvolutionStrategy(x0, sigma, {"bounds": [0.0, 1.0], "popsize": cfg["population"],
                                                  "seed": cfg["seed"] + si, "verbose": -9})
        best_f, best_x = math.inf, list(x0)
        gens = a.generations or int(st["generations"])
        for g in range(gens):
            if (time.time() - t_start) / 60.0 > a.minutes:
                break
            xs = es.ask()
            t0 = time.time()
            res = list(pool.map(lambda x: evaluate(cfg, st, list(x), checks), xs))
            fs = [r[0] for r in res]
            es.tell(xs, fs)
            for k, (x, (f, d)) in enumerate(zip(xs, res)):
                ew.writerow([name, g, k, round(f, 4), json.dumps(d, separators=(",", ":")),
                             json.dumps([round(float(v), 6) for v in x])])
            i = min(range(len(fs)), key=fs.__getitem__)
            if fs[i] < best_f:
                best_f, best_x = fs[i], [float(v) for v in xs[i]]
                (a.out / "best.json").write_text(json.dumps({"stage": name, "generation": g, "f": best_f, "x": best_x,
                                                             "values": {f.name: f.from_unit(z) for f, z in zip(cfg["free"], best_x)},
                                                             "detail": res[i][1]}, indent=1))
                write_best(cfg, best_x, a.out / f"best-{name}.yaml", name, g, best_f, res[i][1])
            med = sorted(fs)[len(fs) // 2]
            d0 = next(iter(res[i][1].values()))
            gw.writerow([name, g, round(min(fs), 3), round(med, 3), round(best_f, 3), round(time.time() - t0, 1),
                         d0.get("passed"), round(d0.get("walked_s", 0), 2)])
            genlog.flush()
            evlog.flush()
            print(f"{name} gen {g}: best {min(fs):.2f} median {med:.2f} best-so-far {best_f:.2f} "
                  f"passed {d0.get('passed')} walked {d0.get('walked_s', 0):.1f} s ({time.time() - t0:.0f} s)", flush=True)
        x0 = best_x
    pool.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
