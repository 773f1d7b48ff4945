"""The documented scan of Taga's 1991 walker over u0 and the ankle gains (and nothing else).

The 1991 model is to walk 20 s at u0 = 5.5 with the ankle gains p_af = 10,
p_ae = 124; where our engine needs other values they are found by this scan. Each grid point
is one 20 s run of params/models/taga1991.yaml with u0 and both sides' ankle gains set.

    .venv/bin/python -m pipeline.taga.sweeps.scan1991 --out results/scan1991.csv
"""
from __future__ import annotations

import argparse
import csv
import itertools
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from ..analysis.sweep import grid
from ..client import atomic
from ..client.runner import ROOT, run

MODEL = ROOT / "params" / "models" / "taga1991.yaml"
FIELDS = ["u0", "p_af", "p_ae", "outcome", "simulated_time", "distance", "mean_speed",
          "stride_period", "cycles"]


def ankle_sets(u0: float, paf: float, pae: float) -> dict[str, float]:
    sets = {"neurons.u0": u0}
    for side in ("r", "l"):
        sets[f"muscles.{side}_ankle_flexor.terms.0.gain"] = paf
        sets[f"muscles.{side}_ankle_extensor.terms.0.gain"] = pae
    return sets


def one(point: tuple[float, float, float], duration: float) -> dict:
    u0, paf, pae = point
    s = run([MODEL], {**ankle_sets(u0, paf, pae), "run.duration": duration})
    return {"u0": u0, "p_af": paf, "p_ae": pae, **{k: s.get(k) for k in FIELDS[3:]}}


def frange(spec: str) -> list[float]:
    """'a:b:step' or 'a,b,c'."""
    if ":" in spec:
        a, b, st = map(float, spec.split(":"))
        return grid(a, b, st)
    return [float(x) for x in spec.split(",")]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--u0", default="2:12:0.5", help="u0 values, a:b:step or a,b,c")
    ap.add_argument("--paf", default="0,5,10,20,50,100", help="ankle flexor gains")
    ap.add_argument("--pae", default="0:300:25", help="ankle extensor gains")
    ap.add_argument("--duration", type=float, default=20.0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", type=Path, default=ROOT / "results" / "scan1991.csv")
    a = ap.parse_args(argv)
    grid = list(itertools.product(frange(a.u0), frange(a.paf), frange(a.pae)))
    a.out.parent.mkdir(parents=True, exist_ok=True)
    tmp = a.out.with_suffix(".csv.part")
    t0 = time.monotonic()
    rows = []
    with ThreadPoolExecutor(a.jobs) as ex, tmp.open("w", newline="") as f:
        w = csv.DictWriter(f, FIELDS)
        w.writeheader()
        for i, r in enumerate(ex.map(lambda p: one(p, a.duration), grid), 1):
            w.writerow(r)
            rows.append(r)
            if i % 20 == 0 or i == len(grid):
                walk = sum(x["outcome"] == "walking" for x in rows)
                print(f"\rscan1991: {i}/{len(grid)} runs, {walk} walking, "
                      f"{i / (time.monotonic() - t0):.1f} runs/s", end="", file=sys.stderr)
    print(file=sys.stderr)
    atomic.finish_file(tmp, a.out)  # fsync, rename, fsync the folder
    for r in rows:
        if r["outcome"] == "walking":
            print(f"walking: u0={r['u0']} p_af={r['p_af']} p_ae={r['p_ae']} speed={r['mean_speed']:.3f} "
                  f"period={r['stride_period']:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
