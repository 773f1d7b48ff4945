"""make's RESULTS and CORES, refused before anything runs (issue 22, point 9): `make report
RESULTS=/` wrote the pipeline's folders into the filesystem root, `make report CORES=0` hung past
SIGTERM. Cheap: each make stops as it reads the Makefile, before the build and the pipeline (a
fresh BUILD folder stays unmade, as does RESULTS)."""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest
from conftest import ROOT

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
    res = tmp_path / "it's a folder"
    p = make(tmp_path, "-n", "report", "QUICK=1", f"RESULTS={res}", "CORES=3")
    assert p.returncode == 0, p.stderr
    assert "--cores 3" in p.stdout and "Stop." not in p.stderr
    assert not res.exists()


def test_the_pipeline_entry_refuses_them_too(tmp_path):
    """snakemake run by hand: the config check (pconfig.load) says the same, before any job."""
    for results in ("/", "/tmp/..", "."):
        with pytest.raises(pconfig.ConfigError, match="results: .*(filesystem root|the checkout)"):
            pconfig.load({"quick": "1", "results": results})
    (tmp_path / "f").write_text("x")
    with pytest.raises(pconfig.ConfigError, match="exists and is not a folder"):
        pconfig.load({"quick": "1", "results": str(tmp_path / "f")})
    assert pconfig.load({"quick": "1", "results": str(tmp_path / "r")})["results"] == str(tmp_path / "r")
