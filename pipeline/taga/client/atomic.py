"""Writing results so that a reader never sees half of one, even after a crash or a power
loss: write NAME.part, flush, fsync, rename over NAME, fsync the folder. Every result the
Python side writes (summaries, sweeps, measures, calibration states and logs, the report)
goes through here.
"""
from __future__ import annotations

import json
import os
import shutil
from pathlib import Path
from typing import Any


def fsync_dir(d: str | Path) -> None:
    """Make a rename or a new entry in folder `d` durable."""
    fd = os.open(str(d), os.O_RDONLY | os.O_DIRECTORY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def part_of(path: str | Path) -> Path:
    path = Path(path)
    return path.with_name(path.name + ".part")


def write_bytes(path: str | Path, data: bytes) -> Path:
    """Write `data` to `path` atomically and durably; return the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = part_of(path)
    try:
        with open(tmp, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    fsync_dir(path.parent)
    return path


def write_text(path: str | Path, text: str) -> Path:
    return write_bytes(path, text.encode())


def write_json(path: str | Path, obj: Any, indent: int | None = 1, **kw: Any) -> Path:
    """JSON without NaN or infinities (allow_nan=False: every reader, jansson too, can read it)."""
    return write_text(path, json.dumps(obj, indent=indent, allow_nan=False, **kw) + "\n")


def finish_file(tmp: str | Path, path: str | Path) -> Path:
    """Move a file another library wrote (e.g. a PDF) into place, durably."""
    tmp, path = Path(tmp), Path(path)
    with open(tmp, "rb+") as f:
        os.fsync(f.fileno())
    os.replace(tmp, path)
    fsync_dir(path.parent)
    return path


def _fsync_tree(d: Path) -> None:
    for root, _dirs, files in os.walk(d):
        for name in files:
            with open(os.path.join(root, name), "rb") as f:
                os.fsync(f.fileno())
        fsync_dir(root)


def old_of(path: str | Path) -> Path:
    path = Path(path)
    return path.with_name(path.name + ".old")


def recover_dir(dest: str | Path) -> None:
    """After a crash between the two renames of replace_dir: put the previous folder back."""
    dest = Path(dest)
    old = old_of(dest)
    if not dest.exists() and old.exists():
        os.replace(old, dest)
        fsync_dir(dest.parent)


def replace_dir(tmp: str | Path, dest: str | Path) -> Path:
    """Put the complete folder `tmp` in place of `dest`. The previous `dest` stays whole until
    `tmp` is complete and durable; in between the two renames it is at DEST.old, which
    recover_dir puts back."""
    tmp, dest = Path(tmp), Path(dest)
    _fsync_tree(tmp)
    old = old_of(dest)
    if old.exists():
        shutil.rmtree(old)
    if dest.exists():
        os.replace(dest, old)
    os.replace(tmp, dest)
    fsync_dir(dest.parent)
    shutil.rmtree(old, ignore_errors=True)
    return dest
