"""The nightly regression's measures from the report's numbers.json (pipeline/taga/regress.py):
every experiment's headline numbers and every claim's verdict, each with its tolerance, and a
drift of any of them named."""
from __future__ import annotations

import copy
import json
import os
import time

import yaml

from pipeline.taga import regress

NUMBERS = {
    "stability": {"confirmed_ranges": {"slopes.progressive-up": {"confirmed": [0.0, 2.5]},
                                       "gravity.increase": {"confirmed": [9.81, 14.81]},
                                       "robustness.feedback": {"confirmed": [0.2, 1.4]}},
                  "pushmap": {"forward": {"smallest_fatal": 125.0, "verdict_survived": 0}}},
    "perturbations": [{"scenario": "added-weight", "outcome": "walking", "speed": [1.25, 0.95]},
                      {"scenario": "push-forward", "outcome": "fell", "speed": [1.25, 1.6]}],
    "global_angle_variants": [{"scenario": "states-without-phi-cycle", "outcome": "walking", "stable": True}],
    "timestep_cycle": [{"key": "dt=0.001+gravity=world", "outcome": "walking", "stable": True}],
    "integrators": {"cvode": {"speed": 1.26}, "substeps": [{"substeps": 1, "outcome": "fell"}]},
    "integrators_enough": 5,
    "cycle": {"converged_at": 14.42, "phase": 0.54, "mean_speed": 1.248, "stride_period": 1.108},
    "checks": [{"section": "4.2", "claim": "The robot decreases its speed in downslope", "verdict": False}],
}


def test_every_experiment_and_verdict_is_a_measure():
    m = regress.numbers_measures(NUMBERS)
    assert m["slopes.progressive-up.high"] == 2.5 and m["gravity.increase.high"] == 14.81
    assert "robustness.feedback.high" not in m  # the robustness ranges come from their sweeps (collect)
    assert m["pushmap.forward.smallest_fatal"] == 125.0 and m["pushmap.forward.verdict_survived"] == 0
    assert m["perturbation.added-weight.speed.after"] == 0.95
    assert m["perturbation.push-forward.speed.after"] is None  # a fallen run shows no gait numbers
    assert m["global_angle.states-without-phi-cycle.stable"] is True
    assert m["timestep_cycle.dt=0.001+gravity=world.stable"] is True
    assert m["integrators.fewest_substeps"] == 5 and m["cycle.phase"] == 0.54
    assert m["verdict.4.2.the_robot_decreases_its_speed_in_downslope"] is False
    tol = {k: regress.tolerance_for(k) for k in m}
    assert tol["slopes.progressive-up.high"] == 0.25 and tol["gravity.increase.high"] == 0.125
    assert tol["pushmap.forward.smallest_fatal"] == 2.5 and tol["perturbation.added-weight.speed.after"] == 0.01
    assert tol["verdict.4.2.the_robot_decreases_its_speed_in_downslope"] == 0.0


def test_a_flipped_slope_or_verdict_drifts_naming_the_measure(tmp_path, capsys):
    base = {"measures": {k: {"value": v, "tolerance": regress.tolerance_for(k)}
                         for k, v in regress.numbers_measures(NUMBERS).items()}}
    (tmp_path / "b.yaml").write_text(yaml.safe_dump(base))
    same = tmp_path / "same.json"
    same.write_text(json.dumps(regress.numbers_measures(NUMBERS)))
    assert regress.main(["compare", "--measures", str(same), "--baseline", str(tmp_path / "b.yaml")]) == 0
    flipped = copy.deepcopy(NUMBERS)
    flipped["stability"]["confirmed_ranges"]["slopes.progressive-up"]["confirmed"] = [0.0, 8.0]
    flipped["checks"][0]["verdict"] = True
    f = tmp_path / "flipped.json"
    f.write_text(json.dumps(regress.numbers_measures(flipped)))
    runs = tmp_path / "runs" / "steady" / "default"
    runs.mkdir(parents=True)
    (runs / "summary.json").write_text("{}")
    old = tmp_path / "runs" / "slope" / "value=1"
    old.mkdir(parents=True)
    (old / "summary.json").write_text("{}")
    os.utime(old / "summary.json", (time.time() - 3600, time.time() - 3600))
    since = time.time() - 60
    assert regress.main(["compare", "--measures", str(f), "--baseline", str(tmp_path / "b.yaml"),
                         "--runs", str(tmp_path / "runs"), "--since", str(since)]) == 1
    out = capsys.readouterr().out
    assert "regress: 1 runs recomputed, 1 reused" in out
    assert "2 of" in out and "slopes.progressive-up.high: 2.5 -> 8 (tolerance 0.25)" in out
    assert "verdict.4.2.the_robot_decreases_its_speed_in_downslope: False -> True" in out


def test_the_atlas_and_the_search_are_measures_with_their_resolution():
    n = {"atlas": {"published-corrected": {"push": {"forward": {"smallest_fatal": 35.0, "survived_at_verdict": 0}},
                                           "slope": {"sudden-up": 0.75}, "mass_kg": 3.0, "force_n": 160.0}},
         "robust": {"best": "q6 x0.85", "score": 2.4, "verify": {"reached": False, "push_200": {"forward": "3 of 16"}}}}
    m = regress.numbers_measures(n)
    w = "atlas.published-corrected"
    assert m[f"{w}.push.forward.smallest_fatal"] == 35.0 and m[f"{w}.slope.sudden-up"] == 0.75
    assert m[f"{w}.mass.limit_kg"] == 3.0 and m["robust.best"] == "q6 x0.85" and m["robust.verify.reached"] is False
    tol = {k: regress.tolerance_for(k) for k in m}
    assert tol[f"{w}.push.forward.smallest_fatal"] == 2.5 and tol[f"{w}.push.forward.survived_at_verdict"] == 0.0
    assert tol[f"{w}.slope.sudden-up"] == 0.125 and tol[f"{w}.force.limit_n"] == 5.0 and tol["robust.score"] == 0.0
    moved = copy.deepcopy(n)
    moved["atlas"]["published-corrected"]["push"]["forward"]["smallest_fatal"] = 45.0
    base = {"measures": {k: {"value": v, "tolerance": tol[k]} for k, v in m.items()}}
    rows, ok = regress.compare(regress.numbers_measures(moved), base)
    assert not ok and [r[0] for r in rows if r[4].startswith("DRIFT")] == [f"{w}.push.forward.smallest_fatal"]
