"""The robustness groups are data: params/groups.yaml says which paths each group scales, the
simulator builds each number's groups from it when it loads a model (c/groups.c), and a
scheduled change's `group:` must be one of its names. A new group is that file and a scenario
(and, for the pipeline, its line in the config: tests/README.md)."""
from __future__ import annotations

import csv
import shutil
from pathlib import Path

import pytest
import yaml
from helpers import MODEL91, ROOT

from pipeline.taga import pconfig
from pipeline.taga.client import naming

GROUPS = ROOT / "params" / "groups.yaml"
THESIS_FIVE = ["weights", "feedback", "impedance", "rhythmic", "time_constants"]


def copy_params(tmp_path: Path, scenarios: bool = False) -> Path:
    """A copy of the models, the default walker and the groups file (and with scenarios, of
    every scenario): tmp_path/params."""
    p = tmp_path / "params"
    shutil.copytree(ROOT / "params" / "models", p / "models")
    for f in ("walker.yaml", "groups.yaml"):
        shutil.copy(ROOT / "params" / f, p / f)
    if scenarios:
        for d in naming.SCENARIO_DIRS:
            shutil.copytree(ROOT / d, tmp_path / d)
    (p / "scenarios").mkdir(exist_ok=True)
    return p


def scaling(group: str, factor: float, action: str = "scale") -> str:
    key = "factor" if action == "scale" else "value"
    return (f"# A test of a new group: {group} {action} at 0.1 s\n"
            f"schedule:\n  - {{name: g, at: {{time: 0.1}}, action: {action}, group: {group}, {key}: {factor}}}\n")


def motion(r) -> list[tuple[str, ...]]:
    """The trace's rows without the schedule's own columns (sched_NAME: a change's value)."""
    rows = list(csv.reader((r.out / "trace.csv").open()))
    keep = [i for i, name in enumerate(rows[0]) if not name.startswith("sched_")]
    return [tuple(row[i] for i in keep) for row in rows]


def test_the_groups_file_holds_the_theses_five_with_their_sections():
    g = yaml.safe_load(GROUPS.read_text())["groups"]
    assert list(g) == THESIS_FIVE  # the order gives the bits: 1 << k for the k-th
    assert [g[n]["section"] for n in THESIS_FIVE] == [f"4.7.{k}" for k in range(1, 6)]
    # the rows the report compares with, one for each group the config sweeps
    assert set(pconfig.report_reference_groups()) >= set(pconfig.load({"quick": "0", "results": "R"})["robustness"]["groups"])


def test_a_new_group_is_a_groups_file_entry_and_a_scenario(run_taga, tmp_path):
    """Adding a group in a copy of params/: its entry in the groups file and a scenario scaling
    it; nothing else. It scales what its paths name, and nothing when the factor is 1."""
    p = copy_params(tmp_path)
    with (p / "groups.yaml").open("a") as f:
        f.write("  beta:\n    meaning: \"the neurons' adaptation (beta)\"\n    paths: [neurons.beta]\n")
    scen = p / "scenarios" / "robustness-beta.yaml"
    args = ("--duration", "0.3", "--trace-every", "0.01")
    alone = run_taga("run", p / "models" / "taga1991.yaml", *args, out="alone")
    scen.write_text(scaling("beta", 1.0))
    same = run_taga("run", p / "models" / "taga1991.yaml", scen, *args, out="one")
    scen.write_text(scaling("beta", 2.0))
    twice = run_taga("run", p / "models" / "taga1991.yaml", scen, *args, out="two")
    assert alone.code == same.code == twice.code == 0, (alone.stderr, same.stderr, twice.stderr)
    assert motion(same) == motion(alone) != motion(twice)
    t = motion(twice)
    assert t[:11] == motion(alone)[:11]  # the same up to the change at 0.1 s (rows every 0.01 s)
    # alone, the scenario runs on the copy's walker, with the copy's groups
    scen.write_text(scaling("beta", 1.0))
    r = run_taga("run", scen, "--duration", "0.2", "--no-trace", out="walker")
    assert r.code == 0, r.stderr
    # the group is the numbers under its paths: a value beta may not take is refused there
    scen.write_text(scaling("beta", -1.0, "set"))
    r = run_taga("run", p / "models" / "taga1991.yaml", scen, "--duration", "0.2", out="bad")
    assert r.code == 2 and "sets its group to values the parameters refuse" in r.stderr and "neurons.beta" in r.stderr
    # the shipped files know no such group, and say which they know
    r = run_taga("run", MODEL91, scen, "--duration", "0.2", out="shipped")
    assert r.code == 2 and "'beta' is not a group (allowed: weights, feedback, impedance, rhythmic, time_constants)" in r.stderr


def test_the_pipeline_sweeps_a_new_group_from_its_line_in_the_config(tmp_path, monkeypatch):
    """The third file of a new group: its line under the config's robustness.groups, naming its
    scenario; the config check wants the scenario and the group's `reference` (its published
    ranges, `{}` for none) in the groups file."""
    c = pconfig.load({"quick": "0", "results": "R"})
    c["robustness"]["groups"]["beta"] = "robustness-beta"
    p = copy_params(tmp_path, scenarios=True)
    monkeypatch.setattr(pconfig, "ROOT", tmp_path)
    monkeypatch.setattr(naming, "ROOT", tmp_path)
    with pytest.raises(pconfig.ConfigError, match="robustness.groups.beta: unknown scenario 'robustness-beta'"):
        pconfig.check(c)
    (p / "scenarios" / "robustness-beta.yaml").write_text(scaling("beta", 1.0))
    with pytest.raises(pconfig.ConfigError, match="robustness.groups.beta: no group 'beta' with a `reference:` in "
                                                  "params/groups.yaml"):
        pconfig.check(c)
    with (p / "groups.yaml").open("a") as f:
        f.write("  beta:\n    meaning: \"the neurons' adaptation (beta)\"\n    paths: [neurons.beta]\n    reference: {}\n")
    pconfig.check(c)
    assert pconfig.robustness_references()["beta"] == {"section": "", "what": "the neurons' adaptation (beta)"}
    assert naming.scenario_file("robustness-beta") == "params/scenarios/robustness-beta.yaml"


def test_a_path_pattern_covers_each_name_and_everything_under_it(run_taga, tmp_path):
    """`*` is any one name or index; a path is its number and every number under it."""
    p = copy_params(tmp_path)
    with (p / "groups.yaml").open("a") as f:
        f.write("  knees:\n    meaning: \"the knees' impedance\"\n    paths: [impedance.*.k]\n"
                "  neurons:\n    meaning: \"every number of the neurons\"\n    paths: [neurons]\n")
    model = p / "models" / "taga1991.yaml"
    scen = p / "scenarios" / "s.yaml"
    scen.write_text(scaling("knees", -1.0, "set"))
    r = run_taga("run", model, scen, "--duration", "0.2")
    assert r.code == 0, r.stderr  # an impedance k may be negative; b is not in the group
    scen.write_text(scaling("neurons", -1.0, "set"))
    r = run_taga("run", model, scen, "--duration", "0.2")
    assert r.code == 2 and "sets its group to values the parameters refuse" in r.stderr and "neurons." in r.stderr


@pytest.mark.parametrize("text, msg", [
    ("groups:\n  weights: {meaning: m, paths: [neurons.w0], pths: [x]}\n",
     "groups.yaml:2: groups.weights: unknown key 'pths' (allowed: paths, meaning, section, reference, source)"),
    ("groups:\n  weights: {meaning: m}\n", "groups.yaml:2: groups.weights.paths: missing (required)"),
    ("groups:\n  weights: {meaning: m, paths: [neurons..w0]}\n",
     "groups.yaml:2: groups.weights.paths: 'neurons..w0' is not a parameter path (allowed: names or indices joined by dots"),
    ("groups:\n  weights:\n    paths: [neurons.w0]\n", "groups.yaml:2: groups.weights.meaning: missing (required)"),
    ("groups:\n  Weights: {meaning: m, paths: [neurons.w0]}\n",
     "groups.yaml:2: groups: 'Weights' is not a group name (allowed: a-z, 0-9 and _"),
    ("groups:\n  weights:\n    meaning: m\n    paths: [neurons.w0]\n    reference: {thesis: [1.2, 0.8]}\n",
     "groups.yaml:5: groups.weights.reference.thesis: [1.2, 0.8] is not a range of factors (allowed: 0 <= low <= high)"),
    ("group: {}\n", "groups.yaml:1: (top level): unknown key 'group' (allowed: groups, source)"),
])
def test_a_bad_groups_file_is_refused_naming_its_line_and_key(run_taga, tmp_path, text, msg):
    p = copy_params(tmp_path)
    (p / "groups.yaml").write_text(text)
    r = run_taga("check", p / "models" / "taga1991.yaml")
    assert r.code == 2 and msg in r.stderr, r.stderr
    assert f"the groups file of {p / 'models' / 'taga1991.yaml'}" in r.stderr


def test_without_a_groups_file_a_change_naming_a_group_says_where_it_looked(run_taga, tmp_path):
    p = copy_params(tmp_path)
    (p / "groups.yaml").unlink()
    scen = p / "scenarios" / "s.yaml"
    scen.write_text(scaling("feedback", 1.1))
    model = p / "models" / "taga1991.yaml"
    assert run_taga("check", model).code == 0  # a model that names no group needs none
    r = run_taga("run", model, scen, "--duration", "0.2")
    assert r.code == 2 and f"'feedback' is not a group (allowed: none: no groups file at {p / 'groups.yaml'})" in r.stderr
