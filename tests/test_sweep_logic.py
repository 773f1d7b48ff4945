"""Direct tests of the sweep logic (pipeline/taga/analysis/sweep.py) on synthetic points: the grid, the
refinement between coarse neighbours that disagree, the stable intervals, the one containing the
reference, and what counts as stable. No simulator run: each stability is given."""
from __future__ import annotations

import json
import math
import random

import pytest
import yaml

from pipeline.taga import pconfig
from pipeline.taga.analysis import sweep
from pipeline.taga.sweeps import search, sweep_step

FINE = 0.01


def close(a, b, tol: float = 1e-9) -> bool:
    """Two values (or sequences of them) equal to within rounding: grid() rounds to 10 decimals."""
    if isinstance(a, (list, tuple)):
        return len(a) == len(b) and all(close(x, y, tol) for x, y in zip(a, b))
    return abs(a - b) <= tol


# ---- grid -----------------------------------------------------------------------------------
def test_grid_holds_both_ends_and_every_step_without_drift():
    g = sweep.grid(0.0, 2.0, 0.1)
    assert len(g) == 21 and g[0] == 0.0 and g[-1] == 2.0
    # 3 * 0.1 is 0.30000000000000004 in floating point: the grid's values are the decimal ones,
    # so a run's key (factor=0.3) and a value read back from it compare equal
    assert g[3] == 0.3 and g[7] == 0.7
    assert all(close(b - a, 0.1) for a, b in zip(g, g[1:]))
    assert sweep.grid(1.0, 1.0, 0.1) == [1.0]
    assert sweep.grid(9.81, 13.81, 2.0) == [9.81, 11.81, 13.81]


def test_grid_never_passes_its_upper_end():
    for lo, hi, step in ((0.0, 1.0, 0.6), (0.5, 0.6, 0.04), (0.0, 2.0, 0.3)):
        assert max(sweep.grid(lo, hi, step)) <= hi + 1e-9, (lo, hi, step)
    assert sweep.grid(0.0, 1.0, 0.6) == [0.0, 0.6]
    # a step that divides the span reaches its end exactly, despite the floating-point quotient
    assert sweep.grid(0.5, 2.0, 0.1)[-1] == 2.0 and len(sweep.grid(0.5, 2.0, 0.1)) == 16
    assert sweep.grid(0.7, 0.8, 0.01)[-1] == 0.8 and len(sweep.grid(0.7, 0.8, 0.01)) == 11


# ---- refinement -----------------------------------------------------------------------------
def test_refinement_fills_only_gaps_between_disagreeing_neighbours():
    # non-monotone: unstable, stable, stable, unstable, stable, unstable
    coarse = [(0.0, False), (0.1, True), (0.2, True), (0.3, False), (0.4, True), (0.5, False)]
    fine = sweep.refinement(coarse, FINE)
    expect = [round(a + i * FINE, 10) for a in (0.0, 0.2, 0.3, 0.4) for i in range(1, 10)]
    assert close(fine, expect)
    assert not any(0.1 < x < 0.2 for x in fine)  # both stable: nothing to refine there
    assert not set(fine) & {x for x, _ in coarse}  # strictly between: no coarse point is run twice


def test_refinement_does_not_depend_on_the_order_of_the_points():
    coarse = [(round(0.1 * i, 10), i in (3, 4, 5, 9)) for i in range(12)]
    shuffled = coarse[:]
    random.Random(1).shuffle(shuffled)
    assert sweep.refinement(shuffled, FINE) == sweep.refinement(coarse, FINE)


def test_refinement_of_a_uniform_or_single_point_scan_is_empty():
    assert sweep.refinement([(x, True) for x in sweep.grid(0, 2, 0.1)], FINE) == []
    assert sweep.refinement([(x, False) for x in sweep.grid(0, 2, 0.1)], FINE) == []
    assert sweep.refinement([(1.0, True)], FINE) == []
    assert sweep.refinement([], FINE) == []


# ---- intervals and containing ---------------------------------------------------------------
def test_intervals_are_the_maximal_runs_of_stable_points():
    pts = [(0.0, False), (0.1, True), (0.2, True), (0.3, False), (0.4, True), (0.5, False), (0.6, True), (0.7, True)]
    assert sweep.intervals(pts) == [(0.1, 0.2), (0.4, 0.4), (0.6, 0.7)]  # a lone stable point is [x, x]
    assert sweep.intervals(reversed(pts)) == sweep.intervals(pts)  # sorted first
    assert sweep.intervals([(x, False) for x in (0.1, 0.2)]) == []
    assert sweep.intervals([(x, True) for x in (0.1, 0.2)]) == [(0.1, 0.2)]  # a run that reaches the scan's end
    assert sweep.intervals([]) == []


def test_containing_picks_the_interval_of_the_reference_within_rounding():
    ivs = [(0.1, 0.2), (0.4, 1.0), (1.3, 1.5)]
    assert sweep.containing(ivs, 1.0) == (0.4, 1.0)
    assert sweep.containing(ivs, 1.0 + 5e-10) == (0.4, 1.0)  # a value read back from text, off by rounding
    assert sweep.containing(ivs, 0.4 - 5e-10) == (0.4, 1.0)
    assert sweep.containing(ivs, 1.2) is None  # between two stable intervals
    assert sweep.containing(ivs, 1.0 + 1e-6) is None
    assert sweep.containing([], 1.0) is None


# ---- stable_of ------------------------------------------------------------------------------
@pytest.mark.parametrize("summary, stable", [
    ({"stable": True, "outcome": "walking"}, True),
    ({"stable": False, "outcome": "fell"}, False),
    ({"stable": None, "outcome": "walking"}, False),  # too short to judge is not stable
    ({"outcome": "walking"}, False),                  # no verdict (a crashed run) is not stable
    ({"stable": 1}, False), ({"stable": "true"}, False),  # only the JSON true counts
])
def test_stable_is_the_summary_verdict_and_nothing_else(summary, stable):
    assert sweep.stable_of(summary) is stable


def test_read_points_pairs_each_file_with_its_value_and_verdict(tmp_path):
    files = []
    for v, st in ((0.5, True), (0.6, None)):
        f = tmp_path / f"factor={v}" / "summary.json"
        f.parent.mkdir()
        f.write_text(json.dumps({"stable": st}))
        files.append(f)
    pts = sweep.read_points(files, lambda f: float(f.parent.name.split("=")[1]))
    assert [(x, s) for x, s, _ in pts] == [(0.5, True), (0.6, False)]
    seen = []
    sweep.read_points(files, lambda f: 0.0, load=lambda fs: seen.extend(fs) or [{} for _ in fs])
    assert seen == files  # the checker, when given, reads every file


# ---- the two passes together ----------------------------------------------------------------
def scan(stable, lo: float, hi: float, step: float, fine: float) -> list[tuple[float, float]]:
    """The sweep as the pipeline runs it: the coarse grid, the refinement, the intervals of all points."""
    coarse = [(x, stable(x)) for x in sweep.grid(lo, hi, step)]
    refined = [(x, stable(x)) for x in sweep.refinement(coarse, fine)]
    return sweep.intervals(coarse + refined)


def test_two_passes_find_every_edge_of_a_non_monotone_stable_set_to_the_fine_step():
    # two stable intervals, each wider than the coarse step, edges off the coarse grid
    def stable(x: float) -> bool:
        return 0.43 - 1e-9 <= x <= 1.27 + 1e-9 or 1.55 - 1e-9 <= x <= 1.72 + 1e-9
    ivs = scan(stable, 0.0, 2.0, 0.1, FINE)
    assert len(ivs) == 2
    assert close(ivs[0], (0.43, 1.27)) and close(ivs[1], (1.55, 1.72))  # exact: the edges lie on the fine grid
    assert close(sweep.containing(ivs, 1.0), (0.43, 1.27))


def test_an_edge_between_fine_points_is_bracketed_within_one_fine_step():
    edge_lo, edge_hi = 0.4337, 1.2651  # not on any grid

    def stable(x: float) -> bool:
        return edge_lo <= x <= edge_hi
    lo, hi = scan(stable, 0.0, 2.0, 0.1, FINE)[0]
    # the reported interval is the outermost stable points: inside the true one, by less than a fine step
    assert edge_lo <= lo < edge_lo + FINE and edge_hi - FINE < hi <= edge_hi


def test_a_scan_that_is_stable_at_its_end_reports_the_end():
    ivs = scan(lambda x: x >= 0.35, 0.0, 2.0, 0.1, FINE)
    assert close(ivs, [(0.35, 2.0)])  # the upper end is the scan's (the report marks it "scan end")


# ---- the search after the coarse grid (pipeline/taga/sweeps/search.py) -------------
LINE = search.Line(anchor=0.0, fine=0.01, step=10, lo=0, hi=400)  # factors 0 to 4 by 0.01, coarse 0.1


def run_search(stable_value, line: search.Line = LINE, lo: float = 0.0, hi: float = 2.0):
    """The sweep as the pipeline now runs it: the coarse grid, then every task (bisections and
    extensions) with the oracle, counting the runs. Returns (intervals of values, runs, ended)."""
    calls: list[int] = []

    def oracle(n: int) -> bool:
        calls.append(n)
        return stable_value(line.value(n))
    coarse = [(n, oracle(n)) for n in range(line.index(lo), line.index(hi) + 1, line.step)]
    pts, ended = list(coarse), {}
    for t in search.tasks(coarse, line):
        if t["task"] == "bisect":
            pts += search.bisect(t["a"], t["b"], t["stable_a"], oracle)
        else:
            probes, how = search.extend(t["from"], t["dir"], line, oracle)
            pts += probes
            ended[t["dir"]] = how
    assert len(calls) == len(set(calls)), "no point is run twice"
    ivs = [(line.value(a), line.value(b)) for a, b in search.intervals(pts)]
    return ivs, len(calls), ended, pts


def test_line_maps_indices_to_the_values_of_the_grid_and_back():
    assert LINE.value(0) == 0.0 and LINE.value(78) == 0.78 and LINE.value(10) == 0.1
    assert all(LINE.index(LINE.value(n)) == n for n in range(-50, 450))
    slope = search.Line(anchor=0.0, fine=0.5, step=4, lo=0, hi=60, sign=-1, degrees=True)
    assert slope.value(4) == round(-math.radians(2.0), 7)  # the coarse slope grid's value, as the runs' keys
    assert all(slope.index(slope.value(n)) == n for n in range(0, 61))
    grav = search.Line(anchor=1.81, fine=0.25, step=4, lo=-6, hi=32)
    assert grav.value(-6) == 0.31 and grav.value(4) == 2.81 and grav.index(0.31) == -6


def test_tasks_bisect_each_disagreeing_neighbour_pair_and_extend_stable_ends():
    coarse = [(0, False), (10, True), (20, True), (30, False), (40, True)]
    t = search.tasks(coarse, search.Line(0.0, 0.01, 10, 0, 60))
    assert [x for x in t if x["task"] == "bisect"] == [
        {"task": "bisect", "a": 0, "b": 10, "stable_a": False}, {"task": "bisect", "a": 20, "b": 30, "stable_a": True},
        {"task": "bisect", "a": 30, "b": 40, "stable_a": False}]
    assert [x for x in t if x["task"] == "extend"] == [{"task": "extend", "from": 40, "dir": 1}]
    # at the declared limit, or not stable at the end: nothing to extend; neighbours one step apart: nothing to bisect
    assert search.tasks(coarse, search.Line(0.0, 0.01, 10, 0, 40)) == t[:-1]
    assert search.tasks([(0, True), (1, False)], LINE) == []


def test_bisection_finds_each_edge_to_the_fine_step_in_fewer_runs_than_refinement():
    def stable(x: float) -> bool:
        return 0.43 - 1e-9 <= x <= 1.27 + 1e-9
    ivs, runs, ended, _ = run_search(stable)
    assert close(ivs, [(0.43, 1.27)])
    # 21 coarse points and at most ceil(log2(10)) = 4 bisection runs per edge, against 9 per edge
    # for every-1 % refinement
    assert 21 + 2 * 3 <= runs <= 21 + 2 * 4
    refined = len(sweep.refinement([(x, stable(x)) for x in sweep.grid(0.0, 2.0, 0.1)], FINE))
    assert refined == 18 and runs - 21 < refined
    assert ended == {}


def test_every_stable_interval_among_the_runs_is_still_reported():
    def stable(x: float) -> bool:
        return 0.43 - 1e-9 <= x <= 1.27 + 1e-9 or 1.55 - 1e-9 <= x <= 1.72 + 1e-9
    ivs, _, _, _ = run_search(stable)
    assert close(ivs, [(0.43, 1.27), (1.55, 1.72)])
    assert close(sweep.containing(ivs, 1.0), (0.43, 1.27))


def test_a_range_that_reaches_the_scan_end_is_extended_until_it_fails():
    ivs, runs, ended, _ = run_search(lambda x: 0.35 - 1e-9 <= x <= 2.63 + 1e-9)
    assert close(ivs, [(0.35, 2.63)])  # beyond the coarse scan's 2.0, to the fine step
    assert ended == {1: "failure"}
    assert runs == 21 + 4 + 7 + 4  # the low edge's bisection, 2.1..2.7 by coarse steps, the high edge's bisection


def test_a_range_stable_up_to_the_declared_limit_is_marked_as_such():
    ivs, _, ended, _ = run_search(lambda x: x >= 0.35 - 1e-9, line=search.Line(0.0, 0.01, 10, 0, 255))
    assert close(ivs, [(0.35, 2.55)])  # the limit is run even off the coarse grid
    assert ended == {1: "limit"}
    # and at the low end: a scan from 0.6 extended down to its limit 0.2, which fails there
    ivs, _, ended, _ = run_search(lambda x: 0.27 - 1e-9 <= x <= 1.3 + 1e-9, line=search.Line(0.0, 0.01, 10, 20, 400),
                                  lo=0.6, hi=2.0)
    assert close(ivs, [(0.27, 1.3)]) and ended == {-1: "failure"}


def test_the_cvode_and_thesis_joints_sweeps_extend_by_their_own_coarser_step():
    cfg = yaml.safe_load(open("pipeline/config/config.yaml"))
    rb, fine = cfg["robustness"], cfg["robustness"]["fine"]
    line = search.line_of(cfg, "robustness", "feedback")
    assert line.step == round(rb["coarse"]["step"] / fine) and line.value(line.hi) == rb["limit"]["hi"]
    line = search.line_of(cfg, "robustness-cvode", "feedback")  # the shipped config: ours' grid
    assert line.step == round(rb["coarse"]["step"] / fine) and line.value(line.hi) == rb["limit"]["hi"]
    cfg["robustness"]["coarse"]["lo"] = cfg["robustness"]["limit"]["lo"] = 0.0  # a grid from 0, as before tau > 0
    cfg["joints"]["coarse"] = {"lo": 0.0, "hi": 2.0, "step": 0.2}
    line = search.line_of(cfg, "robustness-joints", "feedback")
    assert line.step == 20 and (line.lo, line.hi) == (0, 400)
    # stable to the limit 4.0 from a scan ending at 2.0: 10 runs by 0.2 (20 by ours, 0.1)
    probes, how = search.extend(200, 1, line, lambda n: True)
    assert how == "limit" and [n for n, _ in probes] == list(range(220, 401, 20))
    # failing at 3.3: the failing step (3.4) then its edge bisected back to 3.23
    probes, how = search.extend(200, 1, line, lambda n: n <= 323)
    assert how == "failure" and [n for n, _ in probes][:7] == [220, 240, 260, 280, 300, 320, 340]
    assert max(n for n, s in probes if s) == 323 and min(n for n, s in probes if not s) == 324
    # without joints.coarse the thesis joints' sweeps use ours; the CVODE sweep likewise
    del cfg["joints"]["coarse"]
    assert search.line_of(cfg, "robustness-joints", "feedback").step == round(rb["coarse"]["step"] / fine)
    cfg["integrators"]["robustness_coarse"] = {"lo": 0.0, "hi": 2.0, "step": 0.25}
    assert search.line_of(cfg, "robustness-cvode", "feedback").step == 25
    del cfg["integrators"]["robustness_coarse"]
    assert search.line_of(cfg, "robustness-cvode", "feedback").step == round(rb["coarse"]["step"] / fine)


@pytest.mark.parametrize("g, ok", [
    ({"lo": 0.0, "hi": 2.0, "step": 0.2}, True), ({"lo": 0.0, "hi": 2.0, "step": 0.25}, True),
    ({"lo": 0.0, "hi": 2.0, "step": 0.0}, False), ({"lo": 0.0, "hi": 2.0, "step": 0.205}, False),
    ({"lo": 0.005, "hi": 2.0, "step": 0.2}, False), ({"lo": 1.2, "hi": 2.0, "step": 0.2}, False),
    ({"lo": 0.0, "hi": 2.0}, False), ({"lo": 0.0, "hi": True, "step": 0.2}, False), ("0-2", False)])
def test_a_sweeps_own_grid_must_contain_the_reference_on_the_fine_grid(g, ok):
    ok_, msg = sweep.grid_problem(g, {"reference": 1.0, "fine": 0.01}, "joints.coarse")
    assert ok_ is ok and msg.startswith("joints.coarse: ")


def test_the_edges_of_the_range_containing_the_reference():
    pts = [(0, False), (43, True), (42, False), (100, True), (127, True), (128, False), (200, True)]
    assert search.edge(pts, 100, "lo") == (43, 42)
    assert search.edge(pts, 100, "hi") == (127, 128)
    assert search.edge([(0, True), (100, True)], 100, "hi") == (100, None)  # nothing beyond: the scan's end
    assert search.edge([(100, False)], 100, "lo") is None  # the reference itself is not stable


def test_a_confirmation_moves_an_edge_inward_until_the_long_run_survives():
    long_ok = lambda n: 45 <= n <= 125  # noqa: E731  the long runs fail nearer the edges than the horizon's
    c = search.confirm(43, 42, 100, 10, long_ok)
    assert c["confirmed"] == 45 and c["inside"] == [(43, False), (44, False), (45, True)] and c["outside"] == (42, False)
    c = search.confirm(127, 128, 100, 10, long_ok)
    assert c["confirmed"] == 125 and [n for n, _ in c["inside"]] == [127, 126, 125]
    # an edge that holds: one long run inside, one outside
    c = search.confirm(125, 126, 100, 10, long_ok)
    assert c["confirmed"] == 125 and c["inside"] == [(125, True)] and c["outside"] == (126, False)
    # at most `steps` moves, and never past the reference
    assert search.confirm(43, 42, 100, 1, long_ok)["confirmed"] is None
    assert search.confirm(102, 103, 100, 10, lambda n: False)["inside"][-1][0] == 100


def test_the_ends_of_a_sweep_say_whether_and_how_its_scan_was_passed():
    coarse = [LINE.value(n) for n in range(0, 201, 10)]
    ext = {"task": {"task": "extend", "from": 200, "dir": 1}, "ended": "failure",
           "probes": [[2.1, False], [2.05, True], [2.08, False], [2.06, True], [2.07, False]]}
    e = sweep_step.ends(coarse, [], [0.83, 2.06], [ext], LINE)
    assert e["hi"] == {"scan_end": 2.0, "reached": True, "limit": 4.0, "extended": "failure", "to": 2.1}
    assert e["lo"] == {"scan_end": 0.0, "reached": False, "limit": 0.0, "extended": None, "to": None}
    lim = {"task": {"task": "extend", "from": 200, "dir": 1}, "ended": "limit",
           "probes": [[LINE.value(n), True] for n in range(210, 401, 10)]}
    e = sweep_step.ends(coarse, [], [0.83, 4.0], [lim], LINE)
    assert e["hi"]["reached"] and e["hi"]["extended"] == "limit" and e["hi"]["to"] == 4.0
    assert sweep_step.ends(coarse, [], None, [], LINE)["hi"]["reached"] is False  # no range: nothing reached


@pytest.mark.parametrize("g, msg", [
    ({"lo": 0.0, "hi": 2.0, "step": 0.205}, "integrators.robustness_coarse: lo and step on the fine grid"),
    ({"lo": 1.5, "hi": 2.0, "step": 0.2}, "integrators.robustness_coarse: {lo, hi, step}, step > 0, containing"),
])
def test_a_bad_cvode_grid_stops_the_pipeline_before_any_run(g, msg):
    cfg = pconfig.load({"quick": "0"})
    pconfig.check(cfg)  # the shipped config passes
    cfg["integrators"]["robustness_coarse"] = g
    with pytest.raises(pconfig.ConfigError, match=msg.replace("(", r"\(").replace("{", r"\{").replace("}", r"\}")):
        pconfig.check(cfg)
