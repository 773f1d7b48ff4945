"""State snapshots: a run split anywhere, saved and loaded, is the run never split, bit for bit."""
from __future__ import annotations

import json
from pathlib import Path

import pytest
from helpers import MODEL91, MODEL95, ROOT

TIMING = ("wall_time", "real_time_factor", "step_cost_us")


def physics(summary: dict) -> dict:
    return {k: v for k, v in summary.items() if k not in TIMING and k not in ("state_saved", "state_loaded")}


def same_run(a: Path, b: Path) -> None:
    assert (a / "trace.csv").read_bytes() == (b / "trace.csv").read_bytes()
    assert (a / "events.csv").read_bytes() == (b / "events.csv").read_bytes()
    assert physics(json.loads((a / "summary.json").read_text())) == physics(json.loads((b / "summary.json").read_text()))


@pytest.mark.parametrize("model,duration,splits", [
    (MODEL95, 5.0, [0.0, 0.37, 1.3, 2.6]),   # at the start, inside the 65 ms force, at the hold's end, mid-stride
    (MODEL91, 5.0, [0.5, 3.3]),
])
@pytest.mark.slow  # 5 s runs split and whole: seconds each; left out of `make test-fast`
def test_split_runs_are_the_unsplit_run(run_taga, tmp_path, model, duration, splits):
    full = run_taga("run", model, "--duration", str(duration), "--trace-every", "0.005", out="full")
    assert full.code == 0, full.stderr
    for t in splits:
        state = tmp_path / f"s{t}.state"
        first = run_taga("run", model, "--duration", str(duration), "--trace-every", "0.005",
                         "--save-state", state, "--save-state-at", str(t), out=f"a{t}")
        assert first.code == 0, first.stderr
        assert first.summary["state_saved"]["time"] == pytest.approx(t, abs=1e-3)
        assert first.summary["simulated_time"] < duration
        cont = run_taga("run", model, "--duration", str(duration), "--trace-every", "0.005",
                        "--load-state", state, out=f"b{t}")
        assert cont.code == 0, cont.stderr
        same_run(full.out, cont.out)


THESIS_JOINTS = ["--set", "numerics.planar=hinge_plane2d", "--set", "numerics.fixed_joints=joint"]


@pytest.mark.slow  # the thesis's joints split and whole: 6 s; left out of `make test-fast`
def test_the_thesis_joints_split_and_share_a_prefix(run_taga, tmp_path):
    """With ODE hinges, a plane-2d joint and fixed joints the body rotations are the steps' own
    (not the projection's): split mid-stride, and saved before the change and continued into
    other factors, the runs are the runs never split."""
    # on the human-card walker, named (a scenario alone runs on the report's): its outcomes below
    scen = [MODEL95, ROOT / "params/thesis/robustness-rhythmic.yaml"]
    args = [*scen, "--duration", "6", "--trace-every", "0.005", *THESIS_JOINTS]
    full = run_taga("run", *args, out="full")
    assert full.code == 0, full.stderr
    state = tmp_path / "mid.state"
    assert run_taga("run", *args, "--save-state", state, "--save-state-at", "2.6", out="a").code == 0
    cont = run_taga("run", *args, "--load-state", state, out="b")
    assert cont.code == 0, cont.stderr
    same_run(full.out, cont.out)
    pre = tmp_path / "prefix.state"
    assert run_taga("run", *scen, "--duration", "6", "--no-trace", *THESIS_JOINTS, "--save-state", pre,
                    "--save-state-at", "change", out="pre").code == 0
    outcomes = []
    for factor in ("0.5", "2.6"):
        one = ["--duration", "8", "--no-trace", *THESIS_JOINTS, "--set", f"schedule.0.factor={factor}"]
        alone = run_taga("run", *scen, *one, out=f"alone{factor}")
        again = run_taga("run", *scen, *one, "--load-state", pre, out=f"cont{factor}")
        assert again.code == 0, again.stderr
        assert physics(again.summary) == physics(alone.summary)
        assert (again.out / "events.csv").read_bytes() == (alone.out / "events.csv").read_bytes()
        outcomes.append(alone.summary["outcome"])
    assert outcomes == ["walking", "fell"]  # both ways a continued run can end


@pytest.mark.slow  # 3 s of CVODE three times: 10 s of CPU, left out of `make test-fast`
def test_chained_splits_and_cvode(run_taga, tmp_path):
    args = [MODEL95, "--duration", "3", "--set", "numerics.cpg_integrator=cvode"]
    full = run_taga("run", *args, out="full")
    s1, s2 = tmp_path / "1.state", tmp_path / "2.state"
    assert run_taga("run", *args, "--save-state", s1, "--save-state-at", "1.1", out="a").code == 0
    mid = run_taga("run", *args, "--load-state", s1, "--save-state", s2, "--save-state-at", "2.2", out="b")
    assert mid.code == 0, mid.stderr
    end = run_taga("run", *args, "--load-state", s2, out="c")
    assert end.code == 0, end.stderr
    same_run(full.out, end.out)
    assert end.summary["cpg_steps"] == full.summary["cpg_steps"]


@pytest.mark.slow  # 5 s with CVODE's shadow, whole and split: 14 s of CPU, left out of `make test-fast`
def test_shadow_and_scheduled_ramp(run_taga, tmp_path):
    """Euler's CVODE shadow, and a split in the middle of a slope ramp (the schedule writes
    into the parameters while it ramps: from 3 to 8 s; split at 4.2 s, the ramp still running at
    the end)."""
    args = [MODEL95, ROOT / "params/thesis/slope-progressive-up.yaml", "--duration", "5", "--set",
            "numerics.cpg_shadow=cvode"]
    full = run_taga("run", *args, out="full")
    state = tmp_path / "s.state"
    assert run_taga("run", *args, "--save-state", state, "--save-state-at", "4.2", out="a").code == 0
    cont = run_taga("run", *args, "--load-state", state, out="b")
    assert cont.code == 0, cont.stderr
    same_run(full.out, cont.out)
    assert cont.summary["cpg_shadow"] == full.summary["cpg_shadow"]


@pytest.mark.slow  # a prefix and its sweep's runs: 1.5 s; left out of `make test-fast`
def test_a_sweep_shares_its_prefix(run_taga, tmp_path):
    """Saved just before the change fires, the prefix continues into any factor of the sweep."""
    scen = [MODEL95, ROOT / "params/thesis/robustness-feedback.yaml"]
    state = tmp_path / "prefix.state"
    pre = run_taga("run", *scen, "--duration", "6", "--no-trace", "--save-state", state,
                   "--save-state-at", "change", out="pre")
    assert pre.code == 0, pre.stderr
    assert pre.summary["state_saved"]["time"] == pytest.approx(3.0, abs=1e-3)  # the scenario's change
    for factor in ("0.7", "1.3"):
        alone = run_taga("run", *scen, "--duration", "6", "--no-trace", "--set", f"schedule.0.factor={factor}",
                         out=f"alone{factor}")
        cont = run_taga("run", *scen, "--duration", "6", "--no-trace", "--set", f"schedule.0.factor={factor}",
                        "--load-state", state, out=f"cont{factor}")
        assert cont.code == 0, cont.stderr
        assert physics(cont.summary) == physics(alone.summary)
        assert (cont.out / "events.csv").read_bytes() == (alone.out / "events.csv").read_bytes()
        # its timing is that of what it simulated itself, from the state's time on
        s, t0 = cont.summary, cont.summary["state_loaded"]["time"]
        assert t0 == pytest.approx(3.0, abs=1e-3)
        assert s["step_cost_us"] == pytest.approx(1e6 * s["wall_time"] / (s["steps"] - round(t0 / s["dt"])), rel=1e-9)
        assert s["real_time_factor"] == pytest.approx((s["simulated_time"] - t0) / s["wall_time"], rel=1e-9)


@pytest.mark.slow  # runs to convergence: 5 s; left out of `make test-fast`
def test_a_run_the_early_stop_ended_goes_on_into_a_longer_run(run_taga, tmp_path):
    """A sweep's run that stopped early (the horizon passed, or the gait converged), saved where
    it ended, continues into the long run that confirms it (no early stop, a later horizon, a
    longer duration): that run from t = 0, bit for bit, its trace too (the stopped run's last
    row lay off the trace's grid). Loaded by a run with the stopped run's own rule, it stops at
    once and is the stopped run again."""
    scen = [MODEL95, ROOT / "params/thesis/robustness-weights.yaml"]
    rule = ["--set", "outcome.measure.stable_rule=horizon", "--set", "schedule.0.factor=1.3"]
    cases = {  # the early stop's settings, the long run's; the stop's reason
        "horizon": (["--set", "outcome.measure.horizon=1.5", "--duration", "9", "--trace-every", "0.005"],
                    ["--set", "outcome.measure.horizon=4", "--duration", "10", "--trace-every", "0.005"], "horizon"),
        "converged": (["--set", "outcome.measure.horizon=30", "--duration", "65", "--no-trace"],
                      ["--set", "outcome.measure.horizon=14", "--duration", "20", "--no-trace"], "converged"),
    }
    for name, (short, long, reason) in cases.items():
        state = tmp_path / f"{name}.state"
        stop = run_taga("run", *scen, *rule, *short, "--set", "outcome.stop_when_converged=true",
                        "--save-state", state, out=f"stop-{name}")
        assert stop.code == 0, stop.stderr
        assert reason in stop.summary["stopped_early"]["reason"]
        assert (stop.out / "events.csv").read_text().rstrip().splitlines()[-1].split(",")[1] == "stop"
        full = run_taga("run", *scen, *rule, *long, "--set", "outcome.stop_when_converged=false", out=f"full-{name}")
        cont = run_taga("run", *scen, *rule, *long, "--set", "outcome.stop_when_converged=false",
                        "--load-state", state, out=f"cont-{name}")
        assert cont.code == 0, cont.stderr
        assert full.summary["simulated_time"] > stop.summary["simulated_time"] + 1
        assert full.summary["stopped_early"] is None
        again = run_taga("run", *scen, *rule, *short, "--set", "outcome.stop_when_converged=true",
                         "--load-state", state, out=f"again-{name}")
        assert again.code == 0, again.stderr
        if name == "horizon":
            rows = [float(r.split(",")[0]) for r in (stop.out / "trace.csv").read_text().splitlines()[-3:]]
            assert rows[-1] - rows[-2] < rows[-2] - rows[-3] - 1e-6  # the stopped run's last row: off the grid
            same_run(full.out, cont.out)
            same_run(stop.out, again.out)
        else:
            assert physics(cont.summary) == physics(full.summary)
            assert physics(again.summary) == physics(stop.summary)
            for a, b in ((cont, full), (again, stop)):
                assert (a.out / "events.csv").read_bytes() == (b.out / "events.csv").read_bytes()


def test_states_that_cannot_continue_are_refused(run_taga, tmp_path):
    scen = [MODEL95, ROOT / "params/thesis/robustness-feedback.yaml"]
    state = tmp_path / "prefix.state"
    assert run_taga("run", *scen, "--duration", "4", "--no-trace", "--save-state", state,
                    "--save-state-at", "change", out="pre").code == 0
    cases = {
        "neurons.u0": (["--set", "neurons.u0=3"], "at neurons.u0: saved '3.1892567941855274', this run '3'"),
        "an earlier change": (["--set", "schedule.0.at.time=1"], "before the state's time"),
        "a trace it lacks": ([], "no trace.csv"),
    }
    for name, (extra, message) in cases.items():
        r = run_taga("run", *scen, "--duration", "4", *extra, *([] if name == "a trace it lacks" else ["--no-trace"]),
                     "--load-state", state, out="x")
        assert r.code == 2, name
        assert message in r.stderr, (name, r.stderr)
        assert not (tmp_path / "x" / "summary.json").exists()
    damaged = tmp_path / "damaged.state"
    damaged.write_bytes(state.read_bytes()[:-100])
    r = run_taga("run", *scen, "--no-trace", "--load-state", damaged, out="y")
    assert r.code == 2 and "damaged" in r.stderr
    other = tmp_path / "other.state"
    other.write_bytes(b"not a state\n" * 10)
    r = run_taga("run", *scen, "--no-trace", "--load-state", other, out="z")
    assert r.code == 2 and "not a taga state" in r.stderr
    r = run_taga("run", MODEL95, "--save-state-at", "1", out="n")
    assert r.code == 2 and "--save-state FILE" in r.stderr


def test_a_state_past_the_runs_end_is_refused(run_taga, tmp_path):
    """A state saved at 0.5 s continues a 0.5 s run (zero steps) but not a 0.3 s one, which would
    run to 0.5 s under the params_hash of a genuine 0.3 s run."""
    state = tmp_path / "half.state"
    assert run_taga("run", MODEL91, "--duration", "1", "--no-trace", "--save-state", state,
                    "--save-state-at", "0.5", out="pre").code == 0
    r = run_taga("run", MODEL91, "--duration", "0.3", "--no-trace", "--load-state", state, out="short")
    assert r.code == 2, r.stderr
    assert "past this run's end" in r.stderr
    assert not (tmp_path / "short" / "summary.json").exists()
    r = run_taga("run", MODEL91, "--duration", "0.5", "--no-trace", "--load-state", state, out="same")
    assert r.code == 0, r.stderr
