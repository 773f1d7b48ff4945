"""No module of c/ calls into one that calls back into it (issue: the model is data, the run
is state): the call graph between the simulator's modules, read from the symbols each object
file defines and uses (`nm`), must have no cycle.

    python tests/lint/cycles.py build/obj        # exit 1 and the cycles when there are any
"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path


def symbols(obj: Path) -> tuple[set[str], set[str]]:
    out = subprocess.run(["nm", "--defined-only", "-g", str(obj)], capture_output=True, text=True, check=True).stdout
    defined = {line.split()[-1] for line in out.splitlines() if line.strip()}
    out = subprocess.run(["nm", "--undefined-only", str(obj)], capture_output=True, text=True, check=True).stdout
    used = {line.split()[-1] for line in out.splitlines() if line.strip()}
    return defined, used


def graph(objdir: Path) -> dict[str, set[str]]:
    objs = sorted(p for p in objdir.glob("*.o"))
    table = {o.stem: symbols(o) for o in objs}
    owner = {sym: mod for mod, (defined, _) in table.items() for sym in defined}
    return {mod: {owner[s] for s in used if s in owner and owner[s] != mod} for mod, (_, used) in table.items()}


def cycles(g: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(g.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(g):
        if v not in index:
            visit(v)
    return out


def main(argv: list[str]) -> int:
    objdir = Path(argv[1] if len(argv) > 1 else "build/obj")
    g = graph(objdir)
    if not g:
        print(f"cycles: no object files in {objdir} (build first)", file=sys.stderr)
        return 2
    found = cycles(g)
    for comp in found:
        edges = [f"{a} -> {b}" for a in comp for b in sorted(g[a]) if b in comp]
        print(f"cycles: {' <-> '.join(comp)}: {', '.join(edges)}")
    if not found:
        print(f"cycles: none among {len(g)} modules")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
