"""One pipeline run: build/taga on the model and a scenario, with the overrides of its key.

A run whose simulator fails still writes summary.json, so that the tables show it instead of
dropping it: outcome `crashed` (the simulator exited with an error: a model failure, or a
summary that is not valid), `infrastructure` (it exited 1: its output could not be written,
a full disk, a folder not writable, the run's lock held by another process), `killed` (it was
killed by a signal twice: the run is tried once more at once, since an out-of-memory kill looks
the same); `timeout` (it ran longer than --timeout seconds, the config's `run_timeout_s`: a
wall-clock limit, met on a busy machine too). None of the last three is the model's verdict,
and the next pipeline retries them (validate.RETRIED_OUTCOMES). The record carries the run's
params_hash, so that the pipeline's cache check (validate.py) accepts it. Every summary it
leaves (the simulator's, once checked, or its own record) is sealed: its sha256 is written
beside it (summary.json.sha256), and the cache trusts no summary whose bytes differ.

    python -m pipeline.taga.run.run_one --model M --scenario S --key K --axes JSON --out DIR [--trace]
        [--timeout S] [--load-state FILE]... [--save-state FILE]

The pipeline's batch runner (pipeline/taga/sweeps/batch.py) calls main() in its own process for each
run of a batch, with the run's messages going to that run's run.log.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import TextIO

from .. import pconfig
from ..client import atomic, naming, safejson
from ..client.runner import TagaError, TagaTimeout, run
from . import provenance, stamps, validate


def resolved_hash(files: list[str], sets: list) -> tuple[str | None, str | None]:
    """(params_hash, version) of the run's parameters, as `taga resolve --hash` prints them;
    (None, None) when taga refuses them."""
    try:
        words = stamps.file_hash(files[0], files[1], tuple((str(k), str(v)) for k, v in sets)).split()
    except pconfig.ConfigError:
        return None, None
    if not words or words[0] == "unbuilt":
        return None, None
    return words[0], (words[1] if len(words) > 1 else None)


def main(argv: list[str] | None = None, log: TextIO | None = None) -> int:
    """One run (the arguments above); its messages go to `log` (default: standard error)."""
    log = log or sys.stderr
    ap = argparse.ArgumentParser()
    ap.add_argument("--model", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--key", required=True)
    ap.add_argument("--axes", required=True, help="JSON: axis name -> parameter path")
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--trace", action="store_true")
    ap.add_argument("--trace-every", default=None)
    ap.add_argument("--extra", action="append", default=[], help="PATH=VALUE applied to every run (config)")
    ap.add_argument("--timeout", type=float, default=0.0, help="seconds a run may take (0: no limit)")
    ap.add_argument("--load-state", type=Path, action="append", default=[],
                    help="start from this saved state (a sweep's run's end, the sweep's shared prefix); "
                         "given more than once, the first that exists and fits the run (an empty file: none)")
    ap.add_argument("--require-state", action="store_true",
                    help="the run starts from its --load-state (a cycle.load scenario), never from t = 0: a "
                         "state missing or refused is a crashed run; its trace starts at the state's time")
    ap.add_argument("--save-state", type=Path, default=None,
                    help="save the run's state where it ends (for a longer run to go on from it)")
    a = ap.parse_args(argv)
    sets = naming.sets(a.key, json.loads(a.axes)) + [tuple(e.split("=", 1)) for e in a.extra]
    if a.trace and a.trace_every:
        sets.append(("run.trace_every", a.trace_every))
    files = [a.model, a.scenario]
    record: dict = {}
    states = [s for s in a.load_state if s.is_file() and s.stat().st_size]
    save = []
    if a.save_state:
        a.save_state.parent.mkdir(parents=True, exist_ok=True)
        save = ["--save-state", str(a.save_state)]
    summary = a.out / "summary.json"
    safejson.sidecar(summary).unlink(missing_ok=True)  # the previous run's checksum: not this one's
    for attempt in (1, 2):
        try:
            if a.require_state and not states:
                raise TagaError(f"the state it starts from is missing or empty: {', '.join(map(str, a.load_state))}", code=2)
            for state in [*states, *([] if a.require_state else [None])]:
                try:
                    run(files, sets, out=a.out, trace=a.trace, timeout=a.timeout or None,
                        extra=(["--load-state", str(state)] + (["--trace-from-state"] if a.require_state and a.trace
                                                                 else []) if state else []) + save)
                    break
                except TagaError as e:
                    if not state or e.code != 2 or (a.require_state and state == states[-1]):
                        raise
                    # the state does not fit this run: the next one, or the whole run, the same result
                    print(f"run_one: {a.scenario} {a.key}: state {state} refused ({e}); "
                          f"{'trying the next' if state != states[-1] else 'running from t = 0'}", file=log)
            data = safejson.read_bytes(summary)
            validate.check(safejson.loads(data, summary), summary)
            # where it was made, then the checksum the cache trusts the run by: the seal is the run's
            # last write, so a run interrupted before it is run again, never kept without its record
            atomic.write_json(a.out / provenance.FILE, provenance.collect(), indent=1)
            validate.seal(summary, data)
            return 0
        except TagaTimeout as e:
            record = {"outcome": "timeout", "exit": None, "error": str(e), "timeout_s": e.timeout}
        except TagaError as e:
            if e.signal is not None and attempt == 1:
                print(f"run_one: {a.scenario} {a.key}: {e}; trying once more", file=log)
                continue
            # exit 1: taga could not write its output (a full disk, a folder not writable, the run's
            # lock held): not the model's doing, so recorded apart and retried by the next pipeline
            outcome = "killed" if e.signal is not None else "infrastructure" if e.code == 1 else "crashed"
            record = {"outcome": outcome, "exit": e.code, "error": str(e)}
            if e.signal is not None:
                record["signal"] = e.signal
        except (ValueError, OSError) as e:  # InvalidSummary, JsonFileError, or runner's own read of it
            record = {"outcome": "crashed", "exit": 0, "error": f"the simulator wrote no valid summary: {e}"}
        record["attempts"] = attempt
        break
    phash, version = resolved_hash(files, sets)
    record.update(stable=False, files=files, sets=[f"{p}={v}" for p, v in sets], params_hash=phash, version=version)
    atomic.write_json(summary, record, indent=2)
    atomic.write_json(a.out / provenance.FILE, provenance.collect(), indent=1)
    validate.seal(summary)  # last, as above
    print(f"run_one: {a.scenario} {a.key}: {record['outcome']} ({record['exit']}): {record['error']}", file=log)
    return 0


if __name__ == "__main__":
    sys.exit(main())
