"""The thesis's own joints beside ours: the plan's runs of that realisation.

The defaults solve each hinge as an ODE ball joint with every body projected back onto the
sagittal plane after each step, and make each foot's two parts one rigid body
(`numerics.planar: ball_projection`, `fixed_joints: merge`; c/README.md, "Conventions"); the thesis
(3.4) uses ODE hinges, a plane-2d joint and ODE fixed joints. `joints:` in pipeline/config/config.yaml
names the run-key axes (config `axes:`) and values that give the thesis's realisation,
`thesis: {planar: hinge_plane2d, fixed: joint}`. With `steady: true` the steady walk runs again
with them (`runs/steady/fixed=joint+planar=hinge_plane2d`; with `steady_duration: S` both ours
and theirs over S seconds, `runs/steady/duration=S[+...]`), and each robustness group of
`robustness_groups` is swept again with them, coarse grid and refinement as for ours (or on the
coarser grid `coarse: {lo, hi, step}`, which costs fewer runs but may miss a stable interval
between two of its points), as sweep kind `robustness-joints` (`sweeps/robustness-joints/GROUP.json`). They are ordinary run keys,
so their runs are cached by content like every other, and each sweep starts from its own shared
prefix (the realisation's axes are part of the prefix's key, pipeline/taga/pconfig.py).
"""
from __future__ import annotations

from typing import Callable

from .analysis.sweep import grid, grid_problem
from .client import naming

KIND = "robustness-joints"

# The realisation's values a run may set (the simulator's numerics.planar and fixed_joints).
ALLOWED = {"numerics.planar": ("ball_projection", "hinge_plane2d"), "numerics.fixed_joints": ("merge", "joint")}


def section(c: dict) -> dict:
    return c.get("joints") or {}


def settings(c: dict) -> dict[str, str]:
    """The run-key axes of the thesis's realisation, {} when the config has none."""
    return dict(section(c).get("thesis") or {})


def groups(c: dict) -> list[str]:
    """The robustness groups swept again with the thesis's joints."""
    return list(section(c).get("robustness_groups") or []) if settings(c) else []


def steady_key(c: dict, thesis: bool) -> str:
    """The run key of the steady walk compared, ours or with the thesis's joints: over
    `joints.steady_duration` seconds when given (the steady scenario's own 10 s end before its
    speed has settled), else the scenario's own duration."""
    d = section(c).get("steady_duration")
    return naming.encode({**({"duration": float(d)} if d else {}), **(settings(c) if thesis else {})})


def steady_runs(c: dict) -> list[str]:
    """The steady runs the comparison needs besides the plan's others: the thesis-joint walk,
    and ours over steady_duration when given."""
    if not (settings(c) and section(c).get("steady")):
        return []
    mine = [f"runs/steady/{steady_key(c, True)}"]
    return mine + ([f"runs/steady/{steady_key(c, False)}"] if section(c).get("steady_duration") else [])


def sweep_runs(c: dict, group: str, values: list[float]) -> list[str]:
    scen = c["robustness"]["groups"][group]
    return [naming.run_dir(scen, {"factor": v, **settings(c)}) for v in values]


def coarse(c: dict) -> dict:
    """The coarse grid of the thesis-joint sweeps: `joints.coarse` ({lo, hi, step}, on the
    robustness sweeps' fine grid) if given, else ours (`robustness.coarse`); also the step of
    their extension past its ends."""
    return dict(section(c).get("coarse") or c["robustness"]["coarse"])


def coarse_runs(c: dict, group: str) -> list[str]:
    return sweep_runs(c, group, grid(**coarse(c)))


def check(c: dict, need: Callable[[bool, str], None]) -> None:
    """The `joints:` entry (optional) beyond its schema (pipeline/schemas/config.schema.yaml):
    axes of config `axes:` with values the simulator takes, groups of robustness.groups, a
    grid of the robustness sweeps' fine grid containing their reference."""
    j = c.get("joints")
    if j is None:
        return
    for k, v in (j.get("thesis") or {}).items():
        path = c["axes"].get(k)
        need(path in ALLOWED, f"joints.thesis.{k}: an axis of `axes:` naming one of {sorted(ALLOWED)}")
        need(v in ALLOWED[path], f"joints.thesis.{k}: one of {', '.join(ALLOWED[path])} (found {v!r})")
    for g in j.get("robustness_groups") or []:
        need(g in c["robustness"]["groups"], f"joints.robustness_groups: '{g}' is not one of robustness.groups")
    if j.get("coarse") is not None:
        need(*grid_problem(j["coarse"], c["robustness"], "joints.coarse"))

