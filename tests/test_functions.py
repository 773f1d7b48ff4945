"""The function checks (pipeline/taga/analysis/functions.py) on synthetic cases with known answers, and
once end to end on the walking published model."""
from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from helpers import ROOT

from pipeline.taga.analysis import functions as F
from pipeline.taga.client.trace import Trace

BASE = {"outcome": "walking", "stride_period": 1.2, "mean_speed": 1.0}


def kos(**walking: dict) -> dict[str, dict]:
    out = {k: F.verdict(BASE, {"outcome": "fell", "fall": {"rule": "height:hat", "time": 12.0}}, 10.0)
           for k in F.KNOCKOUTS}
    for k, s in walking.items():
        out[k] = F.verdict(BASE, s, 10.0)
    return out


def test_a_walker_that_loses_its_gait_without_its_neurons_is_taga_like():
    v = kos()
    assert v["weights_x0"] == {"walks": False, "outcome": "fell", "falls_after_s": 2.0}
    assert F.taga_like(BASE, v) == {"taga_like": True, "reasons": []}


def test_a_walker_that_walks_on_without_weights_or_sensing_is_not():
    v = kos(weights_x0={"outcome": "walking", "stride_period": 1.2, "mean_speed": 1.2},
            sensory_x0={"outcome": "walking", "stride_period": 1.0, "mean_speed": 0.6})
    r = F.taga_like(BASE, v)
    assert not r["taga_like"]
    assert r["reasons"] == ["weights_x0 does not make it fall", "sensory_x0 does not make it fall"]
    assert v["sensory_x0"]["cadence_ratio"] == pytest.approx(1.2)
    assert v["sensory_x0"]["speed_ratio"] == pytest.approx(0.6)


def test_a_cadence_that_does_not_follow_tau_is_not_entrainment():
    r = F.taga_like(BASE, kos(tau_x2={"outcome": "walking", "stride_period": 1.2, "mean_speed": 1.0}))
    assert r == {"taga_like": False, "reasons": ["tau x2 does not lower the cadence"]}
    assert F.taga_like(BASE, kos(tau_x2={"outcome": "walking", "stride_period": 2.0, "mean_speed": 0.5}))["taga_like"]
    assert F.taga_like({"outcome": "fell"}, kos())["reasons"] == ["the baseline does not walk"]


def synthetic() -> Trace:
    """10 samples a second for 2 s: the right foot on in [0, 1), off in [1, 2). The knee torque:
    rhythmic 30, impedance 10, passive -20 (total 20, extensor) in the first half of stance;
    rhythmic -5, impedance 0, passive 0 in the second (flexor: no extensor torque)."""
    t = np.arange(20) / 10.0
    on = (t < 1.0).astype(float)
    early = t < 0.5
    tr_ = np.where(early, 30.0, -5.0) * on
    ti = np.where(early, 10.0, 0.0) * on
    tp = np.where(early, -20.0, 0.0) * on
    th = 0.3 * t  # extending at 0.3 rad/s throughout
    cols = ["t", "r_on", "l_on", "T_r_knee", "Tr_r_knee", "Ti_r_knee", "Tp_r_knee", "th_r_knee"]
    data = np.column_stack([t, on, 1 - on, tr_ + ti + tp, tr_, ti, tp, th])
    return Trace(cols, data)


def test_shares_of_extensor_torque_and_work_on_a_known_trace():
    c = F.contributions(synthetic(), ["r_knee"], 0.0)["r_knee"]
    assert c["early_stance_extensor"] == pytest.approx({"rhythmic": 1.5, "impedance": 0.5, "passive": -1.0})
    assert c["late_stance_extensor"] == {"rhythmic": None, "impedance": None, "passive": None}
    assert c["stance_extensor"] == pytest.approx({"rhythmic": 1.5, "impedance": 0.5, "passive": -1.0})
    # positive power T x omega > 0 only where T > 0 (omega > 0 everywhere): the same shares
    assert c["positive_work"] == pytest.approx({"rhythmic": 1.5, "impedance": 0.5, "passive": -1.0})


def test_stance_is_split_into_its_halves():
    tr = synthetic()
    early, late = F.stance_halves(tr, "r", np.ones(20, dtype=bool))
    assert list(np.flatnonzero(early)) == [0, 1, 2, 3, 4]
    assert list(np.flatnonzero(late)) == [5, 6, 7, 8, 9]
    assert F.extension_sign("abdomen") == -1.0 and F.extension_sign("r_hip") == 1.0


@pytest.mark.slow  # the walker and its five knockouts, 8 s each: 2 s of CPU; left out of `make test-fast`
def test_end_to_end_on_the_walking_published_model(taga, tmp_path):
    model = ROOT / "params" / "models" / "taga1995-published-corrected.yaml"
    p = subprocess.run([sys.executable, "-m", "pipeline.taga.analysis.functions", str(model), "--at", "4", "--after", "4",
                        "--out", str(tmp_path), "--taga", str(taga)], cwd=ROOT, capture_output=True, text=True,
                       timeout=600)
    assert p.returncode == 0, p.stderr
    r = json.loads((tmp_path / "functions.json").read_text())
    assert set(r["knockouts"]) == set(F.KNOCKOUTS)
    assert r["baseline"]["outcome"] == "walking"
    # without rhythmic torques nothing holds the body up
    assert not r["knockouts"]["rhythmic_x0"]["walks"]
    assert "r_knee" in r["contributions"] and "Taga-like" in p.stdout


# ---- numbers given to the simulator as it reads them ------------------------------
@pytest.mark.parametrize("at", [0.00001, 1e-7, 12.5, 1e11])
def test_the_knockout_scenario_holds_numbers_the_simulator_accepts(taga, tmp_path, at):
    """`make functions AT=0.00001` was refused: the scenario said `time: 1e-05`, which the simulator
    (and YAML 1.1) does not read as a number; it is written 1.0e-05."""
    f = tmp_path / "ko.yaml"
    f.write_text(F.scenario_text("time_constants", 0.01, at))
    p = subprocess.run([str(taga), "check", str(ROOT / "params/models/taga1995-human-card.yaml"), str(f)],
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    assert "e-05" not in f.read_text() or "1.0e-05" in f.read_text()


def test_the_simulator_is_taga_bin_unless_given(tmp_path, monkeypatch):
    """`make functions BUILD=DIR` ran build/taga: the default is $TAGA_BIN (make passes its BUILD's)."""
    seen = {}
    monkeypatch.setenv("TAGA_BIN", str(tmp_path / "b" / "taga"))
    monkeypatch.setattr(F, "check", lambda taga, *a, **k: seen.setdefault("taga", taga) and (_ for _ in ()).throw(
        F.FunctionsError("stop")))
    (tmp_path / "m.yaml").write_text("{}\n")
    assert F.main([str(tmp_path / "m.yaml"), "--out", str(tmp_path / "o")]) == 2
    assert seen["taga"] == tmp_path / "b" / "taga"
