"""The data of the report's animations: a run's walker, frame by frame, for the small offline
player embedded in index.html (report/templates/player.js; the PDF shows the figures only).

A scene is JSON: the frame times, the segments (name and side: "r", "l" or "" for the trunk),
per frame every segment's two end points in millimetres (integers, to keep the page small),
the interval of the scheduled change (shaded in the player) and a title.
"""
from __future__ import annotations

import numpy as np

from pipeline.taga.client.trace import Trace
from report.stick import nearest_rows

FPS = 25  # frames per simulated second


def scene(tr: Trace, title: str, mark: tuple[float, float] | None = None, t0: float = 0.0,
          t1: float | None = None, fps: int = FPS) -> dict:
    """The walker of trace `tr` from t0 to t1 (default: the whole run) at `fps` frames per second."""
    t = tr.t
    t1 = float(t[-1]) if t1 is None else t1
    times = np.arange(t0, t1 + 1e-9, 1.0 / fps)
    rows = nearest_rows(t, times)
    segs = tr.segments()
    cols = [tr[f"{s}_{e}_{xy}"] for s in segs for e in ("top", "bot") for xy in ("x", "y")]
    pts = np.rint(np.stack(cols, axis=1)[rows] * 1000).astype(int) if len(rows) else np.zeros((0, 4 * len(segs)), int)
    return {"title": title, "t": [round(float(x), 3) for x in t[rows]],
            "segments": [{"name": s, "side": s[0] if s[:2] in ("r_", "l_") else ""} for s in segs],
            "frames": pts.tolist(), "mark": None if mark is None else [round(float(mark[0]), 3), round(float(mark[1]), 3)]}
