"""The pipeline config's schema (pipeline/schemas/config.schema.yaml): the shipped configs pass
it, a bad value is refused naming its key, what is allowed and the file it came from, the same
through Snakemake's validate (the Snakefile) as through jsonschema (every other loader), and
what a schema cannot say (pconfig.cross_check) is still refused."""
from __future__ import annotations

import copy
import math
import re
import subprocess
import sys

import pytest
import yaml
from helpers import ROOT
from snakemake.utils import validate as snakemake_validate

from pipeline.taga import pconfig
from pipeline.taga.client import schemas, yamltext
from pipeline.taga.run import validate


def shipped(quick: bool) -> dict:
    """The config as pconfig.load builds it: config.yaml, its `model` from params/walker.yaml."""
    c = yamltext.load((ROOT / pconfig.CONFIG).read_text())
    c["model"] = pconfig.default_walker()
    if quick:
        c.update(yamltext.load((ROOT / pconfig.QUICK).read_text()), quick=True)
    return c


def through_snakemake(c: dict) -> None:
    snakemake_validate(c, str(schemas.CONFIG), set_default=False)


@pytest.mark.parametrize("quick", [False, True])
def test_the_shipped_configs_pass_the_schema_both_ways(quick):
    c = shipped(quick)
    assert schemas.problem(c, schemas.CONFIG) is None
    before = copy.deepcopy(c)
    through_snakemake(c)
    assert c == before  # no defaults written into the config (it keys the report)
    pconfig.check(c)


# (a change to the full config, the message's key path and what it says is allowed)
BAD = [
    (lambda c: c["stable"].update(rule="always"), "stable.rule: 'always' is not one of hold, horizon"),
    (lambda c: c["stable"].update(horizon=0), "stable.horizon: 0 is less than or equal to the minimum of 0 (seconds, a number > 0)"),
    (lambda c: c["stable"].update(confirm_steps=-1), "stable.confirm_steps: -1 is less than the minimum of 0 (a whole number >= 0)"),
    (lambda c: c["stable"].update(stop_early="yes"), "stable.stop_early: 'yes' is not of type 'boolean'"),
    (lambda c: c.update(run_timeout_s=-5), "run_timeout_s: -5 is less than or equal to the minimum of 0 (seconds a run may take"),
    (lambda c: c.update(batch_size=0), "batch_size: 0 is less than the minimum of 1 (a whole number >= 1)"),
    (lambda c: c.update(prefixes="no"), "prefixes: 'no' is not of type 'boolean'"),
    (lambda c: c.pop("timestep"), "missing key 'timestep'"),
    (lambda c: c.update(sweeps={}), "unknown key 'sweeps' (allowed: atlas, axes, batch_jobs, batch_size,"),
    (lambda c: c["atlas"].update(parts=["everything"]), "atlas.parts.0: 'everything' is not one of atlas, causes, sensitivity"),
    (lambda c: c["atlas"].update(jobs=0), "atlas.jobs: 0 is less than the minimum of 1"),
    (lambda c: c["atlas"].update(walkers=["nobody"]), "atlas.walkers: 'nobody' is not one of walkers"),
    (lambda c: c["robust"].update(printed="nobody"), "robust.printed: 'nobody' is not one of walkers"),
    (lambda c: c["robust"].update(max_evals=0), "robust.max_evals: 0 is less than the minimum of 1"),
    (lambda c: c["axes"].pop("fx"), "axes: missing key 'fx'"),
    (lambda c: c["axes"].update({"not a name": "run.duration"}), "axes: key 'not a name'"),
    (lambda c: c["extra_sets"].update(nodot=1), "extra_sets: key 'nodot'"),
    (lambda c: c["timestep"].update(dt=[1e-4, 0.1]), "timestep.dt.1: 0.1 is greater than the maximum of 0.05 (a time step in seconds"),
    (lambda c: c["timestep"].update(gravity=["moon"]), "timestep.gravity.0: 'moon' is not one of per_body, world"),
    (lambda c: c["integrators"].update(steady=["rk4"]), "integrators.steady.0: 'rk4' is not one of euler, cvode"),
    (lambda c: c["integrators"].update(substeps=[0]), "integrators.substeps.0: 0 is less than the minimum of 1"),
    (lambda c: c["integrators"].update(robustness_solver="sparse"), "integrators.robustness_solver: 'sparse' is not one of dense, diagonal"),
    (lambda c: c["integrators"].update(robustness_rtol=1.5), "integrators.robustness_rtol: 1.5 is greater than or equal to the maximum of 1"),
    (lambda c: c["integrators"].update(robustness_coarse={"lo": 0.0, "step": 0.2}), "integrators.robustness_coarse: missing key 'hi'"),
    (lambda c: c["slopes"]["sweeps"]["sudden-up"].update(sign=2), "slopes.sweeps.sudden-up.sign: 2 is not one of 1, -1"),
    (lambda c: c["robustness"]["coarse"].update(step=0), "robustness.coarse.step: 0 is less than or equal to the minimum of 0"),
    (lambda c: c["robustness"].pop("limit"), "robustness: missing key 'limit'"),
    (lambda c: c["gravity"]["sweeps"]["decrease"]["coarse"].update(lo=0.0), "gravity.sweeps.decrease.coarse.lo: 0.0 is less than or equal to the minimum of 0 (gravity is > 0)"),
    (lambda c: c["pushmap"].update(phases=0), "pushmap.phases: 0 is less than the minimum of 1"),
    (lambda c: c["floquet"].update(eps=[]), "floquet.eps: [] should be non-empty"),
    (lambda c: c["walkers"].update({"a b": "params/models/taga1991.yaml"}), "walkers: key 'a b'"),
    (lambda c: c.pop("functions"), "missing key 'functions'"),
    (lambda c: c["axes"].pop("trace"), "axes: missing key 'trace' (gait needs the run-key axes duration and trace)"),
    (lambda c: c["durations"].update(steady=5.0), "durations: key 'steady' may not be given here (joints.steady_duration"),
    (lambda c: c["joints"].update(steady=1), "joints.steady: 1 is not of type 'boolean'"),
]


@pytest.mark.parametrize("change, msg", BAD, ids=[m.split(":")[0] for _, m in BAD])
def test_a_bad_value_is_refused_naming_its_key_and_what_is_allowed(change, msg):
    c = shipped(False)
    change(c)
    with pytest.raises(pconfig.ConfigError, match=re.escape(f"pipeline config: {msg}")):
        pconfig.check(c)
    # the Snakefile's check (snakemake.utils.validate) says the same
    with pytest.raises(pconfig.ConfigError) as e:
        pconfig.check(c, schema_check=through_snakemake)
    assert f"pipeline config: {msg}" in str(e.value)


@pytest.mark.parametrize("change, msg", [
    (lambda c: c.update(batch_jobs=2.0), "batch_jobs: 2.0: a whole number, written without a decimal point"),
    (lambda c: c["stable"].update(confirm_steps=3.0), "stable.confirm_steps: 3.0: a whole number"),
    (lambda c: c["stable"].update(horizon=math.nan), "stable.horizon: nan: a finite number"),
    (lambda c: c["robustness"]["limit"].update(hi=math.inf), "robustness.limit.hi: inf: a finite number"),
    # cross-field: a schema cannot compare two values
    (lambda c: c["robustness"]["coarse"].update(lo=2.0, hi=1.0), "robustness.coarse: need hi > lo"),
    (lambda c: c["robustness"].update(reference=3.0), "robustness.coarse must contain its reference"),
    (lambda c: c["robustness"].update(fine=0.5), "robustness.fine: between 0 and the coarse step"),
    (lambda c: c["robustness"]["limit"].update(hi=1.5), "robustness.limit: {lo, hi} around the coarse scan"),
    (lambda c: c["slopes"].update(limit=10.0), "slopes.limit: degrees, at least the coarse scan's end"),
    (lambda c: c["gravity"]["sweeps"]["increase"]["limit"].update(lo=10.0), "gravity.sweeps.increase.limit: {lo, hi} around its coarse scan"),
    (lambda c: c["gravity"].update(reference=25.0), "gravity.sweeps.increase.coarse must contain gravity.reference"),
    (lambda c: c["pushmap"].update(fine=200.0), "pushmap: fine <= step <= max"),
    (lambda c: c["integrators"].update(robustness_groups=["mass"]), "integrators.robustness_groups: 'mass' is not one of robustness.groups"),
    (lambda c: c.update(single=["steady", "no-such-scenario"]), "single: unknown scenario 'no-such-scenario'"),
    # a robustness group the report has no thesis/Taga row for (params/groups.yaml) fails at load, not at the report's end
    (lambda c: c["robustness"]["groups"].update(mass="robustness-weights"),
     "robustness.groups.mass: no group 'mass' with a `reference:` in params/groups.yaml"),
    (lambda c: c["gait"].update(scenario="nowhere"), "gait.scenario: unknown scenario 'nowhere'"),
    (lambda c: c["walkers"].update(x="params/models/none.yaml"), "walkers.x: 'params/models/none.yaml' is not a model file"),
    (lambda c: c.update(model="params/models/none.yaml"), "model: params/models/none.yaml does not exist"),
])
def test_what_a_schema_cannot_say_is_still_refused(change, msg):
    c = shipped(False)
    change(c)
    assert schemas.problem(c, schemas.CONFIG) is None  # the schema lets each of these through
    with pytest.raises(pconfig.ConfigError, match=re.escape(f"pipeline config: {msg}")):
        pconfig.check(c)


def test_the_message_names_the_file_the_key_came_from(tmp_path, monkeypatch):
    quick = yaml.safe_load((ROOT / pconfig.QUICK).read_text())
    quick["stable"]["horizon"] = -3.0
    f = tmp_path / "config-quick.yaml"
    f.write_text(yaml.safe_dump(quick))
    monkeypatch.setattr(pconfig, "QUICK", str(f))
    with pytest.raises(pconfig.ConfigError, match=re.escape(f"stable.horizon: -3.0 is less than or equal to the minimum of 0 "
                                                            f"(seconds, a number > 0) [{f}]")):
        pconfig.load({"quick": "1", "results": "R"})
    with pytest.raises(pconfig.ConfigError, match=re.escape("model: '' should be non-empty") + r".*\[--config model=\]"):
        pconfig.load({"quick": "0", "results": "R", "model": ""})


# ---- every count and size bounded; the config read by the strict loader ----------
BOUNDS = [
    (lambda c: c["pushmap"].update(phases=1000000000), "pushmap.phases: 1000000000 is greater than the maximum of 64 (phases of a stride"),
    (lambda c: c["floquet"].update(eps=[1e300]), "floquet.eps.0: 1e+300 is greater than the maximum of 10 (a perturbation"),
    (lambda c: c["floquet"].update(eps=[0.5] * 17), "floquet.eps: [0.5, "),
    (lambda c: c["floquet"].update(phases=65), "floquet.phases: 65 is greater than the maximum of 64"),
    (lambda c: c["timestep"].update(dt=[1.0]), "timestep.dt.0: 1.0 is greater than the maximum of 0.05"),
    (lambda c: c["timestep"].update(dt=[1e-9]), "timestep.dt.0: 1e-09 is less than the minimum of 1e-06"),
    (lambda c: c["integrators"].update(substeps=[0]), "integrators.substeps.0: 0 is less than the minimum of 1"),
    (lambda c: c["integrators"].update(substeps=[100000]), "integrators.substeps.0: 100000 is greater than the maximum of 1000 (Euler sub-steps"),
    (lambda c: c.update(batch_size=10**9), "batch_size: 1000000000 is greater than the maximum of 10000 (runs per batch job"),
    (lambda c: c.update(run_timeout_s=1e9), "run_timeout_s: 1000000000.0 is greater than the maximum of 86400"),
    (lambda c: c["stable"].update(confirm_steps=10**6), "stable.confirm_steps: 1000000 is greater than the maximum of 100"),
    (lambda c: c["stable"].update(horizon=1e7), "stable.horizon: 10000000.0 is greater than the maximum of 3600 (seconds, at most 3600"),
    (lambda c: c.update(trace_every=5.0), "trace_every: 5.0 is greater than the maximum of 1 (seconds, at most 1"),
    (lambda c: c["robustness"].update(fine=1e-12), "robustness.fine: 1e-12 is less than the minimum of 1e-06"),
    (lambda c: c["pushmap"].update(fine=1e-9), "pushmap.fine: 1e-09 is less than the minimum of 0.01"),
    (lambda c: c["integrators"].update(robustness_rtol=1e-300), "integrators.robustness_rtol: 1e-300 is less than the minimum of 1e-12"),
]


@pytest.mark.parametrize("change, msg", BOUNDS, ids=[m.split(":")[0] for _, m in BOUNDS])
def test_every_count_and_size_is_bounded_both_ways(change, msg):
    """pushmap.phases: 1000000000 and floquet.eps: [1e300] were accepted and failed only when runs
    started; each bound now stops the config with its reason."""
    test_a_bad_value_is_refused_naming_its_key_and_what_is_allowed(change, msg)


@pytest.mark.parametrize("change, msg", [
    (lambda c: c["robustness"]["coarse"].update(lo=0.0, hi=2.0, step=1e-9), "robustness.coarse: (hi - lo) / step is 2e+09 coarse steps, at most 1000"),
    (lambda c: c["robustness"]["limit"].update(hi=1e6), "robustness.limit: (hi - lo) / step is 1e+07 coarse steps, at most 1000"),
    (lambda c: c["slopes"].update(limit=1e6), "slopes.limit: (hi - lo) / step is 500000 coarse steps"),
    (lambda c: c["pushmap"].update(step=1.0, fine=1.0), "pushmap: max / step is 500 pushes per line, at most 100"),
])
def test_the_number_of_points_of_a_grid_is_bounded(change, msg):
    c = shipped(False)
    change(c)
    with pytest.raises(pconfig.ConfigError, match=re.escape(f"pipeline config: {msg}")):
        pconfig.check(c)


def alias_bomb(levels: int = 9) -> str:
    return 'bomb0: &a0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]\n' + "".join(
        f"bomb{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 9)}]\n" for i in range(1, levels))


QUICK_TEXT = (ROOT / pconfig.QUICK).read_text()
DAMAGED = {  # a damaged config-quick.yaml: bytes, and what the one line says (after the file:line)
    "alias bomb": ((QUICK_TEXT + alias_bomb()).encode(), ":%d: an anchor (&a0): anchors and aliases are not allowed"
                   % (QUICK_TEXT.count("\n") + 1)),
    "alias": (b"stable: &s {horizon: 3.0}\nother: *s\n", ":1: an anchor (&s)"),
    "duplicate key": ((QUICK_TEXT + "stable: {rule: hold}\n").encode(), f":{QUICK_TEXT.count(chr(10)) + 1}: key 'stable' given twice"),
    "nested duplicate": (b"stable:\n  horizon: 3.0\n  horizon: 4.0\n", ":3: key 'horizon' given twice"),
    "empty": (b"", ": empty, expected a mapping of the config's keys"),
    "comments only": (b"# nothing\n", ": empty, expected a mapping"),
    "list": (b"- steady\n- walk\n", ": a list, expected a mapping"),
    "not utf-8": (b"stable:\n  rule: \xff\xfe\n", ":2: not UTF-8 (byte 0xff)"),
    "tab-indented": (b"stable:\n\thorizon: 3.0\n", ":2: "),
    "two documents": (b"single: [steady]\n---\nsingle: [walk]\n", ":2: expected a single document in the stream"),
    "not yaml": (b"stable: [1, 2\n", ":2: "),
}


@pytest.mark.parametrize("damage", list(DAMAGED))
def test_a_damaged_config_file_is_one_line_naming_the_file_and_line(tmp_path, monkeypatch, capsys, damage):
    """An empty, list, non-UTF-8, tab-indented or multi-document config gave a traceback, duplicate
    keys were taken silently, an alias bomb hung Snakemake: each is one line, exit 2, from the
    loader every reader shares (pconfig.read_config: the purge's, the batches', the Snakefile's)."""
    data, says = DAMAGED[damage]
    f = tmp_path / "config-quick.yaml"
    f.write_bytes(data)
    monkeypatch.setattr(pconfig, "QUICK", str(f))
    with pytest.raises(pconfig.ConfigError) as e:
        pconfig.load({"quick": "1", "results": str(tmp_path / "r")})
    msg = str(e.value)
    assert msg.startswith(f"pipeline config: {f}{says}"), msg
    assert "\n" not in msg
    # the purge (make report's first step) says the same in one line, exit 2, and writes nothing
    assert validate.main(["purge", "--results", str(tmp_path / "r"), "--quick", "1"]) == 2
    err = capsys.readouterr().err
    assert err == f"validate: {msg}\n"
    assert not (tmp_path / "r").exists()


SNAKEMAKE_WITH = """import sys
from pipeline.taga import pconfig
pconfig.QUICK = sys.argv[1]
from snakemake.cli import main
sys.argv = ["snakemake", "-s", "pipeline/Snakefile", "-n", "--cores", "1", "--quiet", "--config", "quick=1",
            "results=" + sys.argv[2]]
main()
"""


@pytest.mark.slow  # Snakemake's start: seconds
@pytest.mark.parametrize("damage", ["alias bomb", "duplicate key", "two documents"])
def test_snakemake_reads_the_config_through_the_same_loader(tmp_path, damage):
    """Where Snakemake gets `config` (the Snakefile's pconfig.load_or_exit): the alias bomb hung it
    for more than 60 s; now it stops at once with the loader's one line and exit 2."""
    data, says = DAMAGED[damage]
    f = tmp_path / "config-quick.yaml"
    f.write_bytes(data)
    p = subprocess.run([sys.executable, "-c", SNAKEMAKE_WITH, str(f), str(tmp_path / "r")], cwd=ROOT,
                       capture_output=True, text=True, timeout=120)  # a hang guard
    assert p.returncode == 2, p.stdout + p.stderr
    assert p.stderr.strip().splitlines()[-1].startswith(f"pipeline config: {f}{says}"), p.stderr
    assert "Traceback" not in p.stderr


def test_the_reports_walker_is_named_in_one_place(tmp_path, monkeypatch):
    """The config's `model` is the walker params/walker.yaml names (the simulator's default walker),
    not a key of config.yaml that could drift from it; --config model= still gives another."""
    assert pconfig.load({"quick": "0", "results": "R"})["model"] == pconfig.default_walker()
    assert pconfig.load({"quick": "0", "results": "R", "model": "params/models/taga1991.yaml"})["model"] == \
        "params/models/taga1991.yaml"
    conf = yaml.safe_load((ROOT / pconfig.CONFIG).read_text())
    conf["model"] = "params/models/taga1991.yaml"
    f = tmp_path / "config.yaml"
    f.write_text(yaml.safe_dump(conf))
    monkeypatch.setattr(pconfig, "CONFIG", str(f))
    with pytest.raises(pconfig.ConfigError, match=re.escape(f"{f}: model: the report's walker is named in one place, "
                                                            f"{pconfig.WALKER}")):
        pconfig.load({"quick": "0", "results": "R"})
    monkeypatch.undo()
    w = tmp_path / "walker.yaml"
    w.write_text("extends: models/taga1991.yaml\nworld: {g: 1.0}\n")
    monkeypatch.setattr(pconfig, "WALKER", str(w))
    with pytest.raises(pconfig.ConfigError, match=re.escape(f"{w}: expected only `extends: MODEL`")):
        pconfig.load({"quick": "0", "results": "R"})
