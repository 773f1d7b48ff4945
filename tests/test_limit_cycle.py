"""The gait's limit cycle: the return map at right heel strike in
summary.json, convergence and the opt-in early stop, the horizon stable rule, `taga floquet`,
and the refusal of bad values of the new parameters."""
from __future__ import annotations

import json
from pathlib import Path

import pytest
from helpers import MODEL91, MODEL95, SANITIZED

TIMING = {"wall_time", "real_time_factor", "step_cost_us", "version", "files"}


@pytest.mark.slow  # runs to convergence; left out of `make test-fast`
def test_the_1991_walker_converges_onto_its_limit_cycle(taga_once):
    r = taga_once("run", MODEL91, "--duration", "20", "--no-trace")  # test_physics.py's 20 s walk
    assert r.code == 0, r.stderr
    s = r.summary
    rm = s["return_map"]
    assert rm["section"] == "right heel strike" and rm["components"] == 39
    assert rm["tol"] == 1.0 and rm["strides"] == 5
    assert len(rm["times"]) == len(rm["distances"]) >= 20  # one per closed stride
    assert all(t2 > t1 for t1, t2 in zip(rm["times"][1:], rm["times"][2:]))
    # the start-up's first strides are far from the cycle, the last ones on it
    assert rm["distances"][1] > 5
    assert s["converged"] is True and 5.0 < s["converged_at"] < 15.0
    assert s["return_map_distance"] == rm["distances"][-1] and s["return_map_distance"] < 0.5
    assert max(rm["distances"][-5:]) < rm["tol"]
    assert s["stopped_early"] is None and s["simulated_time"] == pytest.approx(20.0)
    # the stable rule that decided: the horizon rule of the models; 20 s is shorter than the
    # settle time and the horizon (5 + 30 s), so it is judged early, on its converged gait
    assert s["stable"] is True and s["stable_rule"] == "horizon" and s["stable_horizon"] == 30.0
    assert s["stable_early"] is True


@pytest.mark.slow  # runs to convergence; left out of `make test-fast`
def test_early_stop_ends_the_run_where_it_converged(run_taga, tmp_path):
    full = run_taga("run", MODEL91, "--duration", "20", out="full")
    stop = run_taga("run", MODEL91, "--duration", "20", "--set", "outcome.stop_when_converged=true", out="stop")
    assert full.code == 0 and stop.code == 0, stop.stderr
    f, s = full.summary, stop.summary
    assert s["converged"] is True and s["converged_at"] == f["converged_at"]
    assert s["simulated_time"] == pytest.approx(f["converged_at"], abs=1e-9) and s["simulated_time"] < 20
    assert s["stopped_early"]["time"] == s["simulated_time"]
    assert "converged" in s["stopped_early"]["reason"] and "stop_when_converged" in s["stopped_early"]["reason"]
    events = (stop.out / "events.csv").read_text().splitlines()
    assert events[-1].endswith("stop,converged: distance < 1 for 5 strides")
    # the same run up to that point: a run of that duration without the stop gives the same
    # summary (but for what names the run's settings) and the same events before the stop
    steps = s["steps"]
    cut = run_taga("run", MODEL91, "--duration", repr(steps * f["dt"]), out="cut")
    assert cut.code == 0, cut.stderr
    c = cut.summary
    assert c["steps"] == steps
    settings = TIMING | {"params_hash", "sets", "duration", "stopped_early"}
    assert {k: v for k, v in s.items() if k not in settings} == {k: v for k, v in c.items() if k not in settings}
    assert c["stopped_early"] is None
    assert events[:-1] == (cut.out / "events.csv").read_text().splitlines()
    # the trace of the stopped run is the full run's up to the stop (its last row aside)
    ft = (full.out / "trace.csv").read_text().splitlines()
    st = (stop.out / "trace.csv").read_text().splitlines()
    assert st[:-1] == ft[:len(st) - 1]


@pytest.mark.slow  # runs to convergence; left out of `make test-fast`
def test_the_horizon_rule_counts_a_converged_run_as_stable_early(run_taga):
    horizon = ["--set", "outcome.measure.stable_rule=horizon"]
    r = run_taga("run", MODEL91, "--duration", "20", "--no-trace", *horizon, "--set", "outcome.stop_when_converged=true")
    assert r.code == 0, r.stderr
    s = r.summary
    assert s["stable_rule"] == "horizon" and s["stable_horizon"] == 30.0
    assert s["stable"] is True and s["stable_early"] is True and s["simulated_time"] < 15
    # not converged and shorter than the horizon: too short to judge
    r = run_taga("run", MODEL91, "--duration", "8", "--no-trace", *horizon)
    assert r.code == 0 and r.summary["converged"] is False and r.summary["stable"] is None
    # the same 8 s under the first rule (10 s hold) is too short as well; at 20 s it is stable
    hold = ["--set", "outcome.measure.stable_rule=hold"]
    r = run_taga("run", MODEL91, "--duration", "8", "--no-trace", *hold)
    assert r.summary["stable"] is None and r.summary["stable_rule"] == "hold"
    r = run_taga("run", MODEL91, "--duration", "20", "--no-trace", *hold)
    assert r.summary["stable"] is True and r.summary["stable_horizon"] == 10.0 and r.summary["stable_early"] is False


@pytest.mark.slow  # runs to the horizon; left out of `make test-fast`
def test_a_run_judged_by_the_horizon_stops_at_the_horizon(run_taga):
    """With outcome.stop_when_converged, a run the horizon rule has judged ends there: the same
    verdict as the run of exactly that length, and the reason in stopped_early."""
    sets = ["--set", "outcome.measure.horizon=3.0", "--set", "outcome.limit_cycle.strides=100"]  # never converges
    stop = run_taga("run", MODEL91, "--duration", "20", "--no-trace", *sets, "--set", "outcome.stop_when_converged=true",
                    out="stop")
    cut = run_taga("run", MODEL91, "--duration", "8", "--no-trace", *sets, out="cut")
    assert stop.code == 0 and cut.code == 0, stop.stderr
    s, c = stop.summary, cut.summary
    assert s["simulated_time"] == pytest.approx(8.0, abs=2e-4)  # settle_time 5 s + the 3 s horizon
    assert s["stopped_early"]["reason"].startswith("horizon") and c["stopped_early"] is None
    assert s["stable"] is True and s["stable"] == c["stable"] and s["stable_early"] is False
    assert (stop.out / "events.csv").read_text().splitlines()[-1].endswith("stop,horizon: 3 s after the last change")


@pytest.mark.slow  # a run split and whole; left out of `make test-fast`
def test_a_split_run_keeps_its_return_map(run_taga, tmp_path):
    """The section's bookkeeping lives in the saved stride state: a run split between a heel
    strike's crossing and its confirmed touchdown is the run never split."""
    full = run_taga("run", MODEL91, "--duration", "12", "--no-trace", out="full")
    t = full.summary["return_map"]["times"][8] + 0.005  # 5 ms after a crossing, before the 20 ms debounce
    state = tmp_path / "s.state"
    assert run_taga("run", MODEL91, "--duration", "12", "--no-trace", "--save-state", state,
                    "--save-state-at", repr(t), out="a").code == 0
    cont = run_taga("run", MODEL91, "--duration", "12", "--no-trace", "--load-state", state, out="b")
    assert cont.code == 0, cont.stderr
    keys = ("return_map", "return_map_distance", "converged", "converged_at", "stable", "stopped_early")
    assert {k: cont.summary[k] for k in keys} == {k: full.summary[k] for k in keys}


@pytest.mark.parametrize("path,value,words", [
    ("outcome.limit_cycle.tol", "0", ["outcome.limit_cycle.tol", "out of range", "1e-12 to 1000"]),
    ("outcome.limit_cycle.tol", "2000.0", ["outcome.limit_cycle.tol", "1e-12 to 1000"]),
    ("outcome.limit_cycle.strides", "0", ["outcome.limit_cycle.strides", "out of range", "1 to 100"]),
    ("outcome.limit_cycle.strides", "2.5", ["outcome.limit_cycle.strides", "whole number"]),
    ("outcome.measure.stable_rule", "strict", ["outcome.measure.stable_rule", "'strict' is not one of: hold|horizon"]),
    ("outcome.measure.horizon", "0", ["outcome.measure.horizon", "out of range", "0.001 to 1e+06 s"]),
    ("outcome.measure.horizon", "-30.0", ["outcome.measure.horizon", "out of range"]),
    ("outcome.stop_when_converged", "maybe", ["outcome.stop_when_converged", "expected true or false"]),
    ("outcome.limit_cycle.window", "3", ["outcome.limit_cycle.window", "unknown key", "tol strides"]),
])
def test_bad_values_of_the_new_parameters_are_refused(run_taga, path, value, words):
    for model in (MODEL91, MODEL95):
        r = run_taga("run", model, "--duration", "1", "--set", f"{path}={value}")
        assert r.code == 2, r.stderr
        for w in words:
            assert w in r.stderr, r.stderr
        assert not r.out.exists()


@pytest.mark.parametrize("args,words", [
    (["floquet", str(MODEL91)], ["floquet needs --out DIR"]),
    (["floquet", str(MODEL91), "--out", "x", "--eps", "0"], ["--eps 0", "> 0 and at most 10"]),
    (["floquet", str(MODEL91), "--out", "x", "--eps", "11"], ["--eps 11"]),
    (["floquet", str(MODEL91), "--out", "x", "--phases", "0"], ["--phases 0", "1 to 64"]),
    (["floquet", str(MODEL91), "--out", "x", "--at", "-1"], ["--at -1", "a time >= 0"]),
    (["run", str(MODEL91), "--eps", "0.5"], ["options of floquet, not run"]),
    (["floquet", str(MODEL91), "--out", "x", "--set", "numerics.planar=hinge_plane2d"], ["ball_projection"]),
])
def test_floquet_refuses_bad_options(run_taga, tmp_path, args, words):
    args = [str(tmp_path / "x") if a == "x" else a for a in args]
    r = run_taga(*args)
    assert r.code == 2, r.stderr
    for w in words:
        assert w in r.stderr, r.stderr
    assert not (tmp_path / "x").exists()


def floquet(run_taga, tmp_path: Path, name: str, *args: str) -> dict:
    out = tmp_path / name
    r = run_taga("floquet", MODEL91, *args, "--out", out, "--quiet", timeout=1200)
    assert r.code == 0, r.stderr
    assert (out / "section.state").exists()
    return json.loads((out / "floquet.json").read_text())


@pytest.mark.slow  # two estimates of 2 x 38 x 4 strides: about a minute of CPU
@pytest.mark.skipif(SANITIZED, reason="hundreds of strides; the plain build runs it")
def test_floquet_multipliers_of_the_1991_walker(run_taga, tmp_path):
    f = floquet(run_taga, tmp_path, "eps1")
    n = len(f["coordinates"]) - 1  # root.y is fixed by the section
    assert n == 38 and len(f["multipliers"]) == n and len(f["jacobian"]["values"]) == n
    assert f["jacobian"]["rows"] == f["jacobian"]["cols"] == [c["name"] for c in f["coordinates"][1:]]
    assert all(len(row) == n for row in f["jacobian"]["values"])
    assert f["section"]["converged"] is True and f["eps"] == 1.0 and f["phases"] == 4
    assert f["strides_simulated"] == 2 * n * 4
    mods = [m["abs"] for m in f["multipliers"]]
    assert mods == sorted(mods, reverse=True) and f["max_abs_multiplier"] == mods[0]
    assert 0.3 < f["max_abs_multiplier"] < 1.0  # the limit cycle is stable
    # the same estimate with half the perturbation: stable too, and not far from it
    g = floquet(run_taga, tmp_path, "eps05", "--eps", "0.5")
    assert g["max_abs_multiplier"] < 1.0 and abs(g["max_abs_multiplier"] - f["max_abs_multiplier"]) < 0.2
