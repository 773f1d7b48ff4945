"""report/stick.py: a stick figure of a run, and a clear error for a window the trace does not hold."""
from __future__ import annotations

import subprocess
import sys

import pytest
from helpers import MODEL91, ROOT

from pipeline.taga.client.trace import read_trace
from report.stick import frame_rows, reach, spaced_rows


@pytest.mark.slow  # a traced walk and matplotlib: 2 s; left out of `make test-fast`
def test_stick_figure_and_a_window_past_the_run(run_taga):
    r = run_taga("run", MODEL91, "--duration", "1.5", out="st")
    assert r.code == 0, r.stderr
    ok = subprocess.run([sys.executable, "-m", "report.stick", str(r.out), "--from", "0.5", "--to", "1.2"], cwd=ROOT,
                        capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    assert (r.out / "stick.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    past = subprocess.run([sys.executable, "-m", "report.stick", str(r.out), "--from", "10", "--to", "14"], cwd=ROOT,
                          capture_output=True, text=True)
    assert past.returncode == 2
    assert "no row from t = 10" in past.stderr and "Traceback" not in past.stderr


@pytest.mark.slow  # traced walks and matplotlib: 1.2 s; left out of `make test-fast`
def test_a_strip_draws_the_walkers_side_by_side(run_taga, tmp_path):
    r = run_taga("run", MODEL91, "--duration", "1.5", out="strip")
    assert r.code == 0, r.stderr
    out = tmp_path / "strip.png"
    ok = subprocess.run([sys.executable, "-m", "report.stick", str(r.out), "--from", "0.5", "--to", "1.4", "--strip",
                         "--out", str(out)], cwd=ROOT, capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    tr = read_trace(r.out)
    rows = frame_rows(tr, [0.5, 0.59, 0.68])
    assert list(tr.t[rows].round(2)) == [0.5, 0.59, 0.68]
    back, ahead = reach(tr, rows)
    assert back < 0 < ahead  # the walker reaches behind and ahead of its hips
    spaced = spaced_rows(tr, 0.0, 1.5)
    hips = [tr["hat_top_x"][i] for i in spaced]  # the 1991 walker: its point-mass HAT at the hips
    assert len(spaced) >= 1 and all(b - a > 0 for a, b in zip(hips, hips[1:]))
