"""A converged cycle saved once and continued with run-time changes (c/README.md, "State
snapshots"): the numerics and contact values, added scheduled changes and another model file with
the same bodies, each recorded in summary.json; everything else refused with its path."""
from __future__ import annotations

import csv
from pathlib import Path

import pytest
from helpers import MODEL91, ROOT, taga_runner

THESIS = ROOT / "params/models/taga1995-thesis-corrected.yaml"
SCEN = ROOT / "params/thesis"
CYCLE_ARGS = ["--duration", "40", "--set", "outcome.stop_when_converged=true", "--no-trace"]


@pytest.fixture(scope="module")
def cycle(taga, tmp_path_factory) -> tuple[Path, float]:
    """The report's walker run until its gait has converged, saved there (at a confirmed right
    heel strike, outcome.stop_when_converged): the state and its time."""
    where = tmp_path_factory.mktemp("cycle")
    state = where / "cycle.state"
    r = taga_runner(taga, where)("run", THESIS, *CYCLE_ARGS, "--save-state", state, out="cycle")
    assert r.code == 0, r.stderr
    s = r.summary
    assert s["stopped_early"]["reason"].startswith("converged")
    assert s["state_saved"]["time"] == s["converged_at"]
    return state, s["converged_at"]


# Each path a run may change where it goes on from a state, with a value that still walks a
# second on from the converged cycle (c/snapshot.c, LOAD_CHANGE).
CHANGES = {
    "numerics.dt": "0.0005",
    "numerics.cpg_integrator": "cvode",
    "numerics.cpg_substeps": "2",
    "numerics.cpg_shadow": "cvode",
    "numerics.cvode.rtol": "1.0e-05",
    "numerics.angular_velocity_filter.mode": "bodies",
    "numerics.angular_velocity_filter.alpha": "0.5",
    "world.gravity": "world",
    "world.ground.k": "30000",
    "world.ground.b": "1000",
    "world.ground.mu": "2.5",
    "contacts.r_heel.radius": "0.01",
    "global_states.definition": "eq4.4",
    "global_angle.sensed": "per_state",
    "global_angle.per_state.phi": "[1.72, 1.47, 1.74, 1.72, 1.47, 1.74]",
}


@pytest.mark.parametrize("path", sorted(CHANGES))
def test_a_cycle_state_takes_each_run_time_change(run_taga, cycle, path):
    state, t = cycle
    r = run_taga("run", THESIS, "--load-state", state, "--duration", str(t + 1.0), "--no-trace",
                 "--set", f"{path}={CHANGES[path]}")
    assert r.code == 0, r.stderr
    loaded = r.summary["state_loaded"]
    assert loaded["changed"] == [path], loaded  # recorded even where it changes nothing (rtol under Euler)
    assert loaded["added_changes"] == 0
    assert abs(loaded["time"] - t) <= 0.5 * float(CHANGES["numerics.dt"]) + 1e-12
    assert r.summary["simulated_time"] == pytest.approx(t + 1.0, abs=1e-3)
    assert r.summary["outcome"] in ("walking", "stalled", "fell")


def test_a_new_time_step_moves_the_clock_onto_its_grid(run_taga, cycle):
    state, t = cycle
    r = run_taga("run", THESIS, "--load-state", state, "--duration", str(t + 0.5), "--no-trace",
                 "--set", "numerics.dt=0.001")
    assert r.code == 0, r.stderr
    loaded = r.summary["state_loaded"]
    assert abs(loaded["time_shift"]) <= 0.0005 + 1e-12
    assert loaded["time"] == pytest.approx(round(t / 0.001) * 0.001, abs=1e-9)
    assert loaded["time"] - loaded["time_shift"] == pytest.approx(t, abs=1e-9)


def test_a_changed_run_is_judged_from_the_state(run_taga, cycle):
    """A cycle continued unchanged has converged already and stops at once; changed, the
    convergence rule waits for its strides after the load, as after a scheduled change."""
    state, t = cycle
    same = run_taga("run", THESIS, "--load-state", state, "--duration", str(t + 20), "--no-trace",
                    "--set", "outcome.stop_when_converged=true", out="same")
    assert same.code == 0, same.stderr
    assert same.summary["simulated_time"] == pytest.approx(t, abs=1e-3)
    changed = run_taga("run", THESIS, "--load-state", state, "--duration", str(t + 20), "--no-trace",
                       "--set", "outcome.stop_when_converged=true", "--set", "numerics.cpg_substeps=10",
                       out="changed")
    assert changed.code == 0, changed.stderr
    stop = changed.summary["stopped_early"]
    assert stop["reason"].startswith("converged")
    strides = 5 * changed.summary["stride_period"]  # outcome.limit_cycle.strides in the models
    assert stop["time"] >= t + strides


def test_a_cycle_state_takes_added_changes_after_its_time(run_taga, cycle, tmp_path):
    state, t = cycle
    at = f"schedule.0.at.time={t!r}"
    r = run_taga("run", THESIS, SCEN / "added-weight.yaml", "--load-state", state, "--set", at,
                 "--duration", str(t + 1.5), "--trace-every", "0.01")
    assert r.code == 0, r.stderr
    assert r.summary["state_loaded"]["added_changes"] == 1
    assert r.summary["changes"][0]["fired"] == pytest.approx(t, abs=1e-3)
    with (r.out / "trace.csv").open() as f:  # the trace starts at the state's time
        rows = list(csv.reader(f))
    assert float(rows[1][0]) == pytest.approx(t, abs=1e-9)
    # saved again and continued, the changed run is the run never split
    mid = tmp_path / "mid.state"
    a = run_taga("run", THESIS, SCEN / "added-weight.yaml", "--load-state", state, "--set", at,
                 "--duration", str(t + 1.5), "--no-trace", "--save-state", mid, "--save-state-at", str(t + 0.7),
                 out="a")
    assert a.code == 0, a.stderr
    b = run_taga("run", THESIS, SCEN / "added-weight.yaml", "--load-state", mid, "--set", at,
                 "--duration", str(t + 1.5), "--no-trace", out="b")
    whole = run_taga("run", THESIS, SCEN / "added-weight.yaml", "--load-state", state, "--set", at,
                     "--duration", str(t + 1.5), "--no-trace", out="whole")
    assert b.code == 0 and whole.code == 0, (b.stderr, whole.stderr)
    skip = {"wall_time", "real_time_factor", "step_cost_us", "state_loaded", "state_saved"}
    assert {k: v for k, v in b.summary.items() if k not in skip} == \
        {k: v for k, v in whole.summary.items() if k not in skip}
    assert (b.out / "events.csv").read_bytes() == (whole.out / "events.csv").read_bytes()


def test_a_cycle_state_goes_to_another_model_with_the_same_bodies(run_taga, cycle):
    """The thesis's walker as written differs from the corrected one in its filter, contact
    values and start-up corrections only (all ended by the cycle's time)."""
    state, t = cycle
    r = run_taga("run", ROOT / "params/models/taga1995-thesis.yaml", "--load-state", state,
                 "--duration", str(t + 0.5), "--no-trace")
    assert r.code == 0, r.stderr
    changed = r.summary["state_loaded"]["changed"]
    assert "numerics.angular_velocity_filter.mode" in changed and "world.ground.k" in changed
    assert r.summary["model"] == "taga1995-thesis"


@pytest.mark.parametrize("name,args,message", [
    ("a neural parameter", [THESIS, "--set", "neurons.u0=6.3"], "at neurons.u0: saved '6.0', this run '6.3'"),
    ("another body", [MODEL91], "differ from the state's run at "),
    ("a change before the state", [THESIS, SCEN / "robustness-feedback.yaml"],
     "schedule.0 (scale) is added to the state's run and fires at t = 3 s, not after the state's time"),
    ("a place passed", [THESIS, SCEN / "slope-sudden-up.yaml"], "fires at x = 14 m, which the walker had passed"),
    ("a correction still acting", [THESIS, "--set",
                                   "corrections.forces=[{segment: l_shank, at: com, force: [10.0, 0.0], start: 0.0, "
                                   "duration: 100.0}]"], "acts after the state's time"),
])
def test_other_changes_are_refused_naming_the_path(run_taga, cycle, tmp_path, name, args, message):
    state, t = cycle
    r = run_taga("run", *args, "--load-state", state, "--duration", str(t + 60), "--no-trace", out="x")
    assert r.code == 2, (name, r.stderr)
    assert message in r.stderr, (name, r.stderr)
    assert not (tmp_path / "x" / "summary.json").exists()


def test_start_values_may_differ_while_equal_corrections_still_act(run_taga, tmp_path):
    """A state saved during the thesis's 65 ms start-up push goes on into a run whose initial
    state differs (the state replaces it) and whose push is the same; only a push that differs
    and still acts is refused."""
    model = ROOT / "params/models/taga1995-thesis.yaml"
    state = tmp_path / "early.state"
    assert run_taga("run", model, "--duration", "0.1", "--no-trace", "--save-state", state,
                    "--save-state-at", "0.03", out="a").code == 0
    other_start = run_taga("run", model, "--load-state", state, "--duration", "0.1", "--no-trace",
                           "--set", "initial.root.velocity=[0.5, 0.0]", out="b")
    assert other_start.code == 0, other_start.stderr
    other_push = run_taga("run", model, "--load-state", state, "--duration", "0.1", "--no-trace",
                          "--set", "corrections.forces.0.duration=0.07", out="c")
    assert other_push.code == 2 and "corrections.forces.0 (until 0.07 s) acts after" in other_push.stderr
