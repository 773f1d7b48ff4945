"""Nothing moves: every scenario on both models, run by two builds of taga, must give the same
trace.csv (SHA-256), events.csv and summary.json physics (every field but the timing and
version ones).

    python -m pipeline.taga.run.samerun --ref OLD_TAGA --new NEW_TAGA [--duration S] [--set P=V]...
    python -m pipeline.taga.run.samerun --new TAGA --record FILE [--duration S]
    python -m pipeline.taga.run.samerun --new TAGA --against FILE

A summary is compared field by field over the reference's fields (the recorded ones, or --ref's):
a field the build under test adds (a new measure) is no movement, a field it lost or changed is.
With --against, `params_hash` is checked against `taga resolve --hash` of the same files and sets
by the build under test, not against the record: it names the parameter files as they were when
recorded, and the files may gain parameters (new keys with their defaults) without any result
moving; the results themselves (trace, events, every other field) are compared with the record.

Exit 0 when every run is the same, 1 with a table of the ones that differ. Use it around any
change that must not change a result (a refactor, a faster step), on the same machine. With
--record the fingerprints of one build are written to FILE (JSON, with the duration and sets
they were made with, and the toolchain that built it: the compiler, libode and SUNDIALS
versions); --against compares a build with them (tests/test_nothing_moves.py does, with
tests/reference/fingerprints.json: a change of any result fails it until the file is recorded
again, deliberately). A build of another toolchain may round differently, so --against compares
only on the toolchain of the record: otherwise it says which part differs and exits 3.
"""
from __future__ import annotations

import argparse
import hashlib
import json
import re
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from ..client.runner import ROOT, TagaError, call, version
from ..client.trace import read_summary
from .provenance import elf_comment

NOT_PHYSICS = {"wall_time", "real_time_factor", "step_cost_us", "version", "build", "state_saved", "state_loaded",
               "files"}
# What names the parameters, not a result: with --against, checked against `taga resolve --hash`.
PARAMS_ID = "params_hash"


# The models samerun runs by default (every scenario on each): the fingerprints' runs.
MODELS = [ROOT / "params/models/taga1995-human-card.yaml", ROOT / "params/models/taga1991.yaml"]
SKIPPED = 3  # exit status of --against on another toolchain than the record's


def toolchain(taga: Path) -> dict:
    """What built taga and what it links: the compiler (the binary's ELF .comment), the ODE and
    SUNDIALS versions (`taga --version`). None for a part that cannot be read."""
    try:
        text = version(taga)
    except TagaError:
        text = ""
    ode = re.search(r"\bODE ([^\s,;)]+)", text)
    sundials = re.search(r"\bSUNDIALS ([^\s,;)]+)", text)
    return {"compiler": elf_comment(taga), "ode": ode and ode.group(1), "sundials": sundials and sundials.group(1)}


def other_toolchain(recorded: dict, taga: Path) -> str | None:
    """Why the record cannot be compared with taga (None when it can): each part of the toolchain
    that is not the record's, or a record without one."""
    rec = recorded.get("toolchain")
    if not rec:
        return "the fingerprints do not record the toolchain they were made with (record them again)"
    now = toolchain(taga)
    diff = [f"{k} {rec.get(k)!r} recorded, {now.get(k)!r} here" for k in ("compiler", "ode", "sundials")
            if rec.get(k) != now.get(k)]
    return "another toolchain: " + "; ".join(diff) if diff else None


def cases(models: list[Path]) -> list[tuple[str, list[Path]]]:
    scen = sorted((ROOT / "params" / "thesis").glob("*.yaml"))  # the thesis's experiments as written
    out = [(m.stem, [m]) for m in models]
    for m in models:
        out += [(f"{m.stem}+{s.stem}", [m, s]) for s in scen]
    return out


def fingerprint(taga: Path, files: list[Path], sets: list[str], out: Path) -> dict:
    setargs = sum((["--set", s] for s in sets), [])
    try:
        call(["run", *files, *setargs, "--out", out, "--quiet"], taga, cwd=ROOT)
        summary = read_summary(out)
    except TagaError as e:
        return {"error": str(e)}
    try:
        h = call(["resolve", *files, *setargs, "--hash"], taga, cwd=ROOT).split()
    except TagaError:
        h = []
    return {
        "resolved_hash": h[0] if h else None,
        "trace": hashlib.sha256((out / "trace.csv").read_bytes()).hexdigest(),
        "events": hashlib.sha256((out / "events.csv").read_bytes()).hexdigest(),
        "summary": {k: v for k, v in summary.items() if k not in NOT_PHYSICS},
        "outcome": summary.get("outcome"),
    }


MISSING = object()


def differences(a: dict, b: dict, recorded: bool = False) -> list[str]:
    """What differs between the reference a and the build under test b: the trace, the events and
    every summary field of a (b may add fields). recorded: a is a record (--against), whose
    params_hash is not compared; b's must be the hash `taga resolve --hash` gives its parameters."""
    if "error" in a or "error" in b:  # both refused the input: the same (their words may differ)
        return [] if "error" in a and "error" in b else [f"error: {a.get('error')} / {b.get('error')}"]
    diff = [k for k in ("trace", "events") if a[k] != b[k]]
    diff += [f"summary.{k}" for k in sorted(a["summary"])
             if not (recorded and k == PARAMS_ID) and a["summary"][k] != b["summary"].get(k, MISSING)]
    if recorded and b["summary"].get(PARAMS_ID) != b.get("resolved_hash"):
        diff.append(f"summary.{PARAMS_ID} (not the hash of its parameters)")
    return diff


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ref", type=Path, default=None, help="the build to compare against")
    ap.add_argument("--record", type=Path, default=None, help="write --new's fingerprints to this file")
    ap.add_argument("--against", type=Path, default=None, help="compare --new with the fingerprints in this file")
    ap.add_argument("--new", required=True, type=Path, help="the build under test")
    ap.add_argument("--duration", type=float, default=8.0, help="seconds per run (default 8)")
    ap.add_argument("--set", action="append", default=[], help="PATH=VALUE for every run")
    ap.add_argument("--models", nargs="+", type=Path, default=MODELS)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args(argv)
    if sum(x is not None for x in (a.ref, a.record, a.against)) != 1:
        ap.error("give one of --ref, --record, --against")
    recorded = json.loads(a.against.read_text()) if a.against else None
    if recorded:
        why = other_toolchain(recorded, a.new)
        if why:
            print(f"samerun: not compared with {a.against}: {why}")
            return SKIPPED
        a.duration, a.set = recorded["duration"], recorded["sets"]
    sets = [f"run.duration={a.duration}", *a.set]
    todo = cases(a.models)
    bad = 0
    prints: dict[str, dict] = {}
    with tempfile.TemporaryDirectory(prefix="samerun-") as tmp, ThreadPoolExecutor(a.jobs) as pool:
        def one(i: int) -> tuple[str, list[str], str, dict]:
            name, files = todo[i]
            # the 1991 walker has no pelvis: its added weight goes to the HAT (pipeline config)
            extra = ["schedule.0.segment=hat"] if "taga1991" in name and "added-weight" in name else []
            n = fingerprint(a.new, files, sets + extra, Path(tmp) / f"n{i}")
            if a.record:
                return name, [], str(n.get("outcome", n.get("error"))), n
            r = recorded["runs"].get(name, {"error": "not recorded"}) if recorded else \
                fingerprint(a.ref, files, sets + extra, Path(tmp) / f"r{i}")
            return name, differences(r, n, recorded=recorded is not None), str(n.get("outcome", n.get("error"))), n
        for name, diff, outcome, n in pool.map(one, range(len(todo))):
            bad += bool(diff)
            prints[name] = n
            print(f"{'DIFFERS' if diff else 'same   '}  {name:45s} {outcome:10s} {' '.join(diff)}")
    if recorded:
        moved = sorted(name for name, n in prints.items() if "error" not in n and name in recorded["runs"]
                       and "summary" in recorded["runs"][name]
                       and recorded["runs"][name]["summary"].get(PARAMS_ID) != n["summary"].get(PARAMS_ID))
        if moved:
            print(f"note: the parameters of {len(moved)} runs are not those recorded (params_hash): the files "
                  "changed since; their results are compared field by field above")
    if a.record:
        for n in prints.values():
            n.pop("resolved_hash", None)
        a.record.write_text(json.dumps({"duration": a.duration, "sets": a.set, "toolchain": toolchain(a.new),
                                        "runs": prints}, indent=1, sort_keys=True) + "\n")
        print(f"samerun: {len(prints)} fingerprints written to {a.record}")
        return 0
    print(f"{len(todo) - bad} same, {bad} differ ({len(todo)} runs of {a.duration:g} s per build)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
