"""The nightly regression: every experiment's headline numbers and every claim's verdict against
a baseline committed in the repository, each with its tolerance.

    python -m pipeline.taga.regress collect --sweeps ROBUSTNESS.json... --steady SUMMARY.json
        [--numbers REPORT/numbers.json] [--runs DIR --since T] --out M.json [--quick 0|1 --model M]
    python -m pipeline.taga.regress compare --measures M.json --baseline B.yaml [--update]

With --numbers (what `make regress` passes: the report's numbers.json, every figure of it
computed from the runs) the measures are also the slope and gravity limits, the push map's
smallest fatal pushes and its 200 N verdicts, the added weight's and the pushes' gait before and
after, the global-angle variants' outcomes, the time step's outcomes from Appendix K and from
the cycle, the integrators' agreement, the cycle itself, and the verdict of every claim the
report judges (`verdict.SECTION.CLAIM`). The runs are deterministic (a run again is the same run
to the bit: the measured noise of a rerun is 0, tests/test_pipeline.py), and an edge moves only
in whole fine steps, so each tolerance is half of what is measured's resolution: an edge half its
sweep's fine step (robustness 0.005, slopes 0.25 deg, gravity 0.125 m/s^2, pushes 2.5 N: any
move of an edge is a drift), a speed, period or time 0.01, a verdict or outcome exactly. --runs and --since count the runs of the results folder made since T (recomputed)
and those older (reused).

`compare` prints measure, baseline, now and verdict, and exits 1 when any measure drifted past
its tolerance (2 when the baseline cannot be read). --update rewrites the baseline's values
from the measures (keeping the tolerances) after a deliberate change. `collect` checks the
steady summary first (pipeline/taga/run/validate.py) and stops with exit 2 naming an invalid
summary or sweep file.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import yaml

from .client import atomic, safejson
from .run import validate

STEADY = ["mean_speed", "stride_period", "step_length", "phi_amplitude", "dphi_mean", "cycles"]
DEFAULT_TOL = {"range": 0.005, "mean_speed": 0.01, "stride_period": 0.01, "step_length": 0.01,
               "phi_amplitude": 0.005, "dphi_mean": 0.01, "cycles": 1}
# by the measure's first word (numbers_measures): the resolution of what it measures (module doc)
KIND_TOL = {"slopes": 0.25, "gravity": 0.125, "pushmap": 2.5, "speed": 0.01, "period": 0.01, "phase": 0.01,
            "time": 0.01, "borne": 0.01, "rms": 0.001}


def _slug(text: str) -> str:
    out = "".join(ch.lower() if ch.isalnum() else "_" for ch in text)
    return "_".join(w for w in out.split("_") if w)[:60]


def numbers_measures(n: dict) -> dict:
    """The headline numbers and verdicts of the report's numbers.json, by measure name."""
    m: dict = {}
    st = n.get("stability") or {}
    for name, r in (st.get("confirmed_ranges") or {}).items():
        kind = name.split(".", 1)[0]
        if kind in ("slopes", "gravity"):
            conf = r.get("confirmed") or [None, None]
            m[f"{name}.low"], m[f"{name}.high"] = conf[0], conf[1]
    for d, pm in (st.get("pushmap") or {}).items():
        m[f"pushmap.{d}.smallest_fatal"] = pm.get("smallest_fatal")
        m[f"pushmap.{d}.verdict_survived"] = pm.get("verdict_survived")
    for r in n.get("perturbations") or []:
        key = f"perturbation.{r['scenario']}"
        m[f"{key}.outcome"] = r.get("outcome")
        for i, when in enumerate(("before", "after")):
            sp = (r.get("speed") or [None, None])[i]
            m[f"{key}.speed.{when}"] = sp if r.get("outcome") != "fell" or when == "before" else None
    for r in n.get("global_angle_variants") or []:
        m[f"global_angle.{r['scenario']}.outcome"] = r.get("outcome")
        m[f"global_angle.{r['scenario']}.stable"] = r.get("stable")
    for part in ("timestep", "timestep_cycle"):
        for r in n.get(part) or []:
            m[f"{part}.{r['key']}.outcome"] = r.get("outcome")
            m[f"{part}.{r['key']}.stable"] = r.get("stable")
    ig = n.get("integrators") or {}
    m["integrators.fewest_substeps"] = n.get("integrators_enough")
    m["integrators.cvode.speed"] = (ig.get("cvode") or {}).get("speed")
    for r in ig.get("substeps") or []:
        m[f"integrators.substeps={r['substeps']}.outcome"] = r.get("outcome")
    cy = n.get("cycle") or {}
    for k in ("converged_at", "phase", "mean_speed", "stride_period"):
        if k in cy:
            m[f"cycle.{k}"] = cy[k]
    for c in n.get("checks") or []:
        m[f"verdict.{c.get('section', '-')}.{_slug(c.get('claim', ''))}"] = c.get("verdict")
    for r in (n.get("scorecard") or {}).get("rows") or []:  # the first page's verdicts (report/scorecard.py)
        m[f"scorecard.{r['id']}"] = r.get("verdict")
    m.update(adaptability_measures(n))
    return m


def adaptability_measures(n: dict) -> dict:
    """Section 9's headline numbers: each walker's atlas (report/adaptability.py atlas_summary) and
    the search toward Taga's adaptability (report/robust.py summary)."""
    m: dict = {}
    for w, a in (n.get("atlas") or {}).items():
        for d, v in (a.get("push") or {}).items():
            m[f"atlas.{w}.push.{d}.smallest_fatal"] = v.get("smallest_fatal")
            m[f"atlas.{w}.push.{d}.survived_at_verdict"] = v.get("survived_at_verdict")
        for k, v in (a.get("slope") or {}).items():
            m[f"atlas.{w}.slope.{k}"] = v
        m[f"atlas.{w}.mass.limit_kg"] = a.get("mass_kg")
        m[f"atlas.{w}.force.limit_n"] = a.get("force_n")
    r = n.get("robust")
    if r:
        m["robust.best"] = r.get("best")
        m["robust.score"] = r.get("score")
        v = r.get("verify") or {}
        m["robust.verify.reached"] = v.get("reached")
        for d, txt in (v.get("push_200") or {}).items():
            m[f"robust.verify.push_200.{d}"] = txt
        for part in ("beyond", "starting"):
            if r.get(part):
                m[f"robust.{part}.best"] = r[part].get("best")
                m[f"robust.{part}.score"] = r[part].get("score")
    return m


# an atlas measure's resolution by its third word: half the atlas's fine steps (pipeline/taga/sweeps/atlas.py Settings)
ATLAS_TOL = {"push": 2.5, "slope": 0.125, "mass": 0.5, "force": 5.0}


def made_since(runs: Path, since: float) -> tuple[int, int]:
    """(recomputed, reused): the runs of runs/*/* whose summary was written at or after `since`
    (a time.time()), and those older."""
    new = old = 0
    for f in runs.glob("*/*/summary.json"):
        try:
            t = f.stat().st_mtime
        except OSError:
            continue
        new += t >= since
        old += t < since
    return new, old


def confirmed_range(conf: dict, horizon_range: list | None) -> list | None:
    """The range the long confirmations leave (pipeline/taga/sweeps/search.py): each end is the edge's
    confirmed value, or the horizon range's own end where there was nothing beyond it to confirm."""
    if not horizon_range:
        return None
    out = list(horizon_range)
    for e in conf.get("edges") or []:
        if e.get("edge") is None:
            return None
        if e["edge"][1] is None:  # nothing beyond it (the scan's start, the declared limit): the end stays
            continue
        if e.get("confirmed") is None:  # no long run inside the edge survived
            return None
        # the end this edge moves: the low end when the point beyond it is lower (a sweep's sides
        # are those of its grid's index, which runs downward for a downslope)
        out[0 if e["edge"][1] < e["edge"][0] else 1] = e["confirmed"]
    return out


def collect(sweeps: list[Path], steady: Path, checker: validate.Checker | None = None,
            confirms: list[Path] | None = None) -> dict:
    """The measures from the robustness sweeps (one file per group; with their confirmations,
    the range reported is the confirmed one and the horizon rule's range is kept beside it) and
    the steady run."""
    m: dict = {}
    conf = {f.name.split(".")[0]: f for f in confirms or []}
    for f in sorted(sweeps):
        try:
            sw = safejson.read(f)
        except safejson.JsonFileError as e:
            raise validate.InvalidSummary(f, f"not a readable sweep ({e.reason})") from e
        if not isinstance(sw, dict) or "containing_reference" not in sw:
            raise validate.InvalidSummary(f, "not a sweep (no 'containing_reference')")
        iv = sw.get("containing_reference")
        if f.stem in conf:
            try:
                c = safejson.read(conf[f.stem])
            except safejson.JsonFileError as e:
                raise validate.InvalidSummary(conf[f.stem], f"not a readable confirmation ({e.reason})") from e
            m[f"robustness.{f.stem}.horizon_low"] = iv[0] if iv else None
            m[f"robustness.{f.stem}.horizon_high"] = iv[1] if iv else None
            iv = confirmed_range(c, iv)
        m[f"robustness.{f.stem}.low"] = iv[0] if iv else None
        m[f"robustness.{f.stem}.high"] = iv[1] if iv else None
    s = checker.summary(steady) if checker else validate.read(steady)
    m["steady.outcome"] = s.get("outcome")
    for k in STEADY:
        m[f"steady.{k}"] = s.get(k)
    return m


def tolerance_for(name: str) -> float:
    """A new measure's tolerance (a baseline keeps its own across updates)."""
    first, last = name.split(".", 1)[0], name.rsplit(".", 1)[-1]
    if first in ("scorecard", "verdict", "robust"):  # a verdict, or the search's own result: exact
        return 0.0
    if first == "atlas":
        word = name.split(".")[2] if name.count(".") >= 2 else ""
        return 0.0 if last == "survived_at_verdict" else ATLAS_TOL.get(word, 0.0)
    if first == "robustness":
        return DEFAULT_TOL["range"]
    if first == "steady":
        return DEFAULT_TOL.get(name.split(".", 1)[1], 0.0)
    if first in KIND_TOL:
        return KIND_TOL[first]
    for word in name.split("."):
        if word in KIND_TOL:
            return KIND_TOL[word]
    if last in ("converged_at",):
        return KIND_TOL["time"]
    if last in ("mean_speed", "stride_period"):
        return KIND_TOL["speed"]
    return 0.0


def compare(measures: dict, baseline: dict) -> tuple[list[tuple[str, str, str, str, str]], bool]:
    rows, ok = [], True
    names = sorted(set(measures) | set(baseline.get("measures", {})))
    for n in names:
        b = baseline.get("measures", {}).get(n)
        now = measures.get(n)
        if b is None:
            rows.append((n, "-", fmt(now), "-", "new (not in the baseline)"))
            continue
        bval, tol = b.get("value"), float(b.get("tolerance", 0))
        if isinstance(bval, str) or isinstance(now, str) or bval is None or now is None:
            good = bval == now
            verdict = "ok" if good else "DRIFT"
        else:
            diff = abs(float(now) - float(bval))
            good = math.isfinite(diff) and diff <= tol + 1e-12
            verdict = "ok" if good else f"DRIFT ({float(now) - float(bval):+.4g})"
        ok &= good
        rows.append((n, fmt(bval), fmt(now), f"{tol:g}", verdict))
    return rows, ok


def fmt(v) -> str:
    if v is None:
        return "none"
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("step", choices=["collect", "compare"])
    ap.add_argument("--sweeps", type=Path, nargs="*", default=[])
    ap.add_argument("--confirm", type=Path, nargs="*", default=[], help="the sweeps' confirmations (NAME.confirm.json)")
    ap.add_argument("--steady", type=Path)
    ap.add_argument("--numbers", type=Path, default=None, help="the report's numbers.json: every experiment and verdict")
    ap.add_argument("--runs", type=Path, default=None, help="the results' runs folder, to count what was recomputed")
    ap.add_argument("--since", type=float, default=None, help="the time (seconds since the epoch) the pipeline started")
    ap.add_argument("--out", type=Path)
    ap.add_argument("--measures", type=Path)
    ap.add_argument("--baseline", type=Path)
    ap.add_argument("--update", action="store_true")
    validate.add_config_args(ap)
    a = ap.parse_args(argv)
    if a.step == "collect":
        try:
            m = collect(a.sweeps, a.steady, validate.checker_from_args(a), a.confirm)
            if a.numbers:
                m.update(numbers_measures(safejson.read(a.numbers)))
        except validate.InvalidSummary as e:
            return validate.fail("regress", e)
        except safejson.JsonFileError as e:
            return validate.fail("regress", validate.InvalidSummary(e.path, f"not the report's numbers ({e.reason})"))
        atomic.write_json(a.out, m)
        return 0
    try:
        measures = safejson.read(a.measures)
    except safejson.JsonFileError as e:
        print(f"regress: cannot read the measures {a.measures}: {e}", file=sys.stderr)
        return 2
    if a.update:
        old = yaml.safe_load(a.baseline.read_text()) if a.baseline.exists() else {}
        tols = {k: v.get("tolerance") for k, v in (old.get("measures") or {}).items()}
        base = {"source": old.get("source", "regression baseline: `make regress UPDATE=1`"),
                "measures": {k: {"value": v, "tolerance": tols.get(k) if tols.get(k) is not None else tolerance_for(k)}
                             for k, v in sorted(measures.items())}}
        atomic.write_text(a.baseline, "# Written by `make regress UPDATE=1`; tolerances are kept across updates.\n"
                              + yaml.safe_dump(base, sort_keys=False))
        print(f"regress: baseline {a.baseline} updated ({len(measures)} measures)")
        return 0
    try:
        baseline = yaml.safe_load(a.baseline.read_text())
    except (OSError, yaml.YAMLError) as e:
        print(f"regress: cannot read the baseline {a.baseline}: {e}", file=sys.stderr)
        return 2
    rows, ok = compare(measures, baseline)
    w = [max(len(r[i]) for r in rows + [("measure", "baseline", "now", "tolerance", "verdict")]) for i in range(5)]
    line = lambda r: "  ".join(x.ljust(w[i]) for i, x in enumerate(r))  # noqa: E731
    drifted = [r for r in rows if not r[4].startswith(("ok", "new"))]
    print(line(("measure", "baseline", "now", "tolerance", "verdict")))
    for r in rows:
        print(line(r))
    if a.runs and a.since is not None:
        new, old = made_since(a.runs, a.since)
        print(f"regress: {new} runs recomputed, {old} reused from the results folder")
    if drifted:
        print(f"regress: {len(drifted)} of {len(rows)} measures drifted:")
        for r in drifted:
            print(f"  {r[0]}: {r[1]} -> {r[2]} (tolerance {r[3]})")
    print(f"regress: {'no drift' if ok else 'DRIFT from the baseline'} ({a.baseline})")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
