"""The Python side as one package: pyproject.toml's import contracts hold and
cover every module, a circle of imports is caught, nothing edits sys.path, and the runtime's
requirements agree with their lock."""
from __future__ import annotations

import ast
import json
import re
import subprocess
import sys
import tomllib

import pytest
from helpers import ROOT

LINT_IMPORTS = ROOT / ".venv" / "bin" / "lint-imports"
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
CONTRACTS = PYPROJECT["tool"]["importlinter"]["contracts"]

pytestmark = pytest.mark.skipif(not LINT_IMPORTS.exists(), reason="lint-imports is installed by make deps")


def layered_modules() -> list[str]:
    (c,) = [c for c in CONTRACTS if c.get("containers") == ["pipeline.taga"]]
    return [m.strip() for layer in c["layers"] for m in re.split(r"[:|]", layer)]


def test_every_module_and_subpackage_of_pipeline_taga_is_in_exactly_one_layer():
    taga = ROOT / "pipeline" / "taga"
    children = sorted([p.stem for p in taga.glob("*.py") if p.stem != "__init__"]
                      + [p.parent.name for p in taga.glob("*/__init__.py")])
    layered = layered_modules()
    assert sorted(layered) == children, \
        "a module or subpackage of pipeline/taga/ that no layer of pyproject.toml names, or one named twice"


def test_every_subpackage_is_installed_and_checked_for_cycles():
    subs = sorted(f"pipeline.taga.{p.parent.name}" for p in (ROOT / "pipeline" / "taga").glob("*/__init__.py"))
    assert set(subs) <= set(PYPROJECT["tool"]["setuptools"]["packages"]), subs
    (acyclic,) = [c for c in CONTRACTS if c["type"] == "acyclic_siblings"]
    assert set(subs) <= set(acyclic["ancestors"]), subs


def lint_imports(*args: str, cwd=ROOT, env=None) -> subprocess.CompletedProcess:
    return subprocess.run([str(LINT_IMPORTS), "--no-cache", *args], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=300)


def test_the_checkouts_imports_keep_every_contract():
    p = lint_imports()
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-2000:]
    assert f"Contracts: {len(CONTRACTS)} kept, 0 broken" in p.stdout


def test_a_circle_of_imports_breaks_the_contract(tmp_path):
    """The same contract on a package whose modules import in a circle (one of them inside a
    function, as the pipeline's circle was hidden): lint-imports fails, naming an edge of it."""
    pkg = tmp_path / "circ"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "low.py").write_text("def f():\n    from . import high  # noqa: PLC0415\n    return high\n")
    (pkg / "high.py").write_text("from . import low\n")
    (tmp_path / "contracts.toml").write_text(
        '[tool.importlinter]\nroot_packages = ["circ"]\n\n[[tool.importlinter.contracts]]\n'
        'name = "No import cycle"\ntype = "acyclic_siblings"\nancestors = ["circ"]\n')
    p = lint_imports("--config", str(tmp_path / "contracts.toml"), cwd=tmp_path, env={"PYTHONPATH": str(tmp_path)})
    assert p.returncode != 0, p.stdout
    assert "No import cycle BROKEN" in p.stdout and re.search(r"\.(low|high) -> \.(high|low)", p.stdout), p.stdout


def test_nothing_edits_sys_path():
    """The package is installed (make deps): no module, test or benchmark puts itself on sys.path."""
    found = []
    for folder in ("pipeline", "report", "tests", "bench"):
        for f in sorted((ROOT / folder).rglob("*.py")):
            for node in ast.walk(ast.parse(f.read_text(), str(f))):
                if (isinstance(node, ast.Attribute) and node.attr == "path" and isinstance(node.value, ast.Name)
                        and node.value.id == "sys"):
                    found.append(f"{f.relative_to(ROOT)}:{node.lineno}")
    snakefile = (ROOT / "pipeline" / "Snakefile").read_text()
    found += ["pipeline/Snakefile"] if "sys.path" in snakefile else []
    assert found == []


def pins(path) -> dict[str, str]:
    out = {}
    for line in path.read_text().splitlines():
        line = line.split("#")[0].strip()
        if line:
            m = re.fullmatch(r"([A-Za-z0-9_.\-\[\]]+)==([^\s=<>!~;]+)", line)
            assert m, f"{path.name}: {line!r} is not pinned (NAME==VERSION)"
            out[re.sub(r"[-_.]+", "-", m.group(1)).lower()] = m.group(2)
    return out


def test_requirements_are_pinned_and_the_runtime_set_is_locked():
    lock = pins(ROOT / "requirements.lock")
    for name in ("requirements-test.txt", "requirements-cluster.txt"):
        assert pins(ROOT / name)
    direct = pins(ROOT / "requirements.txt")
    assert {k: lock.get(k) for k in direct} == direct, "requirements.txt and requirements.lock disagree: make lock"
    assert len(lock) > len(direct)  # the lock holds what they pull in too


def test_the_installed_runtime_packages_are_the_locked_ones():
    """What `make deps` installed is what the lock says (pip check would not see another version)."""
    code = ("import importlib.metadata as m, json, sys; "
            "print(json.dumps({d.metadata['Name']: d.version for d in m.distributions()}))")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    installed = {re.sub(r"[-_.]+", "-", k).lower(): v for k, v in json.loads(p.stdout).items()}
    lock = pins(ROOT / "requirements.lock")
    wrong = {k: (v, installed.get(k)) for k, v in lock.items() if installed.get(k) != v}
    assert wrong == {}, f"locked and installed versions differ (locked, installed): {wrong}"
