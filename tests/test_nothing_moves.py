"""Nothing moves: every scenario on both models gives the trace.csv, events.csv and summary.json
physics recorded in tests/reference/fingerprints.json (6 s runs: the start-up and most scheduled changes). A change that must not change a
result (a refactor, a faster step) keeps this test green; a deliberate change of the physics
records the file again (`python -m pipeline.taga.samerun --new build/taga --record
tests/reference/fingerprints.json --duration 6`) and says why in its commit."""
from __future__ import annotations

import subprocess
import sys

import pytest

from conftest import ROOT, SANITIZED


@pytest.mark.skipif(SANITIZED, reason="the sanitizer build is checked by the other tests; this one compares results")
def test_every_scenario_gives_the_recorded_results(taga):
    p = subprocess.run([sys.executable, "-m", "pipeline.taga.samerun", "--new", str(taga), "--against",
                        str(ROOT / "tests" / "reference" / "fingerprints.json")], cwd=ROOT, capture_output=True,
                       text=True, timeout=900)
    differing = [line for line in p.stdout.splitlines() if line.startswith("DIFFERS")]
    assert p.returncode == 0 and not differing, "\n".join(differing) or p.stderr
    assert "44 same, 0 differ" in p.stdout
