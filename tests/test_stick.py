"""report/stick.py: a stick figure of a run, and a clear error for a window the trace does not hold."""
from __future__ import annotations

import subprocess
import sys

from conftest import MODEL91, ROOT


def test_stick_figure_and_a_window_past_the_run(run_taga):
    r = run_taga("run", MODEL91, "--duration", "1.5", out="st")
    assert r.code == 0, r.stderr
    ok = subprocess.run([sys.executable, "report/stick.py", str(r.out), "--from", "0.5", "--to", "1.2"], cwd=ROOT,
                        capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    assert (r.out / "stick.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    past = subprocess.run([sys.executable, "report/stick.py", str(r.out), "--from", "10", "--to", "14"], cwd=ROOT,
                          capture_output=True, text=True)
    assert past.returncode == 2
    assert "no row from t = 10" in past.stderr and "Traceback" not in past.stderr
