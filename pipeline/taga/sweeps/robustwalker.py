"""The walker file of a search's best (pipeline/taga/sweeps/robust.py): the walker it searched from,
extended by a `set:` block of every moved value, each the walker's own times the factor found,
its source `calibrated:` naming the search's file and each item's factor of the printed value.

    python -m pipeline.taga.sweeps.robustwalker --from robust.json --out params/models/NAME.yaml [--name NAME] [--part main|beyond|starting]

An item scaled as a group (`group:` of a scheduled change: the connections, the rhythmic gains,
tau) is expanded to its numbers by params/groups.yaml's path patterns; an item of named rows
(q1..q8, pi1..pi7, the ground) by its changes' paths. The file is written whole or not at all.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

import yaml

from .. import pconfig
from ..client import atomic, safejson, yamltext
from ..client.runner import ROOT, call, resolve
from . import robust as R


def covered(path: str, pattern: str) -> bool:
    """Whether a number's dotted path lies under a group's pattern (`*`: any one name or index)."""
    p, q = path.split("."), pattern.split(".")
    return len(p) >= len(q) and all(b == "*" or a == b for a, b in zip(p, q))


def group_patterns(groups_file: Path) -> dict[str, list[str]]:
    g = yaml.safe_load(groups_file.read_text()) or {}
    return {n: list(v.get("paths") or []) for n, v in (g.get("groups") or {}).items()}


def moved_values(model: str, factors: dict[str, float], groups_file: Path) -> dict[str, float]:
    """Every number the factors move, path -> the walker's value times its factor."""
    params = resolve([model])
    numbers: dict[str, Any] = json.loads(call(["resolve", model, "--numbers"], cwd=ROOT))
    by_name = {i.name: i for i in R.items(params, None) + R.beyond_items(params)}
    pats = group_patterns(groups_file) if groups_file.exists() else {}
    out: dict[str, float] = {}
    for name, f in sorted(factors.items()):
        for ch in by_name[name].make(f, 0.0, "w"):
            if "group" in ch:
                if ch["group"] not in pats:
                    raise SystemExit(f"robustwalker: group '{ch['group']}' is not in {groups_file}")
                paths = [p for p in numbers if any(covered(p, q) for q in pats[ch["group"]])]
            else:
                paths = [p for p in numbers if p == ch["path"] or covered(p, ch["path"])]
            for p in paths:
                v = numbers[p]
                if isinstance(v, bool) or not isinstance(v, (int, float)):
                    continue
                out[p] = float(v) * float(ch["factor"])
    return out


PARTS = {"main": "every factor inside his Part I ranges", "beyond": "its labelled step beyond his ranges",
         "starting": "every factor inside his Part I ranges, walking from Appendix K a constraint"}


def text(res: dict, src: str, name: str, which: str = "main") -> str:
    part = res if which == "main" else res[which]
    factors = part["best"]["factors"]
    if not factors:
        raise SystemExit("robustwalker: the search's best is the walker itself: nothing to write")
    model = res["model"]
    vals = moved_values(model, factors, ROOT / "params" / "groups.yaml")
    items = {i["name"]: i for i in res.get("items", []) + (res.get("beyond") or {}).get("items", [])}
    what = "; ".join(f"{n} x{f * items.get(n, {}).get('base', 1.0):.4g} of the printed value (x{f:.4g} of "
                     f"{Path(model).name}'s)" for n, f in sorted(factors.items()))
    rec = part["best"]["record"]
    ver = part.get("verify") or {}
    push = ver.get("push_200_survived") or {}
    lines = [f"# {name}: {Path(model).name} with the change of Taga's own numbers that the search toward his",
             f"# Part II adaptability found (pipeline/taga/sweeps/robust.py, {PARTS[which]}).",
             f"# Moved: {what}.",
             f"# Measured by the search from the walker's cycle: score {rec.get('score')} of 4, mean fatal push "
             f"{(rec.get('measures') or {}).get('push_mean')} N over 4 phases both ways;",
             f"# held out: 200 N survived forward at {push.get('forward')} and backward at {push.get('backward')} of "
             f"{ver.get('push_200_lines')} phases, 15 kg {'walks' if ver.get('mass_15kg') else 'falls'}, 3 deg slopes "
             + ", ".join(f"{k} {'walks' if v else 'falls'}" for k, v in (ver.get("slope_3deg") or {}).items()) + ".",
             f"# Written by `python -m pipeline.taga.sweeps.robustwalker --from {src}`.", "",
             f"extends: {Path(model).name}", "", "model:", f"  name: {name}",
             f"  description: {json.dumps(f'{Path(model).stem} with {what}')}", "", "set:",
             f"  source: {json.dumps(f'calibrated: {src}, the search toward Taga 1995 Part II (pipeline/taga/sweeps/robust.py): {what}')}"]
    lines += [f"  {p}: {yamltext.number(v)}" for p, v in vals.items()]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--from", dest="src", required=True, type=Path)
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--name", default=None)
    ap.add_argument("--part", choices=sorted(PARTS), default=None,
                    help="whose best: the search (main), its step beyond the ranges, or the search that must walk "
                         "from Appendix K (starting; the default when robust.json has it)")
    a = ap.parse_args(argv)
    try:
        res = safejson.read_object(a.src)
    except safejson.JsonFileError as e:
        raise SystemExit(f"robustwalker: {e}") from None
    if res.get("schema") != R.SCHEMA or not isinstance(res.get("best"), dict) or not isinstance(res.get("model"), str):
        raise SystemExit(f"robustwalker: {a.src}: not a search's file (schema {R.SCHEMA}, with model and best)")
    for part in ("beyond", "starting"):
        if a.part == part and not isinstance(res.get(part), dict):
            raise SystemExit(f"robustwalker: {a.src} has no `{part}` part")
    name = a.name or a.out.stem
    which = a.part or ("starting" if res.get("starting") else "main")
    reads = [a.src, *(ROOT / f for f in pconfig.extends_chain(res["model"]))]
    if any(a.out.resolve() == Path(f).resolve() for f in reads):
        raise SystemExit(f"robustwalker: --out {a.out} is a file this reads (the search's file or a walker it extends)")
    atomic.write_text(a.out, text(res, str(a.src), name, which))
    print(f"robustwalker: {a.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
