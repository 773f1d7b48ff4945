"""What each Snakemake rule reads, from the DAG: a rule that runs the model
takes as inputs that model file and the files it extends (pconfig.extends_chain), a walker's
rule its walker's, never every file of params/models: an edit of a model no rule reads (u0 in
taga1991.yaml, for the 1995 pipeline) or a new model file reruns nothing. On the dry run of an
empty results folder (seconds); tests/test_pipeline.py checks it on the quick pipeline's results."""
from __future__ import annotations

import os
import re
import subprocess

import pytest
from helpers import ROOT, SANITIZED

from pipeline.taga import pconfig
from pipeline.taga.client.runner import taga_bin

pytestmark = pytest.mark.skipif(SANITIZED, reason="the DAG is the plain build's; nothing here runs the simulator")
MODELS = "params/models/"


def dry_run_jobs(results: str, quick: str) -> list[tuple[str, list[str]]]:
    """(rule, inputs) of every job `snakemake -n` lists on an empty results folder."""
    p = subprocess.run([str(ROOT / ".venv" / "bin" / "snakemake"), "-s", "pipeline/Snakefile", "--cores", "1", "-n",
                        "--config", f"quick={quick}", f"results={results}"], cwd=ROOT, capture_output=True, text=True,
                       timeout=600, env={**os.environ, "TAGA_BIN": str(taga_bin())})
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    jobs = re.findall(r"^(?:rule|checkpoint) (\w+):\n(?:    input: (.*)\n)?", p.stdout, re.M)
    assert len(jobs) > 20, p.stdout[-2000:]
    return [(rule, inputs.split(", ") if inputs else []) for rule, inputs in jobs]


@pytest.mark.slow  # two Snakemake DAGs (quick and full), about 15 s: left out of make test-fast
@pytest.mark.parametrize("quick", ["1", "0"])
def test_each_rule_reads_its_model_and_what_it_extends_not_every_model(tmp_path, quick):
    res = tmp_path / "empty"
    cfg = pconfig.load({"quick": quick, "results": str(res)})
    chain = pconfig.extends_chain(cfg["model"])
    walkers = {f for m in pconfig.walkers(cfg).values() for f in pconfig.extends_chain(m)}
    assert len(chain) >= 2  # the model extends another: the chain is followed
    runners = set()
    for rule, inputs in dry_run_jobs(str(res), quick):
        models = {f for f in inputs if f.startswith(MODELS)}
        if not models:
            continue
        if rule == "entrain":  # Part II's entrainment runs its walkers (config entrain.walkers), each from its chain
            want = {f for n in cfg["entrain"]["walkers"] for f in pconfig.extends_chain(pconfig.walkers(cfg)[n])}
            assert models == want, (rule, sorted(models ^ want))
            continue
        if rule in ("walker_functions", "atlas", "robust"):  # a walker's own rule reads its own chain
            assert models <= walkers, (rule, models - walkers)
            assert any(set(pconfig.extends_chain(m)) == models for m in pconfig.walkers(cfg).values()), models
        else:
            assert models == set(chain), (rule, sorted(models ^ set(chain)))
            runners.add(rule)
    assert {"run", "prefix", "floquet"} <= runners, runners  # the rules that run the model still read it
    unread = {str(p.relative_to(ROOT)) for p in (ROOT / MODELS).glob("*.yaml")} - set(chain) - walkers
    assert "params/models/taga1991.yaml" in unread
    assert not res.exists()
