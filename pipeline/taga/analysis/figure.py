"""The gait card's figure (gait.png): the joint angles and ground forces over the cycle against
the human bands, the torques by term, the checks' table; and how a check's value and band are
written (the figure's table, the command's lines, the report's card)."""
from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Rectangle

from pipeline.taga.analysis.bands import KEYPOINT_SD_DEG, OBJECTIVE, corridor, verdict_line
from pipeline.taga.analysis.card import NPCT, SIDES


def fmt_number(x: Any) -> str:
    if x is None:
        return "n/a"
    ax = abs(x)
    return f"{x:.3f}" if ax < 1 else f"{x:.2f}" if ax < 10 else f"{x:.1f}" if ax < 100 else f"{x:.0f}"


def short_key(k: str) -> str:
    k = k.split(".")[0]
    return {"right": "R", "left": "L"}.get(k, k)


def fmt_value(v: Any, band: list | None = None) -> str:
    """A check's value: one number, both feet, or for more keys the worst against the band."""
    if not isinstance(v, dict):
        return fmt_number(v)
    if len(v) <= 2 or band is None:
        return "  ".join(f"{short_key(k)} {fmt_number(x)}" for k, x in v.items())
    nums = {k: x for k, x in v.items() if isinstance(x, (int, float))}
    if len(nums) < len(v):
        bad = next(k for k in v if k not in nums)
        return f"{short_key(bad)} n/a"
    lo, hi = band

    def off(x: float) -> float:   # how far outside the band (negative: how far inside the nearer end)
        d = []
        if lo is not None:
            d.append(lo - x)
        if hi is not None:
            d.append(x - hi)
        return max(d) if d else 0.0
    worst = max(nums, key=lambda k: off(nums[k]))
    return f"worst {short_key(worst)} {fmt_number(nums[worst])} (of {len(v)})"


def fmt_band(b: list) -> str:
    """A band's ends at one precision, two significant digits of its width (97 - 116, 1.00 - 1.50);
    an open band's end to 4 significant digits."""
    lo, hi = b
    if lo is not None and hi is not None:
        if lo == hi:
            return f"{lo:.4g}"
        d = min(3, max(0, 1 - math.floor(math.log10(abs(hi - lo)))))
        return f"{lo:.{d}f} - {hi:.{d}f}"
    return f">= {lo:.4g}" if lo is not None else f"<= {hi:.4g}"


def plot(card: dict[str, Any], checks: dict[str, Any], rows: list[dict[str, Any]], out: Path) -> None:
    plt.switch_backend("Agg")  # files only, whatever display the machine has

    x = np.linspace(0, 100, NPCT)
    fig = plt.figure(figsize=(17, 21))
    gs = fig.add_gridspec(4, 3, height_ratios=[1, 1, 1, 2.6], hspace=0.42, wspace=0.22)
    colors = {"right": "tab:blue", "left": "tab:orange"}
    styles = {"right": "-", "left": "--"}
    titles = {"hip": "hip flexion (+) / extension (-)", "knee": "knee flexion",
              "ankle": "ankle dorsiflexion (+) / plantarflexion (-)"}
    kp = checks.get("keypoints", {})
    for i, joint in enumerate(("hip", "knee", "ankle")):
        ax = fig.add_subplot(gs[0, i])
        if kp.get(joint):
            cx, clo, chi = corridor(kp[joint], "deg", KEYPOINT_SD_DEG)
            ax.fill_between(cx, clo, chi, color="0.8", alpha=0.6, lw=0, zorder=0)
        for k in kp.get(joint, []):
            (p0, p1), (d0, d1) = k["pct"], k["deg"]
            if p1 - p0 < 2:
                p0, p1 = p0 - 1, p1 + 1
            ax.add_patch(Rectangle((p0, d0), p1 - p0, d1 - d0, color="0.55", alpha=0.45, lw=0, zorder=1))
        for side in SIDES:
            blk = card["kinematics"][side].get(joint)
            if not blk:
                continue
            mu, sd = np.array(blk["curve"]["mean"]), np.array(blk["curve"]["sd"])
            ax.fill_between(x, mu - sd, mu + sd, color=colors[side], alpha=0.2, lw=0, zorder=2)
            ax.plot(x, mu, color=colors[side], lw=1.6, zorder=3, ls=styles[side],
                    label=f"{side} (n={len(card['analysis']['strides'][side])}, mean +- SD)")
            off = card["stance"][side]["toe_off_pct"]["mean"]
            if off is not None:
                ax.axvline(off, color=colors[side], ls=":", lw=1)
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xlim(0, 100)
        ax.set_title(titles[joint], fontsize=11)
        ax.set_xlabel("gait cycle (% from heel strike)")
        ax.set_ylabel("angle (deg)")
        ax.grid(alpha=0.3)
        if i == 0:
            ax.add_patch(Rectangle((0, 0), 0, 0, color="0.55", alpha=0.45, label="human key points, mean (NORMS.md)"))
            ax.add_patch(Rectangle((0, 0), 0, 0, color="0.8", alpha=0.6,
                                   label="human band over the cycle (key points +- SD, joined)"))
            ax.plot([], [], "k:", lw=1, label="toe off (mean)")
            fig.legend(*ax.get_legend_handles_labels(), loc="upper center", ncol=4, fontsize=9,
                       bbox_to_anchor=(0.5, 0.955), frameon=False)
    gk = checks.get("grf_keypoints", {})
    for i, (key, name) in enumerate((("vertical", "vertical ground force"), ("horizontal", "horizontal ground force"))):
        ax = fig.add_subplot(gs[1, i])
        if gk.get(key):
            cx, clo, chi = corridor(gk[key], "bw", 0.0, wrap=False, anchors=[(0.0, 0.0), (60.0, 0.0), (100.0, 0.0)])
            ax.fill_between(cx, clo, chi, color="0.8", alpha=0.6, lw=0, zorder=0, label="human band (NORMS.md, joined)")
        for k in gk.get(key, []):
            (p0, p1), (b0, b1) = k["pct"], k["bw"]
            ax.add_patch(Rectangle((p0, b0), p1 - p0, b1 - b0, color="0.55", alpha=0.45, lw=0, zorder=1))
        for side in SIDES:
            c = card["grf"][side][f"{key}_curve_avg"]
            mu, sd = np.array(c["mean"]), np.array(c["sd"])
            ax.fill_between(x, mu - sd, mu + sd, color=colors[side], alpha=0.2, lw=0)
            ax.plot(x, mu, color=colors[side], lw=1.6, ls=styles[side], label=f"{side} foot")
        ax.axhline(0, color="k", lw=0.5)
        if key == "vertical":
            ax.axhline(1.0, color="k", lw=0.5, ls="--")
        ax.set_xlim(0, 100)
        win = card["analysis"]["force_average_window"] * 1000
        ax.set_title(f"{name} ({win:.0f} ms average), own foot's cycle", fontsize=11)
        ax.set_xlabel("gait cycle (% from that foot's heel strike)")
        ax.set_ylabel("force (body weights)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    ax = fig.add_subplot(gs[1, 2])
    tq = card["torques"]
    names = list(tq)
    pos = np.arange(len(names))
    w = 0.27
    for k, (term, col, lab) in enumerate((("rhythmic_rms", "tab:green", "rhythmic Tr"),
                                          ("impedance_rms", "tab:purple", "impedance Ti"),
                                          ("passive_rms", "tab:red", "passive limit Tp"))):
        ax.bar(pos + (k - 1) * w, [tq[n][term] or 0 for n in names], w, color=col, label=lab)
    ax.plot(pos, [tq[n]["rms"] for n in names], "kD", ms=5, label="total T")
    ax.set_xticks(pos, names, rotation=30, fontsize=8)
    ax.set_ylabel("torque RMS (N m)")
    ax.set_title("joint torque RMS by term (analysed strides)", fontsize=11)
    ax.grid(alpha=0.3, axis="y")
    ax.set_ylim(0, ax.get_ylim()[1] * 1.3)
    ax.legend(fontsize=8, ncol=2, loc="upper left", framealpha=0.9)
    ax = fig.add_subplot(gs[2, 0])
    hip = kp.get("hip")
    if hip:
        cx, clo, chi = corridor(hip, "deg", KEYPOINT_SD_DEG)
        ax.fill_between(cx, clo, chi, color="0.8", alpha=0.6, lw=0, zorder=0, label="human hip band (NORMS.md)")
    for side in SIDES:
        th = (card.get("thigh_space") or {}).get(side)
        if not th:
            continue
        mu = np.array(th["curve"]["mean"])
        ax.plot(x, mu, color=colors[side], ls=styles[side], lw=1.6, label=f"{side} thigh in space")
        blk = card["kinematics"][side].get("hip")
        if blk:
            ax.plot(x, blk["curve"]["mean"], color=colors[side], ls=":", lw=1.0, label=f"{side} hip joint angle")
        ext = (th.get("hip_limit_deg") or {}).get("extension")
        if ext is not None and side == "right":
            ax.axhline(ext, color="tab:red", lw=1, ls="-.", label="hip's passive extension limit")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlim(0, 100)
    ax.set_title("thigh in space (pelvis upright), hip's limit", fontsize=11)
    ax.set_xlabel("gait cycle (% from heel strike)")
    ax.set_ylabel("flexion (+) (deg)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7.5, loc="best")
    ax = fig.add_subplot(gs[2, 1])
    for side in SIDES:
        sh = (card["grf"][side].get("stance_shape") or {})
        if not sh:
            continue
        for k, mk in (("first_peak", "^"), ("trough", "v"), ("second_peak", "^")):
            if sh[k]["mean"] is not None:
                ax.plot(sh[f"{k}_at_pct"]["mean"], sh[k]["mean"], mk, color=colors[side], ms=8)
    band = {r["id"]: r["band"] for r in rows}
    for cid, pid, lab in (("vertical_first_hump", "vertical_first_hump_timing", "first hump"),
                          ("vertical_trough", "vertical_trough_timing", "trough"),
                          ("vertical_second_hump", "vertical_second_hump_timing", "second hump")):
        if cid in band and pid in band:
            (p0, p1), (b0, b1) = band[pid], band[cid]
            ax.add_patch(Rectangle((p0, b0), p1 - p0, b1 - b0, color="0.55", alpha=0.45, lw=0))
            ax.text(0.5 * (p0 + p1), b1 + 0.02, lab, ha="center", fontsize=8)
    ax.set_xlim(0, 100)
    ax.set_title("vertical force: humps, trough vs check bands", fontsize=11)
    ax.set_xlabel("% of stance (heel strike to toe off)")
    ax.set_ylabel("force (body weights)")
    ax.grid(alpha=0.3)
    ax = fig.add_subplot(gs[3, :])
    ax.axis("off")
    lines = [f"{'check':50s} {'value':>28s}   {'band':>17s} {'unit':13s} verdict"]
    for kind in OBJECTIVE:
        lines.append(f"-- {kind.replace('_', '-')} checks" + (" (a calibration may score them)" if kind == "allowed"
                                                             else " (no calibration scores them)"))
        for r in rows:
            if r["objective"] == kind:
                lines.append(f"{r['label'][:50]:50s} {fmt_value(r['value'], r['band'])[:28]:>28s}   "
                             f"{fmt_band(r['band']):>17s} {r['unit'][:13]:13s} {'pass' if r['pass'] else 'FAIL'}")
    lines.append(verdict_line(rows))
    ax.text(0.0, 1.0, "\n".join(lines), family="monospace", fontsize=8.6, va="top", ha="left",
            transform=ax.transAxes)
    st, tr = card["spatiotemporal"], card.get("trunk", {})
    info = [f"speed {fmt_value(st['speed']['mean'])} m/s", f"cadence {fmt_value(st['cadence']['mean'])} steps/min",
            f"stride {fmt_value(st['stride_length']['mean'])} m in {fmt_value(st['stride_time']['mean'])} s",
            f"body {card['body']['mass']:.1f} kg, {card['body']['height'] or float('nan'):.2f} m",
            f"positive work {fmt_value(card['energetics']['positive_work']['mean'])} J/stride",
            f"trunk pitch range {fmt_value(tr.get('pitch_range', {}).get('mean'))} deg",
            f"CoM vertical excursion {fmt_value(card['com']['vertical_excursion']['mean'])} m",
            f"peak joint torque {fmt_value(card['torques_summary']['peak_per_kg'])} N m/kg "
            f"({card['torques_summary']['peak_joint']})",
            "filter torque RMS: " + ("n/a (no Tf_ column)" if card["filter_torque"]["rms"] is None else
                                     ", ".join(f"{k} {v:.1f}" for k, v in card["filter_torque"]["rms"].items())[:40]),
            f"trace every {card['analysis']['trace_every'] * 1000:.2f} ms"]
    ax = fig.add_subplot(gs[2, 2])
    ax.axis("off")
    ax.text(0.0, 1.0, "\n".join(info), family="monospace", fontsize=8.6, va="top", ha="left", transform=ax.transAxes)
    a = card["analysis"]
    shown = "/".join(Path(card["run"]).parts[-2:])  # scenario/key, not the folder it sits in
    fig.suptitle(f"Gait card: {card['model']} ({shown}), last {len(a['strides']['right'])} strides "
                 f"from t = {a['from']:g} s", fontsize=13)
    part = out.with_name(out.name + ".part")
    fig.savefig(part, dpi=90, format="png", bbox_inches="tight")
    plt.close(fig)
    os.replace(part, out)
