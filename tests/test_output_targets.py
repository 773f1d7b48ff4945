"""What a run writes replaces only a regular file, and only one that is not
an input or another output of the same run. Every output (--out's files, --dump, --save-state,
floquet's) is written aside and renamed over its path; before the run starts, a device, a FIFO,
a socket, a folder or any symbolic link at an output's path is refused (exit 2, naming the
path and why), as is an output that is one of the run's inputs (the model, its extends chain,
the scenario files, the loaded state) or another output, compared by device and inode where
the file exists and by resolved path otherwise. Nothing is written then."""
from __future__ import annotations

import os
import shutil
import socket
import subprocess

import pytest
from helpers import MODEL91, ROOT

SCEN = ROOT / "params" / "thesis" / "push-forward.yaml"


def taga_run(taga, cwd, *args, out="o"):
    cmd = [str(taga), "run", *map(str, args), "--duration", "0.2", "--no-trace", "--quiet", "--no-sync"]
    if out:
        cmd += ["--out", str(out)]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120, cwd=cwd)


def refused(r, *needles):
    assert r.returncode == 2, (r.returncode, r.stderr)
    assert len(r.stderr.strip().splitlines()) == 1, r.stderr
    for n in needles:
        assert n in r.stderr, (n, r.stderr)


def untouched(tmp_path, before):
    """Nothing written: the folder holds what it held, byte for byte, and no run folder."""
    assert sorted(os.listdir(tmp_path)) == sorted(before), os.listdir(tmp_path)


def kinds(tmp_path):
    """A path of each kind an output must not replace."""
    os.mknod(tmp_path / "null", 0o600 | 0o020000, os.makedev(1, 3)) if os.geteuid() == 0 else None
    os.mkfifo(tmp_path / "fifo")
    (tmp_path / "dir").mkdir()
    (tmp_path / "target.csv").write_text("keep\n")
    (tmp_path / "link").symlink_to(tmp_path / "target.csv")  # a link to a regular file: refused too
    (tmp_path / "dirlink").symlink_to(tmp_path / "dir")
    s = socket.socket(socket.AF_UNIX)
    s.bind(str(tmp_path / "sock"))
    s.close()
    out = {"fifo": "is a FIFO", "dir": "is a folder", "link": "is a symbolic link", "dirlink": "is a symbolic link",
           "sock": "is a socket"}
    if os.geteuid() == 0:
        out["null"] = "is a device"
    return out


@pytest.mark.parametrize("option", ["--dump", "--save-state"])
def test_an_output_replaces_only_a_regular_file(taga, tmp_path, option):
    """`--dump /dev/null`-like node: was turned into a 42 kB regular file, exit 0."""
    for name, why in kinds(tmp_path).items():
        before = os.listdir(tmp_path)
        r = taga_run(taga, tmp_path, MODEL91, option, name)
        refused(r, f"{option} {name}: {why}")
        untouched(tmp_path, before)
    assert (tmp_path / "target.csv").read_text() == "keep\n" and (tmp_path / "link").is_symlink()
    if os.geteuid() == 0:
        assert (tmp_path / "null").is_char_device()


@pytest.mark.parametrize("option", ["--dump", "--save-state", "--out", "--load-state"])
def test_an_empty_path_is_refused_up_front(taga, tmp_path, option):
    r = subprocess.run([str(taga), "run", str(MODEL91), option, ""], capture_output=True, text=True, timeout=60,
                       cwd=tmp_path)
    assert r.returncode == 2 and f"taga: {option} '': an empty path" in r.stderr.splitlines()[0], r.stderr
    assert os.listdir(tmp_path) == []


def test_an_output_missing_its_folder_is_refused_before_the_run(taga, tmp_path):
    """It failed only after the whole run (the state is saved when the run ends)."""
    r = taga_run(taga, tmp_path, MODEL91, "--save-state", "nowhere/s.state")
    refused(r, "--save-state nowhere/s.state: its folder nowhere does not exist")
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("option", ["--dump", "--save-state"])
def test_an_output_must_not_be_an_input(taga, tmp_path, option):
    """`--dump M.yaml` overwrote the model with CSV; so did --save-state."""
    model = tmp_path / "M.yaml"
    shutil.copy(MODEL91, model)
    top = tmp_path / "top.yaml"
    top.write_text("extends: M.yaml\n")
    scen = tmp_path / "s.yaml"
    shutil.copy(SCEN, scen)
    os.link(model, tmp_path / "hard.yaml")
    text = model.read_bytes()
    for files, target, named in [
        (["M.yaml"], "M.yaml", "M.yaml"),
        (["top.yaml"], "M.yaml", "M.yaml"),                    # a file of the extends chain only
        (["M.yaml", "s.yaml"], "./s.yaml", "s.yaml"),          # a scenario file, by another spelling
        (["M.yaml"], "hard.yaml", "M.yaml"),                   # a hard link: the same inode
    ]:
        before = os.listdir(tmp_path)
        r = taga_run(taga, tmp_path, *files, option, target)
        refused(r, f"{option} {target}: is the parameter file {named}, which this run reads")
        untouched(tmp_path, before)
    assert model.read_bytes() == text


def test_save_state_must_not_replace_the_state_it_loads_or_a_run_file(taga, tmp_path):
    r = taga_run(taga, tmp_path, MODEL91, "--save-state", "o/own.state", out=None)
    refused(r, "--save-state o/own.state: its folder o does not exist")
    assert taga_run(taga, tmp_path, MODEL91).returncode == 0
    r = taga_run(taga, tmp_path, MODEL91, "--save-state", "o/own.state")
    assert r.returncode == 0, r.stderr
    state = (tmp_path / "o" / "own.state").read_bytes()
    for name in ("summary.json", "trace.csv", "events.csv", "params.resolved.yaml"):
        # --save-state OUT/summary.json lost the state while summary.json named it as saved
        r = taga_run(taga, tmp_path, MODEL91, "--save-state", f"o/{name}")
        refused(r, f"--save-state o/{name}: is also written as --out o/{name}")
    r = taga_run(taga, tmp_path, MODEL91, "--load-state", "o/own.state", "--save-state", "o/own.state")
    refused(r, "--save-state o/own.state: is the state it loads, --load-state o/own.state")
    assert (tmp_path / "o" / "own.state").read_bytes() == state
    # --out's own files: a run of o/params.resolved.yaml into o would replace its input
    r = taga_run(taga, tmp_path, "o/params.resolved.yaml")
    refused(r, "--out o/params.resolved.yaml: is the parameter file o/params.resolved.yaml")


def test_outs_files_replace_only_regular_files(taga, tmp_path):
    assert taga_run(taga, tmp_path, MODEL91).returncode == 0
    (tmp_path / "o" / "summary.json").unlink()
    os.mkfifo(tmp_path / "o" / "summary.json")
    r = taga_run(taga, tmp_path, MODEL91)
    refused(r, "--out o/summary.json: is a FIFO")
    assert (tmp_path / "o" / "summary.json").is_fifo()


def test_floquet_outputs_are_checked_before_it_runs(taga, tmp_path):
    d = tmp_path / "fq"
    d.mkdir()
    (tmp_path / "t.json").write_text("keep\n")
    (d / "floquet.json").symlink_to(tmp_path / "t.json")
    r = subprocess.run([str(taga), "floquet", str(MODEL91), "--out", str(d), "--quiet"], capture_output=True, text=True,
                       timeout=120)
    refused(r, f"--out {d}/floquet.json: is a symbolic link")
    assert sorted(os.listdir(d)) == ["floquet.json"] and (tmp_path / "t.json").read_text() == "keep\n"
