"""What feeds a run, for the pipeline's cache: the resolved parameters' hash and the
program version (`taga resolve --hash`), and the arguments of the run."""
from __future__ import annotations

import ast
import hashlib
import json
import shlex
from pathlib import Path
from typing import Iterable

from .. import pconfig
from ..client import naming, schemas
from ..client.runner import ROOT, TagaError, hash_each, set_args, taga_bin

# (binary, model, scenario, sets) -> "HASH VERSION", or the error of a run taga refused
_HASHES: dict[tuple, str | pconfig.ConfigError] = {}


def _resolve(model: str, scenario: str, many: list[tuple]) -> None:
    """Hash every run of `many` (their --set pairs) on the model and the scenario file not hashed
    yet, all with one `taga resolve --hash-each` (the files read once, then a line per run)."""
    binary = str(taga_bin())
    todo = [s for s in dict.fromkeys(many) if (binary, model, scenario, s) not in _HASHES]
    if not todo:
        return
    if not taga_bin().exists():
        _HASHES.update({(binary, model, scenario, s): "unbuilt" for s in todo})
        return
    try:  # each run's PATH=VALUE texts of --set
        out = hash_each([model, scenario], [set_args(list(s))[1::2] for s in todo], Path(binary), cwd=ROOT)
    except TagaError as e:
        _HASHES.update({(binary, model, scenario, s): pconfig.ConfigError(f"run {scenario} {s}: {e}") for s in todo})
        return
    for s, line in zip(todo, out):
        bad = line.startswith("error: ")
        _HASHES[(binary, model, scenario, s)] = pconfig.ConfigError(f"run {scenario} {s}: {line[7:]}") if bad else line.strip()


def file_hash(model: str, scenario: str, sets: tuple) -> str:
    """`HASH VERSION` of a run on the model and the scenario file with these --set pairs (as
    `taga resolve --hash` prints it); ConfigError when taga refuses them."""
    key = (str(taga_bin()), model, scenario, sets)
    if key not in _HASHES:
        _resolve(model, scenario, [sets])
    h = _HASHES[key]
    if isinstance(h, pconfig.ConfigError):
        raise h
    return h


def _file(scenario: str) -> str:
    return naming.scenario_file(scenario)


def _sets(cfg: dict, scenario: str, key: str) -> tuple:
    """Exactly the --set values run_one passes (a traced run's trace_every too)."""
    sets = [(k, str(v)) for k, v in pconfig.run_sets(cfg, scenario, key)]
    if pconfig.traced(cfg, scenario, key):
        sets.append(("run.trace_every", pconfig.trace_every(cfg, scenario, key)))
    return tuple(sets)


def run_hash(cfg: dict, scenario: str, key: str) -> str:
    """`HASH VERSION` of a run: the resolved parameters with exactly the --set values run_one
    passes, so that it equals the summary's params_hash."""
    return file_hash(cfg["model"], _file(scenario), _sets(cfg, scenario, key))


def prime(cfg: dict, runs: Iterable[tuple[str, str]]) -> None:
    """Hash these runs (scenario, key) at once, one taga process per scenario instead of one
    per run (run_hash then reads them); a run that cannot be hashed is left to run_hash, which
    raises its error."""
    groups: dict[str, list[tuple]] = {}
    for scenario, key in runs:
        if not (ROOT / _file(scenario)).exists():
            continue
        try:
            groups.setdefault(scenario, []).append(_sets(cfg, scenario, key))
        except (ValueError, KeyError, pconfig.ConfigError):
            continue
    for scenario, many in groups.items():
        _resolve(cfg["model"], _file(scenario), many)


def content(cfg: dict, scenario: str, key: str) -> str:
    trace = pconfig.traced(cfg, scenario, key)
    return f"{run_hash(cfg, scenario, key)} trace={trace}"


def cycle_content(cfg: dict) -> str:
    """What the cycle state is made of (rule cycle): the hashes of its two runs."""
    files = (cfg["model"], "params/thesis/steady.yaml")
    sets = tuple((k, str(v)) for k, v in pconfig.cycle_sets(cfg))
    at = pconfig.cycle_at(cfg)
    assert at is not None, "cycle_content: the config has no cycle"
    longer = tuple(kv for kv in sets if kv[0] != "run.duration") + \
        (("run.duration", str(at + pconfig.CYCLE_MEASURE_S)),)
    return f"{file_hash(*files, sets)} {file_hash(*files, longer + (('run.trace_every', '0.005'),))}"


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
    if pconfig.loads_cycle(cfg, scenario):  # the cycle state is the run's input: never from t = 0
        out += ["--require-state"]
    for state in pconfig.end_state(cfg, scenario, key):
        out += ["--save-state", state]
    return " ".join(shlex.quote(x) for x in out)


# ---- what a rule's own code is, for its params (rerun when it changes) ------------------------
# A file's imported names by (path, SHA-256 of its text): a Snakefile's evaluation asks for the
# code of several rules, whose files overlap, and a changed file is parsed again.
_IMPORTS: dict[tuple[str, str], list[str]] = {}


def _statements(body: list) -> Iterable[ast.stmt]:
    """Every statement of body and of the blocks within it (functions, classes, if, try, with,
    loops, match): an import is a statement, so expressions need not be walked."""
    for node in body:
        if isinstance(node, ast.stmt):
            yield node
        for _, value in ast.iter_fields(node):
            if isinstance(value, list) and value and isinstance(value[0], (ast.stmt, ast.excepthandler, ast.match_case)):
                yield from _statements(value)


def _package(rel: str, level: int) -> str:
    """The package a relative import of `level` dots names, from the module at `rel` under
    pipeline/taga/ (`from .. import x` in pipeline/taga/run/stamps.py: pipeline.taga); ""
    elsewhere (their relative imports are not followed)."""
    parts = rel.split("/")[:-1]
    if not rel.startswith("pipeline/taga/") or level > len(parts) - 1:
        return ""
    return ".".join(parts[:len(parts) - level + 1]) + "."


def _imports(f: Path, rel: str) -> list[str]:
    """The dotted names f imports (`import a.b`, `from . import x` as pipeline.taga.x beside it,
    `from ..client import y` as pipeline.taga.client.y)."""
    text = f.read_bytes()
    key = (str(f), hashlib.sha256(text).hexdigest())
    if key not in _IMPORTS:
        names: list[str] = []
        for node in _statements(ast.parse(text, rel).body):
            if isinstance(node, ast.Import):
                names += [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = (_package(rel, node.level) if node.level else "") + (node.module or "")
                base = base.rstrip(".")
                names += [f"{base}.{a.name}" if base else a.name for a in node.names] + ([base] if base else [])
        _IMPORTS[key] = names
    return _IMPORTS[key]


# Data a module reads as part of what it does: the schemas that validate.py and pconfig.py
# check with. A change to one is a change to the code that reads it.
DATA = {"pipeline/taga/client/schemas.py": tuple(str(p.relative_to(ROOT)) for p in (schemas.CONFIG, schemas.SUMMARY))}


def code_files(*entries: str) -> list[str]:
    """The Python files a script runs (relative to the checkout): each entry and, transitively,
    every module of the checkout it imports (`from . import x`, `from pipeline.taga.y import z`,
    `from report import figures`), the packages' __init__.py on the way, and the data files
    those modules read as code (DATA)."""
    seen: dict[str, None] = {}
    todo = [ROOT / e for e in entries]
    while todo:
        f = todo.pop()
        rel = str(f.relative_to(ROOT))
        if rel in seen or not f.is_file():
            continue
        seen[rel] = None
        for n in _imports(f, rel):
            parts = n.split(".")
            for cand in (ROOT.joinpath(*parts).with_suffix(".py"), ROOT.joinpath(*parts, "__init__.py")):
                if cand.is_file() and cand != f:
                    todo.append(cand)
    for rel in list(seen):
        seen.update(dict.fromkeys(DATA.get(rel, ())))
    return sorted(seen)


def code_hash(files: list[str], cfg: dict | None = None) -> str:
    """SHA-256 of the files' contents (named) and of the loaded config: a rule's params, so that
    Snakemake (--rerun-triggers params) reruns it when its code, data or config changes."""
    h = hashlib.sha256()
    for rel in sorted(set(files)):
        h.update(rel.encode() + b"\0" + (ROOT / rel).read_bytes() + b"\0")
    if cfg is not None:
        h.update(json.dumps(cfg, sort_keys=True, default=str).encode())
    return h.hexdigest()
