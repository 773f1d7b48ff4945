"""Every experiment of the thesis as a scenario file (params/thesis/, as the thesis ran it; the
others, from the converged cycle and the push-phase map, in params/scenarios/), and the schedule
that drives them."""
from __future__ import annotations

import csv

import pytest
from helpers import MODEL91, MODEL95, ROOT, SANITIZED

from pipeline.taga import pconfig
from pipeline.taga.client import naming, yamltext
from pipeline.taga.client.trace import read_params

THESIS = sorted((ROOT / "params" / "thesis").glob("*.yaml"))
OTHERS = sorted((ROOT / "params" / "scenarios").glob("*.yaml"))
SCENARIOS = THESIS + OTHERS


def test_there_is_one_scenario_per_experiment():
    names = {p.stem for p in THESIS}
    for need in ("steady", "slope-progressive-up", "slope-progressive-down", "slope-sudden-up", "slope-sudden-down",
                 "gravity-increase", "gravity-decrease", "push-forward", "push-backward", "added-weight",
                 "states-without-phi", "no-global-angle", "timestep", "robustness-weights", "robustness-feedback",
                 "robustness-impedance", "robustness-rhythmic", "robustness-time-constants", "gravity-world",
                 "gravity-per-body"):
        assert need in names, need
    for p in THESIS:
        head = p.read_text().splitlines()[0]
        assert head.startswith("# Thesis "), (p.name, head)


def test_the_other_scenarios_say_what_they_follow_and_no_name_is_used_twice():
    """A scenario that is not the thesis's experiment as written is not in params/thesis/, and its
    first line does not claim it is (the shipped ones say which section they follow). The
    pipeline names a scenario by its file's name, so one name is one file (pipeline/taga/client/naming.py)."""
    assert OTHERS
    for p in OTHERS:
        head = p.read_text().splitlines()[0]
        assert head.startswith("# ") and not head.startswith("# Thesis "), (p.name, head)
    names = [p.stem for p in SCENARIOS]
    assert len(names) == len(set(names)), sorted(n for n in names if names.count(n) > 1)
    assert {naming.scenario_file(n) for n in names} == {str(p.relative_to(ROOT)) for p in SCENARIOS}


@pytest.mark.parametrize("scenario", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_scenario_checks_and_runs(run_taga, scenario):
    assert run_taga("check", scenario, "--sources").code == 0
    r = run_taga("run", scenario, "--duration", "0.3", "--trace-every", "0.1")
    assert r.code == 0, r.stderr
    s = r.summary
    assert s["outcome"] in ("walking", "fell", "stalled", "exploded")
    schedule = read_params(r.out).get("schedule") or []  # the pipeline's reader (yamltext.load)
    assert [c["name"] for c in s["changes"]] == [c.get("name", f"change{i}") for i, c in enumerate(schedule)]


def test_a_scenario_names_no_model_and_alone_runs_on_the_reports_walker(run_taga):
    """No scenario names a model (no `extends:`, no `model:` block): alone, each runs on the walker
    params/walker.yaml names, the pipeline's `model:` (the same parameters, so the same hash, as
    that model named first), and on any model named first."""
    walker = pconfig.default_walker()
    assert pconfig.load({"quick": "0", "results": "R"})["model"] == walker
    for p in SCENARIOS:
        tree = yamltext.load(p.read_text()) or {}
        assert "extends" not in tree and "model" not in tree, p.name
        alone = run_taga("resolve", p, "--hash")
        named = run_taga("resolve", ROOT / walker, p, "--hash")
        other = run_taga("resolve", MODEL95, p, "--hash")
        assert alone.code == named.code == other.code == 0, (p.name, alone.stderr, named.stderr, other.stderr)
        assert alone.stdout.split()[0] == named.stdout.split()[0] != other.stdout.split()[0], p.name
    r = run_taga("run", SCENARIOS[0], "--duration", "0.2", "--no-trace")
    assert r.code == 0 and r.summary["model"] == yamltext.load((ROOT / walker).read_text())["model"]["name"]


def test_a_scenario_alone_without_its_default_walker_is_refused(run_taga, tmp_path):
    (tmp_path / "scenarios").mkdir()
    scen = tmp_path / "scenarios" / "steady.yaml"
    scen.write_text((ROOT / "params" / "thesis" / "steady.yaml").read_text())
    r = run_taga("run", scen, "--duration", "0.1")
    assert r.code == 2
    assert (f"{scen}: names no model (no `model:` block, no `extends:`), so it runs on the default walker, but "
            f"{tmp_path}/walker.yaml: cannot read: No such file or directory") in r.stderr
    (tmp_path / "walker.yaml").write_text(f"extends: {MODEL91}\n")
    r = run_taga("run", scen, "--duration", "0.1", "--no-trace")
    assert r.code == 0 and r.summary["model"] == "taga1991", r.stderr


@pytest.mark.parametrize("scenario", ["push-forward", "robustness-feedback", "slope-sudden-down", "timestep"])
def test_scenarios_run_on_the_1991_model(run_taga, scenario):
    r = run_taga("run", MODEL91, ROOT / "params" / "thesis" / f"{scenario}.yaml", "--duration", "0.5", "--no-trace")
    assert r.code == 0, r.stderr
    assert r.summary["model"] == "taga1991"


def rows(run) -> list[dict]:
    return list(csv.DictReader((run.out / "trace.csv").open()))


def test_step_ramp_and_distance_trigger_fire_at_the_right_step(run_taga, tmp_path):
    sched = tmp_path / "schedule.yaml"
    sched.write_text(
        'source: "choice: test"\n'
        "schedule:\n"
        "  - {name: step, at: {time: 0.25}, action: set, path: neurons.u0, value: 6.0}\n"
        "  - {name: ramp, at: {time: 0.1}, action: set, path: world.g, value: 4.9, ramp: 0.2}\n"
        "  - {name: reach, at: {x: 0.3}, action: scale, group: feedback, factor: 2.0}\n")
    r = run_taga("run", MODEL91, sched, "--duration", "0.6", "--trace-every", "0.0001")
    assert r.code == 0, r.stderr
    tr = rows(r)
    # the row at step k holds the state at t = k dt and the value the step from (k - 1) dt used
    by_step = {round(float(x["t"]) / 1e-4): x for x in tr}
    # a step: from the step that starts at t = 0.25 (row 2501) on, not before
    assert float(by_step[2500]["sched_step"]) == 5.5
    assert float(by_step[2501]["sched_step"]) == 6.0
    # a ramp: linear from 9.8 at t = 0.1 to 4.9 at t = 0.3, then held
    assert float(by_step[1000]["sched_ramp"]) == 9.8
    assert abs(float(by_step[1001]["sched_ramp"]) - 9.8) < 1e-12
    assert abs(float(by_step[2001]["sched_ramp"]) - (9.8 + 0.5 * (4.9 - 9.8))) < 1e-9
    assert float(by_step[3001]["sched_ramp"]) == 4.9
    assert float(by_step[5000]["sched_ramp"]) == 4.9
    # a distance trigger: at the first step where the hip has passed x = 0.3 m
    first = next(k for k in sorted(by_step) if float(by_step[k]["hat_x"]) >= 0.3)
    assert float(by_step[first]["sched_reach"]) == 1.0
    assert float(by_step[first + 1]["sched_reach"]) == 2.0
    ev = {e["detail"]: float(e["t"]) for e in csv.DictReader((r.out / "events.csv").open()) if e["kind"] == "schedule"}
    assert ev["step"] == pytest.approx(0.25, abs=1e-9)
    assert ev["ramp"] == pytest.approx(0.1, abs=1e-9)
    assert ev["reach"] == pytest.approx(first * 1e-4, abs=1e-9)
    assert {c["name"] for c in r.summary["changes"]} == {"step", "ramp", "reach"}


@pytest.mark.slow  # two runs per group: 1 s each; left out of `make test-fast`
@pytest.mark.parametrize("group", ["weights", "feedback", "impedance", "rhythmic", "time-constants"])
def test_scale_of_one_reproduces_the_unscaled_run(run_taga, taga_once, group):
    dur = "1.5" if SANITIZED else "6"
    scen = ROOT / "params" / "thesis" / f"robustness-{group}.yaml"
    a = taga_once("run", MODEL91, "--duration", dur)  # the unscaled run: one for every group
    b = run_taga("run", MODEL91, scen, "--duration", dur, "--set", "schedule.0.factor=1.0", out="scaled")
    assert a.code == b.code == 0
    ra, rb = rows(a), rows(b)
    assert len(ra) == len(rb)
    for x, y in zip(ra, rb):
        assert all(x[k] == y[k] for k in x), x["t"]
    assert a.summary["distance"] == b.summary["distance"]


@pytest.mark.slow  # two runs: 1 s; left out of `make test-fast`
def test_a_scale_changes_the_run(run_taga):
    scen = ROOT / "params" / "thesis" / "robustness-rhythmic.yaml"
    a = run_taga("run", MODEL91, "--duration", "6", "--no-trace", out="plain")
    b = run_taga("run", MODEL91, scen, "--duration", "6", "--no-trace", "--set", "schedule.0.factor=1.05", out="s")
    assert a.summary["distance"] != b.summary["distance"]


def test_schedule_refuses_what_cannot_change(run_taga, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("schedule:\n  - {at: {time: 1}, action: set, path: numerics.dt, value: 0.001}\n")
    r = run_taga("run", MODEL91, bad)
    assert r.code == 2 and "numerics.dt cannot change during a run" in r.stderr
    bad.write_text("schedule:\n  - {at: {time: 1}, action: scale, path: neurons.nothing, factor: 2}\n")
    r = run_taga("run", MODEL91, bad)
    assert r.code == 2 and "neurons.nothing names no number" in r.stderr
    bad.write_text("schedule:\n  - {at: {time: 1}, action: scale, group: everything, factor: 2}\n")
    r = run_taga("run", MODEL91, bad)
    assert r.code == 2 and "'everything' is not a group" in r.stderr
