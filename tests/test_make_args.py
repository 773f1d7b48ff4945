"""make's RESULTS and CORES, refused before anything runs: `make report
RESULTS=/` wrote the pipeline's folders into the filesystem root, `make report CORES=0` hung past
SIGTERM. `RESULTS='/tmp/x;echo INJECTED'` ran echo, `RESULTS="/tmp/a b"` left
`/tmp/a b/.lock`, /etc, /proc/self and the checkout's .git, params, build and .venv were accepted:
every variable that reaches a shell is refused with a character the shell reads, and quoted. Cheap: each make stops as it reads the Makefile, before the build and the pipeline (a
fresh BUILD folder stays unmade, as does RESULTS)."""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest
from helpers import ROOT

from pipeline.taga import pconfig


def make(tmp_path: Path, *args: str) -> subprocess.CompletedProcess:
    # a hang guard, not a timing: the refusal takes well under a second. Run as a top-level make
    # (under `make test` the parent's MAKELEVEL and MAKEFLAGS would make it print "Entering
    # directory" and inherit the parent's variables).
    env = {k: v for k, v in os.environ.items() if k not in ("MAKELEVEL", "MAKEFLAGS", "MFLAGS", "MAKEOVERRIDES")}
    return subprocess.run(["make", f"BUILD={tmp_path / 'build'}", *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=120, env=env)


def refused(p: subprocess.CompletedProcess, tmp_path: Path, *words: str) -> None:
    assert p.returncode == 2, p.stdout + p.stderr
    assert p.stdout == ""  # no recipe ran, not even an echo
    for w in words:
        assert w in p.stderr, (w, p.stderr)
    assert not (tmp_path / "build").exists()  # nothing built, no deps stamp


@pytest.mark.parametrize("results", ["/", "//", "/tmp/..", "/./"])
@pytest.mark.parametrize("target", ["report", "regress", "unlock"])
def test_results_in_the_filesystem_root_is_refused(tmp_path, target, results):
    p = make(tmp_path, target, "QUICK=1", f"RESULTS={results}")
    refused(p, tmp_path, f"RESULTS={results} is the filesystem root", "not the filesystem root")


def test_results_through_a_link_to_the_root_is_refused(tmp_path):
    (tmp_path / "root").symlink_to("/")
    p = make(tmp_path, "report", "QUICK=1", f"RESULTS={tmp_path / 'root'}")
    refused(p, tmp_path, "is the filesystem root")


@pytest.mark.parametrize("kind", ["file", "fifo", "device"])
def test_results_that_is_not_a_folder_is_refused(tmp_path, kind):
    path = {"file": tmp_path / "f", "fifo": tmp_path / "p", "device": Path("/dev/null")}[kind]
    if kind == "file":
        path.write_text("x")
    elif kind == "fifo":
        os.mkfifo(path)
    p = make(tmp_path, "report", "QUICK=1", f"RESULTS={path}")
    refused(p, tmp_path, f"RESULTS={path} exists and is not a folder")


@pytest.mark.parametrize("results", [".", "..", str(ROOT), ""])
def test_results_that_is_or_holds_the_checkout_is_refused(tmp_path, results):
    p = make(tmp_path, "report", "QUICK=1", f"RESULTS={results}")
    refused(p, tmp_path, "RESULTS", "the checkout or a folder that holds it")


@pytest.mark.parametrize("cores", ["0", "-1", "1.5", "two", "", "00"])
@pytest.mark.parametrize("target", ["report", "regress", "bench-report"])
def test_cores_not_a_whole_number_from_one_is_refused(tmp_path, target, cores):
    res = tmp_path / "res"
    p = make(tmp_path, target, "QUICK=1", f"RESULTS={res}", f"CORES={cores}")
    refused(p, tmp_path, f"CORES={cores}:", "a whole number >= 1")
    assert not res.exists()  # not even the lock's folder


def test_good_values_pass_the_check(tmp_path):
    """make -n: the recipe is printed with the values given, not run (nothing is made)."""
    res = tmp_path / "a_folder+1.0-x"
    p = make(tmp_path, "-n", "report", "QUICK=1", f"RESULTS={res}", "CORES=3")
    assert p.returncode == 0, p.stderr
    assert "--cores 3" in p.stdout and "Stop." not in p.stderr
    assert f"--results '{res}'" in p.stdout  # quoted where the shell reads it
    assert not res.exists()


# ---- RESULTS (and every variable that reaches a shell) quoted or refused ----------
@pytest.mark.parametrize("results", ["x;echo INJECTED", "a b", "it's", "$$(touch INJECTED)", "x`id`", "a\\b", "x\"y"])
def test_results_with_a_character_the_shell_reads_is_refused_and_nothing_runs(tmp_path, results):
    res = f"{tmp_path}/{results}"
    p = make(tmp_path, "-n", "report", "QUICK=1", f"RESULTS={res}")  # -n: were it not refused, nothing runs
    refused(p, tmp_path, "has a character outside A-Z a-z 0-9 . _ / + -")
    assert "INJECTED" not in p.stdout
    assert sorted(x.name for x in tmp_path.iterdir()) == []  # no folder, no .lock, no INJECTED


@pytest.mark.parametrize("results", ["/etc", "/etc/taga", "/proc/self", "/sys/x", "/dev/shm/x", "/usr/local/r", "/bin/r",
                                     "/boot/r", "/lib/r", "/sbin/r", "/var/lib/r", "/var/tmp", "/tmp", "/root", "/home"])
def test_results_in_a_system_or_top_level_folder_is_refused(tmp_path, results):
    p = make(tmp_path, "-n", "report", "QUICK=1", f"RESULTS={results}")
    refused(p, tmp_path, f"RESULTS={results}", "system folder" if results.count("/") > 1 or results == "/var/tmp"
            else "top-level folder")


@pytest.mark.parametrize("results", [".git", ".git/r", "params", "params/r", "build", "build/r", ".venv/r", "c", "include",
                                     "pipeline/r", "report", "tests/r", "bench", str(ROOT / "tests")])
def test_results_in_a_source_or_control_folder_of_the_checkout_is_refused(tmp_path, results):
    p = make(tmp_path, "-n", "report", "QUICK=1", f"RESULTS={results}")
    refused(p, tmp_path, f"RESULTS={results}")
    assert ("source or control folder" in p.stderr or "git data" in p.stderr
            or "exists and is not a folder" in p.stderr), p.stderr  # a worktree's .git is a file
    assert not (ROOT / results / ".lock").exists()


def test_results_in_a_folder_that_is_not_writable_is_refused(tmp_path):
    if os.geteuid() == 0:
        pytest.skip("root may write anywhere")
    ro = tmp_path / "ro"
    ro.mkdir(mode=0o555)
    p = make(tmp_path, "-n", "report", "QUICK=1", f"RESULTS={ro / 'r'}")
    refused(p, tmp_path, "is not writable")


@pytest.mark.parametrize("results", ["results", "results/other", "/var/tmp/taga-r"])
def test_the_pipelines_own_folder_and_a_folder_of_its_own_pass(tmp_path, results):
    p = make(tmp_path, "-n", "unlock", "QUICK=1", f"RESULTS={results}")  # unlock: RESULTS's check, a short recipe
    assert p.returncode == 0, p.stderr
    assert pconfig.results_problem(results) is None


@pytest.mark.parametrize("results", ["/etc/x", "/tmp", "params", ".git/x", "a b", "x;y", "/var/lib/r"])
def test_the_config_check_refuses_what_make_refuses(results):
    assert pconfig.results_problem(results) is not None


@pytest.mark.parametrize("var, value, target", [
    ("MODEL", "params/models/taga1995-human-card.yaml;echo INJECTED", "report"),
    ("RUN", "x;echo INJECTED", "gait"),
    ("RUN", "$$(echo INJECTED)", "stick"),
    ("LAST", "3;echo INJECTED", "gait"),
    ("AT", "1 --out /etc", "functions"),
    ("CALIBRATION", "x y", "calibrate"),
    ("CAL_ARGS", "--until 3; echo INJECTED", "calibrate"),
    ("QUICK", "1;echo INJECTED", "report"),
    ("BUILD", "b;echo INJECTED", "build"),
])
def test_a_variable_that_reaches_a_shell_with_a_character_it_reads_is_refused(tmp_path, var, value, target):
    p = make(tmp_path, "-n", target, f"RESULTS={tmp_path / 'res'}", f"{var}={value}")
    assert p.returncode == 2, p.stdout + p.stderr
    assert p.stdout == "" and "INJECTED" not in p.stdout
    assert f"{var}={value.replace('$$', '$')}" in p.stderr, p.stderr
    assert sorted(x.name for x in tmp_path.iterdir()) == []


def test_functions_runs_the_build_it_makes_with_numbers_the_cli_accepts(tmp_path):
    """`make functions BUILD=DIR` once ran build/taga; AT=0.00001 is passed as given."""
    p = make(tmp_path, "-n", "functions", "MODEL=params/models/taga1995-human-card.yaml", "AT=0.00001")
    assert p.returncode == 0, p.stderr
    line = p.stdout.replace("\\\n", "")
    assert f"TAGA_BIN='{tmp_path / 'build' / 'taga'}'" in line and f"--taga '{tmp_path / 'build' / 'taga'}'" in line
    assert "--at '0.00001'" in line


# ---- CC's default is gcc, CFLAGS adds to the flags ---------------------------------
def compile_line(tmp_path: Path, *args: str) -> str:
    """The command make would compile c/ynum.c with (make -n: nothing is built)."""
    p = make(tmp_path, "-n", *args, f"{tmp_path / 'build'}/obj/ynum.o")
    assert p.returncode == 0, p.stderr
    return next(line for line in p.stdout.splitlines() if "-c c/ynum.c" in line)


def test_cc_defaults_to_gcc_and_cc_and_cflags_given_are_taken(tmp_path):
    assert compile_line(tmp_path).startswith("gcc ")  # not make's built-in `cc`
    assert compile_line(tmp_path, "CC=clang").startswith("clang ")
    line = compile_line(tmp_path, "CFLAGS=-DTAGA_EXTRA_FLAG=1")
    assert line.startswith("gcc ") and " -DTAGA_EXTRA_FLAG=1 " in line and " -O2 " in line and "-Werror" in line
