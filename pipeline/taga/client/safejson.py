"""The one reader of the JSON files of the pipeline's cache (summaries, batch manifests, sweep
files, the purge's listings), bounded so that a damaged file is only invalid: never a
traceback, a hang or a machine's worth of memory.

- Only a regular file is read: it is opened with O_NONBLOCK (a FIFO's open returns at once)
  and fstat'ed before any read (a FIFO, a device, a folder, a socket is refused).
- At most MAX_BYTES are read.
- Nesting deeper than MAX_DEPTH is refused before parsing (100,000 brackets gave a
  RecursionError), an integer of more than MAX_INT_DIGITS digits while parsing (4,301 digits
  gave Python's ValueError), and so is a key given twice in one object (NaN and Infinity are
  read, as Python's json reads them: the summaries' check names the key that holds one).
- The text must be UTF-8.

Each refusal is a JsonFileError (a ValueError) naming the file and why. `sha256` is the checksum
the cache records of what it trusts (run_one writes it beside each summary: SIDECAR).
This module imports no other module of the pipeline."""
from __future__ import annotations

import array
import hashlib
import itertools
import json
import os
import re
import stat
from pathlib import Path
from typing import Any

MAX_BYTES = 8 * 1024 * 1024  # a summary is a few kB, a sweep's file a few hundred
MAX_DEPTH = 64               # the deepest of the pipeline's own files is under 10
MAX_INT_DIGITS = 100          # a count or a hash prefix; Python's own limit is 4,300
SIDECAR = ".sha256"          # summary.json's checksum: summary.json.sha256 (sha256sum's format)

_STRING = re.compile(rb'"(?:[^"\\]++|\\.)*+"', re.S)
_NOT_BRACKET = re.compile(rb"[^\[\]{}]+")
_INNERMOST = re.compile(rb"\[\]|\{\}")
_STEP = bytes.maketrans(b"[{]}", b"\x01\x01\xff\xff")  # an opening bracket +1, a closing one -1 (signed)


class JsonFileError(ValueError):
    def __init__(self, path: str | Path, reason: str):
        super().__init__(f"{path}: {reason}")
        self.path = Path(path)
        self.reason = reason


def read_bytes(path: str | Path, limit: int = MAX_BYTES) -> bytes:
    """The bytes of a regular file of at most `limit` bytes, else JsonFileError (never blocks)."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC | getattr(os, "O_NOCTTY", 0))
    except OSError as e:  # missing, no permission, a loop of links
        raise JsonFileError(path, f"cannot be read: {e.strerror or e}") from e
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise JsonFileError(path, "cannot be read: not a regular file (a folder, FIFO, device or socket)")
        if st.st_size > limit:
            raise JsonFileError(path, f"{st.st_size} bytes, more than the {limit} a file of the cache may have")
        chunks, n = [], 0
        while n <= limit:
            b = os.read(fd, min(1 << 20, limit + 1 - n))
            if not b:
                break
            chunks.append(b)
            n += len(b)
    except OSError as e:
        raise JsonFileError(path, f"cannot be read: {e.strerror or e}") from e
    finally:
        os.close(fd)
    if n > limit:
        raise JsonFileError(path, f"more than the {limit} bytes a file of the cache may have")
    return b"".join(chunks)


def depth_exceeds(data: bytes, depth: int = MAX_DEPTH) -> bool:
    """Whether JSON text nests deeper than `depth` (or its brackets do not pair): strings taken
    out, then the running depth of its brackets (one pass each for its maximum, its minimum and
    its end for a long text; the innermost pairs removed `depth` times for a short one)."""
    b = _NOT_BRACKET.sub(b"", _STRING.sub(b'""', data))
    if len(b) > 4096:
        steps = array.array("b", b.translate(_STEP))  # +1 and -1
        return max(itertools.accumulate(steps)) > depth or min(itertools.accumulate(steps)) < 0 or sum(steps) != 0
    for _ in range(depth):
        if not b:
            return False
        b2 = _INNERMOST.sub(b"", b)
        if b2 == b:
            return True  # brackets that do not pair
        b = b2
    return bool(b)


def _int(text: str) -> int:
    if len(text.lstrip("-")) > MAX_INT_DIGITS:
        raise ValueError(f"an integer of {len(text.lstrip('-'))} digits (at most {MAX_INT_DIGITS})")
    return int(text)


def _pairs(pairs: list[tuple[str, Any]]) -> dict:
    out = dict(pairs)
    if len(out) != len(pairs):
        seen: set[str] = set()
        dup = next(k for k, _ in pairs if k in seen or seen.add(k))  # type: ignore[func-returns-value]
        raise ValueError(f"key {dup!r} given twice in one object")
    return out


def loads(data: bytes, path: str | Path = "<json>") -> Any:
    """JSON text (bytes) as Python values, with the bounds above, else JsonFileError."""
    if depth_exceeds(data):
        raise JsonFileError(path, f"not valid JSON: nested deeper than {MAX_DEPTH} (or brackets that do not pair)")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise JsonFileError(path, f"not valid JSON: not UTF-8 ({e})") from e
    try:
        return json.loads(text, parse_int=_int, object_pairs_hook=_pairs)
    except (ValueError, RecursionError) as e:  # JSONDecodeError is a ValueError
        raise JsonFileError(path, f"not valid JSON ({e})") from e


def read(path: str | Path, limit: int = MAX_BYTES) -> Any:
    """A JSON file of the cache as Python values, else JsonFileError."""
    return loads(read_bytes(path, limit), path)


def read_object(path: str | Path, limit: int = MAX_BYTES) -> dict:
    """A JSON file that must hold an object."""
    d = read(path, limit)
    if not isinstance(d, dict):
        raise JsonFileError(path, "not a JSON object")
    return d


def read_with_sha256(path: str | Path, limit: int = MAX_BYTES) -> tuple[Any, str]:
    """A JSON file's values and the sha256 of the very bytes they were read from."""
    data = read_bytes(path, limit)
    return loads(data, path), hashlib.sha256(data).hexdigest()


def sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def sidecar(path: str | Path) -> Path:
    """Where a file's checksum is kept: NAME.sha256 beside it."""
    p = Path(path)
    return p.with_name(p.name + SIDECAR)


def sidecar_text(path: str | Path, digest: str) -> str:
    """The checksum line, as sha256sum writes it (`sha256sum -c` checks it in the file's folder)."""
    return f"{digest}  {Path(path).name}\n"


def recorded_sha256(path: str | Path) -> str | None:
    """The checksum recorded beside a file (sidecar), None when there is none or it is damaged."""
    try:
        text = read_bytes(sidecar(path), 4096).decode("ascii")
    except (JsonFileError, UnicodeDecodeError):
        return None
    words = text.split()
    if len(words) == 2 and words[1] == Path(path).name and re.fullmatch(r"[0-9a-f]{64}", words[0]):
        return words[0]
    return None
