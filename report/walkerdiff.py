"""What each shipped walker changed from the paper (Taga 1995 as printed) and from the walker it
extends, computed from the resolved parameters of its baseline run (params.resolved.yaml), with
each changed value's own source text from its file.

Two walkers' trees are flattened to paths (a.b.0.c) without their `source` tables and the
model's name and description; a path whose value differs, or that only one has, is a change.
Left and right pairs with the same change are one line (l/r_knee). The page shows a walker's
changes grouped by their block (world.ground, numerics, segments.l/r_foot, ...).
"""
from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

SKIP = {"source", "model"}  # the source tables, and the model's name and description
SIDE = re.compile(r"(^|\.)(l_|r_|left|right)")


def flatten(tree: Any, prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    if isinstance(tree, dict):
        for k, v in tree.items():
            if k in SKIP:
                continue
            out.update(flatten(v, f"{prefix}{k}."))
    elif isinstance(tree, list):
        for i, v in enumerate(tree):
            out.update(flatten(v, f"{prefix}{i}."))
    else:
        out[prefix[:-1]] = tree
    return out


def source_of(tree: Any, path: str) -> str | None:
    """The source text the file gives for a path: the `source` table beside its value."""
    node, parts = tree, path.split(".")
    for p in parts[:-1]:
        if isinstance(node, list):
            node = node[int(p)] if p.isdigit() and int(p) < len(node) else None
        elif isinstance(node, dict):
            node = node.get(p)
        if node is None:
            return None
    src = node.get("source") if isinstance(node, dict) else None
    if isinstance(src, dict):
        v = src.get(parts[-1])
        return v if isinstance(v, str) else None
    return src if isinstance(src, str) else None


def fmt(v: Any) -> str:
    if v is None:
        return "none"
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def sided(path: str) -> str:
    return re.sub(r"(^|\.)(l_|r_)", r"\1l/r_", re.sub(r"(^|\.)(left|right)(\.|$)", r"\1left/right\3", path))


def changes(base: dict, walker: dict) -> list[dict]:
    """Every path whose value differs between two resolved trees: {"path", "was", "now", "source"},
    left/right pairs merged, sorted by path."""
    a, b = flatten(base), flatten(walker)
    raw = [{"path": p, "was": a.get(p), "now": b.get(p), "source": source_of(walker, p) if p in b else None}
           for p in sorted(set(a) | set(b)) if a.get(p) != b.get(p) or (p in a) != (p in b)]
    merged: dict[tuple, list[dict]] = {}
    for c in raw:
        merged.setdefault((sided(c["path"]), repr(c["was"]), repr(c["now"])), []).append(c)
    out = []
    for (path, _, _), cs in merged.items():
        # one line for a left/right pair changed alike; a side changed alone keeps its own path
        out += [dict(cs[0], path=path)] if len(cs) == 2 and SIDE.search(cs[0]["path"]) else cs
    return sorted(out, key=lambda c: c["path"])


def block(path: str) -> str:
    """The block a path belongs to: its first two parts, or the first one for numerics and the
    lists (feedback rows, muscles, neurons)."""
    parts = path.split(".")
    if parts[0] in ("numerics", "feedback", "muscles", "corrections", "run", "outcome", "global_angle", "global_states"):
        return parts[0]
    return ".".join(parts[:2])


def grouped(ch: list[dict]) -> list[dict]:
    """The changes by block: {"block", "n", "items": [...]} in path order."""
    out: dict[str, list[dict]] = {}
    for c in ch:
        out.setdefault(block(c["path"]), []).append(c)
    return [{"block": k, "n": len(v), "items": v} for k, v in out.items()]


def parent(model: Path, shipped: dict[str, Path]) -> str | None:
    """The nearest walker among the shipped ones that `model` extends (its `extends:` chain)."""
    by_path = {p.resolve(): n for n, p in shipped.items()}
    seen = set()
    cur = model.resolve()
    while cur not in seen:
        seen.add(cur)
        ext = (yaml.safe_load(cur.read_text()) or {}).get("extends")
        if not ext:
            return None
        cur = (cur.parent / ext).resolve()
        if cur in by_path:
            return by_path[cur]
    return None
