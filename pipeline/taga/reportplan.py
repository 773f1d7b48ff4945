"""What the report's jobs wait for (pipeline/rules/report.smk, report/build.py).

Each section of the report whose figures are costly is its own job (`report/build.py --part
NAME`), run as soon as the batches it reads are done, while the other runs go on; the last job
(`--parts`) builds the other sections itself, merges the parts and renders the HTML and the
PDF. The parts are under <results>/report-parts/ (NAME.json, figures in NAME/figures/).
"""
from __future__ import annotations

from . import batch, pconfig


def sweep_files(cfg: dict, kinds: tuple[str, ...] = ("robustness", "slopes", "gravity", "robustness-cvode")) -> list[str]:
    res = cfg["results"]
    cvode = cfg["integrators"].get("robustness_groups") or []
    out: list[str] = []
    if "robustness" in kinds:
        out += [f"{res}/sweeps/robustness/{g}.json" for g in cfg["robustness"]["groups"]]
    if "slopes" in kinds:
        out += [f"{res}/sweeps/slopes/{s}.json" for s in cfg["slopes"]["sweeps"]]
    if "gravity" in kinds:
        out += [f"{res}/sweeps/gravity/{s}.json" for s in cfg["gravity"]["sweeps"]]
    if "robustness-cvode" in kinds:
        out += [f"{res}/sweeps/robustness-cvode/{g}.json" for g in cvode]
        out += [f"{res}/sweeps/robustness-cvode/{g}.dense.json" for g in cvode]
    return out


def report_runs(cfg: dict) -> list[str]:
    """The runs the report reads besides the sweeps' points."""
    return (pconfig.single_runs(cfg) + pconfig.timestep_runs(cfg) + pconfig.integrator_runs(cfg)
            + pconfig.traced_runs(cfg))


def report_inputs(cfg: dict) -> list[str]:
    """Everything the report reads: the batches of its runs, and the sweeps."""
    return batch.manifests_of(cfg, report_runs(cfg)) + sweep_files(cfg)


# The sections whose figures take seconds to draw (stick figures, traces over a stride):
# each is its own job. The others' figures take a fraction of a second, less than a job's own
# start (about 0.7 CPU-s, matplotlib's import), so the last job draws them.
PARTS = ("steady", "responses", "timestep")


def part_inputs(cfg: dict, part: str) -> list[str]:
    if part == "steady":
        return batch.manifests_of(cfg, ["runs/steady/default"])
    if part == "responses":
        return batch.manifests_of(cfg, pconfig.traced_runs(cfg))
    if part == "timestep":
        return batch.manifests_of(cfg, pconfig.timestep_runs(cfg))
    raise ValueError(f"report: unknown part {part!r} (known: {', '.join(PARTS)})")


def part_files(cfg: dict) -> list[str]:
    return [f"{cfg['results']}/report-parts/{p}.json" for p in PARTS]
