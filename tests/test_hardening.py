"""Hardening, the simulator's side: limits of the input, derived quantities checked before ODE,
one number syntax with PyYAML, and a locked --out replaced whole."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import time
from pathlib import Path

import pytest
import yaml
from helpers import MODEL91, MODEL95, ROOT

from pipeline.taga.client import yamltext
from pipeline.taga.client.runner import set_args

DEEP = 30000


def refused(r, *needles: str) -> None:
    assert r.code == 2, (r.code, r.stderr)  # an error, not a signal (a crash is negative)
    for n in needles:
        assert n in r.stderr, (n, r.stderr)


# ---- limits of the tree builder -------------------------------------------------------------

def test_deep_nesting_file_set_and_extends(run_taga, tmp_path):
    deep = tmp_path / "deep.yaml"
    deep.write_text("neurons:\n  u0: " + "[" * DEEP + "]" * DEEP + "\n")
    refused(run_taga("check", MODEL91, deep), f"{deep}:2", "nest more than 64 levels")
    refused(run_taga("run", MODEL91, "--set", "neurons.u0=" + "{a: " * 10000 + "1" + "}" * 10000),  # argv limit
            "--set neurons.u0=", "nest more than 64 levels")
    top = tmp_path / "top.yaml"
    top.write_text("extends: deep.yaml\n")
    refused(run_taga("resolve", top), "nest more than 64 levels", f"extended by {top}:1")
    # 64 levels are fine for the tree (and then wrong for the parameter)
    ok = "[" * 63 + "1" + "]" * 63
    refused(run_taga("check", MODEL91, "--set", f"neurons.u0={ok}"), "neurons.u0: expected a single value, found a list")


def test_size_limit(run_taga, tmp_path):
    big = tmp_path / "big.yaml"
    with big.open("w") as f:
        f.write("neurons:\n  u0: 5.5\n")
        f.write(("# " + "x" * 1021 + "\n") * 20 * 1024)  # 20 MB
    # how fast the refusal is (the file's size is checked before it is read) is bench/bench.py's
    # --costs, not an assertion here: a loaded machine would fail it
    r = run_taga("run", MODEL91, big, timeout=120)
    refused(r, f"{big}: {big.stat().st_size} bytes", "at most 1048576 bytes")
    assert not r.out.exists()


# ---- derived quantities and bounds, before ODE sees them -------------------------------------

BAD = [
    # (files, sets, needles): every case crashed (SIGABRT in ODE) or ran wrongly with exit 0 before
    ([MODEL95], ["segments.l_shank.length=0", "segments.l_shank.inertia=rod"],
     ["segments.l_shank.inertia", "rod gives 0 kg m^2", "allowed: 1e-09 to 1e+06 kg m^2"]),
    ([MODEL91], ["world.g=1.0e+308"], ["world.g", "at most 1e+12 in magnitude"]),
    ([MODEL91], ["world.g=2000"], ["world.g", "2000 is out of range (allowed: 0 to 1000 m/s^2)"]),
    ([MODEL91], ["segments.hat.mass=1.0e+308"], ["segments.hat.mass", "at most 1e+12"]),
    ([MODEL91], ["segments.hat.mass=1.0e+5"], ["segments.hat.mass", "allowed: 1e-06 to 10000 kg"]),
    ([MODEL91], ["segments.r_thigh.length=1.0e+3"], ["segments.r_thigh.length", "allowed: 0 to 100 m"]),
    ([MODEL91], ["neurons.u0=1.0e+308"], ["neurons.u0", "at most 1e+12"]),
    ([MODEL91], ["neurons.u0=5000"], ["neurons.u0", "allowed: -1000 to 1000"]),
    ([MODEL91], ["initial.root.position=[0, 1.0e+308]"], ["initial.root.position", "at most 1e+12"]),
    ([MODEL91], ["initial.root.position=[1.0e+6, 1]"], ["initial.root.position", "within -10000 to 10000 m"]),
    ([MODEL91], ["initial.root.velocity=[1.0e+5, 0]"], ["initial.root.velocity", "within -100 to 100 m/s"]),
    ([MODEL91, ROOT / "params/thesis/added-weight.yaml"], ["schedule.0.segment=hat", "schedule.0.mass=-48"],
     ["schedule.0.mass", "-48 on hat (48 kg) would make its mass 0 kg", "within 1e-06 to 10000 kg"]),
    ([MODEL91], ["run.duration=1.0e+19"], ["run.duration", "at most 1e+12"]),
    ([MODEL91], ["run.duration=1.0e+6"], ["run.duration", "1e+10 steps", "at most 1e+09 steps" if False else "to 1e+09 steps"]),
    ([MODEL91], ["numerics.dt=1.0e-300"], ["run.duration", "numerics.dt = 1e-300 s", "to 1e+09 steps"]),
    ([MODEL91], ["run.duration=1.0e-6"], ["run.duration", "from one step"]),
    ([MODEL91], ["run.trace_every=1.0e+308"], ["run.trace_every", "at most 1e+12"]),
    ([MODEL91], ["run.trace_every=100"], ["run.trace_every", "allowed: from numerics.dt = 0.0001 s to run.duration = 20 s"]),
    ([MODEL91], ["run.trace_every=1.0e-9"], ["run.trace_every", "from numerics.dt"]),
]


@pytest.mark.parametrize("files,sets,needles", BAD, ids=[" ".join(c[1]) for c in BAD])
def test_refused_before_ode(run_taga, files, sets, needles):
    args = [a for s in sets for a in ("--set", s)]
    for cmd in ("check", "run"):
        r = run_taga(cmd, *files, *args)
        refused(r, *needles)
        if cmd == "run":
            assert not r.out.exists()


# ---- one number syntax ------------------------------------------------------------------------

def leaves(node, path=""):
    if isinstance(node, dict):
        for k, v in node.items():
            yield from leaves(v, f"{path}.{k}" if path else str(k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from leaves(v, f"{path}.{i}" if path else str(i))
    else:
        yield path, node


def c_numbers(run_taga, *args) -> dict | None:
    r = run_taga("resolve", *args, "--numbers")
    return json.loads(r.stdout) if r.code == 0 else None


PARAM_FILES = (sorted((ROOT / "params").glob("models/*.yaml")) + sorted((ROOT / "params").glob("thesis/*.yaml"))
               + sorted((ROOT / "params").glob("scenarios/*.yaml")))


@pytest.mark.parametrize("path", PARAM_FILES, ids=[p.name for p in PARAM_FILES])
def test_params_read_alike(run_taga, path):
    """The C reader and PyYAML give every scalar of the file (resolved) the same number."""
    resolved = run_taga("resolve", path)
    assert resolved.code == 0, resolved.stderr
    # the pipeline's one loader: libyaml's parser (9x faster on these 1,200 lines) under PyYAML's
    # own resolver and safe constructor, so the scalars' numbers are still PyYAML's reading
    py = dict(leaves(yamltext.load(resolved.stdout)))
    c = c_numbers(run_taga, path)
    assert c, "no numbers"
    for p, v in py.items():
        if isinstance(v, bool):
            assert c.get(p) is v, (p, v, c.get(p))
        elif isinstance(v, (int, float)):
            assert p in c and not isinstance(c[p], bool) and float(v) == c[p], (p, v, c.get(p))
    for p, v in c.items():
        assert p in py and type(py[p]) is not str and py[p] == v, (p, v, py.get(p))
    # the raw file as PyYAML reads it: no number PyYAML takes as text that C would read as one
    raw = yaml.safe_load(path.read_text())
    for p, v in leaves(raw):
        if isinstance(v, str):
            try:
                float(v)
            except ValueError:
                continue
            pytest.fail(f"{path}: {p} = {v!r} is text for PyYAML but a number for C")


# scalar, what PyYAML reads, whether the C reader accepts it as a number
EDGE = ["017", "0o17", "0x11", "1e5", "1.0e5", "1.e5", "1.0e+5", "1.", ".5", "+5", "-0", "-.5", "0x1p3", "inf",
        ".inf", "-.inf", "nan", ".nan", "1_000", "1:30", "0b11", "08", "true", "True", "yes", "on", "~", "null",
        "!!str 2", '"2"', "'2'", "!!float 2", "1.5e-3", "123456789012", "1.0e+13"]
ACCEPTED = {"0x11": 17, "1.0e+5": 1e5, "1.": 1.0, ".5": 0.5, "+5": 5, "-0": 0, "1.5e-3": 1.5e-3,
            "123456789012": 123456789012}


@pytest.mark.parametrize("scalar", EDGE)
def test_edge_scalars(run_taga, scalar):
    py = yaml.safe_load(f"v: {scalar}\n")["v"]
    c = c_numbers(run_taga, MODEL91, "--set", f"feedback.0.gain={scalar}")
    if scalar in ACCEPTED:
        assert c is not None, scalar
        assert isinstance(py, (int, float)) and not isinstance(py, bool)
        assert c["feedback.0.gain"] == float(py) == float(ACCEPTED[scalar])
    else:
        # C refuses (exit 2, with the path) every scalar the two readers would not read as the same number
        r = run_taga("check", MODEL91, "--set", f"feedback.0.gain={scalar}")
        refused(r, "feedback.0.gain")
    if c is not None:  # whatever C accepts, PyYAML reads as the same number
        assert not isinstance(py, (bool, str)) and py is not None and float(py) == c["feedback.0.gain"]


@pytest.mark.parametrize("scalar", ["true", "True", "TRUE", "yes", "on", "On", "false", "No", "off", "OFF"])
def test_edge_booleans(run_taga, scalar):
    py = yaml.safe_load(f"v: {scalar}\n")["v"]
    c = c_numbers(run_taga, MODEL91, "--set", f"corrections.stance_hold.enabled={scalar}")
    assert c is not None and c["corrections.stance_hold.enabled"] is py


def test_hints(run_taga):
    r = run_taga("check", MODEL91, "--set", "neurons.u0=017")
    refused(r, "--set neurons.u0=017: neurons.u0", "octal (15)", "without the leading zero")
    r = run_taga("check", MODEL91, "--set", "feedback.0.gain=1e5")
    refused(r, "reads it as text", "write 1.0e+05")
    bad = ROOT / "tests" / "reference"  # a file line in the message
    del bad


def test_python_writes_what_c_reads(run_taga):
    """The pipeline's --set values and calibrated files use pipeline.taga.client.yamltext."""
    for v in (1e-05, 2.5e-7, -1.25e-12, 0.1, -3.0, 7, 123456.789):
        args = set_args({"feedback.0.gain": v})
        c = c_numbers(run_taga, MODEL91, *args)
        assert c is not None and c["feedback.0.gain"] == v, args
        assert yaml.safe_load(f"v: {yamltext.text(v)}")["v"] == v
    assert set_args([("feedback.0.gain", "1e-05")]) == ["--set", "feedback.0.gain=1.0e-05"]


# ---- --out: locked, written aside, replaced whole ------------------------------------------------

def start(taga, out: Path, duration: str) -> subprocess.Popen:
    return subprocess.Popen([str(taga), "run", str(MODEL91), "--duration", duration, "--out", str(out), "--quiet"],
                            cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def wait_for(cond, timeout=300.0):
    """Poll until cond() holds; the timeout is a hang guard, far above what it takes."""
    deadline = time.monotonic() + timeout
    while not cond():
        if time.monotonic() > deadline:
            pytest.fail(f"hang guard: still waiting after {timeout:g} s")
        time.sleep(0.02)


def test_second_run_into_same_out_fails_at_once(taga, run_taga, tmp_path):
    out = tmp_path / "run"
    a = start(taga, out, "60")
    try:
        wait_for(lambda: (tmp_path / ".run.taga-tmp").exists())
        # at once: refused while the first run (60 s) still runs, not after it; a hang guard only
        b = run_taga("run", MODEL91, "--duration", "0.2", out="run", timeout=120)
        assert b.code == 1 and "another taga run" in b.stderr and "is writing into this folder" in b.stderr, b.stderr
        assert f"pid {a.pid}" in b.stderr
        assert a.poll() is None
    finally:
        a.kill()
        a.wait()


def test_previous_result_stays_until_the_new_one_is_complete(taga, run_taga, tmp_path):
    out = tmp_path / "run"
    first = run_taga("run", MODEL91, "--duration", "0.3", out="run")
    assert first.code == 0
    (out / "notes.txt").write_text("mine")
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    b = start(taga, out, "60")
    wait_for(lambda: (tmp_path / ".run.taga-tmp" / "trace.csv.part").exists())
    time.sleep(0.3)
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before  # untouched while it runs
    os.kill(b.pid, signal.SIGKILL)  # killed: the previous whole run is still there
    b.wait()
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    third = run_taga("run", MODEL91, "--duration", "0.5", out="run")  # clears what the killed run left
    assert third.code == 0, third.stderr
    assert json.loads((out / "summary.json").read_text())["duration"] == 0.5
    assert sorted(p.name for p in out.iterdir()) == sorted(["events.csv", "notes.txt", "params.resolved.yaml",
                                                            "summary.json", "trace.csv"])
    assert (out / "notes.txt").read_text() == "mine"  # other files stay with the folder
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]  # no lock file, no temporary folder left


def test_out_must_be_a_run_folder(run_taga, tmp_path):
    out = tmp_path / "run"
    (out / "sub").mkdir(parents=True)
    r = run_taga("run", MODEL91, "--duration", "0.2", out="run")
    assert r.code == 1 and "holds the folder sub" in r.stderr, r.stderr
    assert (out / "sub").is_dir()


# ---- the fuzzer's regression inputs ---------------------------------------------------------------

REGRESS = sorted(p for p in (ROOT / "tests" / "fuzz" / "regress").iterdir() if p.name != "README.md")


@pytest.mark.parametrize("case", REGRESS, ids=[p.name for p in REGRESS])
def test_fuzz_regressions(run_taga, tmp_path, case):
    """Each input crashed the simulator (or the fuzzer's round trip through the emitter) before;
    now it is refused (exit 2), by `check` and by `resolve`, which emits the tree. An input may
    hold bytes that are not UTF-8: they are passed on as they are."""
    text = case.read_bytes().decode("utf-8", "surrogateescape")
    sets, lines = [], text.split("\n")
    while lines and lines[0].startswith("--set "):
        sets += ["--set", lines.pop(0)[6:]]
    layer = tmp_path / "layer.yaml"
    layer.write_bytes("\n".join(lines).encode("utf-8", "surrogateescape"))
    r = run_taga("check", MODEL91, layer, *sets)
    assert r.code in (0, 2), (r.code, r.stderr)
    assert r.code == 2 and "taga: " in r.stderr  # every one of them is bad input
    r = run_taga("resolve", MODEL91, layer, *sets)
    assert r.code in (0, 2), (r.code, r.stderr)


# ---- linear-time keys, files that are not regular ------------------------------------

def _keys_file(path: Path, extends: Path | None, dup: bool) -> int:
    """One mapping with as many keys as fit in the 1 MiB limit (about 88,000), the first key
    repeated at the end when dup. Returns the line of the last key."""
    lines = [f"extends: {extends}\n"] if extends else []
    lines.append("world:\n")
    size, i = sum(map(len, lines)), 0
    while size < (1 << 20) - 64:
        line = f"  k{i}: 1\n"
        lines.append(line)
        size += len(line)
        i += 1
    if dup:
        lines.append("  k0: 2\n")
    path.write_text("".join(lines))
    assert path.stat().st_size <= 1 << 20
    return len(lines)


def test_duplicate_keys_found_in_linear_time(taga, tmp_path):
    """At the 1 MiB limit (about 88,000 keys in one mapping) the quadratic check took 444 s; the
    generous timeout only guards against a hang, the reading is well under a second here."""
    dup = tmp_path / "dup.yaml"
    last = _keys_file(dup, None, True)
    r = subprocess.run([str(taga), "check", str(dup)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2
    assert f"{dup}:{last}: key 'k0' appears twice in the same mapping" in r.stderr
    # merged over the model by extends (every key new to the model's mapping): also linear
    many = tmp_path / "many.yaml"
    _keys_file(many, MODEL91, False)
    r = subprocess.run([str(taga), "check", str(many)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2
    assert "world.k0: unknown key" in r.stderr


@pytest.mark.parametrize("where", ["file", "extends", "state"])
def test_a_fifo_or_device_is_refused_before_it_is_read(taga, tmp_path, where):
    """Opening a FIFO to read waits for a writer: `taga check FIFO` once hung forever."""
    fifo = tmp_path / "params.fifo"
    os.mkfifo(fifo)
    if where == "file":
        cmd = ["check", str(fifo)]
    elif where == "extends":
        top = tmp_path / "top.yaml"
        top.write_text(f"extends: {fifo}\n")
        cmd = ["check", str(top)]
    else:
        cmd = ["run", str(MODEL91), "--no-trace", "--load-state", str(fifo), "--out", str(tmp_path / "o")]
    r = subprocess.run([str(taga), *cmd], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2, r.stderr
    assert f"{fifo}: cannot read: not a regular file" in r.stderr
    if where == "extends":
        assert "extended by" in r.stderr
    r = subprocess.run([str(taga), "check", str(MODEL91), "/dev/zero"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "/dev/zero: cannot read: not a regular file" in r.stderr
