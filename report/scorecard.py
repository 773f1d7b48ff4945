"""The report's first page: every claim of the thesis (chapters 3.6 and 4) and of Taga 1995
(Parts I and II) that a run tests, with the thesis's value, Taga's, ours from the converged cycle
and from the start, a verdict by a stated rule and, for every difference, its measured cause.

Every row is computed from numbers.json (report/build.py merges the sections' numbers first), so
a changed run changes its row. A verdict is True (holds), False (differs) or None (not judged,
with the reason in `cause`). The thesis's and Taga's values come from report/reference.yaml and
params/sources/REFERENCE_RESULTS.md (the thesis's chapter 4, which quotes Taga 1995 Part II).
"""
from __future__ import annotations

from typing import Any, Callable, Sequence

Row = dict[str, Any]


def _f(x: Any, fmt: str = "{:.3f}") -> str:
    return "-" if x is None else fmt.format(x)


def _find(numbers: dict, match: Callable[[dict], bool]) -> dict | None:
    """The first claim check of the sections (numbers["checks"]) that `match` accepts."""
    return next((c for c in numbers.get("checks") or [] if match(c)), None)


def _check(numbers: dict, prefix: str) -> dict | None:
    """The first claim check whose claim starts with prefix."""
    return _find(numbers, lambda c: c["claim"].startswith(prefix))


def shape(x: Sequence[float], y: Sequence[float], flat: float = 0.01) -> dict:
    """The shape of a curve y(x): whether it rises to its peak (no point more than `flat`, a
    fraction, below the highest one before it, and the peak more than `flat` above the first
    point), where it peaks, and what it does after: stays within `flat` of the peak (saturates)
    or falls. {"n", "monotone": "rising" | "falling" | None, "rises_to_peak", "peak": [x, y],
    "first", "last", "flat_from": x where the plateau starts or None, "text"}."""
    pts = sorted(zip(x, y))
    if len(pts) < 2:
        return {"n": len(pts), "monotone": None, "rises_to_peak": None, "peak": None, "first": None, "last": None,
                "flat_from": None, "text": "too few points"}
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    d = [b - a for a, b in zip(ys, ys[1:])]
    mono = "rising" if all(v >= 0 for v in d) else "falling" if all(v <= 0 for v in d) else None
    i = max(range(len(ys)), key=lambda k: ys[k])
    top = ys[i]
    near = [abs(v - top) <= flat * abs(top) for v in ys]
    rising = i > 0 and top > ys[0] * (1 + flat) and all(ys[k] >= max(ys[:k + 1]) * (1 - flat) for k in range(i + 1))
    j = i
    while j > 0 and near[j - 1]:
        j -= 1
    level_after = all(near[i:])
    if rising:
        text = f"rises from {ys[0]:.3f} at {xs[0]:g} to {top:.3f} at {xs[i]:g}"
    elif mono == "falling":
        text = f"falls from {ys[0]:.3f} at {xs[0]:g} to {ys[-1]:.3f} at {xs[-1]:g}"
    else:
        text = f"does not rise steadily: {ys[0]:.3f} at {xs[0]:g}, peak {top:.3f} at {xs[i]:g}"
    if i < len(ys) - 1 and mono != "falling":
        text += (f", within {flat * 100:g} % of its peak from {xs[j]:g} to {xs[-1]:g} (saturates)" if level_after
                 else f", then falls to {ys[-1]:.3f} at {xs[-1]:g}")
    elif rising and j < i:
        text += f", within {flat * 100:g} % of it from {xs[j]:g} on"
    return {"n": len(pts), "monotone": mono, "rises_to_peak": rising, "peak": [xs[i], top], "first": [xs[0], ys[0]],
            "last": [xs[-1], ys[-1]], "flat_from": xs[j] if level_after and j < len(ys) - 1 else None, "text": text}


def rises_to_peak(s: dict) -> bool | None:
    """The claim "y rises with x" read from a curve's shape (shape()): it rises to its peak; where
    it stops rising is the shape's text. None for fewer than 2 points."""
    return s["rises_to_peak"]


def row(rid: str, claim: str, source: str, thesis: str, taga: str, cycle: str, start: str, verdict: bool | None,
        rule: str, cause: str, link: str) -> Row:
    return {"id": rid, "claim": claim, "source": source, "thesis": thesis, "taga": taga, "cycle": cycle,
            "start": start, "verdict": verdict, "rule": rule, "cause": cause, "link": link}


def steady_rows(n: dict) -> list[Row]:
    cy, st = n.get("cycle") or {}, n.get("steady") or {}
    walks = None if not st.get("outcome") else st.get("outcome") == "walking" and bool(cy)
    out = [row("steady", "Taga's walker walks, stably", "thesis 4.1; Taga I",
               "stable gait from Appendix K with the 3.7 start-up corrections", "stable walking (Part I)",
               f"{_f(cy.get('mean_speed'), '{:.3f}')} m/s, stride {_f(cy.get('stride_period'), '{:.3f}')} s, converged at "
               f"{_f(cy.get('converged_at'), '{:.1f}')} s" if cy else "no cycle",
               f"{st.get('outcome') or 'no run'}" + (f", {st['mean_speed']:.3f} m/s" if st.get("mean_speed") else ""),
               walks, "the walk goes on to the end of its run and its gait converges (the limit-cycle rule)",
               "no steady run" if walks is None else "" if walks else
               f"the steady walk {st['outcome']}" if st["outcome"] != "walking" else "its gait has not converged", "#steady")]
    for rid, prefix, claim in (("abdomen", "Neurons 1-2", "the abdomen neurons oscillate at twice the frequency"),
                               ("phi_shape", "The global angle rises", "the global angle rises slowly, drops fast")):
        c = _check(n, prefix)
        out.append(row(rid, claim, "thesis 4.1", "yes (Fig. 4.3, 4.5)", "-", "-", c["measure"] if c else "-",
                       c["verdict"] if c else None, c["measure"].split("(")[-1].rstrip(")") if c else "-",
                       "" if c and c["verdict"] else "not measured" if not c else "the measure is outside the band",
                       "#steady"))
    return out


def gait_row(n: dict) -> Row | None:
    """Taga I compares the walk's joint angles and torques with human data (Winter; Figs. 12-14);
    the gait card (appendix A) does the same against human norms."""
    g = n.get("gait") or {}
    if not g.get("checks"):
        return None
    failed = [c["id"] for c in g["checks"] if c.get("pass") is False]
    ok = not failed
    return row("gait", "joint angles, torques and the gait like human walking", "Taga I Figs. 12-14", "-",
               "like Winter's human data (Figs. 12-14)", f"{g.get('passed')} of {g.get('total')} checks in their human bands",
               "-", ok, "every check of the gait card in its band (params/sources/NORMS.md)",
               "" if ok else f"out of band: {', '.join(failed[:6])}{' and %d more' % (len(failed) - 6) if len(failed) > 6 else ''}",
               "#gait")


def robustness_rows(n: dict, ref: dict, edges: dict[str, list[dict]] | None = None) -> list[Row]:
    out = []
    stab = (n.get("stability") or {}).get("confirmed_ranges") or {}
    for g, r in (n.get("robustness") or {}).items():
        rf = ref["robustness"].get(g) or {}
        ours, th, tg, tg1 = r.get("range"), rf.get("thesis"), rf.get("taga"), rf.get("taga1")
        holds = None if not ours or not th else ours[0] <= th[0] + 1e-9 and ours[1] >= th[1] - 1e-9
        taga_ok = None if not ours or not tg1 else ours[0] <= tg1[0] + 1e-9 and ours[1] >= tg1[1] - 1e-9
        cause = ""
        if holds is False or taga_ok is False:
            short = [f"{who}'s {'low' if i == 0 else 'high'} end x{ref_v:.2f}" for who, rv in (("the thesis", th), ("Taga I", tg1))
                     if rv for i, ref_v in enumerate(rv)
                     if (i == 0 and ours[0] > ref_v + 1e-9) or (i == 1 and ours[1] < ref_v - 1e-9)]
            conf = stab.get(f"robustness.{g}") or {}
            past = ", ".join(f"at x{p['value']:.2f} it {p['outcome']} {p['after']:.1f} s after the change"
                             for p in (edges or {}).get(g, []) if p.get("after") is not None)
            cause = (("it holds the thesis's range; " if holds else "") + f"ours ends inside {' and '.join(short)}"
                     + (f"; just past its edge {past}" if past else "")
                     + ("" if conf.get("held", True) else "; its edge not confirmed by the long run")
                     + "; which parameter of the group binds is the sensitivity's (the adaptability section)")
        out.append(row(f"robustness.{g}", f"{rf.get('what', g)}: gait survives the range", f"thesis {rf.get('section', '')}; Taga I, II",
                       f"x{th[0]:.2f} .. x{th[1]:.2f}" if th else "-",
                       (f"x{tg[0]:.2f} .. x{tg[1]:.2f} (II as quoted); x{tg1[0]:.2f} .. x{tg1[1]:.2f} (I)" if tg and tg1 else "-"),
                       f"x{ours[0]:.2f} .. x{ours[1]:.2f}" if ours else "no range", "-",
                       holds, "ours contains the thesis's range (and, noted, Taga's Part I range)",
                       cause,
                       "#robustness"))
    return out


def speed_F_row(n: dict) -> Row:
    pts = n.get("feedback_speed") or []
    s = shape([p["value"] for p in pts], [p["speed"] for p in pts])
    rises = rises_to_peak(s) is True
    cause = "" if rises else "the speed does not rise with F over the stable range"
    if rises and s["monotone"] != "rising":
        cause = f"the thesis's 'increases' holds up to F = {s['peak'][0]:g}, not beyond it"
    return row("speed_F", "mean speed rises with F (the sensory gain)", "thesis 4.7.2 (Fig. 4.21)", "rises", "-",
               s["text"] + " (m/s against F)", "-", rises if pts else None,
               "the curve rises to its peak (no point 1 % below the highest before it), its shape after said",
               cause if pts else "no stable point", "#robustness")


# The slope each way a walker must walk for "walks up and down slopes" (choice, degrees).
SLOPE_DEG = 1.0
# What an independent simulation of Taga's printed model found (params/sources/PUBLISHED.md 5.1).
PRINTED_SLOPES = ("an independent simulation of the printed model also falls beyond about half a degree uphill and "
                  "one to two degrees downhill (PUBLISHED.md 5.1)")
PRINTED_PUSH = ("an independent simulation of the printed model also falls under 200 N at almost every phase, its "
                "fatal pushes a few tens of newtons to about 100 N (PUBLISHED.md 5.1)")


def slope_rows(n: dict, speeds: dict[str, list[tuple[float, float]]], atlas_cause: str) -> list[Row]:
    lim = n.get("slopes_deg") or {}
    out = []
    for kind in ("progressive", "sudden"):
        up, down = lim.get(f"{kind}-up"), lim.get(f"{kind}-down")
        holds = None if up is None or down is None else up >= SLOPE_DEG - 1e-6 and down <= -SLOPE_DEG + 1e-6
        out.append(row(f"slopes.{kind}", f"walks up and down {kind} slopes", "thesis 4.2.%d; Taga II" % (1 if kind == "progressive" else 2),
                       "walks (limits in Figs. 4.9-4.12, not in its text)", "walks on slopes (Part II)",
                       f"up to {_f(up, '{:+.1f}')} deg, down to {_f(down, '{:+.1f}')} deg", "-", holds,
                       f"walks at {SLOPE_DEG:g} degree up and down (choice: the thesis's figures draw several slopes "
                       "each way, their values not in its text)",
                       "" if holds is not False else atlas_cause or PRINTED_SLOPES, "#slopes"))
    pts = speeds.get("up", []) + speeds.get("down", [])
    if pts:
        level = [v for s, v in pts if abs(s) < 1e-9]
        ups = [v for s, v in pts if s > 1e-9]
        downs = [v for s, v in pts if s < -1e-9]
        base = level[0] if level else None
        v_up = ups[-1] if ups else None
        v_dn = downs[-1] if downs else None
        # thesis 4.2.2: "the robot decreases its speed in downslope and increases it in upslope"
        ok = None if base is None or v_up is None or v_dn is None else v_up > base and v_dn < base
        cause = ""
        if ok is False:  # then all three speeds are known
            assert base is not None and v_up is not None and v_dn is not None
            cause = (f"here the walk {'slows' if v_up < base else 'speeds up'} upslope ({base:.2f} -> {v_up:.2f} m/s at "
                     f"{max(s for s, _ in pts):+.1f} deg) and {'speeds up' if v_dn > base else 'slows'} downslope "
                     f"({v_dn:.2f} m/s at {min(s for s, _ in pts):+.1f} deg), as PUBLISHED.md 5.1's independent "
                     "simulation found; the thesis's sentence says the reverse")
        out.append(row("slopes.speed", "speed rises upslope and falls downslope", "thesis 4.2.2", "yes", "-",
                       f"level {_f(base)}, steepest up {_f(v_up)}, steepest down {_f(v_dn)} m/s (sudden, walking runs)", "-", ok,
                       "the steepest walking slope's speed against level walking's", cause, "#slopes"))
    return out


def gravity_row(n: dict) -> Row:
    g = n.get("gravity") or {}
    inc, dec = g.get("increase"), g.get("decrease")
    holds = None if inc is None or dec is None else inc >= 9.81 + 0.25 and dec <= 9.81 - 0.25
    return row("gravity", "small gradual gravity changes are tolerated", "thesis 4.3", "yes (limits not given)", "-",
               f"walks from {_f(dec, '{:.2f}')} to {_f(inc, '{:.2f}')} m/s^2", "-", holds,
               "a gradual change of at least 0.25 m/s^2 each way walks (choice: 'small')",
               "" if holds is not False else "the walker does not tolerate 0.25 m/s^2 on one side", "#slopes")


def push_rows(n: dict, atlas_cause: str) -> list[Row]:
    pm = (n.get("stability") or {}).get("pushmap") or {}
    fw, bw = pm.get("forward") or {}, pm.get("backward") or {}
    out = []
    if fw or bw:
        all_ok = bool(fw) and bool(bw) and fw.get("verdict_survived") == fw.get("verdict_phases") \
            and bw.get("verdict_survived") == bw.get("verdict_phases")
        cause = ""
        if not all_ok:
            cause = (f"the smallest fatal push is {_f(fw.get('smallest_fatal'), '{:g}')} N forward, "
                     f"{_f(bw.get('smallest_fatal'), '{:g}')} N backward (push map); "
                     + (atlas_cause or PRINTED_PUSH))
        out.append(row("push.map", "200 N for 0.1 s at the HAT, forward and backward, survived at every phase",
                       "thesis 4.4.1; Taga II", "survived (one phase, Fig. 4.16)", "robust against mechanical perturbations",
                       f"forward {fw.get('verdict_survived', '-')} of {fw.get('verdict_phases', '-')} phases, backward "
                       f"{bw.get('verdict_survived', '-')} of {bw.get('verdict_phases', '-')}", "-", all_ok,
                       "survived (walking, stable) at every one of the stride's phases", cause, "#perturbations"))
    for r in n.get("perturbations") or []:
        if not r["scenario"].startswith("push"):
            continue
        way = r["scenario"].split("-", 1)[1]
        amp = _find(n, lambda c: c["claim"].endswith("increases when released") and way in c["claim"])
        survived = r["stable"] is True
        out.append(row(f"push.{way}", f"200 N {way} at the cycle time: survived, the global angle's amplitude then grows",
                       "thesis 4.4.1", "survived; amplitude grows", "-",
                       f"{r['outcome']}" + (f"; amplitude {amp['measure']}" if amp and survived else ""), "-",
                       survived and (amp or {}).get("verdict") is not False,
                       "the run walks stably after the push; the amplitude judged only on a survived run",
                       "" if survived and (amp or {}).get("verdict") is not False else
                       ("the walker fell, so its amplitude is not judged; " + (atlas_cause or "see the push map"))
                       if not survived else "the amplitude did not grow", "#perturbations"))
    return out


def weight_row(n: dict) -> Row | None:
    r = next((r for r in n.get("perturbations") or [] if r["scenario"] == "added-weight"), None)
    if r is None:
        return None
    c = _find(n, lambda c: c["section"] == "4.4.2")
    survived = r["stable"] is True
    ok = survived and (c or {}).get("verdict") is True
    cause = ""
    if not survived:
        cause = "the walker fell under the load, so no gait change is judged"
    elif not ok and r["speed"][0] and r["speed"][1]:
        a0, a1 = r["dphi_amp"]
        cause = (f"the load slows the walk from {r['speed'][0]:.2f} to {r['speed'][1]:.2f} m/s "
                 f"({(r['speed'][1] / r['speed'][0] - 1) * 100:+.0f} %), and dPhi/dt's amplitude changes "
                 f"{(a1 / a0 - 1) * 100:+.0f} %" if a0 and a1 else "")
    return row("weight", "+15 kg on the pelvis: survived; Phi amplitude and mean dPhi/dt fall, dPhi/dt amplitude the same",
               "thesis 4.4.2; Taga II", "yes (Fig. 4.17)", "robust against loads (Part II)",
               f"{r['outcome']}; " + (c["measure"] if c and survived else "-"), "-", ok,
               "survived, and each of the three changes as the thesis says (the same: within 20 %)", cause, "#perturbations")


def global_angle_rows(n: dict) -> list[Row]:
    rows = {r["scenario"]: r for r in n.get("global_angle_variants") or []}
    out = []
    for rid, base, claim in (("eq44", "states-without-phi", "global states without the global angle (eq. 4.4) walk"),
                             ("per_state", "no-global-angle", "per-state constants in place of the global angle walk")):
        st, cy = rows.get(base), rows.get(f"{base}-cycle")
        ok_c = None if cy is None else cy["outcome"] == "walking" and cy.get("stable") is not False
        ok_s = None if st is None else st["outcome"] == "walking" and st.get("in_order") is True
        verdict = ok_c if ok_c is not None else ok_s
        cause = ""
        if ok_s is False and ok_c:
            cause = "the start-up: from Appendix K it falls, from the converged cycle it walks"
        elif verdict is False:
            cause = "it falls from the converged cycle too"
        out.append(row(rid, claim, "thesis 4.5", "walks (Fig. 4.18)", "-",
                       "-" if cy is None else cy["outcome"] + (f", {cy['speed']:.3f} m/s" if cy.get("speed") and cy["outcome"] != "fell" else ""),
                       "-" if st is None else st["outcome"], verdict,
                       "from the cycle: walks and stays stable (the start judged apart)", cause, "#global-angle"))
    return out


def timestep_rows(n: dict) -> list[Row]:
    out = []
    start = n.get("timestep_largest_walking") or {}
    cyc = n.get("timestep_cycle_largest_stable") or {}
    rng = n.get("timestep_cycle_stable_range") or {}
    start_dts = sorted({r["dt"] for r in n.get("timestep") or [] if r["outcome"] == "walking"})
    outcomes = {r["outcome"] for r in n.get("timestep") or []}
    depends = None if not n.get("timestep") else len(outcomes) > 1
    cause = ""
    if start_dts and rng.get("lo") is not None and (len(start_dts) == 1 or start_dts[0] > rng["lo"]):
        cause = (f"the start-up: from Appendix K it walks only at {', '.join('%g' % (d * 1e3) for d in start_dts)} ms; "
                 f"from the cycle at every step from {rng['lo'] * 1e3:g} to {rng['hi'] * 1e3:g} ms")
    out.append(row("timestep", "the result depends on the time step", "thesis 4.6", "yes (Fig. 4.20)", "-",
                   f"stable from {_f(rng.get('lo') and rng['lo'] * 1e3, '{:g}')} to {_f(rng.get('hi') and rng['hi'] * 1e3, '{:g}')} ms"
                   if rng else "-", f"walks at {', '.join('%g' % (d * 1e3) for d in start_dts) or 'no step'} ms", depends,
                   "from the start (the thesis's protocol) the outcome is not the same at every dt",
                   cause or (f"from the start it {'/'.join(sorted(outcomes))} at every step of the sweep" if depends is False else ""),
                   "#timestep"))
    wb = n.get("timestep_cycle_weight_borne") or {}
    fl = _check(n, "At small time steps the robot starts floating")
    out.append(row("floating", "at small time steps the robot floats", "thesis 4.6", "yes (blamed on rounding)", "-",
                   f"vertical ground force / weight {_f(wb.get('min'))} to {_f(wb.get('max'))}" if wb else "-", "-",
                   fl["verdict"] if fl else None, "the mean vertical ground force falls below 0.95 of the weight at some dt",
                   "double-precision ODE bears the weight at every step of the sweep (the measured ratio): the "
                   "rounding the thesis blamed is not reproduced" if fl and fl["verdict"] is False else "", "#timestep"))
    same = n.get("gravity_modes_same") or {}
    g = _check(n, "Per-body gravity allows a time step more than ten times larger than world gravity (from")
    out.append(row("gravity_modes", "per-body gravity allows a time step ten times world gravity's", "thesis 3.6.1",
                   "yes", "-", f"largest stable: per-body {_f(cyc.get('per_body') and cyc['per_body'] * 1e3, '{:g}')} ms, "
                   f"world {_f(cyc.get('world') and cyc['world'] * 1e3, '{:g}')} ms",
                   f"largest walking: per-body {_f(start.get('per_body') and start['per_body'] * 1e3, '{:g}')} ms, world "
                   f"{_f(start.get('world') and start['world'] * 1e3, '{:g}')} ms", g["verdict"] if g else None,
                   "the largest stable per-body step at least 10 x the world one",
                   (f"ODE's world gravity adds m g to each body as the per-body code does: {same.get('same')} of "
                    f"{same.get('compared')} runs compared are the same to the bit") if g and g["verdict"] is False and same else "",
                   "#timestep"))
    byf = n.get("timestep_cycle_by_filter") or {}
    if byf:
        total = {m: sum(1 for r in n.get("timestep_cycle") or [] if r["filter"] == m) for m in byf}
        k = {m: len(v or []) for m, v in byf.items()}
        best = max((m for m in byf if m != "off"), key=lambda m: k[m], default=None)
        # thesis 3.6.1: "It is possible to generate steady walking without this correction.
        # Nevertheless, stability increases in general when it is included."
        ok = None if "off" not in byf or best is None else k["off"] > 0 and k[best] > k["off"]
        cause = ""
        if ok is False:
            cause = (f"unfiltered it is stable at {k['off']} of {total['off']} steps, filtered at most {k[best]} "
                     f"({best}): the filter adds no stability to this double-precision walker")
            if "bodies" in byf and total.get("bodies") and k["bodies"] == 0:
                cause += "; on the bodies' own rates (the thesis's literal reading) it is stable at none"
        out.append(row("filter", "walking without eq. 3.2's 0.9/0.1 filter is possible; with it stability increases",
                       "thesis 3.6.1 (eq. 3.2)", "yes, both", "-",
                       "; ".join(f"{m}: stable at {k[m]} of {total[m]}" for m in byf), "-", ok,
                       "unfiltered it walks at some step, and a filtered mode is stable at more steps (from the cycle)",
                       cause, "#timestep"))
    return out


def integrator_row(n: dict, substeps: int | None) -> Row | None:
    """Euler with the walker's own sub-steps against CVODE (section 7): the fewest sub-steps whose
    gait (speed and stride) is within the section's tolerance of CVODE's is at most the walker's."""
    it = n.get("integrators") or {}
    subs = it.get("substeps") or []
    if not subs:
        return None
    enough = n.get("integrators_enough")
    one = next((s for s in subs if s["substeps"] == 1), subs[0])
    cv = it.get("cvode") or {}
    ok = None if substeps is None else enough is not None and enough <= substeps
    return row("integrators", "Euler with sub-steps integrates the neurons well enough", "thesis 3.3 (Euler, eq. 3.1)", "yes",
               "-", f"1 sub-step: rms {one['rms']:.4f} against CVODE; speed {_f(one['speed'])} against {_f(cv.get('speed'))} m/s; "
               f"enough: {enough if enough is not None else 'none of ' + ', '.join(str(x['substeps']) for x in subs)}",
               "-", ok, f"the fewest sub-steps within the tolerance of CVODE's gait at most the walker's own ({substeps})",
               "" if ok is not False else "Euler's gait does not match CVODE's at the walker's sub-steps", "#integrators")


def entrainment_row(n: dict) -> Row | None:
    """Taga II: the step cycle is entrained by a rhythmic input to the oscillators (section 9)."""
    e = n.get("entrainment")
    if e is None:
        return None
    ok = e.get("verdict")
    return row("entrainment", "a rhythmic input to the oscillators entrains the step cycle", "Taga II", "-", "yes",
               e.get("best") or "-", "-", ok,
               "some amplitude locks the stride to at least 3 periods of the grid from every start phase",
               "" if ok is not False else "no amplitude of the grid locks the stride to a range of periods",
               "#adaptability")


def trend_row(rid: str, claim: str, source: str, pts: Sequence[tuple[float, float]] | None, unit: str, link: str) -> Row:
    if not pts:
        return row(rid, claim, source, "-", "yes (Part II)", "not measured", "-", None, "-",
                   "not in this run's results (the adaptability section)", link)
    s = shape([p[0] for p in pts], [p[1] for p in pts])
    ys = [p[1] for p in pts]
    spread = (max(ys) - min(ys)) / (sum(ys) / len(ys))
    ok = len(pts) >= 3 and spread >= 0.05
    return row(rid, claim, source, "-", "yes (Part II)", s["text"] + f" ({unit}; {len(pts)} walking points)", "-", ok,
               "at least 3 walking values whose speeds span 5 % of their mean, the shape described",
               "" if ok else f"the speeds span {spread * 100:.1f} % over {len(pts)} walking points", link)


def build(numbers: dict, ref: dict, slope_speeds: dict[str, list[tuple[float, float]]] | None = None,
          edges: dict[str, list[dict]] | None = None, extra: Callable[[dict], list[Row]] | None = None,
          atlas_cause: str = "", substeps: int | None = None) -> list[Row]:
    """Every row of the scorecard, in the order of the thesis. slope_speeds: the sudden slope
    sweeps' speeds against the slope (degrees); edges: per robustness group, the first failing
    points past its range ({"value", "outcome", "after": s from the change to the fall})."""
    rows = steady_rows(numbers) + [r for r in (gait_row(numbers),) if r]
    rows += robustness_rows(numbers, ref, edges) + [speed_F_row(numbers)]
    rows += slope_rows(numbers, slope_speeds or {}, atlas_cause) + [gravity_row(numbers)]
    rows += push_rows(numbers, atlas_cause)
    rows += [r for r in (weight_row(numbers),) if r]
    rows += global_angle_rows(numbers) + timestep_rows(numbers)
    rows += [r for r in (integrator_row(numbers, substeps),) if r]
    rows += [r for r in (entrainment_row(numbers),) if r]
    for name, a in (numbers.get("atlas") or {}).items():  # Taga II's speed control by u0, per atlas walker
        rows.append(trend_row(f"u0.{name}", f"u0 controls the speed ({name})", "Taga II",
                              [tuple(p) for p in a.get("u0") or [] if p[1] is not None], "m/s against u0", "#adaptability"))
    if extra:
        rows += extra(numbers)
    return rows


def tally(rows: list[Row]) -> dict:
    return {"holds": sum(1 for r in rows if r["verdict"] is True), "differs": sum(1 for r in rows if r["verdict"] is False),
            "not_judged": sum(1 for r in rows if r["verdict"] is None), "total": len(rows)}
