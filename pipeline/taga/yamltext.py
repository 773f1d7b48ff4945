"""Values as YAML text that build/taga and PyYAML read alike (README, "Parameter files").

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
# back to its own parser. The one loader of what build/taga writes (pipeline/taga/runner.py,
# trace.py) and of the project's own YAML (models, scenarios, the config, the gait checks, the
# calibration's free files); tests/test_hardening.py reads the raw files with safe_load too.
LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load(text: str) -> Any:
    """YAML text (what build/taga wrote, or a file of the project) as Python values."""
    return yaml.load(text, Loader=LOADER)  # noqa: S506 (a safe loader)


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
