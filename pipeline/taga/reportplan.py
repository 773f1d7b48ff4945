"""What the report's jobs wait for (pipeline/rules/report.smk, report/build.py).

Each section of the report whose figures are costly is its own job (`report/build.py --part
NAME`), run as soon as the batches it reads are done, while the other runs go on; the last job
(`--parts`) builds the other sections itself, merges the parts and renders the HTML and the
PDF. The parts are under <results>/report-parts/ (NAME.json, figures in NAME/figures/).
"""
from __future__ import annotations

from . import joints, pconfig
from .client.runner import ROOT
from .run import stamps
from .sweeps import batch


def sweep_files(cfg: dict, kinds: tuple[str, ...] = ("robustness", "slopes", "gravity", "robustness-cvode",
                                                     joints.KIND)) -> list[str]:
    res = cfg["results"]
    cvode = cfg["integrators"].get("robustness_groups") or []
    out = plain_sweep_files(cfg, kinds, "")
    if "robustness-cvode" in kinds:
        out += [f"{res}/sweeps/robustness-cvode/{g}.json" for g in cvode]
        out += [f"{res}/sweeps/robustness-cvode/{g}.dense.json" for g in cvode]
    if joints.KIND in kinds:  # each range confirmed at its edges as ours are (pipeline/taga/sweeps/search.py)
        out += [f"{res}/sweeps/{joints.KIND}/{g}{x}.json" for g in joints.groups(cfg) for x in ("", ".confirm")]
    return out


def report_runs(cfg: dict) -> list[str]:
    """The runs the report reads besides the sweeps' points."""
    return (pconfig.single_runs(cfg) + pconfig.timestep_runs(cfg) + pconfig.integrator_runs(cfg)
            + pconfig.traced_runs(cfg) + joints.steady_runs(cfg))


def report_inputs(cfg: dict) -> list[str]:
    """Everything the report reads: the batches of its runs, the sweeps, the gait card, the walkers."""
    return (batch.manifests_of(cfg, report_runs(cfg)) + sweep_files(cfg) + gait_files(cfg) + stability_files(cfg)
            + walker_files(cfg) + ([pconfig.cycle_files(cfg)[1]] if pconfig.cycle_at(cfg) is not None else [])
            + adaptability_files(cfg))


def adaptability_files(cfg: dict) -> list[str]:
    """What the report's adaptability section reads: the entrainment (rule entrain) and the atlas
    of each walker of config `atlas` when it is enabled (rule atlas), and the search toward Taga's
    adaptability when config `robust` enables it (rule robust)."""
    out = [f"{cfg['results']}/entrain/entrain.json"] if cfg.get("entrain") else []
    return out + (pconfig.atlas_targets(cfg) if (cfg.get("atlas") or {}).get("enabled") else []) + pconfig.robust_targets(cfg)


def walker_files(cfg: dict) -> list[str]:
    """The function checks of the shipped walkers (rule walker_functions)."""
    return [f"{cfg['results']}/walkers/{n}/functions.json" for n in pconfig.walkers(cfg)]


FUNCTIONS_CODE = ("pipeline/taga/analysis/functions.py", "pipeline/taga/analysis/gait.py", "params/sources/gait-checks.yaml")


def functions_stamp(cfg: dict) -> str:
    """The function checks' code and timing, hashed: rule walker_functions' param."""
    return stamps.code_hash(stamps.code_files(*FUNCTIONS_CODE[:2]) + list(FUNCTIONS_CODE[2:]), cfg.get("functions"))


def confirm_files(cfg: dict, kinds: tuple[str, ...] = ("robustness", "slopes", "gravity")) -> list[str]:
    """The 60 s confirmations of every range's edges (pipeline/taga/sweeps/search.py)."""
    return plain_sweep_files(cfg, kinds, ".confirm")


def plain_sweep_files(cfg: dict, kinds: tuple[str, ...], suffix: str) -> list[str]:
    """<results>/sweeps/<kind>/<name><suffix>.json of the robustness, slope and gravity sweeps
    among `kinds`, in that order (suffix "": the sweep, ".confirm": its edges' confirmations)."""
    return [f"{cfg['results']}/sweeps/{k}/{n}{suffix}.json" for k, n in batch.sweeps(cfg)
            if k in kinds and k in ("robustness", "slopes", "gravity")]


def stability_files(cfg: dict) -> list[str]:
    """What the report's stability section reads (report/stability.py): the confirmations, the
    push-phase map and the Floquet estimates."""
    res = cfg["results"]
    out = confirm_files(cfg)
    if cfg.get("pushmap"):
        out.append(f"{res}/sweeps/pushmap/map.json")
    out += [f"{res}/floquet/eps={e:g}/floquet.json" for e in (cfg.get("floquet") or {}).get("eps") or []]
    return out


def gait_files(cfg: dict) -> list[str]:
    """The gait card of the config's gait run (rule gait): gait.json and gait.png in its folder."""
    run = pconfig.gait_run(cfg)
    return [f"{cfg['results']}/{run}/gait.json", f"{cfg['results']}/{run}/gait.png"] if run else []


GAIT_CODE = ("pipeline/taga/analysis/gait.py", "params/sources/gait-checks.yaml")


def gait_stamp() -> str:
    """The gait card's code and checks, hashed: rule gait's param (a change redoes the card)."""
    return stamps.code_hash(stamps.code_files(GAIT_CODE[0]) + list(GAIT_CODE[1:]))


# The sections whose figures take seconds to draw (stick figures, traces over a stride):
# each is its own job. The others' figures take a fraction of a second, less than a job's own
# start (about 0.7 CPU-s, matplotlib's import), so the last job draws them.
PARTS = ("steady", "responses", "timestep")


def part_inputs(cfg: dict, part: str, read: batch.Reader | None = None) -> list[str]:
    """The batches a figure section reads; `read` (a checkpoint reader) for the responses' sweep
    illustrations (batch step edge.KIND.NAME), which are known once their sweep's range is."""
    if part == "steady":
        return batch.manifests_of(cfg, ["runs/steady/default"])
    if part == "responses":
        traced = batch.manifests_of(cfg, pconfig.traced_runs(cfg))
        if read is None:
            return traced
        edges = [f"edge.{k}.{n}" for k, n in pconfig.illustrated(cfg)]
        return traced + batch.manifests(cfg, edges, read) if edges else traced
    if part == "timestep":
        return batch.manifests_of(cfg, pconfig.timestep_runs(cfg))
    raise ValueError(f"report: unknown part {part!r} (known: {', '.join(PARTS)})")


def part_files(cfg: dict) -> list[str]:
    return [f"{cfg['results']}/report-parts/{p}.json" for p in PARTS]


# What the report's jobs are built from besides the runs: their code (report/build.py and every
# module it imports), the template, the thesis's values and the gait checks, the model and the
# files it extends (the resolved model's sources are counted) and the config; the rules take them
# as inputs and their hash as a param, so that changing any of them rebuilds the report (make
# runs Snakemake with --rerun-triggers params, not mtime).
REPORT_DATA = ("report/templates/*", "report/reference.yaml", "params/groups.yaml", "params/sources/gait-checks.yaml")


def report_code(cfg: dict) -> list[str]:

    data = sorted(str(p.relative_to(ROOT)) for g in REPORT_DATA for p in ROOT.glob(g) if p.is_file())
    # the model and what it extends: the report counts the resolved model's sources
    return stamps.code_files("report/build.py") + data + pconfig.extends_chain(cfg["model"])


def report_stamp(cfg: dict) -> str:
    """The hash of the report's code and data and of the config (without the results folder's
    name: where the results are does not change the report)."""
    return stamps.code_hash(report_code(cfg), {k: v for k, v in cfg.items() if k != "results"})
