"""One short run of each 1995 walker (`make test-fast` runs them; their long walks, their gait
cards and their sweeps are in the slow tests and the pipeline)."""
from __future__ import annotations

import csv
import math

import pytest
from helpers import ROOT

from pipeline.taga import pconfig
from pipeline.taga.client.trace import read_params

# the shipped walkers, as the full pipeline's config names them (`walkers:`)
WALKERS = sorted(set(pconfig.walkers(pconfig.load({"quick": "0"})).values()))


def test_params_models_holds_the_shipped_walkers_alone_each_self_contained():
    """params/models holds the walkers the report ships (config `walkers:`) and the 1991 walker, no
    history (params/archive/); none of them extends an archived file."""
    shipped = {*WALKERS, "params/models/taga1991.yaml"}
    assert {str(p.relative_to(ROOT)) for p in (ROOT / "params" / "models").glob("*.yaml")} == shipped
    assert pconfig.default_walker() in shipped
    for w in sorted(shipped):
        chain = pconfig.extends_chain(w)
        assert chain[0] == w and all(f.startswith("params/models/") for f in chain), chain


@pytest.mark.parametrize("walker", WALKERS)
def test_each_walker_runs_its_first_second(run_taga, walker):
    """1 s of the walker from its own initial state (the published one, as printed, falls only
    at 1.25 s): the run ends at its duration on its time step, upright and moving forward, its
    trace finite, its files named after its model."""
    model = ROOT / walker
    r = run_taga("run", model, "--duration", "1", "--trace-every", "0.05")
    assert r.code == 0, r.stderr
    s = r.summary
    assert s["outcome"] == "walking" and s["fall"] is None, s["fall"]
    assert s["duration"] == 1.0 and abs(s["simulated_time"] - 1.0) <= s["dt"]
    assert s["steps"] == round(s["simulated_time"] / s["dt"])
    assert s["distance"] > 0
    resolved = read_params(r.out)
    assert s["model"] == resolved["model"]["name"]
    rows = list(csv.reader((r.out / "trace.csv").open()))
    ts = [float(row[0]) for row in rows[1:]]
    assert rows[0][0] == "t" and ts[0] == 0.0 and all(a < b for a, b in zip(ts, ts[1:]))
    assert ts[-1] > 1.0 - 0.05 - s["dt"]
    bad = [(rows[0][j], row[0]) for row in rows[1:] for j, v in enumerate(row) if not math.isfinite(float(v))]
    assert not bad, bad[:5]
