"""The pipeline's progress line (pipeline/taga/progress.py): its total never goes backwards when
Snakemake's checkpoints add steps, it estimates the time left once enough is done, and the
wrapped command's output and exit status come through unchanged."""
from __future__ import annotations

import subprocess
import sys

from helpers import ROOT

from pipeline.taga.progress import Progress


def test_the_total_only_grows_and_the_time_left_comes_once_a_tenth_is_done():
    t = iter([0.0, 10.0, 20.0, 30.0, 40.0])
    p = Progress(clock=lambda: next(t))
    assert p.line("Building DAG of jobs...") is None
    first = p.line("1 of 58 steps (2%) done")
    assert first.startswith("progress: 1 done of the 58 steps known") and "checkpoints may add steps" in first and "left" not in first
    assert "left" not in p.line("2 of 58 steps (3%) done")
    assert "left" not in p.line("3 of 58 steps (5%) done")  # 3 done, not yet a tenth of 58
    # a checkpoint adds steps: Snakemake's own total grows and its percentage drops; ours says more steps are known
    line = p.line("41 of 62 steps (66%) done")
    assert "41 done of the 62 steps" in line and "about 15 s left" in line  # 30 s for 41 steps, 21 to go
    assert p.known == 62 and p.done == 41
    assert "41 done of the 62" in p.line("40 of 60 steps (66%) done")  # nothing goes backwards


def test_the_wrapped_commands_output_and_status_come_through():
    script = "import sys; print('out'); [print(f'{i} of 4 steps ({i * 25}%) done', file=sys.stderr) for i in (1, 2, 3, 4)]; sys.exit(3)"
    p = subprocess.run([sys.executable, "-m", "pipeline.taga.progress", "--", sys.executable, "-c", script], cwd=ROOT,
                       capture_output=True, text=True, timeout=60)  # a hang guard
    assert p.returncode == 3 and p.stdout == "out\n"
    lines = p.stderr.splitlines()
    assert lines[0] == "1 of 4 steps (25%) done" and lines[1].startswith("progress: 1 done of the 4 steps")
    assert lines[-2] == "4 of 4 steps (100%) done" and lines[-1].startswith("progress: 4 done of the 4 steps")
