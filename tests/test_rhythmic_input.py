"""The rhythmic input to the neural oscillators (Taga 1995 Part II; neurons.rhythmic_input,
params/inputs/rhythmic-input.yaml, c/README.md "The rhythmic input"): off it is the run without
it, bit for bit; on it changes the run; its values are checked as every value is; a scheduled
change switches it on; a run going on from a state may switch it on there."""
from __future__ import annotations

import csv
import json

import pytest
from helpers import ROOT, taga_runner

MODEL = ROOT / "params/models/taga1995-thesis-uncalibrated.yaml"
LAYER = ROOT / "params/inputs/rhythmic-input.yaml"
AMP = "neurons.rhythmic_input.amplitude"
PERIOD = "neurons.rhythmic_input.period"
TIMING = {"wall_time", "real_time_factor", "step_cost_us", "files", "params_hash", "state_loaded", "state_saved",
          "sets"}


def physics(summary: dict) -> dict:
    return {k: v for k, v in summary.items() if k not in TIMING}


def trace_rows(run) -> list[list[str]]:
    with (run.out / "trace.csv").open() as f:
        return list(csv.reader(f))


def test_the_layer_checks_with_its_sources(run_taga):
    r = run_taga("check", MODEL, LAYER, "--sources")
    assert r.code == 0, r.stderr


def test_the_models_have_no_rhythmic_input_and_keep_their_hash(run_taga):
    """An optional block, absent from every model: their resolved parameters, and so their
    hashes and the pipeline's cached runs, are those from before it existed."""
    for m in sorted((ROOT / "params/models").glob("*.yaml")):
        r = run_taga("resolve", m)
        assert r.code == 0, r.stderr
        assert "rhythmic_input" not in r.stdout, m.name


def test_amplitude_zero_is_the_run_without_it(run_taga):
    a = run_taga("run", MODEL, "--duration", "2", "--trace-every", "0.01", out="plain")
    b = run_taga("run", MODEL, LAYER, "--duration", "2", "--trace-every", "0.01", out="off")
    assert a.code == 0 and b.code == 0, (a.stderr, b.stderr)
    assert (a.out / "trace.csv").read_bytes() == (b.out / "trace.csv").read_bytes()
    assert (a.out / "events.csv").read_bytes() == (b.out / "events.csv").read_bytes()
    assert physics(a.summary) == physics(b.summary)
    assert a.summary["params_hash"] != b.summary["params_hash"]  # the block is in the run's parameters


def test_a_drive_changes_the_run(run_taga):
    a = run_taga("run", MODEL, LAYER, "--duration", "2", "--trace-every", "0.01", out="off")
    b = run_taga("run", MODEL, LAYER, "--duration", "2", "--trace-every", "0.01", "--set", f"{AMP}=0.5",
                 "--set", f"{PERIOD}=0.6", out="on")
    assert a.code == 0 and b.code == 0, (a.stderr, b.stderr)
    ra, rb = trace_rows(a), trace_rows(b)
    assert ra[0] == rb[0]
    assert ra[1] == rb[1]  # t = 0: nothing has acted yet
    assert ra[-1] != rb[-1]
    # only the driven neurons feel it first: at the first row after the start, the hips' outputs
    # differ and the knees' do not yet (they are coupled through the body and Q, a step later)
    head = ra[0]
    i = next(k for k in range(1, len(ra)) if ra[k] != rb[k])
    changed = {head[j] for j in range(len(head)) if ra[i][j] != rb[i][j]}
    assert {"y_rhip_f", "y_rhip_e", "y_lhip_f", "y_lhip_e"} & changed, changed


def test_a_weight_of_zero_everywhere_is_no_drive(run_taga):
    a = run_taga("run", MODEL, "--duration", "1", "--trace-every", "0.01", out="plain")
    b = run_taga("run", MODEL, LAYER, "--duration", "1", "--trace-every", "0.01", "--set", f"{AMP}=0.5",
                 "--set", "neurons.rhythmic_input.weights=0", out="w0")
    assert a.code == 0 and b.code == 0, (a.stderr, b.stderr)
    assert (a.out / "trace.csv").read_bytes() == (b.out / "trace.csv").read_bytes()


@pytest.mark.parametrize("key,value,allowed", [
    ("amplitude", "-0.5", "0 to 1000"),
    ("period", "0.0", "0.01 to 1000 s"),
    ("period", "2000.0", "0.01 to 1000 s"),
    ("phase", "7.0", "-6.28319 to 6.28319 rad"),
])
def test_a_bad_value_is_refused_with_file_line_key_and_range(run_taga, tmp_path, key, value, allowed):
    text = LAYER.read_text()
    lines = text.splitlines()
    n = next(i for i, line in enumerate(lines) if line.startswith(f"    {key}:"))
    lines[n] = f"    {key}: {value}"
    bad = tmp_path / "bad.yaml"
    bad.write_text("\n".join(lines) + "\n")
    r = run_taga("check", MODEL, bad)
    assert r.code == 2
    assert f"{bad}:{n + 1}: neurons.rhythmic_input.{key}: {value} is out of range (allowed: {allowed})" in r.stderr, \
        r.stderr


def test_a_bad_weight_and_a_wrong_length_are_refused(run_taga, tmp_path):
    lines = LAYER.read_text().splitlines()
    n = next(i for i, line in enumerate(lines) if line.startswith("    weights:"))
    bad = tmp_path / "bad.yaml"
    lines[n] = "    weights: [0.0, 0.0, 1.5, -1.0, -1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]"
    bad.write_text("\n".join(lines) + "\n")
    r = run_taga("check", MODEL, bad)
    assert r.code == 2
    assert f"{bad}:{n + 1}: neurons.rhythmic_input.weights.2: 1.5 is out of range (allowed: -1 to 1" in r.stderr
    lines[n] = "    weights: [1.0, -1.0]"
    bad.write_text("\n".join(lines) + "\n")
    r = run_taga("check", MODEL, bad)
    assert r.code == 2
    assert "neurons.rhythmic_input.weights: expected a list of 14 numbers (one per neuron), found 2" in r.stderr
    r = run_taga("check", MODEL, LAYER, "--set", "neurons.rhythmic_input.speed=1")
    assert r.code == 2 and "unknown key (allowed here: amplitude period phase weights)" in r.stderr


def schedule_on(at: float, value: float, ramp: float = 0.0) -> str:
    return ("schedule=[{name: drive, source: 'choice', at: {time: %r}, action: set, path: %s, value: %r, ramp: %r}]"
            % (at, AMP, value, ramp))


def test_a_schedule_switches_it_on(run_taga):
    a = run_taga("run", MODEL, LAYER, "--duration", "2", "--trace-every", "0.01", out="off")
    b = run_taga("run", MODEL, LAYER, "--duration", "2", "--trace-every", "0.01", "--set", f"{PERIOD}=0.6",
                 "--set", schedule_on(1.0, 0.5), out="sched")
    assert a.code == 0 and b.code == 0, (a.stderr, b.stderr)
    ch = b.summary["changes"]
    assert [c["name"] for c in ch] == ["drive"] and ch[0]["fired"] == pytest.approx(1.0, abs=1e-3)
    ra, rb = trace_rows(a), trace_rows(b)
    t = [float(r[0]) for r in ra[1:]]
    head = rb[0]
    col = head.index("sched_drive")
    drop = [j for j in range(len(head)) if j != col]  # b's own column of the change
    before = [k + 1 for k, x in enumerate(t) if x <= 1.0 - 1e-9]
    after = [k + 1 for k, x in enumerate(t) if x >= 1.2]
    assert all(ra[k] == [rb[k][j] for j in drop] for k in before)
    assert any(ra[k] != [rb[k][j] for j in drop] for k in after)
    assert float(rb[before[-1]][col]) == 0 and float(rb[after[0]][col]) == 0.5


def test_a_scheduled_value_out_of_range_is_refused(run_taga):
    r = run_taga("run", MODEL, LAYER, "--duration", "1", "--no-trace", "--set", schedule_on(0.5, 2000.0))
    assert r.code == 2
    assert "neurons.rhythmic_input.amplitude" in r.stderr and "out of range (allowed: 0 to 1000)" in r.stderr


def test_without_the_block_there_is_nothing_to_schedule(run_taga):
    r = run_taga("run", MODEL, "--duration", "1", "--no-trace", "--set", schedule_on(0.5, 0.5))
    assert r.code == 2 and "neurons.rhythmic_input.amplitude" in r.stderr


@pytest.fixture(scope="module")
def state(taga, tmp_path_factory):
    """The report's walker without the block, saved at 2 s."""
    where = tmp_path_factory.mktemp("rin-state")
    st = where / "walk.state"
    r = taga_runner(taga, where)("run", MODEL, "--duration", "2", "--no-trace", "--save-state", st, out="saved")
    assert r.code == 0, r.stderr
    return st


def test_a_run_going_on_from_a_state_switches_it_on(run_taga, state):
    plain = run_taga("run", MODEL, "--load-state", state, "--duration", "3", "--no-trace", out="plain")
    off = run_taga("run", MODEL, LAYER, "--load-state", state, "--duration", "3", "--no-trace", out="off")
    on = run_taga("run", MODEL, LAYER, "--load-state", state, "--duration", "3", "--no-trace",
                  "--set", f"{AMP}=0.5", "--set", f"{PERIOD}=0.6", out="on")
    for r in (plain, off, on):
        assert r.code == 0, r.stderr
    assert plain.summary["state_loaded"]["changed"] == []
    assert "neurons.rhythmic_input" in off.summary["state_loaded"]["changed"]
    assert {"neurons.rhythmic_input", AMP, PERIOD} <= set(on.summary["state_loaded"]["changed"])
    assert (plain.out / "events.csv").read_bytes() == (off.out / "events.csv").read_bytes()
    assert physics(plain.summary) == physics(off.summary)
    assert physics(on.summary) != physics(off.summary)


@pytest.mark.parametrize("integrator", ["euler", "cvode"])
def test_a_driven_run_split_by_a_state_is_the_run_never_split(run_taga, tmp_path, integrator):
    args = [MODEL, LAYER, "--duration", "2", "--no-trace", "--set", f"{AMP}=0.5", "--set", f"{PERIOD}=0.6",
            "--set", f"numerics.cpg_integrator={integrator}"]
    mid = tmp_path / "mid.state"
    whole = run_taga("run", *args, out="whole")
    first = run_taga("run", *args, "--save-state", mid, "--save-state-at", "1.1", out="first")
    rest = run_taga("run", *args, "--load-state", mid, out="rest")
    for r in (whole, first, rest):
        assert r.code == 0, r.stderr
    assert rest.summary["state_loaded"]["changed"] == []
    assert physics(rest.summary) == physics(whole.summary)
    assert (rest.out / "events.csv").read_bytes() == (whole.out / "events.csv").read_bytes()


def test_resolve_gives_the_block_as_numbers(run_taga):
    """`resolve --numbers` (what the tests compare with PyYAML's reading) holds the block."""
    r = run_taga("resolve", MODEL, LAYER, "--numbers")
    assert r.code == 0, r.stderr
    nums = json.loads(r.stdout)
    assert nums[AMP] == 0.0 and nums[PERIOD] == 1.11 and len([k for k in nums if ".weights." in k]) == 14
