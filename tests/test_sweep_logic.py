"""Direct tests of the sweep logic (pipeline/taga/sweep.py) on synthetic points: the grid, the
refinement between coarse neighbours that disagree, the stable intervals, the one containing the
reference, and what counts as stable. No simulator run: each stability is given."""
from __future__ import annotations

import json
import random

import pytest

from pipeline.taga import sweep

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
