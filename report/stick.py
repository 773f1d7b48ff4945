"""Stick figure of a run, like the thesis's figures (segments drawn every N seconds along x).

    .venv/bin/python report/stick.py RUN_DIR [--every 0.09] [--from 0] [--to END] [--out FILE.png]

Replaces the thesis's print-to-file-then-MATLAB chain (Annex A): it reads RUN_DIR/trace.csv.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from pipeline.taga.trace import Trace, read_trace  # noqa: E402


def draw(ax: plt.Axes, tr: Trace, every: float, t0: float = 0.0, t1: float | None = None,
         color: str = "k", xshift: float = 0.0, yshift: float = 0.0) -> int:
    """Draw the walker every `every` seconds between t0 and t1; returns the number of figures."""
    t = tr.t
    t1 = t[-1] if t1 is None else t1
    times = np.arange(t0, t1 + 1e-9, every)
    idx = np.unique(np.searchsorted(t, times - 1e-9).clip(0, len(t) - 1))
    segs = tr.segments()
    for i in idx:
        for sname in segs:
            xs = [tr[f"{sname}_top_x"][i] + xshift, tr[f"{sname}_bot_x"][i] + xshift]
            ys = [tr[f"{sname}_top_y"][i] + yshift, tr[f"{sname}_bot_y"][i] + yshift]
            if xs[0] == xs[1] and ys[0] == ys[1]:
                ax.plot(xs[:1], ys[:1], "o", color=color, ms=2)
            else:
                ax.plot(xs, ys, "-", color=color, lw=0.6)
    return len(idx)


def stick_figure(run: str | Path, out: str | Path, every: float = 0.09, t0: float = 0.0,
                 t1: float | None = None, title: str | None = None) -> Path:
    return stick_plot(read_trace(run), out, every, t0, t1, title or f"{Path(run).name}: every {every:g} s")


def stick_plot(tr: Trace, out: str | Path, every: float, t0: float = 0.0, t1: float | None = None,
               title: str = "") -> Path:
    """Segments drawn every `every` seconds along x, scale in metres (the thesis's figures).
    ValueError when the trace holds no row between t0 and t1 (e.g. the run ended before t0)."""
    sel = (tr.t >= t0) & (tr.t <= (tr.t[-1] if t1 is None else t1))
    if not sel.any():
        raise ValueError(f"the trace has no row from t = {t0:g} to {'its end' if t1 is None else f't = {t1:g}'} s "
                         f"(it runs from {tr.t[0]:g} to {tr.t[-1]:g} s)")
    xmin = min(tr[f"{s}_bot_x"][sel].min() for s in tr.segments())
    xmax = max(tr[f"{s}_bot_x"][sel].max() for s in tr.segments())
    width = max(4.0, min(24.0, (xmax - xmin) * 1.2 + 1))
    fig, ax = plt.subplots(figsize=(width, 2.4))
    n = draw(ax, tr, every, t0, t1)
    ax.axhline(0, color="0.5", lw=0.8)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{title} ({n} figures)" if title else f"every {every:g} s ({n} figures)", fontsize=9)
    fig.tight_layout()
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=130)
    plt.close(fig)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", help="a run folder (with trace.csv)")
    ap.add_argument("--every", type=float, default=0.09, help="seconds between figures (default 0.09, thesis 4.1)")
    ap.add_argument("--from", dest="t0", type=float, default=0.0)
    ap.add_argument("--to", dest="t1", type=float, default=None)
    ap.add_argument("--out", default=None, help="PNG to write (default RUN/stick.png)")
    a = ap.parse_args(argv)
    if not (Path(a.run) / "trace.csv").exists():
        print(f"stick: {a.run}/trace.csv not found (run build/taga run ... --out {a.run} first)", file=sys.stderr)
        return 2
    try:
        out = stick_figure(a.run, a.out or Path(a.run) / "stick.png", a.every, a.t0, a.t1)
    except ValueError as e:
        print(f"stick: {a.run}: {e}", file=sys.stderr)
        return 2
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
