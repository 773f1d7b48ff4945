"""The report's search toward Taga's adaptability (pipeline/taga/sweeps/robust.py, <results>/robust/robust.json):
how far the printed model's own named parameters, each inside Taga's robustness range, move it
toward the 200 N pushes, the 15 kg load and the 3 degree slopes, and which target binds.

`summary(r)` gives numbers.json `robust`; `html(r)` the section's tables. Every number is read
from robust.json."""
from __future__ import annotations

import html as H
from typing import Any

from report import atlas as RA

KINDS = {"connections": "neural connections", "sensory": "sensory input", "impedance": "impedance",
         "rhythmic": "rhythmic controller", "time": "time constants", "ground": "ground (no range of Taga's)",
         "passive": "passive torques (no range of Taga's)"}


def _f(v: Any, nd: int = 3) -> str:
    return RA.fmt(v, nd=nd)


def printed_factor(r: dict, name: str, f: float) -> float:
    """A walker's factor as a factor of the printed value (the ranges' terms)."""
    base = next((i["base"] for i in r.get("items") or [] if i["name"] == name), 1.0)
    return round(f * base, 4)


def factors_text(r: dict, factors: dict[str, float]) -> str:
    if not factors:
        return "none (the walker itself)"
    return "; ".join(f"{n} x{printed_factor(r, n, f):g}" for n, f in factors.items())


def binds(rec: dict, targets: dict) -> list[str]:
    """The cheap targets a scored record misses."""
    if not rec.get("ok"):
        return ["not scored: " + str(rec.get("why"))]
    m = rec["measures"]
    out = []
    short = [k for k, v in m["push"].items() if v is not None and v <= targets["push_n"]]
    if short:
        out.append(f"push lines fatal at or below {targets['push_n']:g} N: {len(short)} of {len(m['push'])}"
                   f" (least {m['push_min']:g} N)")
    for d in ("up", "down"):
        if m[f"slope_{d}_deg"] < targets["slope_deg"]:
            out.append(f"slope {d} {m[f'slope_{d}_deg']:g} deg < {targets['slope_deg']:g}")
    if not rec.get("mass_15kg"):
        out.append(f"{targets['mass_kg']:g} kg at the pelvis falls")
    return out


def verify_summary(v: dict | None) -> dict | None:
    if not v:
        return None
    if not v.get("walks"):
        return {"walks": False}
    n = v.get("push_200_lines")
    return {"walks": True, "push_200": {d: f"{k} of {n}" for d, k in v["push_200_survived"].items()},
            "targets": v["targets"],
            "slope_3deg": v["slope_3deg"], "mass_15kg": v["mass_15kg"], "knockouts_fall": v["knockouts_fall"],
            "reached": (all(k == n for k in v["push_200_survived"].values()) and all(v["slope_3deg"].values())
                        and bool(v["mass_15kg"]))}


def summary(r: dict) -> dict:
    b = r["best"]["record"]
    base = r["baseline"]
    out = {"model": r["model"], "best": factors_text(r, r["best"]["factors"]), "moved": len(r["best"]["factors"]),
            "score": b.get("score"), "baseline_score": base.get("score"),
            "push_mean": (b.get("measures") or {}).get("push_mean"),
            "baseline_push_mean": (base.get("measures") or {}).get("push_mean"),
            "binds": binds(b, r["targets"]), "verify": verify_summary(r.get("verify")),
            "evaluations": r["runs"]["evaluations"], "runs": r["runs"]["count"]}
    for part in ("beyond", "starting"):
        by = r.get(part)
        if by:
            bb = by["best"]["record"]
            out[part] = {"best": factors_text(r, by["best"]["factors"]), "score": bb.get("score"),
                         "push_mean": (bb.get("measures") or {}).get("push_mean"), "binds": binds(bb, r["targets"]),
                         "verify": verify_summary(by.get("verify"))}
    return out


def single_rows(r: dict, part: dict | None = None) -> list[dict]:
    """Per item its best factor alone, and how many of its grid points were not scored (why)."""
    part = part or r
    by: dict[str, list[dict]] = {}
    for s in part.get("singles") or []:
        by.setdefault(s["item"], []).append(s)
    rows = []
    for it in part.get("items") or []:
        pts = by.get(it["name"], [])
        scored = [p for p in pts if p.get("ok")]
        best = max(scored, key=lambda p: (p["score"], p["tie"])) if scored else None
        why: dict[str, int] = {}
        for p in pts:
            if not p.get("ok"):
                w = str(p.get("why") or "")
                w = (f"speed or stride off by > {100 * r['search']['tolerance']:g} %" if "% from the walker" in w
                     else w.split(" (")[0])
                why[w] = why.get(w, 0) + 1
        m = (best or {}).get("measures") or {}
        lo, hi = it["bounds"]
        rows.append({"item": it["name"], "kind": KINDS.get(it["kind"], it["kind"]),
                     "range": f"x{lo * it['base']:g} .. x{hi * it['base']:g}",
                     "best": f"x{best['factor'] * it['base']:g}" if best else "-",
                     "score": _f(best["score"]) if best else "-", "push_mean": _f(m.get("push_mean"), 1),
                     "push_min": _f(m.get("push_min"), 0),
                     "slopes": f"+{_f(m.get('slope_up_deg'))} / -{_f(m.get('slope_down_deg'))}" if m else "-",
                     "mass": _f(best.get("mass_15kg")) if best else "-",
                     "unscored": "; ".join(f"{k}: {v}" for k, v in why.items()) or "-",
                     "points": len(pts)})
    rows.sort(key=lambda x: -float(x["score"]) if x["score"] != "-" else 1.0)
    return rows


def html(r: dict) -> str:
    s = summary(r)
    t = r["targets"]
    lines = len(((r["baseline"].get("measures") or {}).get("push")) or {})
    parts = [f"<p>The search moves only named parameters of {H.escape(r['model'])}, each inside Taga's Part I range of the "
             f"printed value, from its cycle; objective: the mean over {lines} push lines of min(fatal, {t['push_n']:g} N) / "
             f"{t['push_n']:g} N, plus the slope limits up and down capped at {t['slope_deg']:g} deg, plus "
             f"{t['mass_kg']:g} kg survived (4 when every target holds); a candidate whose gait does not converge again "
             f"or whose speed or stride moves more than {100 * r['search']['tolerance']:g} % is not scored. "
             f"{s['evaluations']} candidates, {s['runs']} runs. The walker scores {_f(s['baseline_score'])} "
             f"(mean fatal push {_f(s['baseline_push_mean'], 1)} N); the best, {H.escape(s['best'])}, "
             f"{_f(s['score'])} (mean fatal push {_f(s['push_mean'], 1)} N).</p>"]
    parts.append(RA.table(single_rows(r), [("item", "item"), ("kind", "group"), ("range", "Taga's range (printed values)"),
                                          ("best", "best alone"), ("score", "score"), ("push_mean", "mean fatal push (N)"),
                                          ("push_min", "least (N)"), ("slopes", "sudden slopes (deg)"),
                                          ("mass", f"{t['mass_kg']:g} kg"), ("unscored", "grid points not scored"), ("points", "points")]))
    steps = [{"step": x["step"], "factors": factors_text(r, x["factors"]), "score": _f(x.get("score")),
              "push": _f(x.get("tie"), 1)} for x in r.get("steps") or []]
    parts.append(RA.table(steps, [("step", "step"), ("factors", "factors (of the printed values)"), ("score", "score"),
                                ("push", "mean fatal push (N)")]))
    parts.append(held_out(s["verify"], s["binds"], "the best"))
    by = r.get("beyond")
    if by:
        b = s["beyond"]
        parts.append("<h4>Beyond Taga's ranges (a separate step)</h4><p>The same search over numbers Taga gives no "
                     f"robustness range for, from the best above: the best, {H.escape(b['best'])}, scores "
                     f"{_f(b['score'])} (mean fatal push {_f(b['push_mean'], 1)} N).</p>")
        parts.append(RA.table(single_rows(r, by), [("item", "item"), ("kind", "group"), ("best", "best added"),
                                                 ("score", "score"), ("push_mean", "mean fatal push (N)"),
                                                 ("push_min", "least (N)"), ("slopes", "sudden slopes (deg)"),
                                                 ("mass", f"{t['mass_kg']:g} kg"), ("unscored", "grid points not scored")]))
        parts.append(held_out(b["verify"], b["binds"], "the best beyond the ranges"))
    st = r.get("starting")
    if st:
        b = s["starting"]
        refused = sum(1 for x in st.get("singles") or [] if "Appendix K" in str(x.get("why") or ""))
        parts.append("<h4>Walking from Taga's start (Appendix K) as a constraint</h4><p>The best above does not walk "
                     "from Taga's initial state, so it cannot be a walker file; the same search with that as a hard "
                     f"constraint (the changes from t = 0, the gait converged by the cycle's time; {refused} single "
                     f"changes refused by it): the best, {H.escape(b['best'])}, scores {_f(b['score'])} "
                     f"(mean fatal push {_f(b['push_mean'], 1)} N).</p>")
        steps = [{"step": x["step"], "factors": factors_text(r, x["factors"]), "score": _f(x.get("score")),
                  "push": _f(x.get("tie"), 1)} for x in st.get("steps") or []]
        parts.append(RA.table(steps, [("step", "step"), ("factors", "factors (of the printed values)"), ("score", "score"),
                                    ("push", "mean fatal push (N)")]))
        parts.append(held_out(b["verify"], b["binds"], "the best that walks from Appendix K"))
    return "\n".join(p for p in parts if p)


def held_out(v: dict | None, bind: list[str], what: str) -> str:
    """The held-out checks' paragraph of a best candidate."""
    if v and v.get("walks"):
        sl = ", ".join(f"{k} {'walks' if ok else 'falls'}" for k, ok in v["slope_3deg"].items())
        ko = ", ".join(f"{k} {'falls' if ok else 'walks'}" for k, ok in v["knockouts_fall"].items())
        t = v["targets"]
        return (f"<p><b>Held out</b> (checks the search never saw), {H.escape(what)}: {t['push_n']:g} N survived forward "
                f"at {v['push_200']['forward']} phases, backward at {v['push_200']['backward']}; {t['slope_deg']:g} deg "
                f"slopes: {sl}; {t['mass_kg']:g} kg {'walks' if v['mass_15kg'] else 'falls'}; knockouts: {ko}. "
                + ("Taga's adaptability is reached." if v["reached"] else
                   "Taga's adaptability is not reached; what binds on the search's own measures: "
                   + H.escape("; ".join(bind) or "nothing") + ".") + "</p>")
    if v is not None:
        return f"<p>The walk of {H.escape(what)} could not be remade for the held-out checks.</p>"
    return ""
