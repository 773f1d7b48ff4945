"""A scheduled set or scale is held to the reader's own rules for its path, before the run
starts (c/schedule.c, schedule_check_values): the value a file could not hold is refused with
the change's file and line and what the reader says of it, exit 2, nothing written."""
from __future__ import annotations

import pytest
from helpers import ROOT

PUBLISHED = ROOT / "params/models/taga1995-published.yaml"


def change(action: str, path: str, number: str) -> str:
    key = "value" if action == "set" else "factor"
    return f"schedule=[{{name: c, at: {{time: 0.1}}, action: {action}, path: {path}, {key}: {number}}}]"


@pytest.mark.parametrize("action,path,number,says", [
    ("set", "joints.r_knee.viscosity", "-5.0", "joints.r_knee.viscosity: -5.0 is out of range (allowed: >= 0)"),
    ("set", "joints.r_knee.limit.k_upper", "-1.0", "joints.r_knee.limit.k_upper: -1.0 is out of range"),
    ("scale", "joints.r_knee.limit.b_upper", "-1.0", "factor"),
    ("set", "world.ground.ramp", "-0.5", "world.ground.ramp: -0.5 is out of range (allowed: >= 0)"),
    ("set", "world.ground.k", "0.0", "world.ground.k: 0.0 is out of range (allowed: > 0)"),
    ("set", "joints.r_knee.limit.upper", "-3.0", "is above the upper limit -3"),
    ("scale", "contacts.r_heel.along", "1.0e+12", "contacts.r_heel.along: -41237489557.925644 is out of range"),
    ("scale", "neurons.tau", "0.0", "neurons.tau.0: 0.0 is out of range (allowed: > 0)"),
])
def test_a_scheduled_value_the_files_could_not_hold_is_refused(run_taga, tmp_path, action, path, number, says):
    r = run_taga("run", PUBLISHED, "--set", change(action, path, number), "--duration", "0.2", "--no-trace", out="x")
    assert r.code == 2, r.stderr
    assert says in r.stderr, r.stderr
    assert r.stderr.count("\n") == 1
    assert not (tmp_path / "x").exists()
    check = run_taga("check", PUBLISHED, "--set", change(action, path, number))
    assert check.code == 2 and says in check.stderr


def test_changes_are_checked_in_the_order_they_fire(run_taga):
    """Two scales of one value, each allowed alone, are checked on what the earlier made."""
    both = ("schedule=[{name: a, at: {time: 0.2}, action: set, path: joints.r_knee.limit.upper, value: -2.0}, "
            "{name: b, at: {time: 0.1}, action: set, path: joints.r_knee.limit.lower, value: -1.0}]")
    r = run_taga("check", PUBLISHED, "--set", both)
    assert r.code == 2 and "schedule.0 (a)" in r.stderr and "above the upper limit -2" in r.stderr, r.stderr


def test_allowed_changes_and_groups_still_run(run_taga):
    ok = ("schedule=[{name: a, at: {time: 0.05}, action: scale, group: impedance, factor: 1.5}, "
          "{name: b, at: {time: 0.1}, action: scale, group: time_constants, factor: 1.1}, "
          "{name: c, at: {time: 0.1}, action: scale, group: weights, factor: 2.0}, "
          "{name: d, at: {time: 0.15}, action: set, path: world.ground.k, value: 20000.0}]")
    r = run_taga("run", PUBLISHED, "--set", ok, "--duration", "0.2", "--no-trace")
    assert r.code == 0, r.stderr
    h = run_taga("resolve", PUBLISHED, "--set", ok, "--hash")
    assert h.code == 0, h.stderr


def test_a_scheduled_contact_radius_and_filter_alpha_act(run_taga):
    """contacts.*.radius moves its ODE sphere, the filter's alpha is read at every step: each
    scheduled changes the walk, as the same value from the start would."""
    model = ROOT / "params/models/taga1995-thesis-corrected.yaml"
    base = run_taga("run", model, "--duration", "1.5", "--no-trace", out="base")
    assert base.code == 0, base.stderr
    for name, path, value in (("radius", "contacts.r_heel.radius", "0.02"),
                              ("alpha", "numerics.angular_velocity_filter.alpha", "0.5")):
        sched = f"schedule=[{{name: c, at: {{time: 0.0}}, action: set, path: {path}, value: {value}}}]"
        by_schedule = run_taga("run", model, "--duration", "1.5", "--no-trace", "--set", sched, out=f"s-{name}")
        from_start = run_taga("run", model, "--duration", "1.5", "--no-trace", "--set", f"{path}={value}",
                              out=f"f-{name}")
        assert by_schedule.code == 0 and from_start.code == 0, (by_schedule.stderr, from_start.stderr)
        assert by_schedule.summary["distance"] != base.summary["distance"], name
        assert by_schedule.summary["distance"] == pytest.approx(from_start.summary["distance"], abs=1e-9), name
