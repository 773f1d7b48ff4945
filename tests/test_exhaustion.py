"""Resource exhaustion and ODE's failures. Inputs that once took time or memory out of
all proportion to their size (a `set:` block of many keys, a re-sealed state that declares a
huge unpacked size, `--hash-each` on an endless line) are refused or read in time linear in
them; tags other than !!str are refused; an ODE failure inside a step is a result (exit 0,
exploded), never an exit 1 from ODE's own clean-up."""
from __future__ import annotations

import hashlib
import json
import struct
import subprocess

from helpers import MODEL91

KEYS = 75000  # about a 1 MiB file of `kL_N: 1` lines


def _set_file(path, layer: int, n: int = KEYS) -> None:
    lines = ["set:\n"] + [f"  k{layer}_{i}: 1\n" for i in range(n)]
    path.write_text("".join(lines))
    assert path.stat().st_size <= 1 << 20


def test_set_block_of_many_new_keys_is_linear(taga, tmp_path):
    """Each key of a `set:` block is a new key of the root mapping: yt_set_path searched it key
    by key (88k keys: 27 s). Four such layers make 300k keys, 16 times that if it were still
    quadratic (minutes); with the mapping's key index they take about a second. The timeout is a
    hang guard that the quadratic search would pass only at 1 layer."""
    files = []
    for layer in range(4):
        f = tmp_path / f"set{layer}.yaml"
        _set_file(f, layer)
        files.append(str(f))
    r = subprocess.run([str(taga), "check", str(MODEL91), *files], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2, r.stderr
    assert "k0_0: unknown key" in r.stderr


def test_only_str_tag(taga, tmp_path):
    """README: the only YAML tag allowed is !!str. A !!map (or !!seq) was let through."""
    for text, tag in [("world: !!map\n  g: 9.81\n", "map"), ("neurons:\n  tau: !!seq [1, 2]\n", "seq")]:
        f = tmp_path / f"{tag}.yaml"
        f.write_text(text)
        r = subprocess.run([str(taga), "check", str(MODEL91), str(f)], capture_output=True, text=True, timeout=60)
        assert r.returncode == 2, r.stderr
        line = 1 if tag == "map" else 2
        assert f"{f}:{line}: YAML tag 'tag:yaml.org,2002:{tag}' is not supported" in r.stderr
    f = tmp_path / "str.yaml"
    f.write_text("model:\n  name: !!str t91\n")
    r = subprocess.run([str(taga), "check", str(MODEL91), str(f)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr


def test_ode_failure_inside_a_step_is_a_result(taga, tmp_path):
    """Time constants scaled by 1e-300 (0 is refused: tau > 0) make the neurons infinite within the
    step, so the torques are NaN inside dWorldStep and ODE fails its quaternion check there (dxNormalize4). The guard
    leaves the step by longjmp; ODE's default threading then still held the step's job and
    dCloseODE failed an assertion on it: exit 1 after the results were written, an explosion
    recorded as an infrastructure failure. Now: exit 0, outcome exploded, ODE's message."""
    out = tmp_path / "o"
    r = subprocess.run([str(taga), "run", str(MODEL91), "--duration", "0.3", "--no-trace", "--quiet", "--out", str(out),
                        "--set", "schedule=[{action: scale, group: time_constants, factor: 1.0e-300, at: {time: 0.01}}]"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert "ODE failed at t = 0.0100 s" in r.stderr and "internal error" not in r.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["outcome"] == "exploded"
    assert s["explosion"]["reason"].startswith("ODE: ") and "dxNormalize4" in s["explosion"]["reason"]
    assert "exploded,ODE: " in (out / "events.csv").read_text()


def _sealed(body: bytes) -> bytes:
    """A state file's framing around body (the packed records): the magic line and the SHA-256."""
    d = b"taga-state 2\n" + body
    return d + hashlib.sha256(d).digest()


def test_resealed_state_declaring_a_huge_size_is_refused_at_once(taga, tmp_path):
    """61 bytes that declare 1 GiB of zeros, re-sealed with a valid SHA-256: the unpacker
    allocated and cleared 1 GiB (7 s) before it refused. A state of this run unpacks to at most
    its fixed part and a bounded multiple of the file's length: refused before any allocation."""
    f = tmp_path / "huge.state"
    f.write_bytes(_sealed(struct.pack("<Q", 1 << 30) + struct.pack("<II", 1 << 30, 0)))
    assert f.stat().st_size == 61
    out = tmp_path / "o"
    r = subprocess.run([str(taga), "run", str(MODEL91), "--duration", "0.2", "--no-trace", "--out", str(out),
                        "--load-state", str(f)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2, r.stderr
    assert f"--load-state {f}: damaged or altered (it declares 1073741824 unpacked bytes" in r.stderr
    assert "from a file of 61 bytes" in r.stderr
    assert not out.exists()


def test_hash_each_reads_bounded_lines(taga, tmp_path):
    """`--hash-each /dev/zero` grew to 2.1 GB in 5 s (getline on a line that never ends). A path
    must be a regular file; standard input is read in lines of at most 2 MiB (a --set value may
    be 1 MiB), so an endless line is refused at once, while a line with a 1 MiB value is answered."""
    base = [str(taga), "resolve", str(MODEL91), "--hash-each"]
    r = subprocess.run([*base, "/dev/zero"], capture_output=True, timeout=60)
    assert r.returncode == 2 and not r.stdout
    assert b"--hash-each /dev/zero: cannot read: not a regular file" in r.stderr
    r = subprocess.run([*base, "-"], input=b"\0" * (3 << 20), capture_output=True, timeout=60)
    assert r.returncode == 2 and not r.stdout
    assert b"--hash-each -:1: a line longer than 2097152 bytes" in r.stderr
    big = json.dumps(["model.description=" + "x" * 1000000, "neurons.u0=5"]) + "\n"
    r = subprocess.run([*base, "-"], input=(big + '["neurons.u0=5"]\n').encode(), capture_output=True, timeout=60)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.decode().splitlines()
    assert len(lines) == 2 and not lines[0].startswith("error") and lines[0] != lines[1]


def test_the_emitters_own_tag_reads_back(taga, tmp_path):
    """A plain text with a comma inside a list's mapping is emitted in flow style as `! '...'`
    (libyaml's non-specific tag): refusing `!` with the other tags made such a resolved file
    unreadable (the fuzzer's round trip found it). `!` stays allowed on a single value only."""
    layer = tmp_path / "comma.yaml"
    layer.write_text("corrections:\n  forces:\n    - {segment: hat, at: com, force: [0.0, 0.0], start: 0.0, duration: 0.1}\n"
                     "    - segment: hat\n      at: com\n      force: [0.0, 0.0]\n      start: 0.0\n      duration: 0.1\n"
                     "      source: choice, with a comma\n")
    r = subprocess.run([str(taga), "resolve", str(MODEL91), str(layer)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert "source: ! 'choice, with a comma'" in r.stdout
    resolved = tmp_path / "r.yaml"
    resolved.write_text(r.stdout)
    r = subprocess.run([str(taga), "check", str(resolved)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    bad = tmp_path / "bad.yaml"
    bad.write_text("world: ! {g: 9.81}\n")
    r = subprocess.run([str(taga), "check", str(MODEL91), str(bad)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and f"{bad}:1: YAML tag '!' is not supported" in r.stderr, r.stderr
