"""The thesis's own joints beside ours: the plan's runs (pipeline/taga/joints.py) and the
report's comparison (report/joints.py), on the configs and on synthetic summaries."""
from __future__ import annotations

import json

import jinja2
import pytest
from helpers import ROOT

from pipeline.taga import joints, pconfig, reportplan
from pipeline.taga.run import stamps
from pipeline.taga.sweeps import batch
from report import build, joints as J

THESIS_KEY = "fixed=joint+planar=hinge_plane2d"


def cfg(quick: str = "0", **over):
    c = pconfig.load({"quick": quick, "results": "R"})
    c.update(over)
    return c


@pytest.mark.parametrize("quick", ["0", "1"])
def test_the_plan_runs_the_steady_walk_and_each_group_again_with_the_thesis_joints(quick):
    c = cfg(quick)
    d = c["joints"].get("steady_duration")
    assert joints.steady_runs(c) == ([f"runs/steady/duration={d:g}+{THESIS_KEY}", f"runs/steady/duration={d:g}"] if d
                                     else [f"runs/steady/{THESIS_KEY}"])
    assert joints.steady_key(c, False) == (f"duration={d:g}" if d else "default")
    assert set(joints.groups(c)) <= set(c["robustness"]["groups"]) and joints.groups(c)
    for g in joints.groups(c):
        assert (joints.KIND, g) in batch.sweeps(c)
        ours = pconfig.robustness_coarse(c, g)
        theirs = batch.coarse_runs(c, joints.KIND, g)
        keyed = [r + "+" + THESIS_KEY for r in ours]
        if c["joints"].get("coarse") is None:
            assert keyed == theirs  # the same grid, keyed by the realisation
        else:  # a coarser grid from the same start to the same end, on the fine grid, keyed by the realisation
            own = c["joints"]["coarse"]
            assert len(theirs) < len(keyed) and theirs[0] == keyed[0] and theirs[-1] == keyed[-1]
            values = [round(own["lo"] + i * own["step"], 10) for i in range(len(theirs))]
            assert theirs == [f"runs/{c['robustness']['groups'][g]}/factor={v:g}+{THESIS_KEY}" for v in values]
        assert pconfig.sweep_runs(c, joints.KIND, g, [0.5]) == [f"runs/{c['robustness']['groups'][g]}/factor=0.5+{THESIS_KEY}"]
        assert {f"R/sweeps/{joints.KIND}/{g}.json", f"R/sweeps/{joints.KIND}/{g}.confirm.json"} <= set(reportplan.sweep_files(c))
        scen, key = batch.scenario_and_key(theirs[0])
        sets = dict(pconfig.run_sets(c, scen, key))
        assert sets["numerics.planar"] == "hinge_plane2d" and sets["numerics.fixed_joints"] == "joint"
        # their own shared prefix, keyed by the realisation: ours keep theirs
        assert pconfig.prefix_key(c, scen, key) == THESIS_KEY
        assert f"--load-state R/prefix/{scen}/{THESIS_KEY}.state" in stamps.args(c, scen, key)
        assert pconfig.prefix_key(c, scen, key.split("+")[0]) == "default"
    for r in joints.steady_runs(c):
        assert r in reportplan.report_runs(c) and batch.static_owners(c)[r].startswith("joints.")


def test_a_coarser_grid_for_the_thesis_joints_costs_fewer_runs():
    c = cfg()
    c["joints"] = dict(c["joints"], coarse={"lo": 0.0, "hi": 2.0, "step": 0.2})
    pconfig.check(c)
    runs = batch.coarse_runs(c, joints.KIND, "weights")
    assert len(runs) == 11 and runs[5] == f"runs/robustness-weights/factor=1+{THESIS_KEY}"
    ours = c["robustness"]["coarse"]
    assert len(pconfig.robustness_coarse(c, "weights")) == round((ours["hi"] - ours["lo"]) / ours["step"]) + 1  # ours keep theirs


def test_without_a_joints_entry_nothing_more_runs():
    c = cfg()
    c.pop("joints")
    assert joints.steady_runs(c) == [] and joints.groups(c) == []
    assert not any(k == joints.KIND for k, _ in batch.sweeps(c))
    pconfig.check(c)


@pytest.mark.parametrize("bad, msg", [
    ({"thesis": {"planer": "hinge_plane2d"}}, "joints.thesis.planer"),
    ({"thesis": {"planar": "hinges"}}, "one of ball_projection, hinge_plane2d"),
    ({"thesis": {"dt": 0.001}}, "joints.thesis.dt"),
    ({"thesis": {"planar": "hinge_plane2d"}, "robustness_groups": ["mass"]}, "'mass' is not one of robustness.groups"),
    ({"thesis": {"planar": "hinge_plane2d"}, "steady": "yes"}, "joints.steady: 'yes' is not of type 'boolean'"),
    ({"thesis": {}, "sweeps": []},
     "joints: unknown key 'sweeps' (allowed: coarse, robustness_groups, steady, steady_duration, thesis)"),
    ({"thesis": {"planar": "hinge_plane2d"}, "coarse": {"lo": 1.2, "hi": 2.0, "step": 0.2}}, "containing robustness.reference"),
    ({"thesis": {"planar": "hinge_plane2d"}, "steady_duration": -1}, "joints.steady_duration: -1 is less than or equal to the minimum of 0 (seconds, a number > 0)"),
    ({"thesis": {"planar": "hinge_plane2d"}, "coarse": {"lo": 0.0, "hi": 2.0, "step": 0.205}}, "on the fine grid"),
    ({"thesis": {"planar": "hinge_plane2d"}, "coarse": {"lo": 0.0, "step": 0.2}}, "joints.coarse: missing key 'hi'"),
])
def test_a_bad_joints_entry_stops_the_pipeline_before_any_run(bad, msg):
    with pytest.raises(pconfig.ConfigError, match=msg.replace("(", r"\(").replace(")", r"\)")):
        pconfig.check(cfg(joints=bad))


# ---- the report's comparison, on synthetic summaries and sweep rows ----------------------------
def row(group, ours, intervals=None, end=False):
    return {"group": group, "what": group, "section": "4.7", "ours": ours, "intervals": intervals or ([ours] if ours else []),
            "at_scan_end": end}


def steady(speed, period, in_order=True, violations=0):
    return {"outcome": "walking", "stable": True, "mean_speed": speed, "stride_period": period, "step_length": speed * period / 2,
            "states_in_order": in_order, "state_order_violations": violations, "converged": True}


def test_the_comparison_gives_speed_change_and_edge_shifts_and_says_so():
    d = J.compare(steady(0.934, 0.815), steady(0.901, 0.816, False, 10),
                  [row("weights", [0.78, 1.3]), row("feedback", [0.5, 1.4]), row("impedance", [0.76, 2.0], end=True),
                   row("rhythmic", [0.9, 1.56])],
                  [row("weights", [0.78, 1.3]), row("feedback", [0.55, 1.37]), row("impedance", None),
                   row("rhythmic", None, [[0.7, 0.9], [1.4, 1.4]])],
                  {("sg4", "sg6"): 10},
                  {"impedance": {"outcome": "walking", "stable": False, "states_in_order": False},
                   "rhythmic": {"outcome": "fell", "stable": False, "states_in_order": True}})
    assert d["steady"]["speed_change"] == pytest.approx(0.901 / 0.934 - 1)
    assert d["steady"]["stride_change"] == pytest.approx(0.816 / 0.815 - 1)
    g = {x["group"]: x for x in d["groups"]}
    assert g["weights"]["shift"] == [0, 0]
    assert g["feedback"]["shift"] == pytest.approx([0.05, -0.03])
    assert g["impedance"]["shift"] is None and g["impedance"]["ours_scan_end"]
    s = d["summary"]
    assert "3.5 % slower (0.901 against 0.934 m/s)" in s and "0.1 % longer" in s
    assert "leave their order 10 times (ours 0): sg4 to sg6 10 times" in s
    assert "1 of the 2 robustness groups with a stable range in both has the same range; the edges move, low / high, " \
           "for feedback by +5 / -3 points (0.50-1.40 with ours, 0.55-1.37 with the thesis's)" in s
    assert "no stable range contains the factor 1 in 2 groups (impedance, rhythmic)" in s
    assert ": at 1 itself it walks on to the end of the run in 1 of them, but with its global states out of order" in s
    assert "; its stable intervals: rhythmic 0.70-0.90 and 1.40-1.40." in s
    assert g["impedance"]["thesis_at_one"]["states_in_order"] is False and g["weights"]["thesis_at_one"] is None


def test_the_comparison_names_the_groups_that_move_and_sums_up_those_that_barely_do():
    ours = [row("weights", [0.0, 1.54]), row("feedback", [0.12, 4.0]), row("impedance", [0.75, 4.0]), row("rhythmic", [0.44, 3.54])]
    theirs = [row("weights", [0.0, 1.55]), row("feedback", [0.12, 4.0]), row("impedance", [0.74, 4.0]), row("rhythmic", [0.0, 3.23])]
    s = J.compare(steady(1.188, 1.285), steady(1.197, 1.274), ours, theirs)["summary"]
    assert "1 of the 4 robustness groups with a stable range in both has the same range, 2 have both edges within " \
           "2 points of the factor (weights, impedance); the edges move, low / high, for rhythmic by -44 / -31 points " \
           "(0.44-3.54 with ours, 0.00-3.23 with the thesis's)." in s
    one = J.compare(None, None, ours[:2], [row("weights", [0.0, 1.55]), row("feedback", [0.0, 4.0])])["summary"]
    assert "0 of the 2 robustness groups with a stable range in both have the same range, 1 has both its edges within " \
           "2 points of the factor (weights); the edges move, low / high, for feedback by -12 / +0 points" in one
    two = J.compare(None, None, ours[:2], [row("weights", [0.0, 1.54]), row("feedback", [0.12, 4.0])])["summary"]
    assert "2 of the 2 robustness groups with a stable range in both have the same range." in two


def test_the_comparison_without_runs_says_what_is_missing():
    d = J.compare(None, None, [row("weights", None)], [row("weights", None)])
    assert d["steady"]["speed_change"] is None
    assert d["summary"] == "Neither realisation has a stable range containing the factor 1 for weights."
    faster = J.compare(steady(0.9, 0.8), steady(0.95, 0.78), [row("w", None)], [row("w", [0.9, 1.1])])
    assert "5.6 % faster" in faster["summary"] and "2.5 % shorter" in faster["summary"]
    assert "Only with the thesis's joints does a stable range contain the factor 1 for w." in faster["summary"]
    assert J.compare(steady(0.9, 0.8), steady(0.9, 0.8), [], [])["groups"] == []


def test_the_verdict_at_the_factor_1_is_read_from_the_sweep_s_run(tmp_path):
    class R:  # the report's Results, as far as at_reference uses it
        @staticmethod
        def summary(path):
            return json.loads(path.read_text()) if path.exists() else None
    (tmp_path / "r1").mkdir()
    (tmp_path / "r1" / "summary.json").write_text('{"outcome": "walking", "stable": false, "states_in_order": false}')
    pts = [{"value": 0.9, "stable": True, "run": str(tmp_path / "r0")}, {"value": 1.0, "stable": False, "run": str(tmp_path / "r1")}]
    assert J.at_reference(R, pts, 1.0) == {"outcome": "walking", "stable": False, "states_in_order": False,
                                           "state_order_violations": None, "flight_time": None}
    assert J.at_reference(R, pts, 1.1) is None and J.at_reference(R, [], 1.0) is None


def test_order_breaks_counts_the_changes_that_skip_a_state_after_the_start_up():
    ev = [{"kind": "state", "t": t, "detail": d} for t, d in
          [(0.1, "sg2"), (0.5, "sg4"), (1.0, "sg1"), (1.1, "sg2"), (1.2, "sg3"), (1.3, "sg4"), (1.4, "sg6"),
           (1.5, "sg1"), (1.6, "sg2"), (1.7, "sg3"), (1.8, "sg4"), (1.9, "sg6")]]
    ev.insert(3, {"kind": "touchdown", "t": 1.05, "detail": "right"})
    assert J.order_breaks(ev) == {("sg2", "sg4"): 1, ("sg4", "sg1"): 1, ("sg4", "sg6"): 2}
    assert J.order_breaks(ev, 1.0) == {("sg4", "sg6"): 2}


def test_the_table_shows_both_realisations_side_by_side():
    d = J.compare(steady(0.934, 0.815), steady(0.901, 0.816), [row("weights", [0.78, 1.3])], [row("weights", [0.8, 1.25])])
    d["realisations"] = {"ours": J.OURS, "thesis_joints": J.THESIS}
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(ROOT / "report" / "templates"), autoescape=True)
    html = env.get_template("joints.html.j2").render(joints=d, num=build.num)
    for text in ("0.934", "0.901", "-3.5 %", "0.815", "0.816", "0.78 .. 1.30", "0.80 .. 1.25", "+2 / -5", J.THESIS,
                 "all stable: [0.78, 1.30]", "all stable: [0.80, 1.25]"):
        assert text in html, text
    assert env.get_template("joints.html.j2").render(joints=None, num=build.num).strip() == ""
    assert '{% include "joints.html.j2" %}' in (ROOT / "report" / "templates" / "report.html.j2").read_text()
