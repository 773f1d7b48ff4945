"""The cheaper gait evaluation of a calibration's candidate (`make calibrate` evaluations
per second): `taga run --trace-columns`, and gaitobjective's temporary runs with only the card's
columns and libyaml's parser, which must give the objective of the whole trace to the bit."""
from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest
import yaml
from helpers import MODEL95, ROOT, SANITIZED

from pipeline.taga.analysis import bands, card as gaitcard
from pipeline.taga.calibration import gaitobjective
from pipeline.taga.client import yamltext

MODEL_H4 = ROOT / "params" / "archive" / "models" / "taga1995-human-4-base.yaml"


def rows(path: Path) -> list[list[str]]:
    with path.open(newline="") as f:
        return list(csv.reader(f))


def test_trace_columns_are_the_full_traces_text(run_taga):
    full = run_taga("run", str(MODEL95), "--duration", "1.5", "--trace-every", "0.001", "--no-sync", "--quiet", out="full")
    assert full.code == 0, full.stderr
    want = ["th_r_knee", "t", "F_l_toe_y", "state", "hat_th"]
    sub = run_taga("run", str(MODEL95), "--duration", "1.5", "--trace-every", "0.001", "--no-sync", "--quiet",
                   "--trace-columns", ",".join(want), out="sub")
    assert sub.code == 0, sub.stderr
    a, b = rows(full.out / "trace.csv"), rows(sub.out / "trace.csv")
    header = a[0]
    kept = sorted(want, key=header.index)  # the full header's order, whatever the list's
    assert b[0] == kept
    idx = [header.index(c) for c in kept]
    assert len(b) == len(a) > 1000
    assert all(rb == [ra[i] for i in idx] for ra, rb in zip(a[1:], b[1:]))  # the same text, value by value
    assert (full.out / "events.csv").read_text() == (sub.out / "events.csv").read_text()
    s1, s2 = full.summary, sub.summary
    for k in ("outcome", "distance", "mean_speed", "params_hash", "simulated_time"):
        assert s1.get(k) == s2.get(k), k


def test_trace_columns_naming_every_column_is_the_default_trace(run_taga):
    full = run_taga("run", str(MODEL_H4), "--duration", "1", "--trace-every", "0.0005", "--no-sync", "--quiet", out="full")
    assert full.code == 0, full.stderr
    header = (full.out / "trace.csv").open().readline().strip()
    same = run_taga("run", str(MODEL_H4), "--duration", "1", "--trace-every", "0.0005", "--no-sync", "--quiet",
                    "--trace-columns", header, out="same")
    assert same.code == 0, same.stderr
    assert (same.out / "trace.csv").read_bytes() == (full.out / "trace.csv").read_bytes()


def test_trace_columns_bad_input(run_taga, tmp_path):
    r = run_taga("run", str(MODEL95), "--duration", "0.1", "--quiet", "--trace-columns", "t,no_such_column")
    assert r.code == 2
    assert "no_such_column" in r.stderr
    assert not r.out.exists()
    for extra in (["--no-trace"], ["--save-state", str(tmp_path / "s.state")]):
        r = run_taga("run", str(MODEL95), "--duration", "0.1", "--quiet", "--trace-columns", "t", *extra)
        assert r.code == 2 and "--trace-columns" in r.stderr, r.stderr
    r = run_taga("check", str(MODEL95), "--trace-columns", "t")
    assert r.code == 2 and "option of run" in r.stderr


def test_libyaml_reads_the_resolved_parameters_as_pyyaml(run_taga):
    r = run_taga("run", str(MODEL_H4), "--duration", "0.05", "--no-trace", "--quiet")
    assert r.code == 0, r.stderr
    text = (r.out / "params.resolved.yaml").read_text()
    assert yamltext.load(text) == yaml.safe_load(text)
    assert yamltext.LOADER is getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def test_the_cards_columns(run_taga):
    r = run_taga("run", str(MODEL_H4), "--duration", "0.05", "--trace-every", "0.001", "--quiet")
    assert r.code == 0, r.stderr
    run = gaitcard.load_run(r.out)
    cols = gaitobjective.model_columns((str(MODEL_H4),), str(gaitobjective.taga_bin()))
    assert list(cols) == gaitcard.required_columns(run) == gaitcard.columns_needed(run.params)
    assert set(cols) < set(run.trace.columns) and len(cols) < len(run.trace.columns) / 2


def evaluate(keep: Path | None) -> tuple[float, dict]:
    checks = bands.load_checks()
    f, t, card = gaitobjective.evaluate([MODEL_H4], {}, 10.0, checks, keep=keep,
                                        weights={**gaitobjective.WEIGHTS, "track": 2.0})
    return f, t


@pytest.mark.slow  # two 10 s walks with a 1 ms trace: 4 s; left out of `make test-fast`
@pytest.mark.skipif(SANITIZED, reason="two 10 s walks with a 1 ms trace; covered by the plain build")
def test_a_temporary_candidate_scores_as_its_whole_trace(tmp_path, monkeypatch):
    """The candidate's run with only the card's columns (and libyaml) gives the objective and
    every term of the run with the whole trace (a kept run), to the bit; and when the columns
    named are too few for the run's own parameters, the whole trace is written again."""
    f_full, t_full = evaluate(tmp_path / "kept")
    header = (tmp_path / "kept" / "trace.csv").open().readline().strip().split(",")
    assert len(header) > 150  # the kept run has the whole trace
    assert t_full.get("checks", 0) > 0 and "per_check" in t_full  # a walk with a card, not a fall
    f_sub, t_sub = evaluate(None)
    assert f_sub == f_full
    assert json.dumps(t_sub, sort_keys=True) == json.dumps(t_full, sort_keys=True)
    calls = []
    real = gaitobjective.run_candidate

    def spy(*a, **k):
        calls.append(k.get("columns"))
        return real(*a, **k)

    monkeypatch.setattr(gaitobjective, "model_columns", lambda files, binary: ("t", "cog_x"))
    monkeypatch.setattr(gaitobjective, "run_candidate", spy)
    f_few, t_few = evaluate(None)
    assert calls == [("t", "cog_x"), None]  # the columns first, then the whole trace
    assert f_few == f_full and json.dumps(t_few, sort_keys=True) == json.dumps(t_full, sort_keys=True)
