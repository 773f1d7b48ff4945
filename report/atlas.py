"""The report's "Taga's adaptability": figures and table rows from the atlas (pipeline/taga/sweeps/atlas.py,
results/atlas/<walker>/atlas.json), beside what Taga (1995 Part II) and the thesis report.

`section(atlases, folder)` takes the atlas.json dicts by walker and returns {figures: [paths],
rows: [table rows], causes: [rows], sensitivity: [rows], html: str}; report/build.py wires it."""
from __future__ import annotations

import html
from pathlib import Path
from typing import Any

import matplotlib.pyplot as plt

plt.switch_backend("Agg")

# What the sources report (params/sources/REFERENCE_RESULTS.md, report/reference.yaml's source):
# Taga 1995 Part II in words; the thesis (chapter 4) with its numbers where it gives them.
CLAIMS = {
    "push": {"taga": "robust against mechanical perturbations (Part II)",
             "thesis": "200 N for 0.1 s at the HAT, forward and backward, survived (4.4.1)"},
    "mass": {"taga": "robust against loads with a mass (Part II)",
             "thesis": "+15 kg (147.15 N) on the pelvis: gait about unchanged (4.4.2)"},
    "slope": {"taga": "robust against uneven terrain (Part II)",
              "thesis": "up and down slopes walked, sudden at x = 14 m and over a 5 s ramp; its limits only in "
                        "Figs. 4.9-4.13, no number in the text (4.2)"},
    "u0": {"taga": "speed controlled by the single tonic input u0 (Part II)", "thesis": "not tested"},
}
VERDICT_N = 200.0


def fmt(v: Any, unit: str = "", nd: int = 2) -> str:
    """A value for a table: - for none, yes or no, a float to nd decimals without trailing zeros
    (a whole number keeps its own: 90 stays 90), then the unit."""
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        s = f"{v:.{nd}f}"
        return (s.rstrip("0").rstrip(".") if "." in s else s) + unit
    return f"{v}{unit}"


def push_figure(atlases: dict[str, dict], path: Path) -> Path:
    """The smallest fatal push against the phase, forward and backward, each walker; 200 N marked."""
    fig, axes = plt.subplots(1, 2, figsize=(8.0, 3.0), sharey=True)
    for ax, d in zip(axes, ("forward", "backward")):
        for w, a in atlases.items():
            lines = {n: v for n, v in (a.get("push") or {}).get("lines", {}).items() if n.startswith(d)}
            if not lines:
                continue
            cap = a["settings"]["push_max"]
            ph = [v["phase"] for v in lines.values()]
            f = [cap if v["smallest_fatal"] is None else v["smallest_fatal"] for v in lines.values()]
            ln, = ax.plot(ph, f, "o-", ms=3, label=w)
            odd = [(p, y) for p, y, v in zip(ph, f, lines.values()) if not v["monotone"]]
            if odd:
                ax.plot(*zip(*odd), "x", color=ln.get_color(), ms=7, label=f"{w}: not monotone")
        ax.axhline(VERDICT_N, color="k", ls="--", lw=1, label="thesis 4.4.1: 200 N survived")
        ax.set_title(f"pushed {d} (0.1 s at the HAT)")
        ax.set_xlabel("phase of the stride (from the right heel strike)")
    axes[0].set_ylabel("smallest fatal push (N)")
    axes[1].legend(fontsize=6, loc="upper right")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def u0_figure(atlases: dict[str, dict], path: Path) -> Path:
    """Speed and stride period against u0 (set at the cycle's time), the points that walk."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(8.0, 3.0))
    for w, a in atlases.items():
        pts = [p for p in (a.get("u0") or {}).get("points", []) if p["survived"]]
        if not pts:
            continue
        u = [p["u0"] for p in pts]
        a1.plot(u, [p["mean_speed"] for p in pts], "o-", ms=3, label=w)
        a2.plot(u, [p["stride_period"] for p in pts], "o-", ms=3, label=w)
        fell = [p["u0"] for p in a["u0"]["points"] if not p["survived"]]
        if fell:  # a rug along the bottom, in axes coordinates
            a1.plot(fell, [0.03 + 0.04 * len(a1.lines) / 2] * len(fell), "x", ms=5, color=a1.lines[-1].get_color(),
                    transform=a1.get_xaxis_transform())
    a1.set_xlabel("u0")
    a1.set_ylabel("mean speed (m/s)")
    a2.set_xlabel("u0")
    a2.set_ylabel("stride period (s)")
    a1.set_title("speed against u0 (x: falls)")
    a2.set_title("stride against u0")
    a1.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def rows(atlases: dict[str, dict]) -> list[dict]:
    """One row per measure: the walkers' numbers beside Taga's and the thesis's words."""
    out: list[dict] = []

    def add(measure: str, claim: str, per: dict[str, str]) -> None:
        out.append({"measure": measure, **per, "taga": CLAIMS[claim]["taga"], "thesis": CLAIMS[claim]["thesis"]})

    for d in ("forward", "backward"):
        add(f"push {d}: smallest fatal (N), phase", "push",
            {w: (f"{fmt(a['push']['directions'][d]['smallest_fatal'], ' N')} at "
                 f"{', '.join(str(i) for i in a['push']['directions'][d]['at_phases']) or '-'}/{a['push']['directions'][d]['phases']}")
             for w, a in atlases.items() if a.get("push")})
        add(f"push {d}: median fatal (N)", "push",
            {w: fmt(a["push"]["directions"][d]["median_fatal"], " N") for w, a in atlases.items() if a.get("push")})
        add(f"push {d}: phases surviving 200 N", "push",
            {w: f"{a['push']['directions'][d]['survived_at_verdict']} of {a['push']['directions'][d]['phases']}"
             for w, a in atlases.items() if a.get("push")})
        add(f"push {d}: survival monotone in force", "push",
            {w: fmt(a["push"]["directions"][d]["monotone"]) for w, a in atlases.items() if a.get("push")})
    for k, label in (("sudden-up", "slope up, sudden"), ("sudden-down", "slope down, sudden"),
                     ("ramp-up", "slope up, 5 s ramp"), ("ramp-down", "slope down, 5 s ramp")):
        add(f"{label}: largest walked (deg)", "slope",
            {w: fmt(a["slope"][k]["limit_deg"], " deg") for w, a in atlases.items() if a.get("slope")})
    add("added pelvis mass: largest (kg); 15 kg", "mass",
        {w: f"{fmt(a['mass']['limit_kg'], ' kg')}; 15 kg {'walks' if a['mass']['verdict_survived'] else 'falls'}"
         for w, a in atlases.items() if a.get("mass")})
    add("downward force on the pelvis: largest (N); 147.15 N", "mass",
        {w: f"{fmt(a['force']['limit_n'], ' N')}; 147 N {'walks' if a['force']['verdict_survived'] else 'falls'}"
         for w, a in atlases.items() if a.get("force")})
    add("u0: range that walks; speed over it (m/s)", "u0", {w: _u0_text(a["u0"]) for w, a in atlases.items() if a.get("u0")})
    return out


def _u0_text(u: dict) -> str:
    r = u.get("walks")
    if not r:
        return "the base u0 does not walk"
    sp = [p["mean_speed"] for p in u["points"] if r[0] <= p["u0"] <= r[1] and p["mean_speed"] is not None]
    return f"u0 {r[0]:g}-{r[1]:g}; {min(sp):.2f}-{max(sp):.2f} m/s" if sp else f"u0 {r[0]:g}-{r[1]:g}"


def cause_rows(atlases: dict[str, dict]) -> list[dict]:
    out = []
    for w, a in atlases.items():
        base = (a.get("baseline") or {}).get("measures") or {}
        for c in a.get("causes") or []:
            m, e = c.get("measures"), c.get("effect")
            out.append({"walker": w, "cause": c["cause"], "change": c.get("change") or "-",
                        "push_mean": "-" if not m or "push_mean" not in m else f"{m['push_mean']:.0f} ({e['push_mean']:+.0f})",
                        "push_min": "-" if not m or "push_min" not in m else f"{m['push_min']:.0f} ({e['push_min']:+.0f})",
                        "slope_up": "-" if not m else f"{m['slope_up_deg']:g} ({e['slope_up_deg']:+g})",
                        "slope_down": "-" if not m else f"{m['slope_down_deg']:g} ({e['slope_down_deg']:+g})",
                        "note": c.get("note") or "", "baseline_push_mean": base.get("push_mean")})
    return out


def sensitivity_rows(atlases: dict[str, dict]) -> list[dict]:
    out = []
    for w, a in atlases.items():
        for k, r in enumerate(a.get("sensitivity_ranked") or []):
            bf = r.get("by_factor") or {}
            out.append({"walker": w, "rank": k + 1, "parameter": r["parameter"], "group": r["group"],
                        "push_mean": f"{r['push_mean']:.0f}", "slope_deg": f"{r['slope_deg']:g}",
                        "by_factor": "; ".join(f"x{f}: push {v['push_mean']:+.0f} N, up {v['slope_up_deg']:+g}, "
                                               f"down {v['slope_down_deg']:+g} deg" for f, v in bf.items()),
                        "lost_cycle": ", ".join(f"x{f}" for f in r["lost_cycle"])})
    return out


def _held(h: dict) -> dict:
    if not h or not h.get("walks"):
        return {"push_fw": "-", "push_bw": "-", "slopes": "the changed walk fell", "mass": "-"}
    n = h["push_200_lines"]
    walked = [k for k, ok in h["slope_3deg"].items() if ok]
    return {"push_fw": f"{h['push_200_survived']['forward']} of {n}", "push_bw": f"{h['push_200_survived']['backward']} of {n}",
            "slopes": ", ".join(walked) or "none", "mass": "walks" if h["mass_15kg"] else "falls"}


def leader_rows(atlases: dict[str, dict]) -> list[dict]:
    """The held-out checks of each walker and of its sensitivity's leaders (atlas.json `leaders`)."""
    out = []
    for w, a in atlases.items():
        ld = a.get("leaders")
        if not ld:
            continue
        out.append({"walker": w, "parameter": "the walker itself", "factor": "-", "gain": "-", **_held(ld["walker"])})
        for r in ld["leaders"]:
            out.append({"walker": w, "parameter": r["parameter"], "factor": f"x{r['factor']:g}",
                        "gain": f"{r['push_mean_change']:+.0f}", **_held(r["held_out"])})
    return out


def table(rows_: list[dict], cols: list[tuple[str, str]]) -> str:
    """An HTML table of rows (dicts) by columns (key, heading), every cell escaped."""
    head = "".join(f"<th>{html.escape(t)}</th>" for _, t in cols)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(str(r.get(k, '')))}</td>" for k, _ in cols) + "</tr>" for r in rows_)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def section(atlases: dict[str, dict], folder: Path) -> dict:
    """The figures (written into `folder`), the table rows and the section's HTML."""
    folder.mkdir(parents=True, exist_ok=True)
    figs = [push_figure(atlases, folder / "atlas-push.png"), u0_figure(atlases, folder / "atlas-u0.png")]
    r, c, s = rows(atlases), cause_rows(atlases), sensitivity_rows(atlases)
    walkers = list(atlases)
    rule = next(iter(atlases.values()))["survival_rule"] if atlases else ""
    parts = [f"<p>Survived: {html.escape(rule)}.</p>",
             table(r, [("measure", "measure"), *[(w, w) for w in walkers], ("taga", "Taga 1995 Part II"),
                        ("thesis", "thesis")])]
    parts += [f'<img src="{html.escape(f.name)}" alt="{html.escape(f.stem)}">' for f in figs]
    if c:
        parts.append(table(c, [("walker", "walker"), ("cause", "cause"), ("change", "change"),
                                ("push_mean", "mean fatal push, 4 phases x 2 (N, change)"),
                                ("push_min", "least fatal push (N, change)"),
                                ("slope_up", "sudden slope up (deg, change)"),
                                ("slope_down", "sudden slope down (deg, change)"), ("note", "note")]))
    if s:
        parts.append(table(s, [("walker", "walker"), ("rank", "rank"), ("parameter", "parameter"), ("group", "group"),
                                ("push_mean", "largest |change| of the mean fatal push (N)"),
                                ("slope_deg", "largest |change| of a slope limit (deg)"),
                                ("by_factor", "per factor"), ("lost_cycle", "no cycle at")]))
    ld = leader_rows(atlases)
    if ld:
        st = next(iter(atlases.values()))["settings"]
        n, sl, kg = fmt(st.get("verdict_force"), " N"), fmt(st.get("verdict_slope"), " deg"), fmt(st.get("verdict_mass"), " kg")
        parts.append("<p>The sensitivity's leaders at their better factor, on the checks the cheap measures leave out: "
                     f"{n} at each of {st.get('phases')} phases, {sl} slopes up and down (sudden, and over a "
                     f"{fmt(st.get('ramp'), ' s')} ramp), {kg} at the pelvis.</p>")
        parts.append(table(ld, [("walker", "walker"), ("parameter", "parameter"), ("factor", "factor"),
                                 ("gain", "change of the mean fatal push (N)"), ("push_fw", f"{n} forward"),
                                 ("push_bw", f"{n} backward"), ("slopes", f"{sl} slopes walked"), ("mass", kg)]))
    return {"figures": figs, "rows": r, "causes": c, "sensitivity": s, "leaders": ld, "html": "\n".join(parts)}


if __name__ == "__main__":  # python -m report.atlas OUTDIR atlas.json...
    import json
    import sys

    outdir = Path(sys.argv[1])
    at = {(d := json.loads(Path(f).read_text()))["walker"]: d for f in sys.argv[2:]}
    res = section(at, outdir)
    (outdir / "atlas.html").write_text(res["html"])
    print("\n".join(map(str, res["figures"])))
