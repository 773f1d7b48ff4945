"""Stick figure of a run, like the thesis's figures (segments drawn every N seconds along x).

    .venv/bin/python -m report.stick RUN_DIR [--every 0.09] [--from 0] [--to END] [--out FILE.png] [--strip]

--strip draws the walkers side by side, each about its hips (readable over a long window);
without it they are drawn where they were, over each other, as the thesis's figures.

Replaces the thesis's print-to-file-then-MATLAB chain (Annex A): it reads RUN_DIR/trace.csv.
"""
from __future__ import annotations

import argparse
import sys
import textwrap
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import numpy as np

from pipeline.taga.client.trace import Trace, read_trace

plt.switch_backend("Agg")  # files only, whatever display the machine has



def save(fig: "matplotlib.figure.Figure", out: "Path | str", dpi: float | None = 130,
         rect: tuple[float, float, float, float] | None = None) -> Path:
    """Write a figure as a PNG (its folder made if needed) and close it: laid out tight (inside
    `rect`, a fraction of the figure, when given), at `dpi` (None: matplotlib's default)."""
    fig.tight_layout(rect=rect)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=dpi)
    plt.close(fig)
    return out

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
    return save(fig, out)


# ---- readable stick figures: each walker in its own place -----------------------------------
SIDE_COLOR = {"r": "tab:blue", "l": "tab:orange"}


def scale_bar(ax: plt.Axes, x: float, y: float, length: float = 0.5) -> None:
    """A bar `length` m long, horizontal and vertical from (x, y), labelled: the figure's scale
    once its axes are off."""
    ax.plot([x, x + length], [y, y], color="k", lw=1.4, solid_capstyle="butt")
    ax.plot([x, x], [y, y + length], color="k", lw=1.4, solid_capstyle="butt")
    ax.text(x + length / 2, y - 0.03, f"{length:g} m", ha="center", va="top", fontsize=7)


def side_of(segment: str) -> str | None:
    """"r" or "l" for a segment of one leg (named r_... or l_...), None for the trunk."""
    return segment[0] if segment[:2] in ("r_", "l_") else None


def nearest_rows(t: np.ndarray, times: np.ndarray) -> np.ndarray:
    """The rows of the increasing times t nearest each of `times` (unique, in order)."""
    times = np.asarray(times, dtype=float)
    if not len(t) or not len(times):
        return np.array([], dtype=int)
    hi = np.clip(np.searchsorted(t, times), 1, len(t) - 1)
    lo = hi - 1
    idx = np.where(np.abs(t[lo] - times) <= np.abs(t[hi] - times), lo, hi) if len(t) > 1 else np.zeros(len(times), int)
    return np.unique(idx)


def frame_rows(tr: Trace, times: np.ndarray) -> np.ndarray:
    """The trace rows nearest each time (unique, in order)."""
    return nearest_rows(tr.t, times)


def hip_x(tr: Trace, i: int) -> float:
    """The walker's horizontal reference in row i: the mean of the thighs' top ends (the hips)."""
    tops = [tr[f"{s}_top_x"][i] for s in tr.segments() if s.endswith("thigh")]
    return float(np.mean(tops)) if tops else float(tr["cog_x"][i])


def draw_frame(ax: plt.Axes, tr: Trace, i: int, dx: float, lw: float = 1.6) -> None:
    """The walker of row i shifted by dx, the right leg blue, the left orange, the trunk black."""
    for sname in tr.segments():
        xs = [tr[f"{sname}_top_x"][i] + dx, tr[f"{sname}_bot_x"][i] + dx]
        ys = [tr[f"{sname}_top_y"][i], tr[f"{sname}_bot_y"][i]]
        c = SIDE_COLOR.get(side_of(sname) or "", "k")
        if xs[0] == xs[1] and ys[0] == ys[1]:
            ax.plot(xs[:1], ys[:1], "o", color=c, ms=4 * lw)
        else:
            ax.plot(xs, ys, "-", color=c, lw=lw, solid_capstyle="round")


def reach(tr: Trace, rows: np.ndarray) -> tuple[float, float]:
    """How far behind and ahead of its hips the walker reaches over these rows (m)."""
    hips = np.array([hip_x(tr, int(i)) for i in rows])
    xs = np.concatenate([tr[f"{s}_{e}_x"][rows] - hips for s in tr.segments() for e in ("top", "bot")])
    return float(xs.min()), float(xs.max())


def frames_plot(tr: Trace, rows: np.ndarray, out: str | Path, title: str, labels: list[str],
                per_row: int = 10, inch_per_m: float = 1.6, lw: float = 1.6,
                marked: list[bool] | None = None, width_in: float = 7.4) -> Path:
    """Walkers side by side, each in its own cell as wide as the walker's reach (relative to its
    hips, so none overlaps the next), per_row to a row, each labelled under it; metres to scale."""
    back, ahead = reach(tr, rows)
    cell = ahead - back + 0.08
    nrow = max(1, int(np.ceil(len(rows) / per_row)))
    top = max(max(tr[f"{s}_top_y"][rows].max(), tr[f"{s}_bot_y"][rows].max()) for s in tr.segments())
    gap = top + 0.45
    ncol = min(per_row, len(rows))
    inch_per_m = min(inch_per_m, width_in / (ncol * cell))  # the page's width: its text stays readable there
    fig, ax = plt.subplots(figsize=(max(4.0, ncol * cell * inch_per_m + 0.6), nrow * gap * inch_per_m + 0.5))
    for k, i in enumerate(rows):
        r, c = divmod(k, per_row)
        x0, y0 = c * cell - back, -r * gap  # the hips of this cell's walker
        # each walker at its own place: draw_frame's dx, and its row lowered by y0
        lines_before = len(ax.lines)
        draw_frame(ax, tr, int(i), x0 - hip_x(tr, int(i)), lw)
        for ln in ax.lines[lines_before:]:
            ln.set_ydata(np.asarray(ln.get_ydata()) + y0)
        ax.plot([c * cell + 0.02, (c + 1) * cell - 0.02], [y0, y0], color="0.45", lw=0.8)
        ax.text(x0, y0 - 0.06, labels[k], ha="center", va="top", fontsize=7.5,
                color="tab:red" if marked and marked[k] else "k", weight="bold" if marked and marked[k] else "normal")
    ax.set_aspect("equal")
    bar = 0.5  # metres, drawn left of the last row (the captions name it)
    scale_bar(ax, -bar - 0.12, -(nrow - 1) * gap - 0.05, bar)
    ax.set_xlim(-bar - 0.2, ncol * cell)
    ax.set_ylim(-(nrow - 1) * gap - 0.3, top + 0.08)
    ax.axis("off")
    head = "\n".join(textwrap.wrap(title, width=int(14 * max(4.0, ncol * cell * inch_per_m))))  # about 14 characters an inch
    ax.set_title(f"{head}\nright leg blue, left leg orange, trunk black; each walker drawn about its hips, "
                 f"{cell:.2f} m apart", fontsize=8.5, loc="left")
    return save(fig, out)


def spaced_rows(tr: Trace, t0: float = 0.0, t1: float | None = None, margin: float = 0.05) -> np.ndarray:
    """Rows from t0 to t1 at which the walker, drawn where it was, does not overlap the one
    drawn before: the next row once the hips have moved on by the walker's reach."""
    t1 = float(tr.t[-1]) if t1 is None else t1
    sel = np.flatnonzero((tr.t >= t0) & (tr.t <= t1))
    if not len(sel):
        return sel
    back, ahead = reach(tr, sel)
    width = ahead - back + margin
    out = [int(sel[0])]
    for i in sel[1:]:
        if hip_x(tr, int(i)) - hip_x(tr, out[-1]) >= width:
            out.append(int(i))
    return np.array(out)


def draw_spaced(ax: plt.Axes, tr: Trace, yshift: float = 0.0, t0: float = 0.0, t1: float | None = None,
                lw: float = 1.0) -> int:
    """The walker where it was, as often as it does not overlap itself (spaced_rows), the legs
    coloured; returns the number drawn."""
    rows = spaced_rows(tr, t0, t1)
    for i in rows:
        before = len(ax.lines)
        draw_frame(ax, tr, int(i), 0.0, lw)
        for ln in ax.lines[before:]:
            ln.set_ydata(np.asarray(ln.get_ydata()) + yshift)
    return len(rows)


def stride_plot(tr: Trace, cycle: tuple[float, float], out: str | Path, title: str, n: int = 10) -> Path:
    """One stride, large: the walker at n equal fractions of the stride from right heel strike."""
    t0, t1 = cycle
    times = t0 + (t1 - t0) * np.arange(n) / n
    rows = frame_rows(tr, times)
    labels = [f"{100 * (tr.t[i] - t0) / (t1 - t0):.0f} %\nt = {tr.t[i]:.2f} s" for i in rows]
    return frames_plot(tr, rows, out, title, labels, per_row=n, inch_per_m=2.2, lw=2.0)


def strip_plot(tr: Trace, t0: float, t1: float, every: float, out: str | Path, title: str,
               per_row: int = 10, mark: tuple[float, float] | None = None) -> Path:
    """The thesis's sampling (a walker every `every` seconds from t0 to t1), as a strip of
    walkers side by side instead of drawn over each other; the times within `mark` (a
    scheduled change) in red."""
    rows = frame_rows(tr, np.arange(t0, t1 + 1e-9, every))
    marked = [bool(mark and mark[0] - 1e-9 <= tr.t[i] <= mark[1] + 1e-9) for i in rows]
    return frames_plot(tr, rows, out, title, [f"{tr.t[i]:.2f} s" for i in rows], per_row=per_row,
                       inch_per_m=1.25, lw=1.3, marked=marked)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", help="a run folder (with trace.csv)")
    ap.add_argument("--every", type=float, default=0.09, help="seconds between figures (default 0.09, thesis 4.1)")
    ap.add_argument("--from", dest="t0", type=float, default=0.0)
    ap.add_argument("--to", dest="t1", type=float, default=None)
    ap.add_argument("--out", default=None, help="PNG to write (default RUN/stick.png)")
    ap.add_argument("--strip", action="store_true",
                    help="the walkers side by side, each about its hips, instead of over each other along x")
    a = ap.parse_args(argv)
    if not (Path(a.run) / "trace.csv").exists():
        print(f"stick: {a.run}/trace.csv not found (run build/taga run ... --out {a.run} first)", file=sys.stderr)
        return 2
    try:
        out = Path(a.out or Path(a.run) / "stick.png")
        if a.strip:
            tr = read_trace(a.run)
            t1 = float(tr.t[-1]) if a.t1 is None else a.t1
            if not ((tr.t >= a.t0) & (tr.t <= t1)).any():
                raise ValueError(f"the trace has no row from t = {a.t0:g} to t = {t1:g} s "
                                 f"(it runs from {tr.t[0]:g} to {tr.t[-1]:g} s)")
            out = strip_plot(tr, a.t0, t1, a.every, out, f"{Path(a.run).name}: a walker every {a.every:g} s")
        else:
            out = stick_figure(a.run, out, a.every, a.t0, a.t1)
    except ValueError as e:
        print(f"stick: {a.run}: {e}", file=sys.stderr)
        return 2
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
