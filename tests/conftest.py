"""Shared fixtures: the simulator binary and a runner for it (what else the tests share, the
paths and models: helpers.py)."""
from __future__ import annotations

import fcntl
import json
import os
import subprocess
from pathlib import Path

import pytest
from helpers import MODEL95, ROOT, Result, taga_runner

from pipeline.taga.client.runner import taga_bin

# The package finds the project folder from $TAGA_ROOT, else from the current directory
# (pipeline/taga/client/locate.py): this checkout, for every process a test starts in another folder.
os.environ.setdefault("TAGA_ROOT", str(ROOT))


def pytest_configure(config):
    # `make test-fast` runs -m "not slow": the edit-compile-test loop; `make test` runs everything
    config.addinivalue_line("markers", "slow: a long test (the pipeline, a calibration, a long walk), "
                                       "left out of `make test-fast`")


# `make test` runs pytest on two workers (pytest-xdist, --dist loadfile): each test file is run
# by one worker, so that its module fixtures (the quick pipeline, the calibration's first
# generation, the cache's runs) are made once. A worker lists the longest files first, so that
# they start first and both workers end together; run alone (no worker), pytest keeps the
# files' order.
LONGEST_FIRST = ("test_pipeline.py", "test_calibrate.py", "test_manual.py", "test_limit_cycle.py",
                 "test_snapshot.py", "test_nothing_moves.py")


def pytest_collection_modifyitems(config, items):
    if hasattr(config, "workerinput"):
        rank = {name: i for i, name in enumerate(LONGEST_FIRST)}
        items.sort(key=lambda it: rank.get(it.path.name, len(rank)))  # stable: the files' order otherwise


@pytest.fixture(scope="session")
def taga() -> Path:
    b = taga_bin()
    if not b.exists():
        pytest.fail(f"{b} not built (run make)")
    return b


@pytest.fixture(scope="session")
def _params_lock(tmp_path_factory, request) -> Path:
    return _shared_dir(tmp_path_factory, request) / "params-edit.lock"


@pytest.fixture
def params_read(_params_lock: Path):
    """Held, shared, while a test runs the simulator (run_taga): a test that edits a file of
    params/ in place holds it alone (params_edit), so that no test on the other pytest-xdist
    worker reads that file half-way, e.g. saves a state before the edit and continues it after."""
    with open(_params_lock, "a") as f:
        fcntl.flock(f, fcntl.LOCK_SH)
        yield


@pytest.fixture
def params_edit(_params_lock: Path):
    """Held alone while a test edits a file of params/ in place (see params_read)."""
    with open(_params_lock, "a") as f:
        fcntl.flock(f, fcntl.LOCK_EX)
        yield


@pytest.fixture
def run_taga(taga: Path, tmp_path: Path, params_read):
    return taga_runner(taga, tmp_path)


def _shared_dir(tmp_path_factory, request) -> Path:
    """A folder all pytest-xdist workers of the session see (their temporary folders are beside
    each other); the session's own temporary folder when run without workers."""
    shared = tmp_path_factory.getbasetemp()
    return shared.parent if hasattr(request.config, "workerinput") else shared


@pytest.fixture(scope="session")
def taga_once(taga: Path, tmp_path_factory, request):
    """`taga_once("run", FILE, ...)`: that command run once in the session, however many tests
    ask for it (under pytest-xdist the workers share it: the first makes it under a lock, the
    others read what it recorded). The run's files are shared: never change them. The
    key is the command and the binary (its path, size and time), so a rebuilt taga runs again."""
    shared = _shared_dir(tmp_path_factory, request)

    def once(*args: str, timeout: float = 600) -> Result:
        st = taga.stat()
        key = json.dumps([str(taga), st.st_size, st.st_mtime_ns, [str(a) for a in args]])
        index = shared / "taga-once.json"   # key -> the run's folder name, given out under a lock
        with open(shared / "taga-once.lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            names = json.loads(index.read_text()) if index.exists() else {}
            if key not in names:
                names[key] = f"once-{len(names)}"
                index.write_text(json.dumps(names))
            name = names[key]
        record = shared / f"{name}.json"     # then each run under its own lock
        with open(shared / f"{name}.lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            if not record.exists():
                r = taga_runner(taga, shared)(*args, out=name, timeout=timeout)
                record.write_text(json.dumps({"code": r.code, "stdout": r.stdout, "stderr": r.stderr,
                                              "out": str(r.out) if r.out else None}))
            rec = json.loads(record.read_text())
        return Result(subprocess.CompletedProcess([], rec["code"], rec["stdout"], rec["stderr"]),
                      Path(rec["out"]) if rec["out"] else None)
    return once


@pytest.fixture(scope="session")
def shipped_walk(taga_once) -> Result:
    """The shipped 1995 walker's 20 s run with a fine trace (every 0.5 ms), simulated once for
    the tests that read it (test_calibrate.py its speed and stride, test_gait.py its gait card):
    the trace is output only, the summary is the untraced run's."""
    return taga_once("run", str(MODEL95), "--duration", "20", "--trace-every", "0.0005", "--quiet")
