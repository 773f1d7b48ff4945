"""Speed of the simulator: steps per second and real-time factor of a 10 s run per model and
setting (`make bench`), the wall time of the whole pipeline from empty (`make bench-report`), what
the tests once asserted about cost (--costs) and the test suite's own time (--tests).
Each writes its own section of bench/RESULTS.md (and prints it), leaving the others as they were.
With --ref, every case runs alternately on the reference build and on this one (the machine's
speed drifts: only figures measured side by side compare), and the table gives both medians and
their ratio; `make bench REF=PATH` passes it.

    .venv/bin/python bench/bench.py [--repeats 3] [--duration 10] [--ref OLD_TAGA] [--cases WORD]
    .venv/bin/python bench/bench.py --report [--cores 2] [--quick]
    .venv/bin/python bench/bench.py --costs
    .venv/bin/python bench/bench.py --tests [--suites fast,all] [--ref-tree OTHER_CHECKOUT]

The tests assert behaviour only: a wall time depends on the machine's load, so what a test used
to assert about cost (the quick report under 180 s, a refusal "at once") is measured here, with
the limit the test had, and the machine's load average beside it.
"""
from __future__ import annotations

import argparse
import datetime as dt
import fcntl
import os
import platform
import re
import resource
import shlex
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from pipeline.taga import pconfig
from pipeline.taga.client.runner import ROOT, run, taga_bin
from pipeline.taga.run import stamps

M91 = "params/models/taga1991.yaml"
M95 = "params/models/taga1995-human-card.yaml"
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


def cpu_name() -> str:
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


def timed(cmd: list[str], cwd: Path = ROOT, **kw) -> tuple[subprocess.CompletedProcess, float, float]:
    """Run cmd; its wall time and the CPU time (user + system) of every process it started."""
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd, **kw)
    wall = time.monotonic() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return p, wall, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)


def load() -> str:
    return " ".join(f"{x:.1f}" for x in os.getloadavg())


def cost_section() -> str:
    """What the tests asserted about cost before they asserted behaviour only: each
    case as its test runs it, its wall time against the limit the test had."""
    py, taga = sys.executable, str(taga_bin())
    build = os.path.relpath(taga_bin().parent, ROOT)
    rows = []

    def row(what: str, test: str, limit: float, wall: float, cpu: float, ok: bool) -> None:
        rows.append(f"| {what} | `{test}` | {limit:g} | {wall:.2f} | {cpu:.2f} | {'yes' if ok else 'NO'} | {load()} |")
        print(f"bench: {what}: {wall:.2f} s wall, {cpu:.2f} s CPU", file=sys.stderr)

    with tempfile.TemporaryDirectory(prefix="taga-bench-costs-") as tmp:
        t = Path(tmp)
        res = t / "quick"
        p, wall, cpu = timed(["make", f"BUILD={build}", "report", "QUICK=1", f"RESULTS={res}"])
        row("`make report QUICK=1` from an empty folder", "test_pipeline.py::quick", 180, wall, cpu,
            p.returncode == 0)
        big = t / "big.yaml"
        with big.open("w") as f:
            f.write("neurons:\n  u0: 5.5\n")
            f.write(("# " + "x" * 1021 + "\n") * 20 * 1024)
        p, wall, cpu = timed([taga, "run", M91, str(big), "--out", str(t / "big")])
        row("a 20 MB parameter file refused", "test_hardening.py::test_size_limit", 5, wall, cpu, p.returncode == 2)
        first = subprocess.Popen([taga, "run", M91, "--duration", "60", "--out", str(t / "busy"), "--quiet"], cwd=ROOT)
        try:
            while not (t / ".busy.taga-tmp").exists():
                time.sleep(0.02)
            p, wall, cpu = timed([taga, "run", M91, "--duration", "0.2", "--out", str(t / "busy")])
        finally:
            first.kill()
            first.wait()
        row("a second run into a folder in use refused", "test_hardening.py::test_second_run_into_same_out_fails_at_once",
            10, wall, cpu, p.returncode == 1)
        cfg = pconfig.load({"quick": "1", "results": str(t / "cache")})
        key = pconfig.naming.encode({"factor": 1.0})
        fake = t / "sleeping-taga"
        fake.write_text(f'#!/bin/bash\n[ "$1" = run ] && exec sleep 60\nexec {shlex.quote(taga)} "$@"\n')
        fake.chmod(0o755)
        p, wall, cpu = timed([py, "-m", "pipeline.taga.run.run_one", "--model", cfg["model"], "--scenario",
                              "params/thesis/robustness-feedback.yaml", "--out", str(t / "cache" / "run"),
                              *shlex.split(stamps.args(cfg, "robustness-feedback", key)), "--timeout", "1.5"],
                             env={**os.environ, "TAGA_BIN": str(fake)})
        row("a run past its 1.5 s timeout recorded", "test_cache.py::test_a_run_past_its_timeout_is_recorded_as_timeout",
            30, wall, cpu, p.returncode == 0)
        for target, folder, extra in (("report", t / "locked", ["QUICK=1", f"RESULTS={t / 'locked'}"]),
                                      ("calibrate", t / "cal", [f"CAL_ARGS=--out {t / 'cal'}",
                                                                f"CAL_APPLY={t / 'other.yaml'}"])):
            folder.mkdir()
            with open(folder / ".lock", "w") as f:
                fcntl.flock(f, fcntl.LOCK_EX)
                p, wall, cpu = timed(["make", f"BUILD={build}", target, *extra])
            test = ("test_pipeline.py::test_a_second_make_on_the_same_results_is_refused_at_once" if target == "report"
                    else "test_calibrate.py::test_make_calibrate_applies_the_folder_it_searched_and_holds_its_lock")
            row(f"a second `make {target}` on a folder in use refused", test, 60, wall, cpu, p.returncode != 0)
    return "\n".join([
        "## What the tests no longer assert about cost",
        "",
        f"`bench/bench.py --costs`, {dt.date.today().isoformat()}: each case as its test runs it (the test now",
        "asserts its behaviour only, with a generous subprocess timeout as a hang guard); the limit is",
        f"the wall time the test once asserted. Machine: {cpu_name()}, {os.cpu_count()} cores; the load",
        "average (1, 5, 15 min) as each case ended.",
        "",
        "| case | test | former limit (s) | wall (s) | CPU (s) | as expected | load |",
        "|---|---|---|---|---|---|---|",
        *rows,
    ])


SUITES = {"fast": ("make test-fast", ["test-fast"]), "all": ("make test", ["test"])}
# the test suite's targets on 2 idle cores: (wall, CPU) in seconds
TARGETS = {"fast": (60, 45), "all": (360, 480)}


def durations(out: str, n: int) -> list[str]:
    """The n slowest entries of pytest's --durations report."""
    m = re.search(r"slowest \d+ durations =+\n(.*?)\n(?:\(|=|\d+ passed)", out, re.S)
    return [ln for ln in (m.group(1).splitlines() if m else []) if ln.strip()][:n]


def test_section(suites: list[str], ref_tree: Path | None = None) -> str:
    """The test suite's own time: `make test-fast`, `make test` (wall, and the CPU of every
    process make started), with their slowest tests. With ref_tree (another checkout, built), each
    target runs there first and then here, so that the two are measured side by side."""
    build = os.path.relpath(taga_bin().parent, ROOT)
    trees = ([("reference", ref_tree)] if ref_tree else []) + [("this tree", ROOT)]
    rows, slow = [], []
    for name in suites:
        label, target = SUITES[name]
        for tree_name, tree in trees:
            before = load()
            p, wall, cpu = timed(["make", f"BUILD={build}", *target, "PYTEST_ARGS=--durations=12"], cwd=tree)
            summary = next((ln.strip("= ") for ln in reversed(p.stdout.splitlines())
                            if " passed" in ln or " failed" in ln), "?")
            if p.returncode:  # the figures are still written; what failed is shown
                sys.stderr.write(p.stdout[-6000:] + p.stderr[-3000:])
            tw, tc = TARGETS[name]
            within = "yes" if wall <= tw and cpu <= tc else "no"
            where = f" ({tree_name}: {tree.name})" if ref_tree else ""
            rows.append(f"| `{label}`{where} | {wall:.0f} | {cpu:.0f} | {tw} / {tc} | {within} | {summary} | "
                        f"{before} | {load()} |")
            print(f"bench: {label}{where}: {wall:.0f} s wall, {cpu:.0f} s CPU ({summary})", file=sys.stderr)
            slow += [f"- `{label}`{where}:", "", "```", *durations(p.stdout, 12), "```", ""]
    return "\n".join([
        "## The test suite",
        "",
        f"`bench/bench.py --tests`, {dt.date.today().isoformat()}: each target from a built tree (the C unit",
        "tests and pytest), wall time and the CPU time (user + system) of every process it started;",
        "the target is the suite's budget (wall / CPU, on 2 idle cores); the load average (1, 5, 15 min) before",
        f"and after. Machine: {cpu_name()}, {os.cpu_count()} cores."
        + (f" Side by side with the checkout `{ref_tree.name}` (`--ref-tree`), each target there first." if ref_tree else ""),
        "",
        "| target | wall (s) | CPU (s) | target (s) | within | pytest | load before | load after |",
        "|---|---|---|---|---|---|---|---|",
        *rows,
        "",
        "The slowest tests of each (pytest --durations):",
        "",
        *slow,
    ])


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
    ap.add_argument("--costs", action="store_true", help="time what the tests once asserted about cost instead")
    ap.add_argument("--tests", action="store_true", help="time the test suite instead (make test-fast, make test)")
    ap.add_argument("--suites", default="fast,all", help="with --tests: which of fast, all (default both)")
    ap.add_argument("--ref-tree", type=Path, default=None,
                    help="with --tests: another built checkout (the previous main), each target run there first")
    a = ap.parse_args(argv)
    if a.costs or a.tests:
        name, text = ("costs", cost_section()) if a.costs else ("tests", test_section([x for x in a.suites.split(",") if x], a.ref_tree.resolve() if a.ref_tree else None))
        write_section(a.out, name, text)
        print(text)
        return 0
    if a.report:
        rows = [report_timing(a.cores, True)] if a.quick else []
        rows.append(report_timing(a.cores, False, a.results))
        text = "\n".join([
            "## The pipeline",
            "",
            "`make bench-report` (bench/bench.py --report): `make report` from an empty results folder on",
            f"{a.cores} cores, wall time and the CPU time of every process it started. Machine: {cpu_name()}.",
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
        f"trace.csv, the median of {a.repeats} runs. Machine: {cpu_name()}, {platform.machine()}; `{version}`.",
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
