"""Nothing moves: every thesis scenario (params/thesis/) on both models gives the trace.csv,
events.csv and summary.json physics recorded in tests/reference/fingerprints.json (6 s runs: the
start-up and most scheduled changes). A change that must not change a result (a refactor, a faster step) keeps this test
green; a deliberate change of the physics records the file again (`python -m pipeline.taga.run.samerun
--new build/taga --record tests/reference/fingerprints.json --duration 6`) and says why in its
commit. The record names the toolchain it was made with (compiler, libode, SUNDIALS): another
toolchain may round differently, so there the test is skipped, saying which part differs."""
from __future__ import annotations

import json
import subprocess
import sys

import pytest
from helpers import ROOT, SANITIZED

from pipeline.taga.run import samerun

FINGERPRINTS = ROOT / "tests" / "reference" / "fingerprints.json"


@pytest.mark.slow  # every thesis scenario on both models, 6 s each: 17 s of CPU; left out of `make test-fast`
@pytest.mark.skipif(SANITIZED, reason="the sanitizer build is checked by the other tests; this one compares results")
def test_every_scenario_gives_the_recorded_results(taga, params_read):
    # params_read: held while samerun runs both models, so that a test editing params/ in place
    # (tests/test_pipeline.py edits taga1991.yaml's u0) waits: its edit once made every 1991 run differ
    why = samerun.other_toolchain(json.loads(FINGERPRINTS.read_text()), taga)
    if why:
        pytest.skip(f"{FINGERPRINTS.name}: {why}")
    p = subprocess.run([sys.executable, "-m", "pipeline.taga.run.samerun", "--new", str(taga), "--against",
                        str(FINGERPRINTS)], cwd=ROOT, capture_output=True, text=True, timeout=1800)
    differing = [line for line in p.stdout.splitlines() if line.startswith("DIFFERS")]
    assert p.returncode == 0 and not differing, "\n".join(differing) or p.stderr
    # every thesis scenario present, on each model, and each model alone: counted from the files
    n = len(samerun.cases(samerun.MODELS))
    assert f"{n} same, 0 differ" in p.stdout


def test_the_toolchain_is_read_as_plain_versions(taga):
    """The record's toolchain and this build's are compared as plain version words: a parse that
    kept punctuation ('6.4.1;') made every build look like another toolchain and skipped the test above."""
    t = samerun.toolchain(taga)
    for k in ("ode", "sundials"):
        assert t[k] and all(ch.isdigit() or ch == "." for ch in t[k]), (k, t[k])
