"""The pipeline's configuration: loading, checking (before any run), and the plan of runs."""
from __future__ import annotations

import json
import math
import os
import re
import sys
from pathlib import Path
from typing import Any, Callable

import yaml

from . import joints
from .analysis import sweep
from .analysis.sweep import grid
from .client import naming, safejson, schemas, yamltext
from .client.runner import ROOT

CONFIG = "pipeline/config/config.yaml"
QUICK = "pipeline/config/config-quick.yaml"
# The one place that names the walker the report runs on: the simulator's default walker (a
# scenario alone runs on the model this file extends, c/README.md "Parameter files"), and the
# config's `model:` unless config-quick.yaml or --config model= gives another.
WALKER = "params/walker.yaml"


class ConfigError(ValueError):
    pass


def load(overrides: dict[str, Any], schema_check: Callable[[dict], None] | None = None) -> dict:
    """config.yaml, then config-quick.yaml (each of its top-level keys replaces) when quick,
    then results=/model= given to snakemake --config; checked (check). `schema_check`: how the
    schema is checked (the Snakefile's snakemake.utils.validate), else the jsonschema library."""
    base = read_config(CONFIG)
    if "model" in base:
        raise ConfigError(f"pipeline config: {CONFIG}: model: the report's walker is named in one place, {WALKER} "
                          "(the simulator's default walker too): remove it here, or give another walker with "
                          "--config model= (make report MODEL=)")
    origin = dict.fromkeys(base, CONFIG)
    base["model"], origin["model"] = default_walker(), WALKER
    if str(overrides.get("quick", "0")) not in ("0", "", "False", "false"):
        quick = read_config(QUICK)
        base.update(quick)
        origin.update(dict.fromkeys(quick, QUICK))
        base["quick"] = True
    for k in ("results", "model"):
        if k in overrides:
            base[k] = os.fspath(overrides[k]) if isinstance(overrides[k], os.PathLike) else overrides[k]  # a folder's name
            origin[k] = f"--config {k}="
    check(base, origin, schema_check)
    return base


# What a results folder may not be or be in (pipeline/checkargs.sh refuses the same for make).
RESULTS_CHARS = re.compile(r"[A-Za-z0-9._/+-]+")
SYSTEM = ("/etc", "/proc", "/sys", "/dev", "/usr", "/bin", "/sbin", "/boot", "/lib", "/lib32", "/lib64", "/libx32",
          "/run", "/var")
SOURCE = (".git", "params", "build", ".venv", "c", "include", "pipeline", "report", "tests", "bench")
RESULTS_ALLOWED = ("a writable folder of its own, named with A-Z a-z 0-9 . _ / + - only, not the filesystem root, "
                   "the checkout or a folder that holds it, one of its source or control folders "
                   f"({', '.join(SOURCE)}; results/ is allowed), a top-level or system folder (/tmp, /etc, /usr, "
                   "/var, /proc, ...; /tmp/NAME and /var/tmp/NAME are allowed), nor an existing file that is not a folder")


def _within(p: Path, folders: list[Path]) -> bool:
    return any(p == f or f in p.parents for f in folders)


def _git_dirs(root: Path) -> list[Path]:
    """The checkout's git data: .git, or where a worktree's .git file points and its common folder."""
    out = [root / ".git"]
    try:
        text = (root / ".git").read_text() if (root / ".git").is_file() else ""
    except OSError:
        text = ""
    if text.startswith("gitdir: "):
        g = Path(os.path.realpath(root / text[len("gitdir: "):].strip()))
        out += [g, g.parent.parent]
    return out


CONFIG_BYTES = 1024 * 1024  # the shipped config is 20 kB
MAX_GRID_POINTS = 1000      # coarse steps of a grid or its extension: each is a run of every sweep on it


def read_config(rel: str) -> dict:
    """A config file (relative to the checkout) as a mapping, read by the strict loader
    (yamltext.load_strict: one document, no anchor or alias, no key twice), UTF-8, a regular
    file of at most CONFIG_BYTES; else ConfigError, one line: the file, its line, why."""
    path = ROOT / rel
    try:
        data = safejson.read_bytes(path, CONFIG_BYTES)
    except safejson.JsonFileError as e:
        raise ConfigError(f"pipeline config: {rel}: {e.reason}") from e
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        line = data[:e.start].count(b"\n") + 1
        raise ConfigError(f"pipeline config: {rel}:{line}: not UTF-8 (byte {data[e.start]:#04x})") from e
    try:
        doc = yamltext.load_strict(text)
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark
        where = f"{rel}:{mark.line + 1}" if mark else rel
        why = " ".join(str(x) for x in (e.context, e.problem) if x) or type(e).__name__
        raise ConfigError(f"pipeline config: {where}: {' '.join(why.split())}") from e
    except (yaml.YAMLError, RecursionError) as e:  # a tree nested past Python's own limit
        raise ConfigError(f"pipeline config: {rel}: not YAML ({type(e).__name__})") from e
    if not isinstance(doc, dict):
        what = "empty" if doc is None else f"a {type(doc).__name__}"
        raise ConfigError(f"pipeline config: {rel}: {what}, expected a mapping of the config's keys")
    return doc


def default_walker() -> str:
    """The model params/walker.yaml names with its only key, `extends:` (relative to that file, as
    the simulator reads it), as a path relative to the checkout; else ConfigError."""
    doc = read_config(WALKER)
    ext = doc.get("extends")
    if set(doc) != {"extends"} or not isinstance(ext, str) or not ext:
        raise ConfigError(f"pipeline config: {WALKER}: expected only `extends: MODEL` (the walker a scenario alone "
                          f"and the report run on), found {', '.join(sorted(map(str, doc)))}")
    return os.path.normpath(os.path.join(os.path.dirname(WALKER), ext))


def load_or_exit(overrides: dict[str, Any], schema_check: Callable[[dict], None] | None = None) -> dict:
    """load, for the Snakefile: a bad config is its one line on standard error and exit 2 (not
    Snakemake's report of an exception, with the frames it went through)."""
    try:
        return load(overrides, schema_check)
    except ConfigError as e:
        print(e, file=sys.stderr)
        raise SystemExit(2) from None


def results_problem(results: Any) -> str | None:
    """What is wrong with a results folder (pipeline/checkargs.sh says the same to make before
    anything runs), or None: relative to the checkout; see RESULTS_ALLOWED."""
    allowed = RESULTS_ALLOWED
    if isinstance(results, os.PathLike):
        results = os.fspath(results)
    if not isinstance(results, str) or not results:
        return f"results: {results!r}: expected {allowed}"
    if not RESULTS_CHARS.fullmatch(results) or results.startswith("-"):
        return f"results: {results!r} has a character outside A-Z a-z 0-9 . _ / + - (or starts with -): expected {allowed}"
    p = ROOT / results
    r, root = Path(os.path.realpath(p)), ROOT.resolve()
    if r == Path(r.anchor):
        return f"results: {results} is the filesystem root: expected {allowed}"
    if p.exists() and not p.is_dir():
        return f"results: {results} exists and is not a folder: expected {allowed}"
    if r == root or r in root.parents:
        return f"results: {results} ({r}) is or holds the checkout ({root}): expected {allowed}"
    if _within(r, _git_dirs(root)):
        return f"results: {results} ({r}) is in the checkout's git data: expected {allowed}"
    if _within(r, [root / s for s in SOURCE]):
        return f"results: {results} ({r}) is in a source or control folder of the checkout: expected {allowed}"
    if len(r.parts) == 2:
        return f"results: {results} ({r}) is a top-level folder: expected {allowed}"
    if r == Path("/var/tmp") or (_within(r, [Path(f) for f in SYSTEM]) and not _within(r, [Path("/var/tmp")])):
        return f"results: {results} ({r}) is in a system folder: expected {allowed}"
    e = r
    while not e.exists():
        e = e.parent
    if not e.is_dir() or not os.access(e, os.W_OK | os.X_OK):
        return f"results: {results} ({r}): {e} is not a writable folder: expected {allowed}"
    return None


def check(c: dict, origin: dict[str, str] | None = None, schema_check: Callable[[dict], None] | None = None) -> None:
    """The config by its schema (pipeline/schemas/config.schema.yaml: keys, types, ranges,
    allowed values), then what a schema cannot say (cross_check). A ConfigError names the key's
    path, what it is and, when known (`origin`: top-level key -> the file it came from), the file."""
    def fail(msg: str) -> None:
        top = msg.split(":", 1)[0].split(".", 1)[0]
        where = (origin or {}).get(top) or (" + ".join(dict.fromkeys((origin or {}).values())) if origin else None)
        raise ConfigError(f"pipeline config: {msg}" + (f" [{where}]" if where else ""))

    if schema_check is None:
        why = schemas.problem(c, schemas.CONFIG)
    else:
        try:
            schema_check(c)
            why = None
        except Exception as e:  # noqa: BLE001  snakemake's WorkflowError, raised from jsonschema's error
            why = schemas.from_error(e, schemas.CONFIG)
            if why is None:
                raise
    why = why or schemas.float_for_integer(c, schemas.CONFIG) or schemas.nonfinite(c)
    if why:
        fail(why)

    def need(cond: bool, msg: str) -> None:
        if not cond:
            fail(msg)
    cross_check(c, need)


def robustness_references() -> dict[str, dict]:
    """The row the report compares each robustness group with, from params/groups.yaml (the
    simulator checks the file): its section, its words (`what`) and its published ranges
    (thesis, taga, taga1: [low, high], those published), for each group with a `reference`."""
    groups = (yaml.safe_load((ROOT / "params" / "groups.yaml").read_text(encoding="utf-8")) or {}).get("groups") or {}
    return {name: {"section": g.get("section", ""), "what": g.get("meaning", name), **(g["reference"] or {})}
            for name, g in groups.items() if isinstance(g, dict) and "reference" in g}


def report_reference_groups() -> set[str]:
    """The robustness groups params/groups.yaml gives a reference row for (the thesis's and
    Taga's ranges the report compares with)."""
    return set(robustness_references())


def cross_check(c: dict, need: Callable[[bool, str], None]) -> None:
    """What the schema cannot say: files that exist, scenarios that exist, a grid's hi > lo and
    its reference inside, limits around their grid, fine <= step, names of other keys."""
    why = results_problem(c["results"])
    need(why is None, str(why))
    need((ROOT / c["model"]).exists(), f"model: {c['model']} does not exist")
    scen = naming.scenario_names()

    def scenario(name: str, where: str) -> None:
        need(name in scen, f"{where}: unknown scenario '{name}' (known: {', '.join(sorted(scen))})")

    def grid_ok(r: dict, where: str, reference: float | None = None, ref_name: str = "") -> None:
        need(r["hi"] > r["lo"], f"{where}: need hi > lo (found {r})")
        points(r, r, where)
        if reference is not None:
            need(r["lo"] <= reference <= r["hi"], f"{where} must contain {ref_name} ({reference:g}; found {r})")

    def around(lim: dict, r: dict, where: str, what: str) -> None:
        need(lim["lo"] <= r["lo"] and lim["hi"] >= r["hi"], f"{where}: {{lo, hi}} around {what} (found {lim}, {r})")
        points(lim, r, where)

    def points(span: dict, r: dict, where: str) -> None:  # a schema cannot divide
        n = (span["hi"] - span["lo"]) / r["step"]
        need(n <= MAX_GRID_POINTS, f"{where}: (hi - lo) / step is {n:.6g} coarse steps, at most {MAX_GRID_POINTS} "
                                   f"(each is a run of every sweep on it; found {span}, step {r['step']:g})")

    for s in c["single"]:
        scenario(s, "single")
    for k, f in (c.get("walkers") or {}).items():
        need((ROOT / f).is_file(), f"walkers.{k}: {f!r} is not a model file")
    for s in c["traced"]:
        scenario(s, "traced")
    sweeps_named = {(k, n) for k in ("slopes", "gravity") for n in c[k]["sweeps"]}
    for x in c.get("illustrate") or []:
        need(tuple(x.split("/", 1)) in sweeps_named, f"illustrate: {x!r} is not a sweep of this config "
                                                     f"(known: {', '.join(sorted('/'.join(k) for k in sweeps_named))})")
    for s in c["durations"]:
        scenario(s, "durations")
    rb = c["robustness"]
    rows = report_reference_groups()
    for g, s in rb["groups"].items():
        scenario(s, f"robustness.groups.{g}")
        # the report compares each group with the thesis's and Taga's range: without its row it
        # would fail at the end of a full pipeline, so say it now
        need(g in rows, f"robustness.groups.{g}: no group '{g}' with a `reference:` in params/groups.yaml (the thesis's "
                        f"and Taga's ranges the report compares with, `{{}}` for none; rows: {', '.join(sorted(rows))})")
    grid_ok(rb["coarse"], "robustness.coarse", rb["reference"], "its reference")
    need(rb["fine"] <= rb["coarse"]["step"], "robustness.fine: between 0 and the coarse step")
    around(rb["limit"], rb["coarse"], "robustness.limit", "the coarse scan (where a range that reaches the scan's end stops)")
    sl = c["slopes"]
    for name, sw in sl["sweeps"].items():
        scenario(sw["scenario"], f"slopes.sweeps.{name}")
    grid_ok(sl["coarse"], "slopes.coarse")
    need(sl["fine"] <= sl["coarse"]["step"], "slopes.fine: between 0 and the coarse step")
    need(sl["limit"] >= sl["coarse"]["hi"], "slopes.limit: degrees, at least the coarse scan's end")
    points({"lo": sl["coarse"]["lo"], "hi": sl["limit"]}, sl["coarse"], "slopes.limit")
    for name, sw in c["gravity"]["sweeps"].items():
        scenario(sw["scenario"], f"gravity.sweeps.{name}")
        grid_ok(sw["coarse"], f"gravity.sweeps.{name}.coarse", c["gravity"]["reference"], "gravity.reference")
        around(sw["limit"], sw["coarse"], f"gravity.sweeps.{name}.limit", "its coarse scan")
    scenario(c["timestep"]["scenario"], "timestep.scenario")
    for g in c["integrators"].get("robustness_groups") or []:
        need(g in rb["groups"], f"integrators.robustness_groups: '{g}' is not one of robustness.groups")
    for where, g in (("integrators.robustness_coarse", c["integrators"].get("robustness_coarse")),
                     ("joints.coarse", (c.get("joints") or {}).get("coarse"))):
        if g is not None:
            if where.startswith("integrators"):
                need(*sweep.grid_problem(g, rb, where))
            points({"lo": min(g["lo"], rb["limit"]["lo"]), "hi": max(g["hi"], rb["limit"]["hi"])}, g, where)
    for m, per in c["model_sets"].items():
        for sc in per:
            scenario(sc, f"model_sets.{m}")
    joints.check(c, need)  # the thesis's joints beside ours (pipeline/taga/joints.py)
    pm = c.get("pushmap")
    if pm:
        scenario(pm["scenario"], "pushmap.scenario")
        need(pm["fine"] <= pm["step"] <= pm["max"], "pushmap: fine <= step <= max")
        need(pm["max"] / pm["step"] <= 100, f"pushmap: max / step is {pm['max'] / pm['step']:.6g} pushes per line, at most 100 "
                                            "(each is a run at every phase and direction)")
    if c.get("gait") is not None:
        scenario(c["gait"]["scenario"], "gait.scenario")
    for w in (c.get("atlas") or {}).get("walkers") or []:
        need(w in (c.get("walkers") or {}), f"atlas.walkers: '{w}' is not one of walkers")
    for k in ("walker", "printed"):
        w = (c.get("robust") or {}).get(k)
        need(w is None or w in (c.get("walkers") or {}), f"robust.{k}: '{w}' is not one of walkers")


# ---- the plan -------------------------------------------------------------------------
def run(scenario: str, **overrides: Any) -> str:
    return naming.run_dir(scenario, overrides)


def sweeps(c: dict) -> list[tuple[str, str]]:
    """Every sweep of the plan, as (kind, name)."""
    out = [("robustness", g) for g in c["robustness"]["groups"]]
    out += [("slopes", s) for s in c["slopes"]["sweeps"]]
    out += [("gravity", s) for s in c["gravity"]["sweeps"]]
    out += [("robustness-cvode", g) for g in c["integrators"].get("robustness_groups") or []]
    out += [(joints.KIND, g) for g in joints.groups(c)]  # the thesis's joints (pipeline/taga/joints.py)
    return out


# The steps of pipeline/taga/sweeps/batch.py whose runs the plan knows before any checkpoint (besides
# each sweep's coarse.KIND.NAME), and whether a config has runs for each.
STATIC_STEPS: dict[str, Callable[[dict], bool]] = {
    "single": lambda c: bool(c["single"]), "traced": lambda c: True, "timestep": lambda c: True,
    "integrators": lambda c: True, "joints": lambda c: bool(joints.settings(c)), "pushbase": lambda c: bool(c.get("pushmap")),
}
_FORCEABLE = re.compile(r"(?:batches/(?P<batch>[^/]+)\.(?P<j>[0-9]+)\.json"
                        r"|sweeps/(?P<kind>[^/.]+)/(?P<name>[^/.]+)(?:\.(?:coarse|phases|dense|confirm|search\.[0-9]+|edge\.(?:lo|hi)))?\.json"
                        r"|regress/measures\.json|report/index\.html)")


def target_problem(c: dict, rel: str) -> str | None:
    """Why a rule output (relative to the results folder) the purge would force is not one of
    this config's plan, or None: a batch of a step it has (a sweep's coarse grid, a static step
    with runs, the push map's grid, a CVODE sweep's dense checks), a file of one of its sweeps
    (or of its push map), the regression's measures, the report. A forced target it has not
    stops Snakemake as it builds its DAG (`batch: unknown step ...`)."""
    m = _FORCEABLE.fullmatch(rel)
    if not m:
        return "not an output the purge forces"
    sw = set(sweeps(c)) | ({("pushmap", "map")} if c.get("pushmap") else set())
    if m["batch"]:
        step = m["batch"].split(".")
        if len(step) == 1:
            ok = step[0] in STATIC_STEPS and STATIC_STEPS[step[0]](c)
        elif len(step) == 3 and step[0] == "coarse":
            ok = (step[1], step[2]) in sw
        elif len(step) == 3 and step[0] == "dense" and step[1] == "robustness-cvode":
            ok = step[2] in (c["integrators"].get("robustness_groups") or [])
        elif len(step) == 3 and step[0] == "edge":
            ok = (step[1], step[2]) in illustrated(c)
        else:
            ok = False
        return None if ok else f"no step {m['batch']} in this configuration"
    if m["kind"] and (m["kind"], m["name"]) not in sw:
        return f"no sweep {m['kind']}/{m['name']} in this configuration"
    return None


# The sweeps: kind -> the config section, and the runs of a sweep at given values.
SWEEP_SECTION = {"robustness": "robustness", "robustness-cvode": "robustness", "slopes": "slopes", "gravity": "gravity",
                 joints.KIND: "robustness"}


def sweep_runs(c: dict, kind: str, name: str, values: list[float], **extra: Any) -> list[str]:
    """The runs of a sweep at these values; `extra`: more overrides (a confirmation's)."""
    if extra:
        return [with_overrides(r, extra) for r in sweep_runs(c, kind, name, values)]
    if kind == "robustness":
        return [run(c["robustness"]["groups"][name], factor=v) for v in values]
    if kind == joints.KIND:
        return joints.sweep_runs(c, name, values)
    if kind in ("robustness-cvode", "robustness-cvode-dense"):
        rtol = c["integrators"]["robustness_rtol"]
        solver = "dense" if kind.endswith("dense") else c["integrators"]["robustness_solver"]
        return [run(c["robustness"]["groups"][name], factor=v, integrator="cvode", rtol=rtol, solver=solver)
                for v in values]
    return [run(c[kind]["sweeps"][name]["scenario"], value=v) for v in values]


def with_overrides(r: str, extra: dict) -> str:
    """A run `runs/SCENARIO/KEY` with more overrides in its key."""
    _, scenario, key = r.split("/")
    return run(scenario, **{**naming.decode(key), **extra})


def sweep_reference(c: dict, kind: str) -> float:
    return float(c[SWEEP_SECTION[kind]]["reference"])


# The sweep kinds whose steps are the rule pair of pipeline/rules/sweeps.smk (a coarse grid, then
# its search's final range); the push map has its own (rules/search.smk).
SWEEP_KINDS = ("robustness", "slopes", "gravity", "robustness-cvode", joints.KIND)


def sweep_step_args(c: dict, kind: str, name: str) -> dict[str, Any]:
    """What the sweep steps of a kind are given (pipeline/taga/sweeps/sweep_step.py): the axis its runs
    vary (`factor` for the robustness kinds, `value` for slopes and gravity), its fine step (a
    slope's in the radians of its runs, the others the config's own) and the reference its
    range contains."""
    fine = slope_fine(c, name) if kind == "slopes" else c[SWEEP_SECTION[kind]]["fine"]
    return {"axis": "factor" if SWEEP_SECTION[kind] == "robustness" else "value", "fine": fine,
            "reference": sweep_reference(c, kind)}


def slope_fine(c: dict, sweep: str) -> float:
    """The fine step of a slope sweep, in the radians of its runs."""
    return round(abs(slope_values(c, sweep, [c["slopes"]["fine"]])[0]), 7)


def robustness_grid(c: dict, kind: str) -> dict:
    """The coarse grid ({lo, hi, step}) of a robustness sweep kind, also the step of its
    extension past the grid's ends: ours (`robustness.coarse`); the CVODE sweep's
    (`integrators.robustness_coarse`) and the thesis joints' (`joints.coarse`) when given, else ours."""
    if kind == joints.KIND:
        return joints.coarse(c)
    own = (c.get("integrators") or {}).get("robustness_coarse") if kind == "robustness-cvode" else None
    return dict(own or c["robustness"]["coarse"])


def robustness_coarse(c: dict, group: str) -> list[str]:
    return sweep_runs(c, "robustness", group, grid(**robustness_grid(c, "robustness")))


def slope_values(c: dict, sweep: str, degrees: list[float]) -> list[float]:
    sign = c["slopes"]["sweeps"][sweep]["sign"]
    return [round(sign * math.radians(d), 7) for d in degrees]


def slope_coarse(c: dict, sweep: str) -> list[str]:
    return sweep_runs(c, "slopes", sweep, slope_values(c, sweep, grid(**c["slopes"]["coarse"])))


def gravity_coarse(c: dict, sweep: str) -> list[str]:
    return sweep_runs(c, "gravity", sweep, grid(**c["gravity"]["sweeps"][sweep]["coarse"]))


def timestep_scenarios(c: dict) -> list[str]:
    """The time-step sweep's scenarios: the thesis's protocol, then from the cycle (if any)."""
    t = c["timestep"]
    return [t["scenario"]] + ([t["cycle_scenario"]] if t.get("cycle_scenario") and c.get("cycle") else [])


def timestep_keys(c: dict, scenario: str) -> list[dict]:
    """The overrides of the time-step sweep's runs of one scenario: every step and gravity mode,
    and from the cycle also every filter mode of `timestep.cycle_filters` (if any)."""
    t = c["timestep"]
    filters = t.get("cycle_filters") if scenario == t.get("cycle_scenario") else None
    return [dict(dt=d, gravity=g, **({"filter": f} if f is not None else {}))
            for f in (filters or [None]) for d in t["dt"] for g in t["gravity"]]


def timestep_runs(c: dict) -> list[str]:
    return [run(s, **k) for s in timestep_scenarios(c) for k in timestep_keys(c, s)]


def integrators_scenario(c: dict) -> str:
    """The scenario of the integrator study's runs: steady-cycle from the converged cycle when the
    config has one and lists it in cycle.load, else the steady walk from Appendix K."""
    s = c["integrators"].get("scenario", "steady")
    return s if s == "steady" or loads_cycle(c, s) else "steady"


def shadow_key(c: dict, substeps: int) -> str:
    """The run key of the steady walk with Euler at `substeps` beside its CVODE shadow."""
    return naming.encode({"shadow": "cvode", "substeps": substeps, "solver": c["integrators"]["shadow_solver"]})


def integrator_runs(c: dict) -> list[str]:
    s = integrators_scenario(c)
    out = [run(s, integrator=i) for i in c["integrators"]["steady"] if i != "euler"]
    out += [f"runs/{s}/{shadow_key(c, n)}" for n in c["integrators"]["substeps"]]
    return out


def edge_values(points: list[dict]) -> list[float]:
    """The values on either side of every change of verdict in a sweep's points."""
    pts = sorted(points, key=lambda p: p["value"])
    out: set[float] = set()
    for a, b in zip(pts, pts[1:]):
        if bool(a["stable"]) != bool(b["stable"]):
            out |= {a["value"], b["value"]}
    return sorted(out)


def illustrated(c: dict) -> list[tuple[str, str]]:
    """(kind, name) of the sweeps the report illustrates by their edge (config `illustrate`)."""
    return [tuple(x.split("/", 1)) for x in c.get("illustrate") or []]


def edge_pair(final: dict) -> list[dict]:
    """A sweep's last surviving point on its swept side (the far end of the stable range that
    holds the reference) and the first failing point beyond it, in that order (the failure
    missing where the scan ends stable)."""
    iv, pts = final.get("containing_reference"), sorted(final.get("points") or [], key=lambda p: p["value"])
    if not iv or not pts:
        return []
    ref = final.get("reference")
    ref = float(ref) if ref is not None else (iv[0] + iv[1]) / 2
    up = pts[-1]["value"] - ref >= ref - pts[0]["value"]
    far = iv[1] if up else iv[0]
    last = [p for p in pts if abs(p["value"] - far) <= 1e-12 and p["stable"]]
    beyond = [p for p in (pts if up else pts[::-1]) if (p["value"] > far if up else p["value"] < far) and not p["stable"]]
    return last[:1] + beyond[:1]


def illustrate_runs(c: dict, kind: str, name: str, final: dict) -> list[str]:
    """The traced runs that illustrate a sweep: its edge pair (edge_pair), each again with a
    trace (axis `trace`, the config's trace_every), so the report draws the last surviving run
    beside the first failure."""
    return sweep_runs(c, kind, name, [p["value"] for p in edge_pair(final)], trace=str(c["trace_every"]))


def robustness_cvode_dense(c: dict, group: str, final: dict) -> list[str]:
    """The dense-solver runs that check the diagonal CVODE sweep's verdicts at its edges."""
    return sweep_runs(c, "robustness-cvode-dense", group, edge_values(final["points"]))


def robustness_coarse_cvode(c: dict, group: str) -> list[str]:
    return sweep_runs(c, "robustness-cvode", group, grid(**robustness_grid(c, "robustness-cvode")))


def single_runs(c: dict) -> list[str]:
    return [run(s) for s in c["single"]]


def walkers(c: dict) -> dict[str, str]:
    """The shipped walkers whose function checks and gait cards the report's first page gives
    (config `walkers`: name -> model file), {} when the config has none."""
    return dict(c.get("walkers") or {})


def atlas_walkers(c: dict) -> list[str]:
    """The walkers whose adaptability atlas the pipeline makes (config `atlas`), [] when off."""
    at = c.get("atlas") or {}
    return list(at.get("walkers") or []) if at.get("enabled") else []


def atlas_jobs(c: dict) -> int:
    """The simulator processes one atlas runs at once (its Snakemake threads)."""
    return int((c.get("atlas") or {}).get("jobs") or 1)


def atlas_targets(c: dict) -> list[str]:
    return [f"{c['results']}/atlas/{w}/atlas.json" for w in atlas_walkers(c)]


def robust_targets(c: dict) -> list[str]:
    """The search toward Taga's adaptability (rule robust) when config `robust` enables it."""
    return [f"{c['results']}/robust/robust.json"] if (c.get("robust") or {}).get("enabled") else []


def robust_args(c: dict) -> str:
    """pipeline/taga/sweeps/robust.py's options but --out."""
    r, w = c["robust"], walkers(c)
    args = [f"--model {w[r['walker']]}", f"--printed {w[r['printed']]}", f"--jobs {r['jobs']}",
            f"--max-evals {r['max_evals']}", f"--beyond-evals {r['beyond_evals']}", f"--starting-evals {r['starting_evals']}"]
    return " ".join(args + (["--quick"] if c.get("quick") else []))


def atlas_state(c: dict, name: str) -> list[str]:
    """The main cycle state when the walker is the report's (rule cycle makes it), else []: the
    atlas makes its own cycle state the same way."""
    return [cycle_files(c)[0]] if cycle_at(c) is not None and walkers(c).get(name) == c["model"] else []


def atlas_args(c: dict, name: str) -> str:
    """The atlas's command-line options (pipeline/taga/sweeps/atlas.py) but --model and --out."""
    at = c["atlas"]
    settings = dict(at["settings"])
    if cycle_at(c) is not None:
        settings["cycle_at"] = cycle_at(c)
    args = [f"--walker {name}", f"--parts {','.join(at['parts'])}", f"--jobs {at['jobs']}",
            "--settings '" + json.dumps(settings, sort_keys=True, separators=(",", ":")) + "'"]
    args += [f"--state {s}" for s in atlas_state(c, name)]
    if c.get("quick"):
        args.append("--quick")
    return " ".join(args)


def extends_chain(model: str) -> list[str]:
    """A model file and every file it extends (relative to the checkout): what a run of it reads."""
    out: list[str] = []
    f = ROOT / model
    while f.is_file() and str(f) not in out and len(out) < 16:
        out.append(str(f))
        ext = (yamltext.load(f.read_text()) or {}).get("extends")
        if not isinstance(ext, str):
            break
        f = (f.parent / ext).resolve()
    return [str(Path(p).relative_to(ROOT)) for p in out]


def gait_run(c: dict) -> str | None:
    """The run whose gait card the report shows (config `gait`: a scenario, its duration and a
    trace fine enough for pipeline/taga/analysis/gait.py), None when the config has none."""
    g = c.get("gait")
    return run(g["scenario"], duration=g["duration"], trace=g["trace_every"]) if g else None


def traced_runs(c: dict) -> list[str]:
    out = [f"runs/{s}/{k}" for s, keys in c["traced"].items() for k in keys if k != "*"]
    g = gait_run(c)
    return out + ([g] if g and g not in out else [])


def traced(c: dict, scenario: str, key: str) -> bool:
    """Whether a run writes trace.csv: config `traced`, the gait card's run, and every run whose
    key sets its trace interval (axis `trace`: a sweep's illustration, illustrate_runs)."""
    keys = c["traced"].get(scenario) or []
    return key in keys or "*" in keys or f"runs/{scenario}/{key}" == gait_run(c) or "trace=" in key


def trace_every(c: dict, scenario: str, key: str) -> str:
    """A traced run's trace interval (s): its key's own (axis `trace`), else the config's."""
    own = naming.decode(key).get("trace")
    return own if own is not None else str(c["trace_every"])


# What only judges a run or decides where it ends (a state continues across them, taga's
# --load-state): a long confirmation of an edge differs from its sweep's run only in these.
JUDGED = ("run.duration", "outcome.measure.horizon", "outcome.stop_when_converged")


# ---- chapter 4 on the converged cycle (config `cycle`) ------------------------------------------
def cycle_at(c: dict) -> float | None:
    """The cycle state's time, where every scheduled change of chapter 4 fires; None: no cycle."""
    cy = c.get("cycle")
    return float(cy["at"]) if cy else None


def cycle_files(c: dict) -> tuple[str, str]:
    """The cycle state and its description (rule cycle, pipeline/taga/run/cycle.py)."""
    return f"{c['results']}/cycle/cycle.state", f"{c['results']}/cycle/cycle.json"


def loads_cycle(c: dict, scenario: str) -> bool:
    """A scenario that starts from the cycle state with its own numerics or states (config
    `cycle.load`): the state is its input, not a shortcut."""
    return bool(c.get("cycle")) and scenario in c["cycle"]["load"]


def from_cycle(c: dict, scenario: str) -> bool:
    """A scenario whose scheduled change fires at the cycle's time (it schedules one)."""
    return cycle_at(c) is not None and bool(scenario_info(scenario)["schedule"]) and not loads_cycle(c, scenario)


CYCLE_MEASURE_S = 10.0  # s past cycle.at the cycle's traced walk goes on (its per-state means, pipeline/taga/run/cycle.py)


def cycle_sets(c: dict) -> list[tuple[str, Any]]:
    """The --set values of the cycle run: the steady scenario as every run has it, to `at`."""
    return [kv for kv in run_sets(c, "steady", "default") if kv[0] != "run.duration"] + [("run.duration", cycle_at(c))]


def prefix_key(c: dict, scenario: str, key: str) -> str | None:
    """The key of the shared prefix a run starts from (`taga run --load-state`): its key without
    the axes that set a scheduled change (schedule.*), which cannot act before that change
    fires, and without those of JUDGED (a long confirmation of an edge shares its sweep's
    prefix). None when the run sets no such scheduled axis, is traced (its trace must start at
    t = 0), or the config turns prefixes off (`prefixes: false`)."""
    if not c.get("prefixes", True) or traced(c, scenario, key):
        return None
    over = naming.decode(key)
    if not any(c["axes"][k].startswith("schedule.") for k in over):
        return None
    return naming.encode({k: v for k, v in over.items() if not c["axes"][k].startswith("schedule.")
                          and c["axes"][k] not in JUDGED})


def prefix_state(c: dict, scenario: str, key: str) -> list[str]:
    """The state file of a run's prefix under the results folder, or [] (see prefix_key): the
    cycle state for a run of a `cycle.load` scenario (also traced), and for a run whose change
    fires at the cycle's time and that sets nothing else (its prefix is the unchanged walk)."""
    if loads_cycle(c, scenario):
        return [cycle_files(c)[0]]
    pk = prefix_key(c, scenario, key)
    if pk == "default" and from_cycle(c, scenario):
        return [cycle_files(c)[0]]
    return [f"{c['results']}/prefix/{scenario}/{pk}.state"] if pk else []


def confirmed_scenarios(c: dict) -> set[str]:
    """The scenarios of the sweeps whose edges are confirmed by long runs (pipeline/taga/sweeps/search.py):
    the robustness groups (also with the thesis's joints), the slopes and the gravity sweeps."""
    return ({c["robustness"]["groups"][g] for g in c["robustness"]["groups"]}
            | {sw["scenario"] for k in ("slopes", "gravity") for sw in c[k]["sweeps"].values()})


def end_state(c: dict, scenario: str, key: str) -> list[str]:
    """Where a sweep's run saves its state when it ends (`taga run --save-state`), for the long
    run that may confirm its verdict to go on from there (confirm_states), or []: for a point of
    a confirmed sweep (a scheduled axis, no JUDGED one) that integrates its rhythm by Euler (a
    CVODE state holds the solver's whole history), with prefixes on. The file is an accelerator,
    never an input: without it the long run starts from the prefix, or from t = 0, the same run."""
    if not c.get("prefixes", True) or scenario not in confirmed_scenarios(c) or traced(c, scenario, key):
        return []
    over = naming.decode(key)
    paths = {c["axes"][k]: v for k, v in over.items()}
    if not any(p.startswith("schedule.") for p in paths) or any(p in JUDGED for p in paths):
        return []
    if paths.get("numerics.cpg_integrator", "euler") != "euler":
        return []
    return [f"{c['results']}/ends/{scenario}/{key}.state"]


def confirm_states(c: dict, scenario: str, key: str) -> list[str]:
    """The states a run may start from, the furthest first: for a long confirmation, the end
    state of its sweep's run (its key without the JUDGED axes), then the shared prefix."""
    over = naming.decode(key)
    judged = {k for k in over if c["axes"][k] in JUDGED}
    ends = end_state(c, scenario, naming.encode({k: v for k, v in over.items() if k not in judged})) if judged else []
    return ends + prefix_state(c, scenario, key)


def run_sets(c: dict, scenario: str, key: str) -> list[tuple[str, Any]]:
    """Every --set of one run: its key, the config's extra sets, the stable rule, its duration.

    The stable rule and its horizon (config `stable`) go to every run. A run of a scenario that
    schedules a change also stops early (`stable.stop_early`: when its gait has converged, once
    the horizon has passed, or after a fall), and its duration is the scenario's (or
    `durations`') plus the horizon, a bound it stops before. A key's own axes win."""
    own = naming.sets(key, c["axes"])
    sets: list[tuple[str, Any]] = list(own)
    paths = {p for p, _ in own}
    sets += [kv for kv in c["extra_sets"].items() if kv[0] not in paths]
    sets += list(((c["model_sets"].get(Path(c["model"]).stem) or {}).get(scenario) or {}).items())
    st = c["stable"]
    info = scenario_info(scenario)
    judged = {"outcome.measure.stable_rule": st["rule"], "outcome.measure.horizon": st["horizon"]}
    duration = c["durations"].get(scenario)
    at = cycle_at(c)
    if at is not None and from_cycle(c, scenario) and not any(p.startswith("schedule.0.at") for p in paths):
        # the change at the cycle's time, the run as long after it as the scenario's after its own
        sets.append(("schedule.0.at", f"{{time: {yamltext.number(at)}}}"))
        base = duration if duration is not None else info["duration"]
        if base is not None:
            duration = round(float(base) - float(info["at"] or 0.0) + at, 6)
    if at is not None and loads_cycle(c, scenario):  # judged from the state's time: the horizon after it
        duration = round(at + float(st["horizon"]), 6)
    if (info["schedule"] or loads_cycle(c, scenario)) and st["rule"] == "horizon" and st["stop_early"]:
        judged["outcome.stop_when_converged"] = "true"
        base = duration if duration is not None else info["duration"]
        if base is not None and not loads_cycle(c, scenario):
            duration = round(float(base) + float(st["horizon"]), 6)
    sets += [(p, v) for p, v in judged.items() if p not in paths]
    if duration is not None and "run.duration" not in paths:
        sets.append(("run.duration", duration))
    return sets


_SCEN: dict[str, dict] = {}


def scenario_info(scenario: str) -> dict:
    """Whether a scenario file schedules a change, and its own run.duration (None: the model's)."""
    if scenario not in _SCEN:
        try:
            d = yamltext.load((ROOT / naming.scenario_file(scenario)).read_text()) or {}
        except (OSError, yaml.YAMLError):
            d = {}
        sch = d.get("schedule") or []
        at = (sch[0].get("at") or {}) if sch and isinstance(sch[0], dict) else {}
        _SCEN[scenario] = {"schedule": bool(sch), "duration": (d.get("run") or {}).get("duration"),
                           "at": at.get("time") if isinstance(at, dict) else None}
    return _SCEN[scenario]
