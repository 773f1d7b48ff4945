"""The pipeline's cycle (pipeline/taga/run/cycle.py, config `cycle`): the converged walk every chapter-4
experiment starts from, refused when the gait has not converged by its time; the plan's runs on it."""
from __future__ import annotations

import json

import numpy as np
import pytest

from pipeline.taga import pconfig
from pipeline.taga.run import cycle, stamps


def test_per_state_means_average_the_symmetric_states():
    t = np.arange(12.0)
    state = np.array([1, 2, 3, 4, 5, 6, 1, 2, 3, 4, 5, 6])
    phi = np.array([1.0, 2, 3, 3, 4, 5, 1, 2, 3, 3, 4, 5])
    assert cycle.per_state_means(t, state, phi, 0.0) == [2.0, 3.0, 4.0, 2.0, 3.0, 4.0]
    # only the rows at or after `since`; a pair one of whose states was never seen there is None
    assert cycle.per_state_means(t, state, phi, 6.0) == [2.0, 3.0, 4.0, 2.0, 3.0, 4.0]
    assert cycle.per_state_means(t, state, phi, 9.0) == [None] * 6


def test_the_plan_starts_chapter_4_from_the_cycle():
    c = pconfig.load({"quick": "0", "results": "R"})
    at = pconfig.cycle_at(c)
    sets = dict(pconfig.run_sets(c, "robustness-feedback", "factor=1.2"))
    assert sets["schedule.0.at"] == f"{{time: {at}}}"
    # as long after the change as the scenario's own run is after its own (33 s at 3 s), plus the horizon
    assert float(sets["run.duration"]) == pytest.approx(33.0 - 3.0 + at + c["stable"]["horizon"])
    # the push map's runs keep their own time; a cycle.load scenario runs the horizon after the state
    assert "schedule.0.at" not in dict(pconfig.run_sets(c, "push-phase", f"at={at + 0.3}+fx=200"))
    load = dict(pconfig.run_sets(c, "timestep-cycle", "dt=0.0005+gravity=world"))
    assert float(load["run.duration"]) == pytest.approx(at + c["stable"]["horizon"])
    assert "--require-state" in stamps.args(c, "timestep-cycle", "dt=0.0005+gravity=world")
    # the cycle run is the steady walk to `at`, with every run's judging settings
    cs = dict(pconfig.cycle_sets(c))
    assert float(cs["run.duration"]) == at and cs["outcome.measure.horizon"] == c["stable"]["horizon"]
    # the thesis's protocol stays: the scenarios of 4.1, 4.5 and 4.6 from t = 0
    assert "timestep" in pconfig.timestep_scenarios(c) and not pconfig.loads_cycle(c, "timestep")
    assert pconfig.prefix_state(c, "timestep", "dt=0.0005+gravity=world") == []


def test_a_walker_not_converged_by_the_cycle_time_stops_the_step(taga, tmp_path, capsys):
    c = pconfig.load({"quick": "1", "results": str(tmp_path)})
    c["cycle"] = dict(c["cycle"], at=3.0)
    rc = cycle.make(c, tmp_path / "cycle")
    assert rc == 2
    err = capsys.readouterr().err
    assert "has not converged by cycle.at = 3 s" in err and err.count("\n") == 1
    assert not (tmp_path / "cycle" / "cycle.state").exists() and not (tmp_path / "cycle" / "cycle.json").exists()


@pytest.mark.slow  # the corrected thesis walker to 15 s, twice (about 4 s)
def test_the_cycle_is_saved_where_the_gait_has_converged(taga, tmp_path):
    c = pconfig.load({"quick": "1", "results": str(tmp_path)})
    assert cycle.make(c, tmp_path / "cycle") == 0
    info = json.loads((tmp_path / "cycle" / "cycle.json").read_text())
    assert info["converged_at"] <= info["time"] <= c["cycle"]["at"] + 1e-3  # the step nearest `at`
    assert 0.0 <= info["phase"] < 1.0 and info["strike_before"] <= info["time"]
    assert (tmp_path / "cycle" / "cycle.state").stat().st_size > 0
