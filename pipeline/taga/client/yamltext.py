"""Values as YAML text that build/taga and PyYAML read alike (c/README.md, "Parameter files").

PyYAML reads numbers by YAML 1.1: `1e-05` (no dot) is text, `1.0e-05` a number. Python's
repr writes the first; build/taga refuses what the two readers would read differently, so
every number the Python side hands to the simulator (--set values, calibrated files) is
written here, with a dot before any exponent."""
from __future__ import annotations

import math
import re
from typing import Any

import yaml

# a number the C side would read but PyYAML reads as text: exponent without a dot
_LOOSE = re.compile(r"^[-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)[eE][-+]?[0-9]+$")


# libyaml's parser under PyYAML's safe constructor and resolver: the same values as
# yaml.safe_load, about 10x faster on a params.resolved.yaml; PyYAML built without libyaml falls
# back to its own parser. The one loader of what build/taga writes (pipeline/taga/client/runner.py,
# trace.py) and of the project's own YAML (models, scenarios, the config, the gait checks, the
# calibration's free files); tests/test_hardening.py reads the raw files with safe_load too.
LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load(text: str) -> Any:
    """YAML text (what build/taga wrote, or a file of the project) as Python values."""
    return yaml.load(text, Loader=LOADER)  # noqa: S506 (a safe loader)


class StrictLoader(yaml.SafeLoader):
    """PyYAML's safe loader, stricter, for the project's own settings (the pipeline config): one
    document, no anchor or alias (an alias bomb expands to billions of nodes in whatever walks
    the tree, Snakemake's validate among them), no key given twice in a mapping. Each refusal is
    a yaml.MarkedYAMLError with its line (load_strict)."""

    def compose_node(self, parent, index):  # noqa: ANN001, ANN201 (PyYAML's signature)
        ev = self.peek_event()
        if isinstance(ev, yaml.AliasEvent):
            raise yaml.composer.ComposerError(None, None, f"an alias (*{ev.anchor}): anchors and aliases are not "
                                              "allowed here", ev.start_mark)  # type: ignore[arg-type]
        if getattr(ev, "anchor", None) is not None:
            raise yaml.composer.ComposerError(None, None, f"an anchor (&{ev.anchor}): anchors and aliases are not "
                                              "allowed here", ev.start_mark)
        return super().compose_node(parent, index)

    def construct_mapping(self, node, deep=False):  # noqa: ANN001, ANN201
        seen: set = set()
        for key_node, _ in node.value:
            key = (key_node.tag, key_node.value) if isinstance(key_node, yaml.ScalarNode) else None
            if key is not None and key in seen:
                raise yaml.constructor.ConstructorError(None, None, f"key {key_node.value!r} given twice in one mapping",
                                                        key_node.start_mark)
            seen.add(key)
        return super().construct_mapping(node, deep)


def load_strict(text: str) -> Any:
    """One YAML document by StrictLoader; a yaml.YAMLError (MarkedYAMLError: with its line) when
    it is more than one, holds an anchor or alias or a key twice, or is not YAML."""
    loader = StrictLoader(text)
    try:
        return loader.get_single_data()
    finally:
        loader.dispose()


def number(x: float) -> str:
    """A finite float as YAML 1.1 text that reads back as exactly x."""
    if not math.isfinite(x):
        raise ValueError(f"{x!r}: parameter files hold finite numbers only")
    s = repr(float(x))
    if "e" in s:
        mant, exp = s.split("e")
        if "." not in mant:
            mant += ".0"
        s = f"{mant}e{'' if exp[0] in '+-' else '+'}{exp}"
    return s


def text(value: Any) -> str:
    """A value (number, bool, str, list or dict) as a YAML flow value."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return number(value)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(text(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {text(v)}" for k, v in value.items()) + "}"
    s = str(value)
    if _LOOSE.match(s):  # e.g. a run key's `1e-05`
        return number(float(s))
    return s
