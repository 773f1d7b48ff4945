"""The parameter-file reference (`taga params-reference`, params/REFERENCE.md) is the reader's own.

The binary writes it from the tables of c/params.c (c/paramsdoc.c); `make params-doc` checks it in
and `make lint` compares the two. Here: the checked-in file is the binary's output, every key that
a shipped model or scenario holds is in it, and the command refuses arguments.
"""
from __future__ import annotations

import re

from helpers import ROOT

from pipeline.taga.client import yamltext

REFERENCE = ROOT / "params" / "REFERENCE.md"


def reference_rows(text: str) -> dict[str, str]:
    """Path -> kind, from the reference's table rows (| `path` | kind | ...)."""
    return {m[1]: m[2].strip() for m in re.finditer(r"^\| `([^`]+)` \| ([^|]*)\|", text, re.M)}


def test_the_checked_in_reference_is_the_binarys_output(run_taga):
    r = run_taga("params-reference")
    assert r.code == 0, r.stderr
    assert r.stdout == REFERENCE.read_text(), "params/REFERENCE.md is stale: run `make params-doc`"


def test_params_reference_takes_no_arguments(run_taga):
    r = run_taga("params-reference", "extra")
    assert r.code == 2 and "params-reference takes no arguments" in r.stderr and not r.stdout


def list_rows(tree, rows: dict[str, str], path: str) -> list[str]:
    """The missing keys of the rows of a list of entries at path."""
    out = []
    for item in tree:
        for k, v in item.items() if isinstance(item, dict) else ():
            if k == "source":
                continue
            p = f"{path}.N.{k}"
            if p not in rows:
                out.append(p)
            elif rows[p].startswith(("mapping", "list of entries")):
                out += documented(v, rows, p)
    return out


def documented(tree, rows: dict[str, str], path: str = "") -> list[str]:
    """The keys of a resolved tree (named entries as NAME, list rows as N) missing from rows."""
    if isinstance(tree, list):
        return list_rows(tree, rows, path) if rows.get(path, "").startswith("list of entries") else []
    if not isinstance(tree, dict):
        return []
    out = []
    named = bool(path) and rows.get(path, "").startswith("mapping of named entries")
    for k, v in tree.items():
        if k == "source":
            continue
        if named:
            out += documented(v, rows, f"{path}.NAME") if isinstance(v, dict) else [f"{path}.{k}"]
            continue
        p = f"{path}.{k}" if path else k
        if p not in rows:
            out.append(p)
        elif rows[p].startswith(("mapping", "list of entries")):
            out += documented(v, rows, p)
    return out


def test_every_key_of_the_shipped_files_is_in_the_reference(run_taga):
    rows = reference_rows(REFERENCE.read_text())
    assert {"world.g", "segments.NAME.mass", "feedback.N.gain", "muscles.NAME.terms.N.gate"} <= set(rows), sorted(rows)[:20]
    files = [*sorted((ROOT / "params" / "models").glob("*.yaml")), *sorted((ROOT / "params" / "thesis").glob("*.yaml")),
             *sorted((ROOT / "params" / "scenarios").glob("*.yaml"))]
    bad = {}
    for f in files:
        r = run_taga("resolve", f)
        assert r.code == 0, r.stderr
        missing = sorted(set(documented(yamltext.load(r.stdout), rows)))
        if missing:
            bad[f.name] = missing
    assert not bad, f"keys of the shipped files that params/REFERENCE.md does not list: {bad}"
