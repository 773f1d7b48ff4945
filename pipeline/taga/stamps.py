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
        sets.append(("run.trace_every", pconfig.trace_every(cfg, scenario, key)))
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
        out += ["--trace", "--trace-every", pconfig.trace_every(cfg, scenario, key)]
    for state in pconfig.confirm_states(cfg, scenario, key):  # the furthest first
        out += ["--load-state", state]
    for state in pconfig.end_state(cfg, scenario, key):
        out += ["--save-state", state]
    return " ".join(shlex.quote(x) for x in out)


# ---- what a rule's own code is, for its params (rerun when it changes) ------------------------
def code_files(*entries: str) -> list[str]:
    """The Python files a script runs (relative to the checkout): each entry and, transitively,
    every module of the checkout it imports (`from . import x`, `from pipeline.taga.y import z`,
    or a module beside it, as report/build.py imports figures)."""
    import ast  # noqa: PLC0415

    seen: dict[str, None] = {}
    todo = [ROOT / e for e in entries]
    while todo:
        f = todo.pop()
        rel = str(f.relative_to(ROOT))
        if rel in seen or not f.is_file():
            continue
        seen[rel] = None
        for node in ast.walk(ast.parse(f.read_text(), rel)):
            names: list[str] = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = (("pipeline.taga." if f.parent.name == "taga" else "") if node.level else "") + (node.module or "")
                base = base.rstrip(".")
                names = [f"{base}.{a.name}" if base else a.name for a in node.names] + ([base] if base else [])
            for n in names:
                parts = n.split(".")
                for cand in (ROOT.joinpath(*parts).with_suffix(".py"), f.parent / f"{parts[0]}.py"):
                    if cand.is_file() and cand != f:
                        todo.append(cand)
    return sorted(seen)


def code_hash(files: list[str], cfg: dict | None = None) -> str:
    """SHA-256 of the files' contents (named) and of the loaded config: a rule's params, so that
    Snakemake (--rerun-triggers params) reruns it when its code, data or config changes."""
    import hashlib  # noqa: PLC0415

    h = hashlib.sha256()
    for rel in sorted(set(files)):
        h.update(rel.encode() + b"\0" + (ROOT / rel).read_bytes() + b"\0")
    if cfg is not None:
        h.update(json.dumps(cfg, sort_keys=True, default=str).encode())
    return h.hexdigest()
