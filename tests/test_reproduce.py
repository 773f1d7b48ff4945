"""params.resolved.yaml alone reproduces the run bit for bit."""
from __future__ import annotations

import shutil

import yaml
from helpers import MODEL91, MODEL95U, ROOT, SANITIZED


def test_resolved_file_reproduces_the_trace(run_taga, tmp_path):
    scen = tmp_path / "scenario.yaml"
    scen.write_text('set:\n  source: "choice: test"\n  feedback.3.gain: -1.25\n')
    a = run_taga("run", MODEL91, scen, "--set", "neurons.u0=5.75", "--duration", "1.5" if SANITIZED else "4",
                 out="a")
    assert a.code == 0, a.stderr
    b = run_taga("run", a.out / "params.resolved.yaml", out="b")
    assert b.code == 0, b.stderr
    assert (a.out / "trace.csv").read_bytes() == (b.out / "trace.csv").read_bytes()
    assert (a.out / "events.csv").read_bytes() == (b.out / "events.csv").read_bytes()
    sa, sb = a.summary, b.summary
    assert sa["params_hash"] == sb["params_hash"]
    for k in ("outcome", "distance", "mean_speed", "steps", "phi_amplitude"):
        assert sa[k] == sb[k], k
    # and the resolved file resolves to itself
    c = run_taga("run", b.out / "params.resolved.yaml", "--duration", "0.5", out="c")
    assert c.code == 0
    rb = yaml.safe_load((b.out / "params.resolved.yaml").read_text())
    rc = yaml.safe_load((c.out / "params.resolved.yaml").read_text())
    assert rc["run"]["duration"] == 0.5
    rc["run"]["duration"] = rb["run"]["duration"]
    assert rc == rb


def test_hash_follows_the_values(run_taga):
    a = run_taga("run", MODEL95U, "--duration", "0.2", "--no-trace", out="a").summary["params_hash"]
    b = run_taga("run", MODEL95U, "--duration", "0.2", "--no-trace", out="b").summary["params_hash"]
    c = run_taga("run", MODEL95U, "--duration", "0.2", "--no-trace", "--set", "neurons.u0=5.6",
                 out="c").summary["params_hash"]
    assert a == b != c


def test_a_group_runs_resolved_file_reproduces_it_and_an_edited_group_is_another_run(run_taga, tmp_path):
    """A robustness run's resolved file named a group but not its paths: it was refused on its
    own (no groups file beside it), and an edit of the group's paths in params/groups.yaml kept
    every cached run's hash. The run now carries the groups its changes name, in its hash and
    as the resolved file's own `groups:` block."""
    params = tmp_path / "params"
    shutil.copytree(ROOT / "params", params)
    scen, steady = params / "thesis" / "robustness-feedback.yaml", params / "thesis" / "steady.yaml"
    model = params / "models" / MODEL91.name
    at = ["--set", "schedule.0.at.time=0.2", "--set", "schedule.0.factor=1.2", "--duration", "0.5"]
    a = run_taga("run", model, scen, *at, out="a")
    assert a.code == 0, a.stderr
    resolved = yaml.safe_load((a.out / "params.resolved.yaml").read_text())
    assert resolved["groups"]["feedback"]["paths"] == ["neurons.feedback_scale"] and len(resolved["groups"]) == 1
    b = run_taga("run", a.out / "params.resolved.yaml", out="b")
    assert b.code == 0, b.stderr
    assert (a.out / "trace.csv").read_bytes() == (b.out / "trace.csv").read_bytes()
    assert a.summary["params_hash"] == b.summary["params_hash"]
    assert (a.out / "params.resolved.yaml").read_bytes() == (b.out / "params.resolved.yaml").read_bytes()

    def hashes() -> tuple[str, str]:
        h = [run_taga("resolve", model, f, "--hash") for f in (scen, steady)]
        assert all(r.code == 0 for r in h), [r.stderr for r in h]
        return h[0].stdout.split()[0], h[1].stdout.split()[0]
    before = hashes()
    g = params / "groups.yaml"
    text = g.read_text()
    assert "paths: [neurons.feedback_scale]" in text and "paths: [neurons.tau" in text
    g.write_text(text.replace("paths: [neurons.feedback_scale]", "paths: [neurons.feedback_scale, neurons.u0]"))
    edited = hashes()
    assert edited[0] != before[0] and edited[1] == before[1]  # the run that scales it, and no other
    g.write_text(text.replace("paths: [neurons.tau", "paths: [neurons.tau, neurons.u0"))  # another group
    assert hashes() == before
