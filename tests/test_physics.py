"""The engine against an independent integration of Taga's 1991 equations, and the 1991 walker."""
from __future__ import annotations

import csv

import pytest
from helpers import MODEL91, SANITIZED
from reference.taga1991_lagrange import simulate


@pytest.mark.slow  # the equations integrated in Python: 8-10 s each; left out of `make test-fast`
@pytest.mark.parametrize("planar", ["ball_projection", "hinge_plane2d"])
def test_ode_engine_matches_the_1991_equations(run_taga, planar):
    T = 0.3 if SANITIZED else 0.6
    ref = simulate(T, 1e-4)
    r = run_taga("run", MODEL91, "--duration", str(T), "--trace-every", "0.05", "--set", f"numerics.planar={planar}")
    assert r.code == 0, r.stderr
    rows = list(csv.DictReader((r.out / "trace.csv").open()))
    assert len(rows) == len(ref)
    worst = 0.0
    for row, (t, xh, yh, t5, t8, t11, t14) in zip(rows, ref):
        assert abs(float(row["t"]) - t) < 1e-9
        ours = [float(row[c]) for c in ("hat_x", "hat_y", "r_thigh_th", "l_thigh_th", "r_shank_th", "l_shank_th")]
        for a, b in zip(ours, (xh, yh, t5, t8, t11, t14)):
            worst = max(worst, abs(a - b))
    # first-order ODE steps against RK4 at the same step: agreement to a few 1e-4
    assert worst < 2e-3, worst


@pytest.mark.slow  # a 20 s walk (`make test-fast` runs the 1991 walker short); left out of `make test-fast`
@pytest.mark.skipif(SANITIZED, reason="20 s of walking is covered by the plain build")
def test_1991_walker_walks_20_s(taga_once):
    r = taga_once("run", MODEL91, "--duration", "20", "--no-trace")  # test_limit_cycle.py's too
    assert r.code == 0
    s = r.summary
    assert s["outcome"] == "walking"
    # Its limit cycle, which any start from 0.5 to 1.5 m/s reaches (params/HISTORY.md): 0.889 m/s
    # with a 0.843 s stride, the same with either planar realisation. The tolerance (10 % on the
    # speed, 5 % on the stride) admits another ODE build or solver setting, and still tells this
    # gait from the others the scan of params/HISTORY.md found (1.9 m/s with the ankle gains 10, 75).
    assert s["mean_speed"] == pytest.approx(0.889, rel=0.10)
    assert s["stride_period"] == pytest.approx(0.843, rel=0.05)
    assert s["cycles"] >= 15  # 20 s at 0.843 s a stride is 23 strides, less the start-up


def test_1991_walker_falls_from_rest(run_taga):
    """The listing's at-rest start falls (README): the model file starts at 0.9 m/s."""
    r = run_taga("run", MODEL91, "--duration", "5", "--no-trace", "--set", "initial.root.velocity=[0, 0]")
    assert r.summary["outcome"] == "fell"
