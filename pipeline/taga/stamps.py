"""What feeds a run, for the pipeline's cache: the resolved parameters' hash and the
program version (`taga resolve --hash`), and the arguments of the run."""
from __future__ import annotations

import functools
import json
import shlex
import subprocess
from pathlib import Path

from . import pconfig
from .runner import ROOT, set_args, taga_bin


def model_files() -> list[str]:
    return sorted(str(p.relative_to(ROOT)) for p in (ROOT / "params" / "models").glob("*.yaml"))


@functools.lru_cache(maxsize=None)
def _hash(model: str, scenario: str, sets: tuple) -> str:
    if not taga_bin().exists():
        return "unbuilt"
    cmd = [str(taga_bin()), "resolve", model, f"params/scenarios/{scenario}.yaml", *set_args(list(sets)), "--hash"]
    p = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    if p.returncode:
        raise pconfig.ConfigError(f"run {scenario} {sets}: {p.stderr.strip()}")
    return p.stdout.strip()


def run_hash(cfg: dict, scenario: str, key: str) -> str:
    """`HASH VERSION` of a run: the resolved parameters with exactly the --set values run_one
    passes (a traced run's trace_every too), so that it equals the summary's params_hash."""
    sets = [(k, str(v)) for k, v in pconfig.run_sets(cfg, scenario, key)]
    if pconfig.traced(cfg, scenario, key):
        sets.append(("run.trace_every", str(cfg["trace_every"])))
    return _hash(cfg["model"], scenario, tuple(sets))


def content(cfg: dict, scenario: str, key: str) -> str:
    trace = pconfig.traced(cfg, scenario, key)
    return f"{run_hash(cfg, scenario, key)} trace={trace}"


def prefix_args(cfg: dict, scenario: str, pkey: str) -> str:
    """The --set arguments of a prefix run (the sweep's scenario with its own change values)."""
    return " ".join(shlex.quote(x) for x in set_args(pconfig.run_sets(cfg, scenario, pkey)))


def args(cfg: dict, scenario: str, key: str) -> str:
    sets = pconfig.run_sets(cfg, scenario, key)
    axes = dict(cfg["axes"])
    extra = [f"{p}={v}" for p, v in sets[len(pconfig.naming.sets(key, axes)):]]
    out = ["--key", key, "--axes", json.dumps(axes)]
    for e in extra:
        out += ["--extra", e]
    if pconfig.traced(cfg, scenario, key):
        out += ["--trace", "--trace-every", str(cfg["trace_every"])]
    for state in pconfig.prefix_state(cfg, scenario, key):
        out += ["--load-state", state]
    return " ".join(shlex.quote(x) for x in out)
