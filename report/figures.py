"""The report's figures, each drawn from runs (matplotlib), beside the thesis's own."""
from __future__ import annotations

import math
from pathlib import Path
from typing import Sequence

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Rectangle

from pipeline.taga.client.trace import Trace
from report.stick import draw, draw_spaced, save as stick_save

plt.switch_backend("Agg")  # files only, whatever display the machine has

plt.rcParams.update({"font.size": 8, "axes.titlesize": 9, "figure.dpi": 110, "savefig.dpi": 130,
                     "axes.grid": True, "grid.alpha": 0.3})


def save(fig: plt.Figure, path: Path, rect: tuple[float, float, float, float] | None = None) -> Path:
    """The report's figures at matplotlib's default resolution (stick.save)."""
    return stick_save(fig, path, dpi=None, rect=rect)


def last_cycle(tr: Trace, touchdowns: Sequence[float]) -> tuple[float, float] | None:
    """The last complete stride (between the last two right touchdowns) of a run."""
    td = [t for t in touchdowns if t <= tr.t[-1]]
    if len(td) < 2:
        return None
    return td[-2], td[-1]


def stick_rows(traces: list[tuple[str, Trace]], path: Path, every: float, title: str) -> Path:
    """Several runs one above the other, as the thesis's slope and time-step figures: each
    walker drawn where it was, as often as it does not overlap the one before (`every` is
    unused: the spacing follows the walker's speed), the label left of each row."""
    xmax = max(max(tr[f"{s}_bot_x"].max() for s in tr.segments()) for _, tr in traces)
    xmin = min(min(tr[f"{s}_bot_x"].min() for s in tr.segments()) for _, tr in traces)
    width = float(np.clip((xmax - xmin) * 0.9 + 2.0, 5.0, 8.0))  # the page's width: its text stays readable
    fig, ax = plt.subplots(figsize=(width, 0.5 + 0.9 * len(traces) * width / 8.0))
    for k, (label, tr) in enumerate(traces):
        shift = -2.0 * k
        n = draw_spaced(ax, tr, yshift=shift)
        ax.axhline(shift, color="0.5", lw=0.6)
        ax.annotate(f"{label}\n({n} drawn, to t = {tr.t[-1]:.1f} s)", xy=(0, shift + 0.9), xycoords=("axes fraction", "data"),
                    xytext=(-6, 0), textcoords="offset points", ha="right", va="center", fontsize=7)
    ax.set_xlim(xmin - 0.3, xmax + 0.3)
    ax.set_ylim(-2.0 * (len(traces) - 1) - 0.2, 1.9)
    ax.set_aspect("equal")
    ax.set_yticks([])
    ax.set_xlabel("x (m)")
    ax.set_title(f"{title}; right leg blue, left leg orange", fontsize=8)
    return save(fig, path)


def global_angle(tr: Trace, path: Path, title: str) -> Path:
    """Fig. 4.3: the global angle, its velocity and the global states over the run."""
    fig, axs = plt.subplots(3, 1, figsize=(8, 5), sharex=True)
    axs[0].plot(tr.t, tr["phi"], lw=0.7)
    axs[0].axhline(math.pi / 2, color="0.5", lw=0.6)
    axs[0].set_ylabel("Phi (rad)")
    axs[1].plot(tr.t, tr["dphi"], lw=0.7, color="C1")
    axs[1].set_ylabel("dPhi/dt (rad/s)")
    axs[2].step(tr.t, tr["state"], where="post", lw=0.7, color="C2")
    axs[2].set_yticks(range(0, 7))
    axs[2].set_ylabel("state (0 = none)")
    axs[2].set_xlabel("t (s)")
    axs[0].set_title(title)
    return save(fig, path)


def cycle_panels(tr: Trace, cycle: tuple[float, float], cols: list[tuple[str, str]], path: Path, title: str,
                 ylabel: str, ncols: int = 4, hline: float | None = None) -> Path:
    """Small multiples over one stride, against the fraction of the stride."""
    sel = (tr.t >= cycle[0]) & (tr.t <= cycle[1])
    phase = (tr.t[sel] - cycle[0]) / (cycle[1] - cycle[0])
    n = len(cols)
    nrows = math.ceil(n / ncols)
    fig, axs = plt.subplots(nrows, ncols, figsize=(2.2 * ncols, 1.5 * nrows + 0.4), sharex=True, squeeze=False)
    for k, (col, label) in enumerate(cols):
        a = axs[k // ncols][k % ncols]
        a.plot(phase, tr[col][sel], lw=0.8)
        if hline is not None:
            a.axhline(hline, color="0.5", lw=0.6)
        a.set_title(label, fontsize=7)
    for k in range(n, nrows * ncols):
        axs[k // ncols][k % ncols].axis("off")
    fig.suptitle(f"{title} (x: fraction of the stride from right touchdown; y: {ylabel})", fontsize=8)
    return save(fig, path)


def neurons(tr: Trace, path: Path, title: str) -> Path:
    """Fig. 4.7: the 14 neuron outputs over the run."""
    names = tr.prefixed("y_")
    fig, axs = plt.subplots(len(names), 1, figsize=(8, 0.55 * len(names) + 0.6), sharex=True)
    for a, n in zip(axs, names):
        a.plot(tr.t, tr[f"y_{n}"], lw=0.6)
        a.set_ylabel(n, rotation=0, ha="right", fontsize=7)
        a.tick_params(labelsize=6)
    axs[-1].set_xlabel("t (s)")
    axs[0].set_title(title)
    return save(fig, path)


def response(tr: Trace, path: Path, title: str, t0: float, t1: float, every: float | None,
             mark: tuple[float, float] | None, extra: str | None = None, extra_label: str = "",
             extra_scale: float = 1.0) -> Path:
    """Figs. 4.8-4.19: the change (a schedule column, times extra_scale), the global angle and
    its velocity against time, the change shaded; with `every`, a stick figure above them (the
    walkers at their positions along x, every `every` seconds)."""
    rows = (1 if every else 0) + (1 if extra else 0) + 2
    fig = plt.figure(figsize=(9, 1.55 * rows + 0.6))
    gs = fig.add_gridspec(rows, 1, height_ratios=([1.6] if every else []) + [1] * (rows - (1 if every else 0)))
    k = 0
    if every:
        ax = fig.add_subplot(gs[0])
        draw(ax, tr, every, t0, t1)
        ax.axhline(0, color="0.5", lw=0.6)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        k = 1
    sel = (tr.t >= t0) & (tr.t <= t1)
    axes = []
    if extra:
        a = fig.add_subplot(gs[k])
        a.plot(tr.t[sel], tr[extra][sel] * extra_scale, lw=0.8, color="C4")
        a.set_ylabel(extra_label)
        axes.append(a)
        k += 1
    a1 = fig.add_subplot(gs[k], sharex=axes[0] if axes else None)
    a1.plot(tr.t[sel], tr["phi"][sel], lw=0.7)
    a1.set_ylabel("Phi (rad)")
    a2 = fig.add_subplot(gs[k + 1], sharex=a1)
    a2.plot(tr.t[sel], tr["dphi"][sel], lw=0.7, color="C1")
    a2.set_ylabel("dPhi/dt (rad/s)")
    a2.set_xlabel("t (s)")
    axes += [a1, a2]
    axes[0].set_title(title)
    if mark:
        for a in axes:
            a.axvspan(mark[0], max(mark[1], mark[0] + 0.02), color="C3", alpha=0.2, lw=0)
    for a in axes[:-1]:
        a.tick_params(labelbottom=False)
    return save(fig, path)


def stability(points: dict[str, list[dict]], path: Path, title: str, xlabel: str,
              reference: dict[str, tuple[Sequence[float], Sequence[float]]] | None = None, transform=lambda v: v) -> Path:
    """Stable (filled) or not (open) against the swept value, one row per sweep."""
    names = list(points)
    fig, ax = plt.subplots(figsize=(8, 0.5 * len(names) + 1.0))
    for k, name in enumerate(names):
        xs = [transform(p["value"]) for p in points[name]]
        st = [p["stable"] for p in points[name]]
        ax.scatter([x for x, s in zip(xs, st) if s], [k] * sum(st), s=12, color="C2", label="stable" if k == 0 else None)
        ax.scatter([x for x, s in zip(xs, st) if not s], [k] * (len(st) - sum(st)), s=12, facecolors="none",
                   edgecolors="C3", label="not stable" if k == 0 else None)
        if reference and name in reference:
            for kind, (lo, hi), off, c in [("thesis", reference[name][0], 0.22, "C0"), ("Taga", reference[name][1], -0.22, "C1")]:
                ax.plot([lo, hi], [k + off, k + off], color=c, lw=2, alpha=0.6,
                        label=f"{kind} range" if k == 0 else None)
    ax.set_yticks(range(len(names)))
    ax.set_yticklabels(names)
    ax.set_xlabel(xlabel)
    ax.set_title(title)
    ax.legend(fontsize=6, loc="upper right")
    return save(fig, path)


def speed_vs(points: list[dict], path: Path, title: str, xlabel: str, note: str = "") -> Path:
    """A measure against the swept value, every point drawn, with its least-squares line."""
    pts = sorted((p["value"], p["speed"]) for p in points if p.get("speed") is not None)
    xs, ys = [x for x, _ in pts], [y for _, y in pts]
    fig, ax = plt.subplots(figsize=(6, 2.8))
    ax.plot(xs, ys, "o-", ms=3, lw=0.8, label="stable runs")
    if len(xs) >= 2 and max(xs) > min(xs):
        k, b = np.polyfit(xs, ys, 1)
        ax.plot([xs[0], xs[-1]], [k * xs[0] + b, k * xs[-1] + b], "--", color="0.4", lw=0.8,
                label=f"least squares, {k:+.3f} m/s per unit")
    if note:
        ax.text(0.01, 0.03, note, transform=ax.transAxes, fontsize=7, va="bottom")
    lo, hi = (min(ys), max(ys)) if ys else (0.0, 1.0)
    pad = max(0.05, 0.15 * (hi - lo))
    ax.set_ylim(lo - pad, hi + pad)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("mean speed after the change (m/s)")
    ax.set_title(title)
    ax.legend(fontsize=7, loc="upper right")
    return save(fig, path)


def timestep(rows: list[dict], path: Path, title: str) -> Path:
    """Figs. 3.6 and 4.20: how long and how far the walker goes at each time step, per gravity
    mode. The time axis runs from 0 to the runs' length (a run that ends without a fall is drawn
    at its end, not as a dip below it); the second mode is drawn with open markers over the
    first, so that identical results show as both markers on one line."""
    fig, axs = plt.subplots(1, 2, figsize=(8.5, 3.0))
    modes = (("per_body", "C0", "o", "-", 6, "C0"), ("world", "C3", "s", "--", 4, "none"))
    series = {m: sorted((x for x in rows if x["gravity"] == m), key=lambda x: x["dt"]) for m, *_ in modes}
    same = bool(series["per_body"]) and [(x["dt"], x["survived"], x["distance"]) for x in series["per_body"]] == \
        [(x["dt"], x["survived"], x["distance"]) for x in series["world"]]
    length = max([x.get("duration") or x["survived"] for x in rows] or [1.0])
    for mode, c, mk, ls, ms, face in modes:
        r = series[mode]
        if not r:
            continue
        dts = [x["dt"] * 1e3 for x in r]
        label = mode + (" (the same as per_body at every step)" if mode == "world" and same else "")
        for a, key in ((axs[0], "survived"), (axs[1], "distance")):
            a.semilogx(dts, [min(x[key], length) if key == "survived" else x[key] for x in r], marker=mk, ls=ls,
                       color=c, ms=ms, mfc=face, lw=1.0, label=label)
        for x in r:
            if x["outcome"] == "exploded":
                axs[0].plot(x["dt"] * 1e3, min(x["survived"], length), "x", color="k", ms=8, zorder=5)
    axs[0].axhline(length, color="0.5", lw=0.6, ls=":")
    axs[0].text(0.02, length, " run's end", transform=axs[0].get_yaxis_transform(), fontsize=7, va="bottom")
    axs[0].set_ylim(0, length * 1.12)
    axs[1].set_ylim(0, max([x["distance"] for x in rows] + [1.0]) * 1.12)
    axs[0].set_ylabel("time before a fall or explosion (s)")
    axs[1].set_ylabel("distance walked (m)")
    for a in axs:
        a.set_xlabel("time step (ms)")
        a.legend(fontsize=7, loc="lower left")
    fig.suptitle(title, fontsize=9)
    return save(fig, path)


def integrators(rows: list[dict], path: Path, title: str) -> Path:
    """Euler's error against CVODE on the same inputs, by sub-steps per physics step."""
    r = sorted(rows, key=lambda x: x["substeps"])
    fig, axs = plt.subplots(1, 2, figsize=(8, 2.6))
    axs[0].loglog([x["substeps"] for x in r], [x["rms"] for x in r], "o-", ms=3, label="RMS")
    axs[0].loglog([x["substeps"] for x in r], [x["max"] for x in r], "s--", ms=3, label="max")
    axs[0].set_xlabel("Euler sub-steps per physics step")
    axs[0].set_ylabel("|f(u) Euler - f(u) CVODE|")
    axs[0].legend(fontsize=7)
    axs[1].semilogx([x["substeps"] for x in r], [x["speed"] for x in r], "o-", ms=3)
    axs[1].set_xlabel("Euler sub-steps per physics step")
    axs[1].set_ylabel("mean speed (m/s)")
    fig.suptitle(title, fontsize=9)
    return save(fig, path)


def gait_curves(card: dict, checks: dict, path: Path, title: str) -> Path:
    """The gait card's joint angles and vertical ground force over the gait cycle (each foot from
    its own heel strike, mean and SD of the strides) over the human key points of NORMS.md (grey
    boxes, from gait-checks.yaml), at the size of the page."""
    fig, axs = plt.subplots(2, 2, figsize=(7.6, 5.4))
    colors, styles = {"right": "tab:blue", "left": "tab:orange"}, {"right": "-", "left": "--"}
    panels = (("hip", "hip flexion (+) (deg)", checks.get("keypoints", {}).get("hip", []), "deg"),
              ("knee", "knee flexion (deg)", checks.get("keypoints", {}).get("knee", []), "deg"),
              ("ankle", "ankle dorsiflexion (+) (deg)", checks.get("keypoints", {}).get("ankle", []), "deg"),
              ("grf", "vertical ground force (body weights)", checks.get("grf_keypoints", {}).get("vertical", []), "bw"))
    for ax, (what, ylabel, keys, unit) in zip(axs.flat, panels):
        for k in keys:
            (p0, p1), (v0, v1) = k["pct"], k[unit]
            if p1 - p0 < 2:
                p0, p1 = p0 - 1, p1 + 1
            ax.add_patch(Rectangle((p0, v0), p1 - p0, v1 - v0, color="0.6", alpha=0.5, lw=0, zorder=1))
        for side in ("right", "left"):
            blk = (card["grf"][side].get("vertical_curve_avg") if what == "grf"
                   else (card["kinematics"][side].get(what) or {}).get("curve"))
            if not blk or blk.get("mean") is None:
                continue
            mu, sd = np.asarray(blk["mean"], dtype=float), np.asarray(blk["sd"], dtype=float)
            x = np.linspace(0, 100, len(mu))
            ax.fill_between(x, mu - sd, mu + sd, color=colors[side], alpha=0.2, lw=0, zorder=2)
            ax.plot(x, mu, color=colors[side], ls=styles[side], lw=1.3, zorder=3, label=f"{side} foot")
            off = ((card.get("stance") or {}).get(side) or {}).get("toe_off_pct", {}).get("mean")
            if off is not None:
                ax.axvline(off, color=colors[side], ls=":", lw=0.9)
        ax.axhline(1.0 if what == "grf" else 0.0, color="k", lw=0.5, ls="--" if what == "grf" else "-")
        ax.set_xlim(0, 100)
        ax.set_ylabel(ylabel)
        ax.set_xlabel("gait cycle (% from that foot's heel strike)")
    axs[0][0].add_patch(Rectangle((0, 0), 0, 0, color="0.6", alpha=0.5, label="human key points"))
    axs[0][0].plot([], [], "k:", lw=0.9, label="toe off")
    fig.legend(*axs[0][0].get_legend_handles_labels(), loc="upper center", ncol=4, fontsize=7.5, frameon=False,
               bbox_to_anchor=(0.5, 0.955))
    fig.suptitle(title, fontsize=9)
    return save(fig, path, rect=(0, 0, 1, 0.92))
