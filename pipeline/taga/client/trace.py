"""Reading a run's files: trace.csv, summary.json, events.csv and params.resolved.yaml.

The simulator's client (runner.py) for what a run wrote: each file read one way, by one reader,
and each failure a RunFileError (a TagaError) that names the file."""
from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

import numpy as np
import pandas as pd
import yaml

from . import safejson, yamltext
from .runner import TagaError


class RunFileError(TagaError):
    """A run's file is missing or cannot be read (`path` names it)."""

    def __init__(self, path: Path, why: str, line: int | None = None):
        super().__init__(f"{path}{f':{line}' if line else ''}: {why}")
        self.path = path


@dataclass
class Trace:
    columns: list[str]
    data: np.ndarray  # rows x columns

    def __getitem__(self, name: str) -> np.ndarray:
        return self.data[:, self.columns.index(name)]

    def has(self, name: str) -> bool:
        return name in self.columns

    @property
    def t(self) -> np.ndarray:
        return self["t"]

    def segments(self) -> list[str]:
        return [c[:-6] for c in self.columns if c.endswith("_top_x")]

    def prefixed(self, prefix: str) -> list[str]:
        return [c[len(prefix):] for c in self.columns if c.startswith(prefix)]


def read_trace(run: str | Path) -> Trace:
    """trace.csv of a run folder (or the file itself). pandas' parser: the same doubles as
    numpy.loadtxt, bit for bit (checked on 19,231 x 187 values), in less than half its time."""
    path = Path(run) / "trace.csv" if Path(run).is_dir() else Path(run)
    try:
        df = pd.read_csv(path)
        return Trace([str(c) for c in df.columns], df.to_numpy(dtype=float))
    except (OSError, ValueError) as e:  # pandas' EmptyDataError and ParserError are ValueErrors
        line, why = _bad_cell(path) or (None, f"cannot be read ({e})")
        raise RunFileError(path, why, line) from e


def _bad_cell(path: Path) -> tuple[int, str] | None:
    """Where a trace that pandas refused stops being a table of numbers: (line, why), or None."""
    try:
        with path.open(newline="") as f:
            rows = csv.reader(f)
            header = next(rows, None)
            for line, row in enumerate(rows, start=2):
                if header is not None and len(row) != len(header):
                    return line, f"{len(row)} values, the header names {len(header)}"
                for name, v in zip(header or [], row):
                    try:
                        float(v)
                    except ValueError:
                        return line, f"column {name}: {v!r} is not a number"
    except (OSError, UnicodeDecodeError, csv.Error):
        return None
    return None


def read_summary(run: str | Path) -> dict:
    path = Path(run) / "summary.json"
    try:
        out = safejson.read(path)  # bounded: a regular file, its size, depth and digits
    except safejson.JsonFileError as e:
        raise RunFileError(path, e.reason) from e
    if not isinstance(out, dict):
        raise RunFileError(path, "not a JSON object")
    return out


def read_params(run: str | Path) -> dict:
    """params.resolved.yaml of a run folder: the parameters it ran on (yamltext.load)."""
    path = Path(run) / "params.resolved.yaml"
    try:
        out = yamltext.load(path.read_text())
    except (OSError, ValueError, yaml.YAMLError) as e:
        raise RunFileError(path, f"cannot be read ({e})") from e
    if not isinstance(out, dict):
        raise RunFileError(path, "not a mapping")
    return out


def survived(summary: Mapping[str, Any]) -> float:
    """How long the walker lasted (s): until its fall, else the whole run."""
    fall = summary.get("fall")
    return float(fall["time"] if fall else summary.get("simulated_time") or 0.0)


def read_events(run: str | Path) -> list[dict]:
    path = Path(run) / "events.csv"
    try:
        with path.open() as f:
            return list(csv.DictReader(f))
    except (OSError, ValueError, csv.Error) as e:
        raise RunFileError(path, f"cannot be read ({e})") from e
