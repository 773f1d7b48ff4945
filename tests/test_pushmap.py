"""The push-phase map's logic (pipeline/taga/sweeps/pushmap.py) and the confirmed
ranges the regression and the report take (pipeline/taga/regress.py, report/stability.py), on
synthetic summaries: no simulator run."""
from __future__ import annotations

import cmath
from pathlib import Path

from pipeline.taga import regress
from pipeline.taga.sweeps import pushmap
from report import stability

CFG = {"pushmap": {"scenario": "push-phase", "phases": 4, "step": 100.0, "max": 500.0, "fine": 5.0, "after": 12.0,
                   "base_duration": 15.0, "verdict": 200.0}}


def test_the_phases_are_fractions_of_the_first_stride_after_convergence_and_after():
    base = {"converged_at": 10.7, "return_map": {"times": [9.9, 10.7, 11.5, 12.3, 13.1, 13.9]}}
    ph = pushmap.phases(base, CFG)
    assert ph["strike"] == 12.3 and abs(ph["period"] - 0.8) < 1e-9
    assert ph["times"] == [12.3, 12.5, 12.7, 12.9]
    # converged later than `after`: the first strike after convergence
    ph = pushmap.phases({**base, "converged_at": 12.5}, CFG)
    assert ph["strike"] == 13.1
    # never converged, or no whole stride left: no phases, and why
    assert pushmap.phases({**base, "converged_at": None}, CFG)["times"] == []
    assert "no whole stride" in pushmap.phases({"converged_at": 13.5, **{"return_map": base["return_map"]}}, CFG)["why"]


def test_the_grid_and_its_runs():
    ph = {"times": [12.3, 12.5, 12.7, 12.9]}
    runs = pushmap.coarse_runs(CFG, ph)
    assert len(runs) == 2 * 4 * 5 and runs[0] == "runs/push-phase/at=12.3+fx=100"
    assert "runs/push-phase/at=12.9+fx=-500" in runs
    assert pushmap.coarse_runs(CFG, {"times": []}) == []


def lines_of(first_fatal: dict[str, float | None]) -> dict[str, list[tuple[float, bool]]]:
    return {n: [(m, f is None or m < f) for m in (100.0, 200.0, 300.0, 400.0, 500.0)] for n, f in first_fatal.items()}


def test_bisections_go_to_the_lines_where_a_direction_fails_first():
    lines = lines_of({"forward-00": None, "forward-01": 400.0, "forward-02": 400.0, "forward-03": 500.0,
                      "backward-00": 100.0, "backward-01": 300.0, "backward-02": None, "backward-03": 200.0})
    t = pushmap.tasks(lines, 5.0)
    assert t == [{"task": "bisect", "line": "forward-01", "a": 60, "b": 80, "stable_a": True},
                 {"task": "bisect", "line": "forward-02", "a": 60, "b": 80, "stable_a": True},
                 {"task": "bisect", "line": "backward-00", "a": 0, "b": 20, "stable_a": True}]  # 0 N: the unpushed walk
    assert pushmap.tasks(lines_of({"forward-00": None}), 5.0) == []  # survived everywhere: nothing to bisect


def test_the_map_gives_the_smallest_fatal_push_and_the_verdict_at_every_phase():
    lines = lines_of({"forward-00": None, "forward-01": 400.0, "forward-02": 500.0, "forward-03": None,
                      "backward-00": 200.0, "backward-01": 300.0, "backward-02": 200.0, "backward-03": 300.0})
    lines["forward-01"] += [(340.0, True), (370.0, False), (355.0, True), (360.0, False)]  # a bisection's probes
    lines["backward-01"] = [(100.0, True), (200.0, False), (300.0, True), (400.0, False), (500.0, False)]
    m = pushmap.summarise(CFG, {"times": [1, 2, 3, 4]}, lines)
    fw, bw = m["directions"]["forward"], m["directions"]["backward"]
    assert fw["smallest_fatal"] == 360.0 and fw["at_phases"] == [1] and fw["verdict_survived"] == 4
    assert bw["smallest_fatal"] == 200.0 and bw["at_phases"] == [0, 1, 2]
    assert bw["verdict_survived"] == 1 and bw["verdict_phases"] == 4  # 200 N survived only at phase 3
    assert fw["monotone"] is True and bw["monotone"] is False  # backward-01 survives 300 N after failing 200 N
    assert m["lines"]["backward-01"]["monotone"] is False


def conf(lo_edge, lo_conf, hi_edge, hi_conf, lo_out=False, hi_out=False):
    return {"edges": [{"side": "lo", "edge": lo_edge, "confirmed": lo_conf, "outside": [lo_edge[1], lo_out] if lo_edge and lo_edge[1] is not None else None},
                      {"side": "hi", "edge": hi_edge, "confirmed": hi_conf, "outside": [hi_edge[1], hi_out] if hi_edge and hi_edge[1] is not None else None}]}


def test_the_confirmed_range_moves_with_the_long_runs():
    # both edges hold
    c = conf([0.5, 0.49], 0.5, [1.71, 1.72], 1.71)
    assert regress.confirmed_range(c, [0.5, 1.71]) == [0.5, 1.71]
    assert stability.confirmed_range([0.5, 1.71], c) == ([0.5, 1.71], True)
    # the high edge moved inward: the long run at 1.71 fell, 1.69 survived
    c = conf([0.5, 0.49], 0.5, [1.71, 1.72], 1.69)
    assert regress.confirmed_range(c, [0.5, 1.71]) == [0.5, 1.69]
    assert stability.confirmed_range([0.5, 1.71], c) == ([0.5, 1.69], False)
    # an end with nothing beyond (the scan's start, or the declared limit) keeps the horizon's end
    c = conf([0.0, None], None, [1.71, 1.72], 1.71)
    assert regress.confirmed_range(c, [0.0, 1.71]) == [0.0, 1.71]
    # an edge no long run confirmed: no range
    c = conf([0.5, 0.49], None, [1.71, 1.72], 1.71)
    assert regress.confirmed_range(c, [0.5, 1.71]) is None and stability.confirmed_range([0.5, 1.71], c)[0] is None
    # the outside point survived the long run: confirmed inside, but the edge did not hold as found
    c = conf([0.5, 0.49], 0.5, [1.71, 1.72], 1.71, hi_out=True)
    assert stability.confirmed_range([0.5, 1.71], c) == ([0.5, 1.71], False)


def test_the_decay_rate_of_a_geometric_return_recovers_its_factor():
    floor = 0.3
    for r in (0.5, 0.8, 0.9):
        d = [5.0 * r ** k for k in range(30)]
        assert abs(stability.decay_rate(d, floor) - r) < 1e-9
    # the peak may come a stride or two after the push; the floor ends the fit
    d = [1.0, 4.0] + [8.0 * 0.7 ** k for k in range(20)] + [0.3, 0.25, 0.35]
    assert abs(stability.decay_rate(d, floor) - 0.7) < 1e-9
    # a complex pair modulates the decay; its magnitude is still found within a few per cent
    lam = 0.8 * cmath.exp(1j * 2.0)
    d = [abs(6.0 * lam ** k + 6.0 * lam.conjugate() ** k * 0.3) for k in range(40)]
    assert abs(stability.decay_rate(d, 0.05) - 0.8) < 0.05
    # too few strides above the floor: no estimate
    assert stability.decay_rate([0.7, 0.65, 0.5], floor) is None
    assert stability.decay_rate([], floor) is None


def write_floquet(dirp: Path, eps: float, mu: float, converged: bool = True):
    d = dirp / "floquet" / f"eps={eps:g}"
    d.mkdir(parents=True)
    (d / "floquet.json").write_text(__import__("json").dumps({
        "max_abs_multiplier": mu, "section": {"converged": converged, "time": 10.7},
        "multipliers": [{"re": 0.0, "im": mu, "abs": mu}, {"re": 0.0, "im": -mu, "abs": mu}], "strides_simulated": 10}))


def test_the_floquet_margin_is_given_only_when_the_estimates_agree(tmp_path):
    cfg = {"floquet": {"eps": [0.5, 1.0], "agree": 0.1}}
    write_floquet(tmp_path / "a", 0.5, 0.80)
    write_floquet(tmp_path / "a", 1.0, 0.84)
    f = stability.floquet_context(tmp_path / "a", cfg)
    assert f["reliable"] is True and f["margin"] == 0.84 and f["stable"] is True
    write_floquet(tmp_path / "b", 0.5, 0.71)
    write_floquet(tmp_path / "b", 1.0, 1.30)  # the 1995 walker's estimates
    f = stability.floquet_context(tmp_path / "b", cfg)
    assert f["reliable"] is False and f["margin"] is None and f["stable"] is None and f["spread"] > 0.4
    write_floquet(tmp_path / "c", 0.5, 0.80, converged=False)
    write_floquet(tmp_path / "c", 1.0, 0.81)
    assert stability.floquet_context(tmp_path / "c", cfg)["reliable"] is False  # a section off the cycle
    write_floquet(tmp_path / "d", 0.5, 0.80)
    assert stability.floquet_context(tmp_path / "d", cfg)["reliable"] is False  # one estimate agrees with nothing
    assert stability.floquet_context(tmp_path / "e", cfg) is None


def test_a_downslope_range_moves_its_steep_end():
    # a downslope sweep's grid runs downward: its "hi" edge (the steep one) is the low end in value
    c = {"edges": [{"side": "lo", "edge": [0.0, None], "confirmed": 0.0},
                   {"side": "hi", "edge": [-0.0785398, -0.0872665], "confirmed": -0.0698132,
                    "outside": [-0.0872665, False]}]}
    assert regress.confirmed_range(c, [-0.0785398, 0.0]) == [-0.0698132, 0.0]
    assert stability.confirmed_range([-0.0785398, 0.0], c) == ([-0.0698132, 0.0], False)
