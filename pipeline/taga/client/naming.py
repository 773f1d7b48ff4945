"""Run folders named from their overrides: <results>/runs/<scenario>/<key>.

A key is `default` or `axis=value+axis=value`, the axes named in pipeline/config/config.yaml
(`axes:` maps a short name to a parameter path, e.g. factor: schedule.0.factor)."""
from __future__ import annotations

from typing import Any, Mapping

from .runner import ROOT

# The scenarios, one name each: the thesis's experiments as it wrote them (params/thesis/) and
# the others (params/scenarios/: from the converged cycle, the push-phase map).
SCENARIO_DIRS = ("params/thesis", "params/scenarios")


def scenario_file(scenario: str) -> str:
    """The file of a scenario, relative to the project: in the first folder of SCENARIO_DIRS
    that holds it (params/scenarios/ for one no folder holds)."""
    for d in SCENARIO_DIRS:
        if (ROOT / d / f"{scenario}.yaml").is_file():
            return f"{d}/{scenario}.yaml"
    return f"{SCENARIO_DIRS[-1]}/{scenario}.yaml"


def scenario_names() -> set[str]:
    """Every scenario's name (its file's, without .yaml)."""
    return {p.stem for d in SCENARIO_DIRS for p in (ROOT / d).glob("*.yaml")}


def fmt(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


def encode(overrides: Mapping[str, Any]) -> str:
    if not overrides:
        return "default"
    return "+".join(f"{k}={fmt(v)}" for k, v in sorted(overrides.items()))


def decode(key: str) -> dict[str, str]:
    if key == "default":
        return {}
    out = {}
    for part in key.split("+"):
        k, _, v = part.partition("=")
        if not k or not _:
            raise ValueError(f"run key {key!r}: expected axis=value pieces joined by +")
        out[k] = v
    return out


def sets(key: str, axes: Mapping[str, str]) -> list[tuple[str, str]]:
    """The --set pairs of a run key."""
    out = []
    for k, v in decode(key).items():
        if k not in axes:
            raise ValueError(f"run key {key!r}: unknown axis {k!r} (known: {sorted(axes)})")
        out.append((axes[k], v))
    return out


def run_dir(scenario: str, overrides: Mapping[str, Any]) -> str:
    return f"runs/{scenario}/{encode(overrides)}"
