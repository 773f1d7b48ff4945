"""params.resolved.yaml alone reproduces the run bit for bit."""
from __future__ import annotations

import yaml
from helpers import MODEL91, MODEL95U, SANITIZED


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
