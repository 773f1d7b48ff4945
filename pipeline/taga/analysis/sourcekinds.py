"""Where each value of a model comes from: the source of every number the resolved model holds.

    .venv/bin/python -m pipeline.taga.analysis.sourcekinds params/models/taga1995-human-card.yaml [--list]

A model file may extend another (`extends:`) and override its values, by a mapping merged key
by key, a list that replaces the whole list, or a `set:` block of dotted paths (README,
"Parameter files"). A value counts once, with the source of the file that set it last: a
coefficient that Taga 1991 gave and the calibration overrode is `calibrated`, not `Taga 1991`
(so that no value is counted twice). Each number counts (a list of six gains is six values). A value's source is
the nearest `source:` text above it: a string, or in a mapping of `source:` texts the entry of
its key (c/README.md, "Sources"); the kind is the text's first word(s): thesis, Taga 1995, Taga 1991,
anthropometric, choice or calibrated, else `none`. covering_source finds, for one value, the
text that covers it by the same rule; `make calibrate --apply` marks the texts it overrides.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any, Sequence

from ..client import yamltext

KINDS = ("thesis", "Taga 1995", "Taga 1991", "anthropometric", "choice", "calibrated")


def kind_of(src: Any) -> str:
    """The kind of a source text (its leading words), `none` for no text."""
    if isinstance(src, str):
        for k in KINDS:
            if src.startswith(k):
                return k
    return "none"


def leaves(node: Any, src: Any, path: str, out: dict[str, Any]) -> None:
    """Every number (or other scalar) under node, by dotted path (list entries by index), with its source."""
    if isinstance(node, dict):
        s = node.get("source", src)
        here = s if isinstance(s, str) else src
        for k, v in node.items():
            if k == "source":
                continue
            sub = s[k] if isinstance(s, dict) and k in s else here
            leaves(v, sub, f"{path}.{k}" if path else str(k), out)
    elif isinstance(node, list):
        for i, v in enumerate(node):
            leaves(v, src, f"{path}.{i}", out)
    else:
        out[path] = src


def lists_in(node: Any, path: str = "") -> list[str]:
    """The paths of the lists in a file's tree: each replaces the list that was there."""
    found: list[str] = []
    if isinstance(node, dict):
        for k, v in node.items():
            if k != "source":
                found += lists_in(v, f"{path}.{k}" if path else str(k))
    elif isinstance(node, list):
        found.append(path)
    return found


def under(p: str, root: str) -> bool:
    return p == root or p.startswith(root + ".")


def chain(model: Path) -> list[tuple[Path, dict]]:
    """The model file and the files it extends, the deepest first."""
    files: list[tuple[Path, dict]] = []
    f: Path | None = model.resolve()
    while f is not None and all(f != g for g, _ in files):
        t = yamltext.load(f.read_text()) or {}
        files.append((f, t))
        ext = t.get("extends")
        f = (f.parent / ext).resolve() if ext else None
    return files[::-1]


def value_sources(model: Path) -> dict[str, Any]:
    """{dotted path: source text} of every value of the resolved model, each from the file that set it last."""
    result: dict[str, Any] = {}
    for _, tree in chain(model):
        body = {k: v for k, v in tree.items() if k not in ("extends", "set", "model")}
        for root in lists_in(body):
            for p in [p for p in result if under(p, root)]:
                del result[p]
        leaves(body, None, "", result)
        sets = tree.get("set")
        if isinstance(sets, dict):
            src = sets.get("source")
            for p, v in sets.items():
                if p == "source" or "source" in p.split("."):  # a source text, not a value
                    continue
                for q in [q for q in result if under(q, p)]:
                    del result[q]
                leaves(v, src, p, result)
    return result


def covering_source(tree: Any, path: str) -> tuple[str, str, str] | None:
    """The source text that covers a value: (the text's path, the text, the value's path below it)."""
    best = None
    node = tree
    here: list[str] = []
    parts = path.split(".")
    for i, part in enumerate(parts):
        if isinstance(node, dict):
            src = node.get("source")
            if isinstance(src, str):
                best = (".".join(here + ["source"]), src, ".".join(parts[i:]))
            elif isinstance(src, dict) and isinstance(src.get(part), str):
                best = (".".join(here + ["source", part]), src[part], ".".join(parts[i + 1:]) or part)
            node = node.get(part)
        elif isinstance(node, list) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        else:
            break
        here.append(part)
    return best


def overridden_sources(tree: Any, paths: Sequence[str], tag: str) -> dict[str, str]:
    """{source path: its text with the overriding values named}, for the texts covering `paths`."""
    hits: dict[str, tuple[str, list[str]]] = {}
    for p in paths:
        c = covering_source(tree, p)
        if c:
            hits.setdefault(c[0], (c[1], []))[1].append(c[2])
    return {sp: f"{text} [overridden here: {', '.join(rel)} ({tag})]" for sp, (text, rel) in hits.items()}


def source_kinds(model: Path) -> dict[str, int]:
    """How many values of the resolved model come from each kind of source."""
    counts: dict[str, int] = {}
    for src in value_sources(model).values():
        k = kind_of(src)
        counts[k] = counts.get(k, 0) + 1
    return counts


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m pipeline.taga.analysis.sourcekinds", description=__doc__.split("\n\n")[0])
    ap.add_argument("model", type=Path)
    ap.add_argument("--list", action="store_true", help="every value's path, kind and source text")
    a = ap.parse_args(argv)
    if a.list:
        for p, s in sorted(value_sources(a.model).items()):
            print(f"{p}\t{kind_of(s)}\t{s}")
    for k, n in sorted(source_kinds(a.model).items(), key=lambda kv: -kv[1]):
        print(f"{k}: {n}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
