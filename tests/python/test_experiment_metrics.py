"""Experiment metrics on hand-built trajectories: deadlocks, stalls, path length, layer shares."""

import numpy as np
import pytest

from afnav.experiment.metrics import DeadlockRule, deadlock_episodes, path_length_m, run_metrics
from afnav.experiment.plan import make_plan
from afnav.experiment.report import bar_verdict, group_figures, summarise


def series(t, x, y, layer="input", clearance=1.0):
    n = len(t)
    return {"t_s": t, "x_m": x, "y_m": y, "clearance_m": np.full(n, clearance),
            "layer": np.array([layer] * n if isinstance(layer, str) else layer)}


def test_straight_drive_has_no_deadlock_and_exact_length():
    t = np.arange(0, 60, 0.1)
    x, y = 0.3 * t, np.zeros_like(t)
    assert path_length_m(x, y) == pytest.approx(0.3 * t[-1])
    m = run_metrics(series(t, x, y), [20.0, 59.0], 2, 0, "reached")
    assert not m["deadlock"] and not m["stalled"]
    assert m["waypoints_reached"] == 2 and m["share_input"] == 1.0


def test_oscillating_in_place_for_40_s_is_a_deadlock():
    t = np.arange(0, 100, 0.1)
    x = np.where(t < 30, 0.3 * t, 9.0 + 0.2 * np.sin(t))  # arrives at x = 9 m, then wiggles in place
    x = np.where(t > 70, 9.0 + 0.3 * (t - 70), x)          # and gets free at t = 70 s
    y = 0.1 * np.cos(3 * t) * (t > 30)
    episodes = deadlock_episodes(t, x, y, DeadlockRule())
    assert len(episodes) == 1
    start, end = episodes[0]
    assert 29 <= start <= 33 and 69 <= end <= 73
    assert run_metrics(series(t, x, y), [95.0], 1, 0, "reached")["deadlock"]


def test_short_stop_is_not_a_deadlock():
    t = np.arange(0, 60, 0.1)
    x = np.where(t < 20, 0.3 * t, np.where(t < 40, 6.0, 6.0 + 0.3 * (t - 40)))  # stands 20 s < 30 s
    assert deadlock_episodes(t, x, np.zeros_like(t), DeadlockRule()) == []


def test_circling_without_reaching_a_waypoint_is_a_stall_not_a_deadlock():
    t = np.arange(0, 400, 0.1)
    x, y = 2 * np.cos(0.15 * t), 2 * np.sin(0.15 * t)  # 2 m circle at 0.3 m/s
    m = run_metrics(series(t, x, y, layer="AFF_corridor"), [], 3, 0, "timeout")
    assert not m["deadlock"] and m["stalled"] and m["outcome"] == "timeout"
    assert m["share_AFF"] == 1.0


def test_plan_and_summary_counts():
    plan = make_plan(layouts=["1", "2"], runs_per_layout=3)
    assert len(plan) == 2 * 3 + 2 * 3
    assert len({s.key for s in plan}) == len(plan)
    with pytest.raises(ValueError, match="runs_per_layout = 0"):
        make_plan(runs_per_layout=0)
    rec = lambda lay, seed, coll, wp: {"spec": {"variant": "paper", "layout": lay, "seed": seed}, "key": f"{lay}/{seed}",
                                      "outcome": "reached" if wp == 4 else "timeout", "collisions": coll,
                                      "min_clearance_m": 0.1 + seed / 100, "mean_clearance_m": 0.5,
                                      "waypoints_reached": wp, "waypoints_total": 4, "time_s": 100.0,
                                      "path_length_m": 30.0, "deadlock": False, "stalled": False,
                                      "share_CA": 0.0, "share_OA": 0.1, "share_RCF": 0.2, "share_AFF": 0.3,
                                      "share_input": 0.4, "share_blind": 0.0,
                                      "collision_events": []}
    records = [rec("1", 1, 0, 4), rec("1", 2, 2, 4), rec("2", 1, 0, 3)]
    g = group_figures(records)
    assert g["runs"] == 3 and g["runs_with_collision"] == 1 and g["collisions"] == 2 and g["timeouts"] == 1
    assert g["waypoints_reached_fraction"] == pytest.approx(11 / 12)
    assert g["min_clearance_m"] == pytest.approx(0.11)
    s = summarise(records, {"scenario": "x"})
    assert [p["layout"] for p in s["per_layout"]] == ["1", "2"]
    assert s["per_layout"][0]["collisions"] == 2
    assert {f["key"] for f in s["failing_runs"]} == {"1/2", "2/1"}
    lines = bar_verdict(s, "out/failures.md")
    assert lines[0].endswith("2 of 3 runs fail; why, run by run: out/failures.md")
    assert sorted(lines[1:]) == ["  1/2: 2 contacts", "  2/1: 3 of 4 waypoints (timeout)"]


def test_the_bar_verdict_says_met_or_lists_what_failed():
    ok = {"runs": 150, "failing_runs": []}
    assert bar_verdict(ok, "f.md") == ["the paper's bar (no collision, no deadlock, every waypoint reached): met by all 150 runs"]
    failing = [{"key": f"run-{i}", "outcome": "reached", "collisions": 1 if i % 2 else 0, "deadlock": i % 2 == 0,
                "waypoints_reached": 6, "waypoints_total": 6} for i in range(12)]
    lines = bar_verdict({"runs": 150, "failing_runs": failing}, "f.md", max_listed=10)
    assert "12 of 150 runs fail" in lines[0]
    assert lines[1:3] == ["  run-0: a deadlock", "  run-1: 1 contact"]
    assert len(lines) == 1 + 10 + 1 and lines[-1] == "  ... and 2 more"


def _record(layout, seed, contacts=(), deadlocks=(), missed=None, reached=6):
    return {"key": f"paper/layout-{layout}/seed-{seed:04d}", "spec": {"variant": "paper", "layout": layout, "seed": seed},
            "collisions": len(contacts), "deadlock": bool(deadlocks), "waypoints_reached": reached,
            "waypoints_total": 6,
            "collision_events": [{"x_m": x, "y_m": y, "what": w, "kind": "agent"} for x, y, w in contacts],
            "deadlock_details": [{"x_m": x, "y_m": y} for x, y in deadlocks], "missed_leg": missed}


def test_failure_events_place_each_failure_where_its_record_says(tmp_path):
    from afnav.plots._failure_map import failure_events, failure_map
    from afnav.scenario import load_scenario

    records = [
        _record("3", 1, contacts=[(8.6, 8.7, "AGV (hall)"), (8.8, 8.9, "AGV (hall)")]),
        _record("7", 29, deadlocks=[(13.4, 0.7)], missed={"waypoint_index": 2, "x_m": 13.5, "y_m": 0.6}, reached=2),
        # A run that reached every waypoint keeps its last leg in missed_leg: not a failure.
        _record("1", 2, missed={"waypoint_index": 5, "x_m": 2.0, "y_m": 0.1}),
    ]
    ev = failure_events(records)
    assert [(e["x_m"], e["y_m"], e["what"], e["run"]) for e in ev["contacts"]] == [
        (8.6, 8.7, "AGV (hall)", "L3 s1"), (8.8, 8.9, "AGV (hall)", "L3 s1")]
    assert [(e["x_m"], e["y_m"], e["run"]) for e in ev["deadlocks"]] == [(13.4, 0.7, "L7 s29")]
    assert [(e["x_m"], e["y_m"], e["run"]) for e in ev["missed"]] == [(13.5, 0.6, "L7 s29")]
    path = failure_map(records, load_scenario("office"), tmp_path / "failures.png")
    assert path.stat().st_size > 10_000


def test_a_run_failing_at_two_places_is_labelled_at_both():
    from afnav.plots._failure_map import failure_events, labelled_events

    records = [
        # Two contacts 0.28 m apart: one place, one label.
        _record("3", 1, contacts=[(8.6, 8.7, "AGV (hall)"), (8.8, 8.9, "AGV (hall)")]),
        # A contact in the hall and, 12 m away, the end short of a waypoint: two labels.
        _record("3", 12, contacts=[(8.6, 8.7, "AGV (hall)")], missed={"waypoint_index": 2, "x_m": 13.5, "y_m": 0.6},
                reached=2),
    ]
    got = [(e["run"], e["x_m"], e["y_m"]) for e in labelled_events(failure_events(records), spacing_m=1.5)]
    assert got == [("L3 s1", 8.6, 8.7), ("L3 s12", 8.6, 8.7), ("L3 s12", 13.5, 0.6)]
