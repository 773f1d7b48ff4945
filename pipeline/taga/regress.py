"""The nightly regression: the robustness ranges and the steady-gait measures against a
baseline committed in the repository, each with its tolerance.

    python -m pipeline.taga.regress collect --sweeps ROBUSTNESS.json... --steady SUMMARY.json --out M.json
        [--quick 0|1 --model M]
    python -m pipeline.taga.regress compare --measures M.json --baseline B.yaml [--update]

`compare` prints measure, baseline, now and verdict, and exits 1 when any measure drifted past
its tolerance (2 when the baseline cannot be read). --update rewrites the baseline's values
from the measures (keeping the tolerances) after a deliberate change. `collect` checks the
steady summary first (pipeline/taga/validate.py) and stops with exit 2 naming an invalid
summary or sweep file.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import yaml

from . import atomic, safejson, validate

STEADY = ["mean_speed", "stride_period", "step_length", "phi_amplitude", "dphi_mean", "cycles"]
DEFAULT_TOL = {"range": 0.015, "mean_speed": 0.02, "stride_period": 0.02, "step_length": 0.02,
               "phi_amplitude": 0.01, "dphi_mean": 0.02, "cycles": 1}


def confirmed_range(conf: dict, horizon_range: list | None) -> list | None:
    """The range the long confirmations leave (pipeline/taga/search.py): each end is the edge's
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
    key = "range" if name.startswith("robustness.") else name.split(".", 1)[1]
    return DEFAULT_TOL.get(key, 0.0)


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
    ap.add_argument("--out", type=Path)
    ap.add_argument("--measures", type=Path)
    ap.add_argument("--baseline", type=Path)
    ap.add_argument("--update", action="store_true")
    validate.add_config_args(ap)
    a = ap.parse_args(argv)
    if a.step == "collect":
        try:
            m = collect(a.sweeps, a.steady, validate.checker_from_args(a), a.confirm)
        except validate.InvalidSummary as e:
            return validate.fail("regress", e)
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
    print(line(("measure", "baseline", "now", "tolerance", "verdict")))
    for r in rows:
        print(line(r))
    print(f"regress: {'no drift' if ok else 'DRIFT from the baseline'} ({a.baseline})")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
