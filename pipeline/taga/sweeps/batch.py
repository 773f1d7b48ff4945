"""Batches: one pipeline job runs many simulations (one job per run cost more than the runs).

A *step* is a list of runs the plan names at once: the coarse grid of a sweep, its refinement
(known when the coarse step is judged), the dense-solver checks of the CVODE sweep's edges
(known when that sweep is judged), the single runs, the traced runs, the time-step runs, the
integrator runs. A step's runs are dealt to ceil(n / batch_size) batches (at least batch_jobs
when it has that many runs, so that the cores share even a small step): batch `STEP.J` holds
every k-th run from the J-th. A batch is one job of rule `run` (pipeline/rules/runs.smk), so
Snakemake schedules tens of jobs instead of one per run; its output is a manifest,
`<results>/batches/STEP.J.json`, that lists its runs. Every run is still its own `taga`
process with its own timeout, into its own folder `runs/<scenario>/<key>/` with its own
run.log, and a failed or killed simulation is recorded in its summary.json as before
(pipeline/taga/run/run_one.py, called here in one Python process for the whole batch).

The cache stays by content and per run: the rule's params are every run's parameter hash and
arguments (stamps.content, stamps.args), so a changed parameter reruns its batch, and the
batch reruns only the runs whose summary is not the valid one for their parameters (missing,
invalid, another run's hash or version, killed, timed out under a smaller limit, traced
without a trace). A run belongs to exactly one batch: the static steps own their runs in the
order above (a traced run that is also a point of a coarse grid belongs to the grid), and a
step known later leaves out the runs an earlier step owns; its consumers then wait for those
batches too.

    python -m pipeline.taga.sweeps.batch --batch STEP.J --out MANIFEST [--results DIR] [--quick 0|1] [--model M]

Step names: `coarse.KIND.NAME`, `fine.KIND.NAME`, `dense.robustness-cvode.NAME` (KIND one of
robustness, slopes, gravity, robustness-cvode, robustness-joints), `single`, `traced`, `timestep`,
`integrators`, `joints` (the steady walk with the thesis's joints, pipeline/taga/joints.py),
`pushbase` (the unpushed walk of the push-phase map), `coarse.pushmap.map` (its grid, known once
the phases are), `edge.KIND.NAME` (a slope or gravity sweep's last surviving run and first
failure again with a trace, known once its range is: config `illustrate`). `fine.KIND.NAME` names no batch: a sweep's search after its coarse grid runs in
search jobs (pipeline/taga/sweeps/search.py, rule sweep_search), one per bisection or extension, whose
results list the runs they made.
"""
from __future__ import annotations

import argparse
import contextlib
import fcntl
import json
import math
import shlex
import signal
import sys
from pathlib import Path
from typing import Callable, Iterable, Iterator

from .. import joints, pconfig
from ..client import atomic, naming, safejson
from ..client.runner import ROOT
from ..run import run_one, stamps, validate
from . import pushmap

# (kind, name, stage) -> the JSON of a sweep's checkpoint: stage "coarse" is
# sweeps/KIND/NAME.coarse.json (what to search: pipeline/taga/sweeps/search.py), "range" is
# sweeps/KIND/NAME.json, "phases" sweeps/pushmap/NAME.phases.json (the push-phase map's times).
Reader = Callable[[str, str, str], dict]

STATIC = ("single", "traced", "timestep", "integrators", "joints", "pushbase")


def file_reader(results: str | Path) -> Reader:
    """A Reader of the checkpoints' files under `results` (for a batch job, which runs after them)."""
    base = Path(results) if Path(results).is_absolute() else ROOT / results

    def read(kind: str, name: str, stage: str) -> dict:
        f = base / "sweeps" / kind / (f"{name}.{stage}.json" if stage in ("coarse", "phases") else f"{name}.json")
        return safejson.read_object(f)
    return read


sweeps = pconfig.sweeps  # every sweep of the plan, as (kind, name)


def coarse_runs(cfg: dict, kind: str, name: str) -> list[str]:
    return {"robustness": pconfig.robustness_coarse, "slopes": pconfig.slope_coarse, "gravity": pconfig.gravity_coarse,
            "robustness-cvode": pconfig.robustness_coarse_cvode, joints.KIND: joints.coarse_runs}[kind](cfg, name)


def search_outputs(cfg: dict, kind: str, name: str, read: Reader) -> list[str]:
    """The search jobs' results of a sweep (step `fine.KIND.NAME`): one per task of its coarse
    checkpoint (a bisection or an extension, pipeline/taga/sweeps/search.py), each listing its runs."""
    return [f"{cfg['results']}/sweeps/{kind}/{name}.search.{j}.json" for j in range(len(read(kind, name, "coarse")["tasks"]))]


def dense_runs(cfg: dict, name: str, read: Reader) -> list[str]:
    return pconfig.robustness_cvode_dense(cfg, name, read("robustness-cvode", name, "range"))


def _static_lists(cfg: dict) -> list[tuple[str, list[str]]]:
    lists = [(f"coarse.{k}.{n}", coarse_runs(cfg, k, n)) for k, n in sweeps(cfg)]
    lists += [("single", pconfig.single_runs(cfg)), ("traced", pconfig.traced_runs(cfg)),
              ("timestep", pconfig.timestep_runs(cfg)), ("integrators", pconfig.integrator_runs(cfg)),
              ("joints", joints.steady_runs(cfg))]
    # the unpushed walk that gives the push-phase map its phases
    lists.append(("pushbase", [pushmap.base_run(cfg)] if cfg.get("pushmap") else []))
    return lists


def _deal(step: str, runs: list[str], cfg: dict) -> list[tuple[str, str]]:
    """(run, batch) of a step's own runs: every k-th run from the J-th goes to batch STEP.J."""
    n = len(runs)
    if not n:
        return []
    k = max(math.ceil(n / cfg.get("batch_size", 1)), min(n, cfg.get("batch_jobs", 1)))
    return [(r, f"{step}.{i % k}") for i, r in enumerate(runs)]


_PLAN: dict[str, tuple[dict[str, list[str]], dict[str, str]]] = {}  # per config, in one process


def _static(cfg: dict) -> tuple[dict[str, list[str]], dict[str, str]]:
    """(step -> its runs, run -> the batch that owns it) of the static steps (the first step
    naming a run owns it); kept per config, since Snakemake asks for every job, often."""
    memo = json.dumps(cfg, sort_keys=True, default=str)
    if memo not in _PLAN:
        lists = dict(_static_lists(cfg))
        owner: dict[str, str] = {}
        for step, runs in lists.items():
            mine = [r for r in dict.fromkeys(runs) if r not in owner]
            owner.update(_deal(step, mine, cfg))
        _PLAN[memo] = (lists, owner)
    return _PLAN[memo]


def static_owners(cfg: dict) -> dict[str, str]:
    """run -> batch of every run the static steps name."""
    return dict(_static(cfg)[1])


def step_runs(cfg: dict, step: str, read: Reader) -> list[tuple[str, str]]:
    """Every run a step names, in its order, each with the batch that owns it (perhaps another
    step's: a run an earlier step owns is not run twice)."""
    lists, owner = _static(cfg)
    kind = step.split(".")
    if step in lists:
        return [(r, owner[r]) for r in dict.fromkeys(lists[step])]
    owner = dict(owner)
    if kind[0] == "fine" and len(kind) == 3:
        return []  # a sweep's search: its jobs run their points one after the other (search_outputs)
    elif kind[:2] == ["coarse", "pushmap"] and len(kind) == 3:
        runs = list(dict.fromkeys(pushmap.coarse_runs(cfg, read("pushmap", kind[2], "phases"))))
    elif kind[0] == "dense" and len(kind) == 3 and kind[1] == "robustness-cvode":
        runs = list(dict.fromkeys(dense_runs(cfg, kind[2], read)))
    elif kind[0] == "edge" and len(kind) == 3:  # a sweep's illustration: its edge pair, traced
        runs = list(dict.fromkeys(pconfig.illustrate_runs(cfg, kind[1], kind[2], read(kind[1], kind[2], "range"))))
    else:
        raise ValueError(f"batch: unknown step {step!r}")
    owner.update(_deal(step, [r for r in runs if r not in owner], cfg))
    return [(r, owner[r]) for r in runs]


def split_batch(batch: str) -> tuple[str, int]:
    step, _, j = batch.rpartition(".")
    if not step or not j.isdigit():
        raise ValueError(f"batch: {batch!r} is not STEP.J")
    return step, int(j)


def batch_runs(cfg: dict, batch: str, read: Reader) -> list[str]:
    """The runs of one batch, in the order it runs them."""
    step, _ = split_batch(batch)
    return [r for r, b in step_runs(cfg, step, read) if b == batch]


def manifest(cfg: dict, batch: str) -> str:
    return f"{cfg['results']}/batches/{batch}.json"


def manifests(cfg: dict, steps: Iterable[str], read: Reader) -> list[str]:
    """The manifests of every batch that runs a run of these steps (what a consumer waits for);
    for a sweep's search (`fine.KIND.NAME`), the results of its search jobs."""
    out = set()
    for s in steps:
        k = s.split(".")
        if k[0] == "fine" and len(k) == 3:
            out |= set(search_outputs(cfg, k[1], k[2], read))
        else:
            out |= {manifest(cfg, b) for _, b in step_runs(cfg, s, read)}
    return sorted(out)


def manifests_of(cfg: dict, runs: Iterable[str]) -> list[str]:
    """The manifests of the batches that own these runs, each one a static step names."""
    owner = static_owners(cfg)
    runs = list(runs)
    missing = [r for r in runs if r not in owner]
    if missing:
        raise ValueError(f"batch: no static step names {missing}")
    return sorted({manifest(cfg, owner[r]) for r in runs})


def summaries(cfg: dict, steps: Iterable[str], read: Reader) -> list[str]:
    """The summaries of every run these steps name, in their order."""
    return [f"{cfg['results']}/{r}/summary.json" for s in steps for r, _ in step_runs(cfg, s, read)]


def scenario_and_key(run: str) -> tuple[str, str]:
    _, scenario, key = run.split("/")
    return scenario, key


# ---- what the rule gives a batch job ---------------------------------------------------------
def scenario_files(cfg: dict, batch: str, read: Reader) -> list[str]:
    return sorted({naming.scenario_file(scenario_and_key(r)[0]) for r in batch_runs(cfg, batch, read)})


def prefix_states(cfg: dict, batch: str, read: Reader) -> list[str]:
    return sorted({s for r in batch_runs(cfg, batch, read) for s in pconfig.prefix_state(cfg, *scenario_and_key(r))})


def checkpoints_read(batch: str) -> list[tuple[str, str, str]]:
    """The checkpoints (kind, name, stage) a batch's list of runs is read from."""
    step, _ = split_batch(batch)
    kind = step.split(".")
    if kind[:2] == ["coarse", "pushmap"]:
        return [("pushmap", kind[2], "phases")]
    if kind[0] in ("dense", "edge"):
        return [(kind[1], kind[2], "coarse"), (kind[1], kind[2], "range")]
    return []


def content(cfg: dict, batch: str, read: Reader) -> list[str]:
    """The rule's params: what feeds each run (its parameter hash, version, trace, arguments)."""
    runs = batch_runs(cfg, batch, read)
    stamps.prime(cfg, [scenario_and_key(r) for r in runs])
    return [f"{r} {stamps.content(cfg, *scenario_and_key(r))} {stamps.args(cfg, *scenario_and_key(r))}" for r in runs]


def runtime_min(cfg: dict, batch: str, read: Reader) -> int:
    """Minutes a cluster may give a batch: a few per run, whatever the runs' own timeout."""
    return 10 + 5 * len(batch_runs(cfg, batch, read))


# ---- the batch job --------------------------------------------------------------------------
def run_argv(cfg: dict, run: str) -> list[str]:
    """run_one's arguments for a run, exactly those the per-run rule gave it."""

    scenario, key = scenario_and_key(run)
    return ["--model", cfg["model"], "--scenario", naming.scenario_file(scenario),
            "--out", f"{cfg['results']}/{run}", "--timeout", str(cfg["run_timeout_s"]),
            *shlex.split(stamps.args(cfg, scenario, key))]


def why_rerun(cfg: dict, checker: validate.Checker, run: str) -> str | None:
    """Why a run must be (re)done, None when its summary is the valid one for its parameters."""
    d = results_dir(cfg) / run
    p = d / "summary.json"
    if not p.exists():
        return "no summary"
    try:
        s = checker.summary(p)
    except validate.InvalidSummary as e:
        return e.reason
    # a kill, a shorter timeout; else its checksum must be the one run_one recorded: not edited since
    why = validate.stale_reason(s, cfg.get("run_timeout_s")) or validate.seal_problem(p)
    if why:
        return why
    if pconfig.traced(cfg, *scenario_and_key(run)) and not (d / "trace.csv").exists():
        return "traced, but no trace.csv"
    return None


def results_dir(cfg: dict) -> Path:
    """The config's results folder, absolute."""
    return Path(cfg["results"]) if Path(cfg["results"]).is_absolute() else ROOT / cfg["results"]


@contextlib.contextmanager
def run_lock(d: Path) -> Iterator[None]:
    """The pipeline's lock of a run folder (flock on its sibling .NAME.job.lock, held while the
    run is made): two jobs that need the same run, e.g. the long confirmations of both edges of
    a one-point range, make it once, the second waiting for the first."""
    d.parent.mkdir(parents=True, exist_ok=True)
    with open(d.parent / f".{d.name}.job.lock", "a") as f:
        fcntl.flock(f, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(f, fcntl.LOCK_UN)


def ensure(cfg: dict, checker: validate.Checker, run: str, argv: list[str], say: Callable[[str], None]) -> str | None:
    """Make a run unless its valid summary is there (run_one with `argv`, its messages in the
    run's run.log, as the per-run rule's `2> run.log`): why it was made, None when it was not.
    The check is made again under the run's lock, so a run another job made meanwhile is used."""

    if not why_rerun(cfg, checker, run):
        return None
    d = results_dir(cfg) / run
    with run_lock(d):
        why = why_rerun(cfg, checker, run)
        if not why:
            return None
        say(f"{run}: running ({why})")
        d.mkdir(parents=True, exist_ok=True)
        with open(d / "run.log", "w") as runlog:
            run_one.main(argv, log=runlog)
    return why


def run_batch(cfg: dict, batch: str, read: Reader, out: Path, log=sys.stderr) -> int:
    """Run the runs of a batch that need it, one after the other, then write its manifest."""
    checker = validate.Checker(cfg)
    rows = []
    base = results_dir(cfg)
    runs = batch_runs(cfg, batch, read)
    stamps.prime(cfg, [scenario_and_key(r) for r in runs])
    for run in runs:
        why = ensure(cfg, checker, run, run_argv(cfg, run), lambda m: print(f"batch {batch}: {m}", file=log, flush=True))
        s = validate.read(base / run / "summary.json", sealed=True)
        rows.append({"run": run, "outcome": s["outcome"], "params_hash": s["params_hash"], "ran": bool(why),
                     "sha256": safejson.recorded_sha256(base / run / "summary.json")})
    atomic.write_json(out, {"batch": batch, "runs": rows})
    print(f"batch {batch}: {sum(r['ran'] for r in rows)} of {len(rows)} runs run", file=log)
    return 0


def _terminate(signum, frame):  # noqa: ARG001
    raise SystemExit(128 + signum)  # unwinds subprocess.run, which kills the simulator it waits for


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--batch", required=True, help="STEP.J")
    ap.add_argument("--out", required=True, type=Path, help="the manifest to write")
    ap.add_argument("--results", default=None, help="the results folder (config `results`)")
    validate.add_config_args(ap)
    a = ap.parse_args(argv)
    signal.signal(signal.SIGTERM, _terminate)

    def step() -> int:
        cfg = validate.config_from_args(a)
        return run_batch(cfg, a.batch, file_reader(cfg["results"]), a.out)
    return validate.guarded(f"batch {a.batch}", step)


if __name__ == "__main__":
    sys.exit(main())

