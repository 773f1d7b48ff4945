"""summary.json against its schema (pipeline/schemas/summary.schema.json): every summary the
simulator writes, for each outcome it gives cheaply, and the records run_one writes when it
fails, pass it; a summary with a wrong type, a missing or unknown key, or a value out of range
is refused by the pipeline's cache validation (pipeline/taga/run/validate.py), naming the key."""
from __future__ import annotations

import copy
import json
import subprocess
import sys

import pytest
from helpers import MODEL91, ROOT

from pipeline.taga.client import schemas
from pipeline.taga.client.runner import taga_bin
from pipeline.taga.run import validate

PUBLISHED = ROOT / "params" / "models" / "taga1995-published.yaml"  # falls at 1.25 s as printed (README)
PUSH = ROOT / "params" / "thesis" / "push-forward.yaml"
STEADY = ROOT / "params" / "thesis" / "steady.yaml"
QUIET = ("--no-trace", "--quiet")

# name -> (the outcome the run is made for, taga's arguments)
RUNS = {
    "walked": ("walking", [MODEL91, "--duration", "2", "--set", "outcome.measure.horizon=0.5"]),
    "fell": ("fell", [PUBLISHED, "--duration", "2"]),
    "exploded": ("exploded", [MODEL91, "--duration", "1", "--set", "numerics.dt=0.01", "--set", "run.trace_every=0.04"]),
    "stalled": ("stalled", [MODEL91, "--duration", "2", "--set", "outcome.measure.settle_time=0.5",
                            "--set", "outcome.measure.min_speed=10"]),
    # a scheduled change (the gait before and after it) and Euler's CVODE shadow
    "changed": ("walking", [MODEL91, PUSH, "--duration", "0.8", "--set", "schedule.0.at.time=0.3",
                            "--set", "numerics.cpg_shadow=cvode"]),
}


def taga(*args, out) -> subprocess.CompletedProcess:
    return subprocess.run([str(taga_bin()), "run", *map(str, args), *QUIET, "--out", str(out)], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)


def run_one(out, key: str, axes: dict, *extra: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pipeline.taga.run.run_one", "--model", str(MODEL91), "--scenario", str(STEADY),
                           "--key", key, "--axes", json.dumps(axes), "--out", str(out), *extra], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)


@pytest.fixture(scope="module")
def made(tmp_path_factory) -> dict:
    """name -> (path of its summary.json, the outcome it was made for)"""
    d = tmp_path_factory.mktemp("summaries")
    out = {}
    for name, (outcome, args) in RUNS.items():
        p = taga(*args, out=d / name)
        assert p.returncode == 0, p.stderr
        out[name] = (d / name / "summary.json", outcome)
    # saved before its first step (nothing judged), and a run continued from a saved state
    p = taga(MODEL91, "--duration", "1", "--save-state", d / "s0.state", "--save-state-at", "0", out=d / "not_started")
    assert p.returncode == 0, p.stderr
    out["not_started"] = (d / "not_started" / "summary.json", "not_started")
    p = taga(MODEL91, "--duration", "1", "--save-state", d / "s.state", "--save-state-at", "0.5", out=d / "saved")
    assert p.returncode == 0, p.stderr
    p = taga(MODEL91, "--duration", "1", "--load-state", d / "s.state", out=d / "continued")
    assert p.returncode == 0, p.stderr
    out["saved"] = (d / "saved" / "summary.json", "walking")
    out["continued"] = (d / "continued" / "summary.json", "walking")
    # bad input: taga exits 2 and writes nothing; the pipeline's run records it as crashed
    p = taga(MODEL91, "--duration", "1", "--set", "numerics.dt=-1", out=d / "refused")
    assert p.returncode == 2 and "numerics.dt" in p.stderr and not (d / "refused").exists()
    p = run_one(d / "crashed", "dt=-1", {"dt": "numerics.dt"})
    assert p.returncode == 0, p.stderr
    out["crashed"] = (d / "crashed" / "summary.json", "crashed")
    p = run_one(d / "timeout", "default", {}, "--timeout", "0.05")  # the steady walk, stopped at 0.05 s
    assert p.returncode == 0, p.stderr
    out["timeout"] = (d / "timeout" / "summary.json", "timeout")
    return out


def test_every_summary_the_simulator_and_run_one_write_passes_the_schema(made):
    for name, (path, outcome) in made.items():
        s = json.loads(path.read_text())
        assert s["outcome"] == outcome, (name, s["outcome"])
        assert schemas.problem(s, schemas.SUMMARY) is None, (name, schemas.problem(s, schemas.SUMMARY))
        if outcome == "not_started":  # a valid summary, but no run's verdict: the cache refuses it
            with pytest.raises(validate.InvalidSummary, match="outcome not_started: nothing was simulated"):
                validate.read(path)
        else:
            assert validate.read(path) == s
    keys = {name: set(json.loads(p.read_text())) for name, (p, _) in made.items()}
    assert "cpg_shadow" in keys["changed"] and "state_saved" in keys["not_started"] and "state_loaded" in keys["continued"]
    assert json.loads(made["changed"][0].read_text())["changes"][0]["before"]  # the change fired: its gait before


def test_the_schema_knows_every_key_the_simulator_writes(made):
    sim = schemas.load(schemas.SUMMARY)["$defs"]["simulator"]
    written = set().union(*(json.loads(p.read_text()) for p, o in made.values() if o not in validate.FAIL_OUTCOMES))
    assert written == set(sim["properties"])  # no key the schema does not describe, none it describes in vain
    assert set(sim["required"]) == written - {"cpg_shadow", "state_loaded", "state_saved"}


def damaged(s: dict, how) -> dict:
    s = copy.deepcopy(s)
    how(s)
    return s


BAD = [
    ("a wrong type", lambda s: s.update(stable="yes"), "stable: 'yes' is not of type 'boolean', 'null'"),
    ("a wrong type", lambda s: s.update(steps=12.5), "steps: 12.5 is not of type 'integer'"),
    ("a wrong type", lambda s: s.update(files="a.yaml"), "files: 'a.yaml' is not of type 'array'"),
    ("a missing key", lambda s: s.pop("params_hash"), "missing key 'params_hash'"),
    ("a missing key", lambda s: s.pop("outcome"), "missing key 'outcome'"),
    ("a missing key", lambda s: s.pop("return_map"), "missing key 'return_map'"),
    ("a missing key", lambda s: s["return_map"].pop("distances"), "return_map: missing key 'distances'"),
    ("an unknown key", lambda s: s.update(verdict="ok"), "unknown key 'verdict'"),
    ("an unknown key", lambda s: s["return_map"].update(extra=1), "return_map: unknown key 'extra'"),
    ("out of range", lambda s: s.update(steps=-1), "steps: -1 is less than the minimum of 0"),
    ("out of range", lambda s: s.update(dt=0.0), "dt: 0.0 is less than or equal to the minimum of 0"),
    ("out of range", lambda s: s.update(params_hash="abc"), "params_hash: 'abc' does not match"),
    ("out of range", lambda s: s.update(outcome="flying"), "outcome: 'flying' is not one of walking, stalled, fell, exploded"),
    ("out of range", lambda s: s.update(stable_rule="always"), "stable_rule: 'always' is not one of horizon, hold"),
    ("out of range", lambda s: s.update(mean_speed=float("nan")), "mean_speed: nan: a finite number"),
]


@pytest.mark.parametrize("what, how, msg", BAD, ids=[f"{w}: {m.split(':')[0]}" for w, _, m in BAD])
def test_a_damaged_summary_is_refused_by_the_cache_naming_the_key(made, tmp_path, what, how, msg):
    good = json.loads(made["walked"][0].read_text())
    validate.check(good, "summary.json")
    f = tmp_path / "summary.json"
    f.write_text(json.dumps(damaged(good, how)))
    with pytest.raises(validate.InvalidSummary) as e:
        validate.read(f)
    assert str(e.value).startswith(f"{f}: {msg}"), str(e.value)


def test_a_change_and_a_failure_record_are_checked_to_their_keys(made):
    ch = json.loads(made["changed"][0].read_text())
    for how, msg in [(lambda s: s["changes"][0].update(action="teleport"), "changes.0.action: 'teleport' is not one of"),
                     (lambda s: s["changes"][0].pop("after"), "changes.0: 'after' is a dependency of 'before'"),
                     (lambda s: s["cpg_shadow"].update(failed=0), "cpg_shadow.failed: 0 is not of type 'boolean'")]:
        with pytest.raises(validate.InvalidSummary, match="^x: " + msg.replace("(", r"\(")):
            validate.check(damaged(ch, how), "x")
    rec = json.loads(made["timeout"][0].read_text())
    for how, msg in [(lambda s: s.pop("timeout_s"), "missing key 'timeout_s'"),
                     (lambda s: s.update(outcome="killed"), "missing key 'signal'"),
                     (lambda s: s.update(stable=True), "stable: False was expected"),
                     (lambda s: s.update(mean_speed=1.0), "unknown key 'mean_speed' (allowed: attempts, error, exit,"),
                     (lambda s: s.update(attempts=0), "attempts: 0 is less than the minimum of 1")]:
        with pytest.raises(validate.InvalidSummary, match="^x: " + msg.replace("(", r"\(")):
            validate.check(damaged(rec, how), "x")


def test_what_the_schema_cannot_say_the_cache_still_checks(made):
    s = json.loads(made["walked"][0].read_text())
    other = "0" * 64
    with pytest.raises(validate.InvalidSummary, match=f"params_hash {s['params_hash']} is not the rule's {other}"):
        validate.check(s, "x", (other, s["version"]))
    with pytest.raises(validate.InvalidSummary, match="is not the simulator's 9.9"):
        validate.check(s, "x", (s["params_hash"], "9.9"))
    assert validate.check(s, "x", (s["params_hash"], s["version"])) is s
