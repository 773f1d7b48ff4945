"""Bad input: a clear message naming file, line, key and what is allowed; exit 2; nothing written."""
from __future__ import annotations

import pytest
from helpers import MODEL91

CASES = [
    ("unknown key", "segments:\n  hat:\n    masss: 40\n",
     ["bad.yaml:3", "segments.hat.masss", "unknown key", "allowed here: mass length radius"]),
    ("wrong type", "world:\n  g: strong\n", ["bad.yaml:2", "world.g", "expected a number, found 'strong'"]),
    ("negative mass", "segments:\n  r_shank: {mass: -4.0}\n", ["bad.yaml:2", "segments.r_shank.mass", "out of range", "> 0"]),
    ("dt zero", "numerics:\n  dt: 0.0\n", ["bad.yaml:2", "numerics.dt", "out of range", "> 0"]),
    ("matrix size", "neurons:\n  w0: [[0, -2], [-2, 0]]\n", ["bad.yaml:2", "neurons.w0", "wrong size", "expected 12"]),
    ("malformed yaml", "neurons: {u0: 5.5\n", ["bad.yaml", "malformed YAML"]),
    ("unknown body", "corrections:\n  forces:\n    - {segment: l_foot, at: com, force: [1118, 0], start: 0, duration: 0.065}\n",
     ["bad.yaml:3", "corrections.forces.0.segment", "unknown segment 'l_foot'", "known: hat, r_thigh"]),
    ("list length", "neurons:\n  tau: [0.05, 0.05]\n", ["bad.yaml:2", "neurons.tau", "expected a list of 12"]),
    ("enum", "numerics:\n  stepper: fast\n", ["numerics.stepper", "'fast' is not one of: world_step|quick_step"]),
]


@pytest.mark.parametrize("name,text,needles", CASES, ids=[c[0] for c in CASES])
def test_bad_file(run_taga, tmp_path, name, text, needles):
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    r = run_taga("run", MODEL91, bad)
    assert r.code == 2, r.stderr
    for n in needles:
        assert n in r.stderr, (n, r.stderr)
    assert not r.out.exists()
    assert run_taga("check", MODEL91, bad).code == 2


def test_missing_file(run_taga):
    r = run_taga("run", "params/models/nonexistent.yaml")
    assert r.code == 2
    assert "params/models/nonexistent.yaml: cannot read" in r.stderr
    assert not r.out.exists()


def test_bad_set(run_taga):
    r = run_taga("run", MODEL91, "--set", "numerics.dt=-1")
    assert r.code == 2 and "--set numerics.dt=-1: numerics.dt: -1 is out of range (allowed: > 0)" in r.stderr
    r = run_taga("run", MODEL91, "--set", "neurons.tau.99=1")
    assert r.code == 2 and "index 99 is past the end of a list of 12" in r.stderr
    r = run_taga("run", MODEL91, "--duration", "abc")
    assert r.code == 2 and "run.duration" in r.stderr
    assert not r.out.exists()
