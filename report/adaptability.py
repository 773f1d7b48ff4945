"""The report's section "Taga's adaptability" (Taga 1995 Part II): the entrainment of the step
cycle by a rhythmic input (pipeline/taga/sweeps/entrain.py, <results>/entrain/entrain.json) and the
atlas of where each walker stands against pushes, slopes, loads and u0 (pipeline/taga/sweeps/atlas.py,
<results>/atlas/<walker>/atlas.json), each beside what Taga and the thesis report, and the search
toward his adaptability within his own ranges (pipeline/taga/sweeps/robust.py, report/robust.py).

Every number is read from those files; a file that is missing leaves its part out, saying so.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from pipeline.taga import pconfig
from pipeline.taga.run import validate
from pipeline.taga.sweeps.atlas import SCHEMA as ATLAS_SCHEMA
from pipeline.taga.sweeps.robust import SCHEMA as ROBUST_SCHEMA
from report import atlas as A, robust as R

# A results file, None when there is none; a damaged one stops the report, named (InvalidSummary).
load = validate.load_json


def load_schema(p: Path, schema: str) -> dict | None:
    """load, and a file that is JSON but not of its schema (its `schema` field) stops the report
    the same way, named: a table built from it would fail on a missing key."""
    d = load(p)
    if d is not None and d.get("schema") != schema:
        raise validate.InvalidSummary(p, f"schema {d.get('schema')!r}, not {schema!r}")
    return d


def entrain_rows(e: dict) -> list[dict]:
    """One row per walker and amplitude: the periods the step cycle locks to from every start
    phase (and from some), as seconds and as fractions of the walker's own stride, and at how
    many of the periods it still walks."""
    rows = []
    for name, w in (e.get("walkers") or {}).items():
        stride = (w.get("undriven") or {}).get("mean") or (w.get("cycle") or {}).get("stride_period")
        for a in w.get("amplitudes") or []:
            rng, anyr = a.get("range") or {}, a.get("range_any") or {}
            periods = sorted({r["period"] for r in a.get("runs") or []})
            rows.append({"walker": name, "stride": stride, "amplitude": a["amplitude"],
                         "locked": rng.get("locked") or [], "min": rng.get("min"), "max": rng.get("max"),
                         "any_min": anyr.get("min"), "any_max": anyr.get("max"),
                         "walks": len(a.get("walks") or []), "periods": len(periods)})
    return rows


def entrainment_verdict(rows: list[dict], min_periods: int = 3) -> tuple[bool | None, str]:
    """Part II's "the step cycle could be entrained by a rhythmic input": some amplitude locks
    the stride to at least `min_periods` periods of the grid from every start phase (a range,
    not the walker's own period alone). (verdict, the best row in words)."""
    if not rows:
        return None, "not measured"
    best = max(rows, key=lambda r: (len(r["locked"]), -r["amplitude"]))
    n = len(best["locked"])
    text = (f"{best['walker']}: at amplitude {best['amplitude']:g} it locks to {n} period{'' if n == 1 else 's'}"
            + (f", {best['min']:.3f} to {best['max']:.3f} s ({best['min'] / best['stride']:.2f} to "
               f"{best['max'] / best['stride']:.2f} of its stride {best['stride']:.3f} s)" if best["locked"] and best["stride"] else ""))
    return len(best["locked"]) >= min_periods, text


def atlas_summary(atlases: dict[str, dict]) -> dict[str, dict]:
    """Per walker the atlas's headline numbers (numbers.json `atlas`, the scorecard's causes)."""
    out = {}
    for name, a in atlases.items():
        dirs = (a.get("push") or {}).get("directions") or {}
        out[name] = {
            "push": {d: {k: v.get(k) for k in ("smallest_fatal", "at_phases", "median_fatal", "survived_at_verdict", "phases")}
                     for d, v in dirs.items()},
            "slope": {k: v.get("limit_deg") for k, v in (a.get("slope") or {}).items()},
            "mass_kg": (a.get("mass") or {}).get("limit_kg"), "force_n": (a.get("force") or {}).get("limit_n"),
            "u0": [[p["u0"], p["mean_speed"]] for p in (a.get("u0") or {}).get("points") or [] if p.get("survived")],
            "lever": lever(a.get("causes") or []),
        }
    return out


def lever(causes: list[dict]) -> dict | None:
    """The tested cause whose change raised the mean fatal push most, with a converged cycle
    left to push from: {"cause", "change", "push_mean", "least"} (N), None when none raised it."""
    best = None
    for c in causes:
        eff = (c.get("effect") or {}).get("push_mean")
        if eff is None or not (c.get("cycle") or {}).get("converged"):
            continue
        if best is None or eff > best["push_mean"]:
            best = {"cause": c["cause"], "change": c["change"], "push_mean": eff,
                    "least": (c.get("measures") or {}).get("push_min")}
    return best if best and best["push_mean"] > 0 else None


def robust_cause(r: dict | None) -> str:
    """The search within Taga's ranges in a clause: its best and the held-out 200 N count."""
    v = (r or {}).get("verify") or {}
    if not r or not v.get("walks"):
        return ""
    reached = "reaches it" if v.get("reached") else "does not reach it"
    return (f"; within Taga's own ranges the best change found ({r['best']}) survives 200 N at "
            f"{v['push_200']['forward']} phases forward and {v['push_200']['backward']} backward and {reached}")


def atlas_cause(summary: dict[str, dict], name: str = "published-corrected", robust: dict | None = None) -> str:
    """The scorecard's cause of the pushes, slopes and load: the printed model's own atlas, and
    how far the search within Taga's ranges gets (report/robust.py summary)."""
    a = summary.get(name)
    if not a:
        return ""
    fw, bw = (a["push"].get("forward") or {}), (a["push"].get("backward") or {})
    n = (fw.get("survived_at_verdict") or 0) + (bw.get("survived_at_verdict") or 0)
    tot = (fw.get("phases") or 0) + (bw.get("phases") or 0)
    sl = a["slope"]
    return (f"Taga's printed model ({name}) falls too: 200 N survived at {n} of {tot} phase-directions, least fatal push "
            f"{fw.get('smallest_fatal')} N forward, {bw.get('smallest_fatal')} N backward; sudden slopes to "
            f"+{sl.get('sudden-up')} / -{sl.get('sudden-down')} deg; pelvis mass to {a['mass_kg']} kg (section 9's atlas; "
            "an independent simulation agrees, PUBLISHED.md 5.1)"
            + (f"; of the causes tested, {a['lever']['cause']} {a['lever']['change']} raises its mean fatal push most "
               f"(+{a['lever']['push_mean']:.0f} N, least {a['lever']['least']:.0f} N)" if a.get("lever") else "")
            + robust_cause(robust))


def section(res: Path, cfg: dict, figdir: Path | None = None) -> dict[str, Any]:
    """{"context", "numbers", "figures"}: the entrainment table and its verdict, and the atlas of
    each walker of config `atlas` whose atlas.json the pipeline made (its figures into figdir)."""
    e = load(res / "entrain" / "entrain.json") if cfg.get("entrain") else None
    rows = entrain_rows(e) if e else []
    verdict, best = entrainment_verdict(rows)
    proto = (e or {}).get("protocol") or {}
    atlases = {}
    for w in pconfig.atlas_walkers(cfg) if (cfg.get("atlas") or {}).get("enabled") else []:
        a = load_schema(res / "atlas" / w / "atlas.json", ATLAS_SCHEMA)
        if a:
            atlases[w] = a
    html, figures = "", []
    if atlases and figdir is not None:
        sec = A.section(atlases, figdir)
        html = sec["html"].replace('src="atlas-', 'src="figures/atlas-')  # the figures folder beside index.html
        figures = sec["figures"]
    summary = atlas_summary(atlases)
    rb = load_schema(res / "robust" / "robust.json", ROBUST_SCHEMA) if (cfg.get("robust") or {}).get("enabled") else None
    return {"context": {"entrain_rows": rows, "entrain_protocol": proto, "entrain_best": best,
                        "entrain_verdict": verdict, "entrain_made": e is not None, "atlas_html": html,
                        "atlas_walkers": list(atlases), "robust_html": R.html(rb) if rb else "",
                        "robust_made": rb is not None},
            "numbers": {"entrainment": {"rows": rows, "verdict": verdict, "best": best, "protocol": proto} if e else None,
                        "atlas": summary or None, "robust": R.summary(rb) if rb else None},
            "figures": figures}
