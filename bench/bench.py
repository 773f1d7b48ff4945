"""Speed of the simulator: steps per second and real-time factor of a 10 s run per model and
setting (`make bench`), and the wall time of the whole pipeline from empty (`make bench-report`).
Each writes its own section of bench/RESULTS.md (and prints it), leaving the other section as it was.
With --ref, every case runs alternately on the reference build and on this one (the machine's
speed drifts: only figures measured side by side compare), and the table gives both medians and
their ratio; `make bench REF=PATH` passes it.

    .venv/bin/python bench/bench.py [--repeats 3] [--duration 10] [--ref OLD_TAGA] [--cases WORD]
    .venv/bin/python bench/bench.py --report [--cores 2] [--quick]
"""
from __future__ import annotations

import argparse
import datetime as dt
import platform
import statistics
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
from pipeline.taga.runner import run, taga_bin  # noqa: E402

M91 = "params/models/taga1991.yaml"
M95 = "params/models/taga1995.yaml"
CASES = [
    ("taga1991, defaults (ball joints + projection)", M91, {}),
    ("taga1991, ODE hinges + plane-2d joint", M91, {"numerics.planar": "hinge_plane2d"}),
    ("taga1995, defaults (dt 0.13 ms, dWorldStep, merged feet, ball joints + projection)", M95, {}),
    ("taga1995, ODE hinges + plane-2d joint", M95, {"numerics.planar": "hinge_plane2d"}),
    ("taga1995, ODE fixed joints in the feet", M95, {"numerics.fixed_joints": "joint"}),
    ("taga1995, ODE hinges, plane-2d and fixed joints (the thesis's joints)", M95,
     {"numerics.planar": "hinge_plane2d", "numerics.fixed_joints": "joint"}),
    ("taga1995, dWorldQuickStep (20 iterations)", M95, {"numerics.stepper": "quick_step"}),
    ("taga1995, CPG by CVODE (dense, rtol 1e-8)", M95, {"numerics.cpg_integrator": "cvode"}),
    ("taga1995, CPG by CVODE (diagonal, rtol 1e-8)", M95,
     {"numerics.cpg_integrator": "cvode", "numerics.cvode.linear_solver": "diagonal"}),
    ("taga1995, CPG by CVODE (dense, rtol 1e-6)", M95,
     {"numerics.cpg_integrator": "cvode", "numerics.cvode.rtol": 1e-6, "numerics.cvode.atol": 1e-8}),
]


def cpu() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def write_section(path: Path, name: str, text: str) -> None:
    """Replace the section between `<!-- name -->` markers in path (append it if absent)."""
    begin, end = f"<!-- {name} -->", f"<!-- /{name} -->"
    block = f"{begin}\n{text.rstrip()}\n{end}\n"
    old = path.read_text() if path.exists() else "# Benchmarks\n\n"
    pat = re.compile(re.escape(begin) + ".*?" + re.escape(end) + "\n?", re.S)
    new = pat.sub(lambda _m: block, old) if pat.search(old) else old.rstrip() + "\n\n" + block
    tmp = path.with_suffix(".tmp")
    tmp.write_text(new)
    tmp.replace(path)


def count_runs(results: Path) -> int:
    return sum(1 for _ in (results / "runs").rglob("summary.json"))


def report_timing(cores: int, quick: bool, keep: Path | None = None) -> str:
    """Run `make report` from an empty results folder and time it (kept if `keep` names it)."""
    if keep is not None and keep.exists() and any(keep.iterdir()):
        raise SystemExit(f"bench: --results {keep} is not empty; the timing is from an empty folder")
    tmp = keep.resolve() if keep is not None else Path(tempfile.mkdtemp(prefix="taga-bench-report-"))
    try:
        cmd = ["make", "-C", str(ROOT), "report", f"CORES={cores}", f"QUICK={int(quick)}", f"RESULTS={tmp}"]
        t0 = time.monotonic()
        cpu0 = os.times()
        proc = subprocess.run(cmd, capture_output=True, text=True)
        wall = time.monotonic() - t0
        cpu1 = os.times()
        if proc.returncode != 0:
            sys.stderr.write(proc.stdout[-4000:] + proc.stderr[-4000:])
            raise SystemExit(f"bench: {' '.join(cmd)} failed (exit {proc.returncode})")
        cpu = (cpu1.children_user - cpu0.children_user) + (cpu1.children_system - cpu0.children_system)
        runs = count_runs(tmp)
        label = "make report QUICK=1" if quick else "make report"
        return (f"| `{label}` | {cores} | {runs} | {wall / 60:.1f} | {cpu / 60:.1f} | "
                f"{dt.date.today().isoformat()} |")
    finally:
        if keep is None:
            shutil.rmtree(tmp, ignore_errors=True)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--duration", type=float, default=10.0)
    ap.add_argument("--out", type=Path, default=ROOT / "bench" / "RESULTS.md")
    ap.add_argument("--ref", type=Path, default=None, help="a reference build of taga, run alternately")
    ap.add_argument("--cases", default="", help="only the cases whose label contains one of these texts (separated by |)")
    ap.add_argument("--report", action="store_true", help="time `make report` from empty instead")
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--quick", action="store_true", help="with --report: QUICK=1 as well as the full report")
    ap.add_argument("--results", type=Path, default=None,
                    help="with --report: run the full report into this (empty) folder and keep it")
    a = ap.parse_args(argv)
    if a.report:
        rows = [report_timing(a.cores, True)] if a.quick else []
        rows.append(report_timing(a.cores, False, a.results))
        text = "\n".join([
            "## The pipeline",
            "",
            f"`make bench-report` (bench/bench.py --report): `make report` from an empty results folder on",
            f"{a.cores} cores, wall time and the CPU time of every process it started. Machine: {cpu()}.",
            "",
            "| command | cores | runs | wall (min) | CPU (min) | date |",
            "|---|---|---|---|---|---|",
            *rows,
        ])
        write_section(a.out, "pipeline", text)
        print(text)
        return 0
    version = subprocess.run([str(taga_bin()), "--version"], capture_output=True, text=True).stdout.strip()
    bins = [taga_bin()] + ([a.ref.resolve()] if a.ref else [])
    rows = []
    for label, model, sets in CASES:
        if a.cases and not any(c.strip() in label for c in a.cases.split("|")):
            continue
        costs: dict[Path, list[float]] = {b: [] for b in bins}
        res = []
        for _ in range(a.repeats):
            for b in bins:  # alternately, so that both see the same machine
                r = run([ROOT / model], {**sets, "run.duration": a.duration}, binary=b)
                costs[b].append(r["step_cost_us"])
                res.append(r)
        cost = statistics.median(costs[bins[0]])
        ref = statistics.median(costs[bins[1]]) if a.ref else None
        r0 = res[0]
        rows.append((label, r0["outcome"], r0["simulated_time"], cost, 1e6 / cost, r0["dt"] / (cost * 1e-6),
                     cost * 1e-6 / r0["dt"], ref))
        print(f"bench: {label}: {cost:.2f} us/step, {r0['dt'] / (cost * 1e-6):.1f}x real time ({r0['outcome']})"
              + (f"; reference {ref:.2f} us/step, {ref / cost:.3f}x" if ref else ""), file=sys.stderr)
    refcols = " reference us per step | speed-up |" if a.ref else ""
    lines = [
        "## The simulator",
        "",
        f"`make bench` (bench/bench.py), {dt.date.today().isoformat()}: {a.duration:g} s simulated per run, without",
        f"trace.csv, the median of {a.repeats} runs. Machine: {cpu()}, {platform.machine()}; `{version}`.",
        "The step cost is the wall time of the stepping loop divided by the steps (summary.json",
        "`step_cost_us`); a run that falls stops half a second after the fall.",
    ]
    if a.ref:
        lines += [f"Reference: `{a.ref}`, run alternately with this build in the same loop; speed-up is the",
                  "reference's median step cost over this build's."]
    lines += [
        "",
        "| case | outcome | simulated (s) | us per step | steps per s | real-time factor | wall s per simulated s |"
        + refcols,
        "|---|---|---|---|---|---|---|" + ("---|---|" if a.ref else ""),
    ]
    for label, out, sim, cost, sps, rtf, wps, ref in rows:
        extra = f" {ref:.2f} | {ref / cost:.3f} |" if ref else ""
        lines.append(f"| {label} | {out} | {sim:.2f} | {cost:.2f} | {sps:,.0f} | {rtf:.1f} | {wps:.3f} |" + extra)
    text = "\n".join(lines) + "\n"
    write_section(a.out, "simulator", text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
