# What the rule files share, included first by the Snakefile: reading a sweep's checkpoints
# (rules/sweeps.smk, rules/search.smk) and what a step waits for and reads (its batches, rule
# `run` of rules/runs.smk). The config (CFG, RES, ...) is the Snakefile's.

def _checkpoint(kind, name, stage):
    """A sweep's checkpoint file (stage coarse: what to refine; range: its result; the push
    map's phases, coarse): the kind's own rule pair (rules/sweeps.smk), or the push map's."""
    if kind in pconfig.SWEEP_KINDS:
        return getattr(checkpoints, f"sweep_{stage}").get(kind=kind, name=name).output[0]
    return getattr(checkpoints, f"{kind}_{stage}").get(name=name).output[0]


def _read(kind, name, stage):
    return safejson.read_object(_checkpoint(kind, name, stage))  # the cache's bounded reader


def _waits(*steps):
    """The manifests of the batches that run these steps' runs (steps formatted by the wildcards)."""
    return lambda w: batch.manifests(CFG, [s.format(**dict(w.items())) for s in steps], _read)


def _reads(*steps):
    """The summaries of these steps' runs, as a step's argument (steps formatted by the wildcards)."""
    return lambda w: batch.summaries(CFG, [s.format(**dict(w.items())) for s in steps], _read)
