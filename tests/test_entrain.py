"""The entrainment measure's locking rule on synthetic right heel strikes (pipeline/taga/sweeps/entrain.py;
no simulation): frequency, spread and phase held over the last strides, and the range of periods
locked on a grid."""
from __future__ import annotations

import math

import pytest

from pipeline.taga.sweeps import entrain

RULE = {"last": 10, "tol": 0.01, "spread": 0.01, "phase_tol": 0.05}
SINCE = 25.0


def strikes(first: float, strides: list[float]) -> list[float]:
    t = [first]
    for d in strides:
        t.append(t[-1] + d)
    return t


def test_strikes_every_period_lock():
    T = 1.05
    t = strikes(20.3, [1.11] * 4 + [T] * 20)
    r = entrain.judge(t, T, "walking", SINCE, RULE)
    assert r["locked"] and r["walks"] and r["strides"] == 10
    assert r["mean"] == pytest.approx(T, abs=1e-9) and r["sd"] == pytest.approx(0, abs=1e-9)
    assert r["phase_spread"] == pytest.approx(0, abs=1e-6)


def test_the_natural_stride_does_not_lock_to_another_period():
    r = entrain.judge(strikes(20.3, [1.11] * 25), 1.05, "walking", SINCE, RULE)
    assert not r["locked"] and r["mean"] == pytest.approx(1.11)


def test_a_mean_within_one_percent_locks_and_beyond_does_not():
    T = 1.0
    inside = entrain.judge(strikes(20.0, [T * 1.004] * 30), T, "walking", SINCE, RULE)
    outside = entrain.judge(strikes(20.0, [T * 1.015] * 30), T, "walking", SINCE, RULE)
    assert inside["locked"]
    assert not outside["locked"]


def test_scattered_strides_do_not_lock_even_with_the_right_mean():
    T = 1.1
    d = [T * (1 + 0.03 * (-1) ** k) for k in range(30)]  # mean T, SD 3 % of T
    r = entrain.judge(strikes(20.0, d), T, "walking", SINCE, RULE)
    assert r["mean"] == pytest.approx(T, rel=1e-3)
    assert r["sd"] == pytest.approx(0.03 * T, rel=1e-3)
    assert not r["locked"]


def test_a_drifting_phase_does_not_lock():
    """Each stride 0.9 % long: the mean passes 1 %, but the 10 strikes that end the last 10
    strides move 9 x 0.009 = 0.081 of a cycle against the drive, 0.0405 either side of their
    mean; a tighter phase tolerance refuses it."""
    T = 1.0
    t = strikes(20.0, [T * 1.009] * 30)
    loose = entrain.judge(t, T, "walking", SINCE, RULE)
    tight = entrain.judge(t, T, "walking", SINCE, {**RULE, "phase_tol": 0.02})
    assert loose["phase_spread"] == pytest.approx(0.0405, abs=1e-4)
    assert loose["locked"] and not tight["locked"]


def test_a_fall_or_too_few_strides_is_not_locked():
    T = 1.05
    t = strikes(20.3, [T] * 20)
    assert not entrain.judge(t, T, "fell", SINCE, RULE)["locked"]
    short = entrain.judge(t[:8], T, "walking", SINCE, RULE)
    assert not short["locked"] and short["mean"] is None
    assert entrain.judge([None, *t], T, "walking", SINCE, RULE)["locked"]  # a stride without a section


def test_the_phase_spread_wraps_around_a_cycle():
    assert entrain.phase_spread([0.98, 2.02, 3.0], 1.0) == pytest.approx(0.02, abs=1e-9)
    assert entrain.phase_spread([0.0, 0.25, 0.5, 0.75], 1.0) == 0.5  # no mean phase
    assert math.isinf(entrain.phase_spread([], 1.0))


def test_the_locked_range_and_whether_it_is_contiguous():
    rows = [{"period": p, "locked": lk} for p, lk in [(1.2, False), (1.0, True), (1.1, True), (0.9, False)]]
    assert entrain.locked_range(rows) == {"min": 1.0, "max": 1.1, "contiguous": True, "locked": [1.0, 1.1]}
    rows.append({"period": 1.3, "locked": True})
    r = entrain.locked_range(rows)
    assert (r["min"], r["max"], r["contiguous"]) == (1.0, 1.3, False)
    assert entrain.locked_range([{"period": 1.0, "locked": False}])["min"] is None


def test_the_strides_after_a_time():
    assert entrain.strides_after([19.0, None, 20.5, 21.5, 22.75], 20.0) == pytest.approx([1.0, 1.25])


def test_the_mean_phase_is_where_the_strikes_fall_in_the_drive():
    T = 1.1
    t = strikes(20.0 + 0.25 * T, [T] * 10)  # 20 s is 18.18 periods: the first strike at 0.43 of one
    assert entrain.mean_phase(t, T) == pytest.approx((20.0 / T + 0.25) % 1.0, abs=1e-9)
    assert entrain.mean_phase([0.98, 2.02], 1.0) == pytest.approx(0.0, abs=1e-9) or \
        entrain.mean_phase([0.98, 2.02], 1.0) == pytest.approx(1.0, abs=1e-9)
    assert entrain.mean_phase([0.0, 0.5], 1.0) is None
    r = entrain.judge(strikes(20.3, [T] * 20), T, "walking", SINCE, RULE)
    assert r["phase"] == pytest.approx((20.3 / T) % 1.0, abs=1e-4)  # rounded to 4 digits


@pytest.mark.parametrize("period", [0.95, 1.1, 1.2345])
@pytest.mark.parametrize("onset", [0.0, 0.25, 0.5])
def test_the_drive_starts_at_its_onset_whatever_the_period(period, onset):
    ph = entrain.drive_phase(20.0, period, onset)
    assert -math.pi <= ph <= math.pi  # within the simulator's bound (+-2 pi)
    assert math.sin(2 * math.pi * 20.0 / period + ph) == pytest.approx(math.sin(2 * math.pi * onset), abs=1e-9)
    assert math.cos(2 * math.pi * 20.0 / period + ph) == pytest.approx(math.cos(2 * math.pi * onset), abs=1e-9)


def test_a_period_is_locked_only_when_it_locks_from_every_onset():
    def row(T, onset, locked, walks=True):
        return {"period": T, "onset": onset, "locked": locked, "walks": walks}
    rows = [row(1.0, 0.0, True), row(1.0, 0.5, True), row(1.1, 0.0, True), row(1.1, 0.5, False, walks=False),
            row(1.2, 0.0, False), row(1.2, 0.5, False)]
    s = entrain.summarise(0.1, rows)
    assert s["range"]["locked"] == [1.0]
    assert s["range_any"]["locked"] == [1.0, 1.1]
    assert s["walks"] == [1.0, 1.2]
    assert s["runs"] == rows and s["amplitude"] == 0.1


def test_a_result_judged_again_by_a_tighter_rule_from_its_numbers():
    """rejudge: the same runs, the rule's tolerances changed; no simulation."""
    T = 1.0
    good = entrain.judge(strikes(20.0, [T] * 30), T, "walking", SINCE, RULE)
    drift = entrain.judge(strikes(20.0, [1.1 * 1.009] * 30), 1.1, "walking", SINCE, RULE)  # spread 0.0405
    assert good["locked"] and drift["locked"] and drift["phase_spread"] == pytest.approx(0.0405, abs=1e-4)
    res = {"protocol": dict(RULE), "walkers": {"w": {"cycle": {}, "amplitudes": [
        {"amplitude": 0.1, "runs": [{**good, "onset": 0.0}, {**drift, "onset": 0.0}]}]}}}
    tight = entrain.rejudge(res, {"tol": 0.01, "spread": 0.01, "phase_tol": 0.02})
    a = tight["walkers"]["w"]["amplitudes"][0]
    assert [r["locked"] for r in a["runs"]] == [True, False]
    assert a["range"]["locked"] == [1.0]
    assert tight["protocol"]["phase_tol"] == 0.02 and res["protocol"]["phase_tol"] == 0.05
    assert not entrain.holds({"period": 1.0, "walks": True, "mean": None, "sd": None, "phase_spread": None}, RULE)
