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

# The source tables, at any depth, and the model's name and description (the top-level `model`;
# a `model` inside a block, like world.ground.model, is a value)
SOURCE, TOP = "source", "model"
SIDE = re.compile(r"(^|\.)(l_|r_|left|right)")


def flatten(tree: Any, prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    if isinstance(tree, dict):
        for k, v in tree.items():
            if k == SOURCE or (k == TOP and not prefix):
                continue
            out.update(flatten(v, f"{prefix}{k}."))
    elif isinstance(tree, list):
        for i, v in enumerate(tree):
            out.update(flatten(v, f"{prefix}{i}."))
    else:
        out[prefix[:-1]] = tree
    return out


def source_of(tree: Any, path: str) -> str | None:
    """The source text the file gives for a path: the `source` table nearest above its value that
    names the next part of the path (world.ground.source.mu; neurons.source.tau for neurons.tau.3)."""
    node, parts, found = tree, path.split("."), None
    for i, p in enumerate(parts):
        if isinstance(node, dict):
            src = node.get("source")
            if isinstance(src, dict) and isinstance(src.get(p), str):
                found = src[p]
            elif isinstance(src, str) and i == len(parts) - 1:
                found = src
            node = node.get(p)
        elif isinstance(node, list) and p.isdigit() and int(p) < len(node):
            node = node[int(p)]
        else:
            break
    return found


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
    raw: list[dict[str, Any]] = [{"path": p, "was": a.get(p), "now": b.get(p), "source": source_of(walker, p) if p in b else None}
           for p in sorted(set(a) | set(b)) if a.get(p) != b.get(p) or (p in a) != (p in b)]
    merged: dict[tuple, list[dict]] = {}
    for c in raw:
        merged.setdefault((sided(c["path"]), repr(c["was"]), repr(c["now"])), []).append(c)
    out: list[dict] = []
    for (path, _, _), cs in merged.items():
        # one line for a left/right pair changed alike; a side changed alone keeps its own path
        out += [dict(cs[0], path=path)] if len(cs) == 2 and SIDE.search(cs[0]["path"]) else cs
    return sorted(out, key=lambda c: c["path"])


INDEX = re.compile(r"\.(\d+)(?=\.|$)")


def compact(ch: list[dict]) -> list[dict]:
    """The changes in few words: the entries of one list (neurons.tau.0 .. .13) changed by one
    factor, or to one value, are one line `neurons.tau.*` with "x1.04" or the value, and `n`."""
    groups: dict[tuple, list[dict]] = {}
    for c in ch:
        was, now = c["was"], c["now"]
        num = isinstance(was, (int, float)) and isinstance(now, (int, float)) and not isinstance(was, bool) and was
        how = ("x", round(now / was, 3)) if num else ("=", repr(now))
        groups.setdefault((INDEX.sub(".*", c["path"]), how), []).append(c)
    out = []
    for (path, how), cs in groups.items():
        if len(cs) == 1:
            out.append(dict(cs[0], n=1, factor=None))
        else:
            out.append({"path": path, "was": cs[0]["was"], "now": cs[0]["now"], "source": cs[0]["source"], "n": len(cs),
                        "factor": how[1] if how[0] == "x" else None})
    return sorted(out, key=lambda c: c["path"])


def words(c: dict) -> str:
    """One compacted change in words: `world.ground.mu 1 -> 2`, `neurons.tau.* (14) x1.04`."""
    if c.get("n", 1) > 1 and c.get("factor") is not None:
        return f"{c['path']} ({c['n']}) x{c['factor']:g}"
    many = f" ({c['n']})" if c.get("n", 1) > 1 else ""
    return f"{c['path']}{many} {fmt(c['was'])} -> {fmt(c['now'])}"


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
