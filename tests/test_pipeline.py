"""The pipeline end to end: `make report QUICK=1` into a temporary folder, its report, the
regression against its baseline, resuming after a kill, bad config, the cluster profile."""
from __future__ import annotations

import fcntl
import hashlib
import json
import os
import re
import shutil
import signal
import subprocess
import time
from pathlib import Path

import pytest
import yaml
from helpers import ROOT, SANITIZED
from test_player import CHROMIUM, check_players

from pipeline.taga import pconfig, regress
from pipeline.taga.client import naming
from pipeline.taga.client.runner import taga_bin

pytestmark = [pytest.mark.skipif(SANITIZED, reason="the pipeline runs the plain build; its pieces are tested under the sanitizers"),
              pytest.mark.slow]  # minutes: the quick pipeline; left out of `make test-fast`
SNAKEMAKE = [str(ROOT / ".venv" / "bin" / "snakemake"), "-s", "pipeline/Snakefile", "--cores", "2"]


BUILD = os.path.relpath(taga_bin().parent, ROOT)  # make builds and runs the binary under test ($TAGA_BIN)


def make(*args: str, timeout: float = 600, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(["make", f"BUILD={BUILD}", *args], cwd=ROOT, capture_output=True, text=True, timeout=timeout,
                          env=env)


@pytest.fixture(scope="module")
def killed(tmp_path_factory) -> dict:
    """Snakemake interrupted while it runs, then started again, on the regression's measures of
    the quick pipeline (18 jobs: its sweeps and single runs): what it left, for
    test_killed_pipeline_resumes_without_redoing_runs. `quick` goes on in the same folder, so
    that these runs are not simulated a second time."""
    res = tmp_path_factory.mktemp("report")
    target = res / "regress" / "measures.json"
    cmd = SNAKEMAKE + [str(target), "--rerun-incomplete", "--rerun-triggers", "params", "input", "code",
                       "--config", "quick=1", f"results={res}"]
    p = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.time() + 600  # a hang guard
    while time.time() < deadline and len(list(res.glob("runs/*/*/summary.json"))) < 3:
        time.sleep(0.2)
    time.sleep(1.5)
    killed_at = time.time()
    os.killpg(p.pid, signal.SIGINT)
    p.wait(timeout=60)
    # runs whose job had finished well before the kill (a job still closing is rerun, rightly)
    done = {q: q.stat().st_mtime for q in res.glob("runs/*/*/summary.json") if q.stat().st_mtime < killed_at - 1.0}
    target_at_kill = target.exists()
    q = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=1200)
    return {"res": res, "target": target, "done": done, "target_at_kill": target_at_kill, "again": q,
            "made": {s: s.stat().st_mtime for s in res.glob("runs/*/*/summary.json")}}


@pytest.fixture(scope="module")
def quick(killed) -> Path:
    res = killed["res"]  # the killed and resumed pipeline's runs, which make report finds made
    p = make("report", "QUICK=1", f"RESULTS={res}", timeout=1800)  # a hang guard; its cost: `make bench`
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    assert f"{res}/report/index.html" in p.stdout
    return res


def pdf_text(path: Path) -> str:
    return subprocess.run(["pdftotext", "-layout", str(path), "-"], capture_output=True, text=True, check=True).stdout


def test_quick_report_exists(quick):
    """The report and its figures. How long the quick pipeline takes is a benchmark, not an
    assertion (bench/bench.py --costs, bench/RESULTS.md): a loaded machine would fail it."""
    assert (quick / "report" / "index.html").stat().st_size > 5000
    assert (quick / "report" / "report.pdf").read_bytes()[:4] == b"%PDF"
    html = (quick / "report" / "index.html").read_text()
    for fig in ("fig4_2_stick_steady.png", "fig4_3_global.png", "fig4_7_neurons.png", "fig4_20_timestep.png"):
        assert f"figures/{fig}" in html, fig
        assert (quick / "report" / "figures" / fig).exists()


def test_every_table_number_comes_from_the_runs(quick):
    """Each number the tables print is in numbers.json, which is read from the runs, and appears in the PDF."""
    n = json.loads((quick / "report" / "numbers.json").read_text())
    text = " ".join(pdf_text(quick / "report" / "report.pdf").split())
    expected = []
    st = json.loads((quick / "runs" / "steady" / "default" / "summary.json").read_text())
    assert n["steady"]["outcome"] == st["outcome"]
    expected.append(st["outcome"])
    for k in ("mean_speed", "stride_period", "step_length"):
        assert n["steady"][k] == st[k]
        if st[k] is not None:
            expected.append(f"{st[k]:.3f}")
    for g, r in n["robustness"].items():
        sw = json.loads((quick / "sweeps" / "robustness" / f"{g}.json").read_text())
        conf = json.loads((quick / "sweeps" / "robustness" / f"{g}.confirm.json").read_text())
        assert r["range"] == regress.confirmed_range(conf, sw["containing_reference"])  # the confirmed range
        assert r["intervals"] == sw["intervals"]
        if r["range"]:
            expected.append(f"{(r['range'][0] - 1) * 100:+.0f}%")
            expected.append(f"{(r['range'][1] - 1) * 100:+.0f}%")
        for lo, hi in r["intervals"]:
            expected.append(f"[{lo:.2f}, {hi:.2f}]")
    for row in n["timestep"]:
        s = json.loads((quick / "runs" / "timestep" / row["key"] / "summary.json").read_text())
        assert row["outcome"] == s["outcome"] and row["distance"] == (s["distance"] or 0.0)
        expected.append(f"{row['distance']:.2f}")
    qcfg = pconfig.load({"quick": "1"})
    # a row for every sub-step count run (the shadow runs' keys carry their solver)
    assert [row["substeps"] for row in n["integrators"]["substeps"]] == qcfg["integrators"]["substeps"]
    for row in n["integrators"]["substeps"]:
        expected.append(f"{row['rms']:.2e}")
    prov = n["provenance"]
    assert prov["runs"] == len(list(quick.glob("runs/*/*/summary.json"))) > 0
    expected.append(prov["commit"][:20])
    missing = [e for e in expected if e not in text]
    assert not missing, missing
    for bad in (r"\bnan\b", r"\bNone\b", r"\binf\b", r"\{\{", r"\}\}"):
        assert not re.search(bad, text), bad


def test_the_stability_block_is_read_from_its_runs(quick):
    """The stable rule on the quick pipeline: every run is judged by the horizon rule of the config, the
    sweeps' edges are searched and confirmed by long runs, the push-phase map and the Floquet
    estimates are in the report as their files give them."""
    cfg = pconfig.load({"quick": "1", "results": str(quick)})
    n = json.loads((quick / "report" / "numbers.json").read_text())["stability"]
    assert n["stable_rule"]["rule"] == "horizon" and n["stable_rule"]["horizon"] == cfg["stable"]["horizon"]
    for s in quick.glob("runs/*/*/summary.json"):
        d = json.loads(s.read_text())
        if "params_hash" in d and "stable_rule" in d:
            assert d["stable_rule"] == "horizon" and d["stable_horizon"] == float(
                naming.decode(s.parent.name).get("horizon", cfg["stable"]["horizon"])), s
    for g in cfg["robustness"]["groups"]:
        sw = json.loads((quick / "sweeps" / "robustness" / f"{g}.json").read_text())
        conf = json.loads((quick / "sweeps" / "robustness" / f"{g}.confirm.json").read_text())
        row = n["confirmed_ranges"][f"robustness.{g}"]
        assert row["horizon"] == sw["containing_reference"]
        assert row["confirmed"] == regress.confirmed_range(conf, sw["containing_reference"])
        assert "refine" in sw or "ends" in sw
        for e in conf["edges"]:  # the long runs: no early stop, the horizon to their end
            for r in e["runs"]:
                d = json.loads((quick / r / "summary.json").read_text())
                assert d["stopped_early"] is None
                assert d["outcome"] == "fell" or d["simulated_time"] >= e["duration"] - 1e-3
                assert d["stable_since"] + d["stable_horizon"] <= e["duration"] + 1e-3
    pm = json.loads((quick / "sweeps" / "pushmap" / "map.json").read_text())
    for d in ("forward", "backward"):
        assert n["pushmap"][d]["smallest_fatal"] == pm["directions"][d]["smallest_fatal"]
        assert n["pushmap"][d]["verdict_phases"] == cfg["pushmap"]["phases"]
    assert len(pm["phases"]["times"]) == cfg["pushmap"]["phases"]
    for e in cfg["floquet"]["eps"]:
        f = json.loads((quick / "floquet" / f"eps={e:g}" / "floquet.json").read_text())
        assert n["floquet"]["estimates"][f"{e:g}"] == f["max_abs_multiplier"]
    assert (n["floquet"]["margin"] is None) == (not n["floquet"]["reliable"])
    text = " ".join(pdf_text(quick / "report" / "report.pdf").split())
    assert "means here" in text and "Pushes at every phase" in text and "stability margin" in text


def test_crashed_runs_are_recorded(quick, tmp_path):
    d = tmp_path / "run"
    p = subprocess.run([str(ROOT / ".venv" / "bin" / "python"), "-m", "pipeline.taga.run.run_one", "--model",
                        "params/models/taga1991.yaml", "--scenario", "params/thesis/added-weight.yaml",
                        "--key", "default", "--axes", "{}", "--out", str(d)], cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 0
    s = json.loads((d / "summary.json").read_text())
    assert s["outcome"] == "crashed" and "unknown segment 'pelvis'" in s["error"]


def test_rerun_is_cached_and_regress_passes_then_fails_on_a_shifted_baseline(quick, tmp_path):
    before = {p: p.stat().st_mtime for p in quick.glob("runs/*/*/summary.json")}
    p = make("regress", "QUICK=1", f"RESULTS={quick}")
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-2000:]
    assert "no drift" in p.stdout
    assert "measure" in p.stdout and "baseline" in p.stdout and "verdict" in p.stdout
    after = {p: p.stat().st_mtime for p in quick.glob("runs/*/*/summary.json")}
    assert all(after[k] == v for k, v in before.items()), "a completed run was redone"
    base = yaml.safe_load((ROOT / "pipeline" / "regress" / "baseline-quick.yaml").read_text())
    key = "steady.stride_period" if base["measures"]["steady.stride_period"]["value"] is not None else "steady.cycles"
    v = base["measures"][key]["value"] or 0
    base["measures"][key]["value"] = v + 10 * (base["measures"][key]["tolerance"] + 1)
    shifted = tmp_path / "shifted.yaml"
    shifted.write_text(yaml.safe_dump(base))
    py = str(ROOT / ".venv" / "bin" / "python")
    r = subprocess.run([py, "-m", "pipeline.taga.regress", "compare", "--measures", str(quick / "regress" / "measures.json"),
                        "--baseline", str(shifted)], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 1
    assert "DRIFT" in r.stdout and key in r.stdout


def test_killed_pipeline_resumes_without_redoing_runs(killed, quick):
    """Snakemake interrupted while it runs, then started again: it finishes, and no run whose job
    had finished is made again (the `killed` fixture: the regression's measures of the quick
    pipeline, 18 runs, not the whole report, to keep it short); nor does the `make report` that
    went on from there (`quick`), before the tests that damage its runs."""
    done, target, q = killed["done"], killed["target"], killed["again"]
    assert len(done) >= 2
    assert not killed["target_at_kill"]
    assert q.returncode == 0, q.stderr[-3000:]
    assert target.exists()
    json.loads(target.read_text())
    for f, m in done.items():
        assert f.stat().st_mtime == m, f"{f} was redone"
    for f, m in killed["made"].items():
        json.loads(f.read_text())  # none is corrupt
        assert f.stat().st_mtime == m, f"{f} was made again by make report"


def test_bad_config_stops_before_any_run(tmp_path):
    res = tmp_path / "bad"
    p = subprocess.run(SNAKEMAKE + ["--config", f"results={res}", "model=params/models/nonexistent.yaml"], cwd=ROOT,
                       capture_output=True, text=True)
    assert p.returncode != 0
    assert "pipeline config: model: params/models/nonexistent.yaml does not exist" in p.stdout + p.stderr
    assert not (res / "runs").exists()


def test_slurm_profile_dry_run():
    p = subprocess.run(SNAKEMAKE[:3] + ["--profile", "pipeline/profiles/slurm", "--dry-run", "--config", "quick=1",
                                         "results=/tmp/taga-slurm-dry-run"], cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr[-2000:]
    assert "This was a dry-run" in p.stdout + p.stderr
    assert "run " in p.stdout + p.stderr


# ---- the cache, the locks, the report, the set-up ---------------------------------
def test_a_damaged_summary_stops_the_report_naming_it_and_the_previous_report_stays(quick, tmp_path):
    res = Path(shutil.copytree(quick, tmp_path / "res", ignore=shutil.ignore_patterns("trace.csv")))
    for s in quick.glob("runs/*/*/trace.csv"):  # the traces, linked: the report only reads them
        (res / s.relative_to(quick)).symlink_to(s)
    before = {f: f.read_bytes() for f in (res / "report").rglob("*") if f.is_file()}
    bad = res / "runs" / "steady" / "default" / "summary.json"
    bad.write_text(bad.read_text()[:300])
    py = str(ROOT / ".venv" / "bin" / "python")
    p = subprocess.run([py, "-m", "report.build", "--results", str(res), "--quick"], cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 2
    assert f"report: cannot go on: {bad}: not valid JSON" in p.stderr and "Traceback" not in p.stderr
    after = {f: f.read_bytes() for f in (res / "report").rglob("*") if f.is_file()}
    assert after == before  # the previous report, whole
    assert not (res / "report.part").exists()
    # the same under Snakemake: the report job fails, and Snakemake neither deletes nor keeps half of it
    sm = subprocess.run(SNAKEMAKE + ["--rerun-triggers", "params", "input", "code", "--config", "quick=1",
                                     f"results={res}", "--allowed-rules", "report", "all", "--forcerun", "report"],
                        cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert sm.returncode != 0
    assert f"report: cannot go on: {bad}" in sm.stdout + sm.stderr
    assert {f: f.read_bytes() for f in (res / "report").rglob("*") if f.is_file()} == before
    # `make report` first removes what fails its check (validate purge), so Snakemake reruns it
    q = subprocess.run([py, "-m", "pipeline.taga.run.validate", "purge", "--results", str(res), "--quick", "1"], cwd=ROOT,
                       capture_output=True, text=True)
    assert q.returncode == 0 and f"validate: removing {bad}" in q.stderr and not bad.exists()


@pytest.mark.parametrize("target", ["report", "regress"])
def test_a_second_make_on_the_same_results_is_refused_at_once(tmp_path, target):
    res = tmp_path / "res"
    res.mkdir()
    with open(res / ".lock", "w") as f:
        fcntl.flock(f, fcntl.LOCK_EX)  # as the first `make report` holds it, through every process it starts
        # at once: make holds the lock with flock -n, so a wait would hang here (the timeout's guard)
        p = make(target, "QUICK=1", f"RESULTS={res}", timeout=300)
    assert p.returncode != 0
    assert f"make {target}: {res} is in use by another make report, regress or calibrate" in p.stderr
    assert not (res / "runs").exists()


def test_make_deps_installs_the_compiler_and_shows_what_it_installs(tmp_path):
    """On a bare machine (here: dpkg-query says nothing is installed, apt-get is a stand-in)."""
    bin_ = tmp_path / "bin"
    bin_.mkdir()
    (bin_ / "dpkg-query").write_text("#!/bin/sh\nexit 1\n")
    (bin_ / "apt-get").write_text("#!/bin/sh\necho \"apt-get $*\"\necho \"Setting up stand-in (1.0) ...\"\n")
    (bin_ / "sudo").write_text('#!/bin/sh\nexec "$@"\n')
    for f in bin_.iterdir():
        f.chmod(0o755)
    env = {**os.environ, "PATH": f"{bin_}:{os.environ['PATH']}"}
    p = subprocess.run(["make", f"BUILD={tmp_path / 'build'}", "deps-system"], cwd=ROOT, capture_output=True, text=True,
                       env=env, timeout=60)
    assert p.returncode == 0, p.stderr
    line = next(x for x in p.stdout.splitlines() if x.startswith("make deps: installing Debian packages:"))
    for pkg in ("gcc", "make", "pkg-config", "libode-dev", "python3-venv"):
        assert f" {pkg}" in line + " ", pkg
    assert "apt-get update" in p.stdout  # apt's own output is shown, not hidden
    assert "apt-get install -y gcc" in p.stdout and "Setting up stand-in" in p.stdout
    assert (tmp_path / "build" / ".deps-system").exists()


def test_sweep_runs_start_from_their_prefix_and_equal_runs_from_zero(quick, tmp_path):
    """Every run of a sweep continued its sweep's shared prefix (c/README.md, "State snapshots"), and
    gave what the same run from t = 0 gives (timing aside)."""
    cfg = pconfig.load({"quick": "1", "results": str(quick)})
    states = sorted(quick.glob("prefix/*/*.state"))
    assert states and all(s.stat().st_size > 0 for s in states)
    checked = 0
    for summary in sorted(quick.glob("runs/*/*/summary.json")):
        scenario, key = summary.parent.parent.name, summary.parent.name
        if not pconfig.prefix_state(cfg, scenario, key) or pconfig.loads_cycle(cfg, scenario):
            continue  # a cycle.load scenario starts from the cycle state by design: not a run from t = 0
        assert "refused" not in (summary.parent / "run.log").read_text()
        if checked >= 2:
            continue
        sets = [x for p, v in pconfig.run_sets(cfg, scenario, key) for x in ("--set", f"{p}={v}")]
        out = tmp_path / f"{scenario}-{checked}"
        p = subprocess.run([str(taga_bin()), "run", cfg["model"], naming.scenario_file(scenario), *sets,
                            "--no-trace", "--quiet", "--out", str(out)], cwd=ROOT, capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
        timing = {"wall_time", "real_time_factor", "step_cost_us", "state_loaded", "state_saved"}  # and where it began and ended
        a = {k: v for k, v in json.loads(summary.read_text()).items() if k not in timing}
        b = {k: v for k, v in json.loads((out / "summary.json").read_text()).items() if k not in timing}
        assert a == b, (scenario, key)
        checked += 1
    assert checked == 2
    # the long confirmations went on from where their sweep's run stopped, and are the runs from t = 0
    ends = [s for s in sorted(quick.glob("runs/*/*stop=false*/summary.json"))
            if (json.loads(s.read_text()).get("state_loaded") or {}).get("file", "").startswith(f"{quick}/ends/")]
    assert len(ends) >= 2
    for i, summary in enumerate(ends[:2]):
        scenario, key = summary.parent.parent.name, summary.parent.name
        loaded = json.loads(summary.read_text())["state_loaded"]
        assert loaded["time"] > 3.0  # past the prefix (a change at t <= 3 s)
        sets = [x for p, v in pconfig.run_sets(cfg, scenario, key) for x in ("--set", f"{p}={v}")]
        out = tmp_path / f"long-{i}"
        p = subprocess.run([str(taga_bin()), "run", cfg["model"], naming.scenario_file(scenario), *sets,
                            "--no-trace", "--quiet", "--out", str(out)], cwd=ROOT, capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
        a = {k: v for k, v in json.loads(summary.read_text()).items() if k not in timing}
        b = {k: v for k, v in json.loads((out / "summary.json").read_text()).items() if k not in timing}
        assert a == b, (scenario, key)
        assert (summary.parent / "events.csv").read_bytes() == (out / "events.csv").read_bytes()


# ---- the report says what it shows, from the runs only ---------------------------------------
def test_the_same_results_give_the_same_report(quick, tmp_path):
    """The report is built from the runs and the config only (its dates and provenance from the
    runs' records): built again from a copy of the same results, index.html is the same byte
    for byte, and Snakemake has nothing left to do (every rule's stamp is stable)."""
    res = tmp_path / "res"
    shutil.copytree(quick, res, ignore=shutil.ignore_patterns("trace.csv", "report", ".snakemake", ".lock"))
    for t in quick.glob("runs/*/*/trace.csv"):
        (res / t.relative_to(quick)).symlink_to(t)
    py = str(ROOT / ".venv" / "bin" / "python")
    for _ in range(2):
        p = subprocess.run([py, "-m", "report.build", "--results", str(res), "--quick", "--parts", str(res / "report-parts")],
                           cwd=ROOT, capture_output=True, text=True)
        assert p.returncode == 0, p.stderr[-3000:]
        assert (res / "report" / "index.html").read_bytes() == (quick / "report" / "index.html").read_bytes()
    dry = subprocess.run([*SNAKEMAKE, "-n", "--rerun-triggers", "params", "input", "code", "--config", "quick=1",
                          f"results={quick}"], cwd=ROOT, capture_output=True, text=True, env={**os.environ, "TAGA_BIN": str(taga_bin())})
    assert dry.returncode == 0 and "Nothing to be done" in dry.stdout + dry.stderr, dry.stdout[-3000:]


def test_the_scorecard_follows_a_changed_run(quick, tmp_path):
    """The first page's scorecard is computed from the runs: the same results with the forward
    push's run made to survive (its summary rewritten, its checksum with it) give that row
    another verdict, and its cause goes with the fall."""
    res = tmp_path / "res"
    shutil.copytree(quick, res, ignore=shutil.ignore_patterns("trace.csv", "report", ".snakemake", ".lock"))
    for t in quick.glob("runs/*/*/trace.csv"):
        (res / t.relative_to(quick)).symlink_to(t)
    def row(d: Path) -> dict:
        return next(r for r in json.loads((d / "report" / "numbers.json").read_text())["scorecard"]["rows"]
                    if r["id"] == "push.forward")
    before = row(quick)
    assert before["verdict"] is False and "fell" in before["cause"]  # the quick walker falls under 200 N forward
    s = res / "runs" / "push-forward" / "default" / "summary.json"
    d = json.loads(s.read_text())
    d.update(outcome="walking", stable=True, fall=None)
    s.write_bytes(json.dumps(d).encode())
    (s.parent / "summary.json.sha256").write_text(f"{hashlib.sha256(s.read_bytes()).hexdigest()}  summary.json\n")
    py = str(ROOT / ".venv" / "bin" / "python")
    p = subprocess.run([py, "-m", "report.build", "--results", str(res), "--quick", "--parts", str(res / "report-parts")],
                       cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr[-3000:]
    after = row(res)
    assert after["verdict"] is True and after["cycle"].startswith("walking") and "fell" not in after["cause"]
    html = (res / "report" / "index.html").read_text()
    assert html.index('id="scorecard"') < html.index('id="steady"')


def test_the_report_shows_no_pipeline_timing_no_issue_numbers_and_its_gait_card(quick):
    html = (quick / "report" / "index.html").read_text()
    for bad in (r"real-time factor", r"us/step", r"\bissue \d", r"\bIssue \d", r"wall time of"):
        assert not re.search(bad, html), bad
    n = json.loads((quick / "report" / "numbers.json").read_text())
    assert "real_time_factor" not in n["steady"] and "step_cost_us" not in n["steady"]
    run = pconfig.gait_run(pconfig.load({"quick": "1", "results": str(quick)}))
    card = json.loads((quick / run / "gait.json").read_text())
    assert n["gait"]["passed"] == card["checks_passed"] and n["gait"]["total"] == card["checks_total"] > 10
    assert "Does it walk like a person?" in html and "figures/gait_card_steady.png" in html
    assert f"{card['checks_passed']} of {card['checks_total']} checks pass" in html
    # the gait card is an extension: an appendix after chapter 4's sections, the scorecard first
    assert html.index("The scorecard") < html.index("Steady walking") < html.index("Robustness") \
        < html.index("Provenance") < html.index("Does it walk like a person?")
    rec = json.loads((quick / "runs" / "steady" / "default" / "provenance.json").read_text())
    assert n["provenance"]["commit"] == (rec["commit"] or "not recorded") and rec["compiler"] in html
    assert "Built by <code>make report</code>" in html and rec["date"] in html


def test_the_report_players_play_offline_in_headless_chromium(quick):
    if CHROMIUM is None:
        pytest.skip("chromium is not installed (make test installs it: apt-get install chromium)")
    check_players(quick / "report" / "index.html")


TIMING = ("wall_time", "real_time_factor", "step_cost_us")


def _physics(p: Path) -> dict:
    return {k: v for k, v in json.loads(p.read_text()).items() if k not in TIMING}


def test_an_unrelated_model_edit_reruns_nothing(quick, params_edit):
    """Changing u0 in taga1991.yaml, which no rule of this pipeline reads, reran the
    Floquet, prefix and gait jobs and 19 batches; a new model file reran 46 jobs. Each rule now
    reads its model and the files it extends (tests/test_rule_inputs.py on the DAG). The edit is
    made in the checkout: params_edit keeps the tests that run taga on the other worker out of it
    (a split run of taga1991.yaml saved before the edit and continued during it was refused)."""
    m91, extra = ROOT / "params/models/taga1991.yaml", ROOT / "params/models/zz-issue22-unrelated.yaml"
    text = m91.read_text()
    assert "\n  u0: 5.5\n" in text
    made = {f: f.stat().st_mtime_ns for f in quick.rglob("*")
            if f.is_file() and f.suffix in (".json", ".state", ".csv", ".html", ".pdf", ".png")}
    try:
        m91.write_text(text.replace("\n  u0: 5.5\n", "\n  u0: 5.6\n", 1))
        extra.write_text("extends: taga1991.yaml\n")
        p = make("report", "QUICK=1", f"RESULTS={quick}")
    finally:
        m91.write_text(text)
        extra.unlink(missing_ok=True)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    assert "Nothing to be done" in p.stdout + p.stderr, p.stdout[-3000:]
    assert [str(f) for f, t in made.items() if f.stat().st_mtime_ns != t] == []


def test_what_the_purge_removes_is_recomputed_and_used(quick):
    """The purge once removed invalid summaries, then Snakemake said "Nothing to be done" (it
    does not remake a missing file that no job it must run needs), and the report and the
    regression kept what they had. A damaged summary, one deleted by hand, and a transient failure
    (`infrastructure`, taga's exit 1) are now run again, and the sweeps, the report and the
    regression's measures are made again from them. (Last in the module: it rebuilds `quick`.)"""
    runs = {"damaged": quick / "runs/robustness-rhythmic/factor=1.4/summary.json",
            "deleted": quick / "runs/robustness-feedback/factor=1.4/summary.json",
            "transient": quick / "runs/robustness-feedback/factor=0.6/summary.json"}
    before = {k: _physics(p) for k, p in runs.items()}
    made = {p: p.stat().st_mtime_ns for p in (quick / "report/index.html", quick / "sweeps/robustness/rhythmic.json",
                                              quick / "sweeps/robustness/feedback.json")}
    runs["damaged"].write_text("{}")
    runs["deleted"].unlink()
    s = json.loads(runs["transient"].read_text())
    runs["transient"].write_text(json.dumps({"outcome": "infrastructure", "exit": 1, "error": "taga: --out ...: in use",
                                             "attempts": 1, "stable": False, "files": s["files"], "sets": s["sets"],
                                             "params_hash": s["params_hash"], "version": s["version"]}))
    p = make("report", "QUICK=1", f"RESULTS={quick}")
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    assert "Nothing to be done" not in p.stdout + p.stderr
    assert "--forcerun" in p.stdout
    for k, path in runs.items():
        assert path.exists(), k
        assert _physics(path) == before[k], k  # the same run again, bit for bit
    for path, t in made.items():
        assert path.stat().st_mtime_ns > t, f"{path} was not made again"
    assert not (quick / ".purged").exists()
    # make regress: a summary deleted by hand is run again and the measures are made again from it
    measures = quick / "regress" / "measures.json"
    t = measures.stat().st_mtime_ns
    runs["deleted"].unlink()
    p = make("regress", "QUICK=1", f"RESULTS={quick}")
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    assert "no drift" in p.stdout
    assert runs["deleted"].exists() and _physics(runs["deleted"]) == before["deleted"]
    assert measures.stat().st_mtime_ns > t
