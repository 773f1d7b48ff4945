"""What the pipeline's cache holds is checked before anything uses it.

A run's summary.json is valid when it parses as a JSON object that its schema
(pipeline/schemas/summary.schema.json) accepts, with the keys and types of its kind (a
simulator's summary, or the record run_one writes when the simulator failed), and its
`params_hash` and `version` equal the rule's (`taga resolve --hash` on the run's parameters,
pipeline/taga/run/stamps.py). The sweep steps, the regression and the report load summaries
through `Checker.summary`, which raises InvalidSummary naming the file.

    python -m pipeline.taga.run.validate purge --results DIR [--quick 0|1] [--model M]

removes every invalid summary under DIR/runs (and any sweep or measures file that is not a
JSON object), and the manifest of every batch (DIR/batches, pipeline/taga/sweeps/batch.py) one of
whose runs has no summary left, so that Snakemake recomputes them; `make report` and `make
regress` run it before Snakemake starts. It also removes the records of runs killed by a signal,
that could not write their output (taga's exit 1) or that timed out (a wall-clock limit, met on a
busy machine as well): all tried again, never a run's verdict. A summary whose sha256 is not the
one run_one recorded beside it (summary.json.sha256) was edited after its run and is removed too.
Every file is read by the bounded reader (pipeline/taga/client/safejson.py): a FIFO, a file too big, too
deeply nested or with a huge integer is invalid, never a hang or a traceback. A summary that is not
UTF-8 or is a folder is removed like any invalid one. The rule outputs it removed are listed in
DIR/.purged, which make passes to Snakemake's --forcerun, so that they and what depends on them
are made again (Snakemake alone does not remake a missing file no job it must run needs);
`validate settled` afterwards drops what exists again.
"""
from __future__ import annotations

import argparse
import os
import re
import shutil
import sys
from pathlib import Path
from typing import Any, Callable, Sequence

from .. import pconfig
from ..client import atomic, naming, safejson, schemas
from ..client.runner import ROOT
from . import stamps

SIM_OUTCOMES = ("walking", "stalled", "fell", "exploded")  # a verdict; the schema also knows not_started
FAIL_OUTCOMES = ("crashed", "killed", "timeout", "infrastructure")  # written by run_one, never by the simulator
# Not the model's doing, so never a run's cached verdict: a kill (an out-of-memory kill looks the
# same) and taga's exit 1 (its output could not be written: a full disk, a folder not writable,
# the run's lock held by another process). The purge and the batches retry them.
# A timeout is a wall-clock limit met on a machine that may have been busy: not a verdict either.
RETRIED_OUTCOMES = ("killed", "infrastructure", "timeout")
# The rule outputs the purge removed, until a Snakemake run has made them again: make passes them
# to Snakemake's --forcerun (Snakemake does not remake a missing file that no job it must run
# needs, so the batch of a removed summary and what depends on it would stay as they are).
FORCED = ".purged"
RUN_NAME = re.compile(r"runs/[^/.][^/]*/[^/.][^/]*")  # a run folder as the listings name it


class InvalidSummary(ValueError):
    def __init__(self, path: str | Path, reason: str):
        super().__init__(f"{path}: {reason}")
        self.path = Path(path)
        self.reason = reason


# ---- the schema, and what it cannot say -------------------------------------------------
def check(summary: Any, path: str | Path, expected: tuple[str, str] | None = None) -> dict:
    """The summary itself if it is valid, else InvalidSummary. Valid: by its schema
    (pipeline/schemas/summary.schema.json: the keys, types and ranges of a simulator's summary or
    of run_one's record of a failed run, no other key), every number finite, a run's verdict
    (not `not_started`), and, when `expected` (the rule's (params_hash, version); None when the
    run is not one the plan can name) is given, of the rule's parameters and simulator."""
    why = schemas.problem(summary, schemas.SUMMARY) or schemas.nonfinite(summary)
    if why:
        raise InvalidSummary(path, why)
    if summary["outcome"] not in SIM_OUTCOMES + FAIL_OUTCOMES:
        raise InvalidSummary(path, f"outcome {summary['outcome']}: nothing was simulated, not a run's verdict")
    if expected is not None:
        h, v = expected
        if summary["params_hash"] != h:
            raise InvalidSummary(path, f"params_hash {summary['params_hash']} is not the rule's {h} "
                                       "(the summary is of other parameters)")
        if summary.get("version") is not None and v and summary["version"] != v:
            raise InvalidSummary(path, f"version {summary['version']} is not the simulator's {v}")
    return summary


def read(path: str | Path, expected: tuple[str, str] | None = None, sealed: bool = False) -> dict:
    """A summary, checked (check), read by the cache's bounded reader (safejson: a regular file,
    bounded in size, depth and digits). `sealed`: its sha256 must also be the one run_one
    recorded beside it (summary.json.sha256, seal_problem)."""
    path = Path(path)
    try:
        data = safejson.read_bytes(path)
        s = safejson.loads(data, path)
    except safejson.JsonFileError as e:  # a folder, a FIFO, too big, too deep, not UTF-8 or JSON
        raise InvalidSummary(path, e.reason) from e
    check(s, path, expected)
    why = seal_problem(path, data) if sealed else None
    if why:
        raise InvalidSummary(path, why)
    return s


def seal_problem(path: str | Path, data: bytes | None = None) -> str | None:
    """Why a summary is not the one its run made, or None: the sha256 of its bytes (`data`, else
    the file's) must be the one run_one recorded beside it (summary.json.sha256); else it was
    edited after its run (a forged mean_speed within the schema), or its run never finished."""
    try:
        now = safejson.sha256(safejson.read_bytes(path) if data is None else data)
    except safejson.JsonFileError as e:
        return e.reason
    rec = safejson.recorded_sha256(path)
    if rec is None:
        return f"no checksum recorded beside it ({safejson.sidecar(path).name}): not trusted"
    if rec != now:
        return f"its sha256 {now[:12]}... is not the {rec[:12]}... recorded when its run made it (edited since)"
    return None


def seal(path: str | Path, data: bytes | None = None) -> None:
    """Record the sha256 of a summary the cache trusts beside it (summary.json.sha256); `data`:
    the bytes it was checked from (else the file's)."""
    data = safejson.read_bytes(path) if data is None else data
    atomic.write_text(safejson.sidecar(path), safejson.sidecar_text(path, safejson.sha256(data)))


def load_json(p: Path) -> dict | None:
    """A JSON object of the results (a sweep's, the push map's, a summary read as data), read by
    the bounded reader (safejson): None when the file does not exist; a damaged one (also a FIFO
    or a folder in its place) raises InvalidSummary naming it."""
    if not os.path.lexists(p):
        return None
    try:
        return safejson.read_object(p)
    except safejson.JsonFileError as e:
        raise InvalidSummary(p, e.reason) from e


# ---- the rule's hash for a run folder ---------------------------------------------------
class Checker:
    """Validates summaries against the plan of a pipeline config (pconfig.load)."""

    def __init__(self, cfg: dict):
        self.cfg = cfg
        self._expected: dict[tuple[str, str], tuple[str, str] | None] = {}

    def expected(self, path: str | Path) -> tuple[str, str] | None:
        """(params_hash, version) the rule gives runs/<scenario>/<key>/summary.json, or None when
        the folder is not one the plan can name (no such scenario, a key of unknown axes)."""

        d = Path(path).parent
        sc, key = d.parent.name, d.name
        if (sc, key) not in self._expected:
            exp = None
            if (ROOT / naming.scenario_file(sc)).exists():
                try:
                    naming.sets(key, self.cfg["axes"])
                    words = stamps.run_hash(self.cfg, sc, key).split()
                    exp = (words[0], words[1] if len(words) > 1 else "") if words and words[0] != "unbuilt" else None
                except (ValueError, stamps.pconfig.ConfigError):
                    exp = None
            self._expected[(sc, key)] = exp
        return self._expected[(sc, key)]

    def summary(self, path: str | Path, sealed: bool = False) -> dict:
        return read(path, self.expected(path), sealed)

    def summaries(self, paths: list[str | Path]) -> list[dict]:
        """Every summary, in order; the first invalid one raises (after the hashes are computed
        together, a taga process per scenario: stamps.prime)."""
        self.prime(paths)
        return [self.summary(p) for p in paths]

    def prime(self, paths: Sequence[str | Path]) -> None:
        """Compute the hashes of these summaries' runs at once (stamps.prime)."""

        stamps.prime(self.cfg, [(Path(p).parent.parent.name, Path(p).parent.name) for p in paths])


def add_config_args(ap: argparse.ArgumentParser) -> None:
    """The options that name the pipeline config a consumer checks summaries against."""
    ap.add_argument("--quick", default="0", help="1: config-quick.yaml on top of config.yaml")
    ap.add_argument("--model", default=None, help="the model every run is on (config `model`)")


def config_from_args(a: argparse.Namespace) -> dict:
    """The pipeline config of add_config_args's options (and a command's --results, if it has one)."""

    over: dict[str, Any] = {"quick": a.quick}
    if a.model:
        over["model"] = a.model
    if getattr(a, "results", None):
        over["results"] = a.results
    return pconfig.load(over)


def checker_from_args(a: argparse.Namespace) -> Checker:
    return Checker(config_from_args(a))


def config_args(cfg: dict) -> str:
    """The same options on a command line (for the Snakefile's rules)."""
    return f"--quick {1 if cfg.get('quick') else 0} --model {cfg['model']}"


def guarded(prog: str, step: Callable[[], int]) -> int:
    """A pipeline command's step with its errors as messages and exit 2: an invalid summary
    (named, with how to recompute it), a bad config, value, file or missing key."""

    try:
        return step()
    except InvalidSummary as e:
        return fail(prog, e)
    except (pconfig.ConfigError, ValueError, OSError, KeyError) as e:
        print(f"{prog}: cannot go on: {e}", file=sys.stderr)
        return 2


def fail(prog: str, e: InvalidSummary) -> int:
    print(f"{prog}: cannot go on: {e}\n{prog}: delete that file (or run `make report` / `make regress`, "
          "which remove invalid summaries first) so that the run is recomputed", file=sys.stderr)
    return 2


# ---- purge ------------------------------------------------------------------------------
def stale_reason(s: dict, timeout_s: float | None) -> str | None:
    """Why a valid record is nevertheless not kept: a kill is not a result of the model."""
    if s.get("outcome") == "killed":
        return "the simulator was killed by a signal: tried again"
    if s.get("outcome") == "infrastructure":
        return "the simulator could not write its output (exit 1: not the model's doing): tried again"
    if s.get("outcome") == "timeout":
        return (f"timed out under {s.get('timeout_s')} s (a wall-clock limit, not the model's verdict; "
                f"the limit is now {timeout_s} s): tried again")
    return None


def _remove(p: Path) -> None:
    """A file (a FIFO, a link), or a folder where a file of the results should be (it would stop
    every run into it); a summary's recorded checksum with it."""
    if p.is_dir() and not p.is_symlink():
        shutil.rmtree(p)
    else:
        p.unlink(missing_ok=True)
    if p.name == "summary.json":
        safejson.sidecar(p).unlink(missing_ok=True)


def _readers(res: Path, removed: list[Path]) -> list[Path]:
    """The results that read a removed run (a sweep's, the regression's measures) and the report:
    Snakemake would not always make them again after a checkpoint it reran (it re-evaluates its
    DAG there, and the same parameters and inputs are no reason to it), so they are forced too."""
    rels = {str(p.parent.relative_to(res)) for p in removed if p.name == "summary.json"}
    gone = [f'"{r}"' for r in rels] + [f'/{r}"' for r in rels]  # a sweep names its runs under {results}/
    if not removed:
        return []
    out = []
    for p in sorted(res.glob("sweeps/*/*.json")) + sorted(res.glob("regress/*.json")):
        try:
            text = safejson.read_bytes(p).decode("utf-8", errors="replace")
        except safejson.JsonFileError:
            continue
        if p.parent.name == "regress" or any(g in text for g in gone):
            out.append(p)
    return out + [res / "report" / "index.html"]


def forced_targets(results: str, removed: list[Path], cfg: dict | None = None, log=None) -> list[str]:
    """What Snakemake is to make again, named as it names its outputs ({results}/...): the rule
    outputs the purge removed, what reads a removed run (_readers), and what earlier purges listed
    (FORCED) that has not been made since (missing, or not newer than that list). With `cfg`,
    only targets of that config's plan (pconfig.target_problem): an entry of another
    configuration's (the full one's batches in a quick run) or of a step that no longer exists
    is dropped, with a note to `log`, never passed to Snakemake (its DAG could not resolve it)."""
    res = Path(results)
    f = res / FORCED
    old, since = [], None
    if f.is_file():
        since = f.stat().st_mtime_ns
        try:
            old = [line for line in safejson.read_bytes(f).decode("utf-8", errors="replace").splitlines() if line.strip()]
        except safejson.JsonFileError:
            old = []
    prefix = f"{results.rstrip('/') or '/'}/"
    name = lambda p: f"{prefix}{p.relative_to(res)}"  # noqa: E731
    new = [name(p) for p in removed if p.name != "summary.json"] + [name(p) for p in _readers(res, removed)]

    def pending(t: str) -> bool:
        return not Path(t).exists() or (since is not None and Path(t).stat().st_mtime_ns <= since)

    out = []
    for t in dict.fromkeys([t for t in old if pending(t)] + new):
        why = None
        if cfg is not None:
            why = (pconfig.target_problem(cfg, t[len(prefix):]) if t.startswith(prefix)
                   else f"not under {prefix}")
        if why:
            if log:
                log(f"validate: not forcing {t}: {why} (of another configuration, or of a step that no longer exists)")
        else:
            out.append(t)
    return out


def purge(results: Path, checker: Checker, log=print) -> list[Path]:
    """Remove the invalid summaries (and sweep/measure files) under `results`; return them."""
    removed: list[Path] = []
    paths = sorted(results.glob("runs/*/*/summary.json"))
    checker.prime(paths)
    timeout_s = checker.cfg.get("run_timeout_s")
    for p in paths:
        try:
            why = stale_reason(checker.summary(p), timeout_s) or seal_problem(p)
        except InvalidSummary as e:
            why = e.reason
        if why:
            log(f"validate: removing {p}: {why}")
            _remove(p)
            removed.append(p)
    # a batch, a sweep's search job or an edge's confirmation (pipeline/taga/sweeps/search.py) whose run
    # is gone runs it again
    listing = sorted(results.glob("batches/*.json")) + sorted(results.glob("sweeps/*/*.search.*.json")) \
        + sorted(results.glob("sweeps/*/*.edge.*.json"))
    for p in listing:
        try:
            runs = [r if isinstance(r, str) else r["run"] for r in safejson.read_object(p)["runs"]]
            if not all(isinstance(r, str) and RUN_NAME.fullmatch(r) for r in runs):
                raise TypeError("a run that is not runs/SCENARIO/KEY")
            missing = [r for r in runs if not (results / r / "summary.json").exists()]
            gone = missing[0] if missing else None
            why = f"its run {gone} has no summary" if gone else None
            # a summary deleted by hand: what reads it is made again too (_readers)
            removed += [results / r / "summary.json" for r in missing
                        if results / r / "summary.json" not in removed]
        except (safejson.JsonFileError, KeyError, TypeError) as e:
            why = f"not a batch manifest ({e.reason if isinstance(e, safejson.JsonFileError) else e})"
        if why:
            log(f"validate: removing {p}: {why}")
            _remove(p)
            removed.append(p)
    for p in sorted(results.glob("sweeps/*/*.json")) + sorted(results.glob("regress/*.json")):
        try:
            safejson.read_object(p)
            why = None
        except safejson.JsonFileError as e:
            why = e.reason
        if why:
            log(f"validate: removing {p}: {why}")
            _remove(p)
            removed.append(p)
    return removed


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("step", choices=["purge", "check", "settled"])
    ap.add_argument("--results", default="results")
    add_config_args(ap)
    ap.add_argument("summaries", nargs="*", type=Path, help="check: these summaries")
    a = ap.parse_args(argv)
    a.results_text, a.results = a.results, Path(a.results)  # as Snakemake names its outputs, and as a path

    try:
        ch = checker_from_args(a)
    except pconfig.ConfigError as e:
        print(f"validate: {e}", file=sys.stderr)
        return 2
    if a.step == "check":
        try:
            ch.summaries(a.summaries)
        except InvalidSummary as e:
            return fail("validate", e)
        return 0
    if a.step == "settled":  # after Snakemake: what it has made again is no longer forced
        f = a.results / FORCED
        if f.is_file():
            left = forced_targets(a.results_text, [], ch.cfg)  # what it has not made (not in its DAG: make regress)
            if left:
                atomic.write_text(f, "".join(t + "\n" for t in left))
            else:
                f.unlink()
        return 0
    if a.results.exists():
        removed = purge(a.results, ch, log=lambda m: print(m, file=sys.stderr))
        forced = forced_targets(a.results_text, removed, ch.cfg, log=lambda m: print(m, file=sys.stderr))
        if forced:
            atomic.write_text(a.results / FORCED, "".join(t + "\n" for t in forced))
        elif (a.results / FORCED).exists():
            (a.results / FORCED).unlink()
        if removed:
            print(f"validate: {len(removed)} invalid or stale result(s) removed from {a.results}; they are recomputed",
                  file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
