"""Closed loop with the eRTIS simulator (fast path) and the layered controller: corridors and a
T-junction for every Table I layout, people walking towards the robot, reproducibility."""

import copy

import numpy as np
import pytest

import afnav
from afnav import scenario as S

TABLE1 = [str(n) for n in range(1, 11)]


def shortened(name: str, **edits) -> S.Scenario:
    """A shipped scenario with a nearer start and waypoints (so that the test stays short)."""
    sc = S.load_scenario(name)
    data = copy.deepcopy(sc.data)
    for k, v in edits.items():
        data[k] = v
    return S.parse_scenario(data, sc.source + " (shortened for the test)")


CORRIDOR = dict(waypoints=[[4.5, 0.0], [7.0, 0.0]],
                start={"x_m": [0.6, 1.4], "y_m": [-0.4, 0.4], "heading_deg": [-20, 20]})
JUNCTION = dict(waypoints=[[7.0, 0.0], [7.0, 3.5]],
                start={"x_m": [3.8, 4.4], "y_m": [-0.4, 0.4], "heading_deg": [-20, 20]})


@pytest.mark.slow
@pytest.mark.parametrize("layout", TABLE1)
@pytest.mark.parametrize("name, edits", [("straight_corridor", CORRIDOR), ("t_junction", JUNCTION)])
def test_corridor_and_junction_reached_without_collision_for_every_layout(name, edits, layout):
    sc = shortened(name, **edits)
    r = afnav.run_scenario(sc, seed=1, fast=True, layout=layout, timeout_s=60.0)
    assert r.outcome == "reached", (name, layout, r.outcome, r.end)
    assert r.collisions == [], (name, layout, r.collisions)
    assert len(r.reached_waypoints) == 2
    assert r.min_clearance_m > 0.0


@pytest.mark.slow
def test_people_walking_towards_the_robot_cause_an_avoidance_and_no_collision():
    sc = S.load_scenario("people_corridor")
    baseline = afnav.run_scenario(sc, seed=1, reactive=False)
    assert [c["kind"] for c in baseline.collisions][:1] == ["agent"]  # the guidance law alone is hit
    r = afnav.run_scenario(sc, seed=1, fast=True)
    assert r.outcome == "reached"
    assert r.collisions == []
    # Where each person passes, the robot is on the other side of the corridor's centre line from them
    # (they walk at y = +0.4 and -0.4; holding y = 0 would touch them: 0.4 < 0.2 + 0.25), and a
    # reactive layer is acting.
    gap = np.hypot(r.agent_x_m - r.x_m[:, None], r.agent_y_m - r.y_m[:, None]) - 0.45
    closest = np.argmin(gap, axis=0)
    person_y = r.agent_y_m[closest, np.arange(2)]
    assert np.all(np.sign(r.y_m[closest]) == -np.sign(person_y)), r.y_m[closest]
    assert np.all(gap.min(axis=0) > 0.0)
    assert all(layer != "input" for layer in r.layer[closest])


def test_same_seed_gives_bit_identical_closed_loop_results():
    a = afnav.run_scenario("doors_corridor", seed=5, fast=True, timeout_s=4.0)
    b = afnav.run_scenario("doors_corridor", seed=5, fast=True, timeout_s=4.0)
    c = afnav.run_scenario("doors_corridor", seed=6, fast=True, timeout_s=4.0)
    for k, v in a.series().items():
        assert np.array_equal(v, b.series()[k]), k
    assert a.summary() == b.summary()
    assert a.start != c.start
    assert len(a.series()["t_s"]) == 40
    assert set(a.layer) - {"input"}  # the reactive layers run


@pytest.mark.slow
def test_the_guidance_slides_round_a_wall_across_its_way_with_the_controllers_points():
    # A 2.4 m wall straight across the line to the waypoint, in the 6 m hall of single_wall.
    world = {"corridors": [{"start": [-1.0, 0.0], "end": [8.0, 0.0], "width_m": 6.0, "closed_start": True,
                            "closed_end": True, "label": "hall wall"}],
             "thick_walls": [{"a": [2.5, -1.2], "b": [2.5, 1.2], "thickness_m": 0.1, "label": "cross wall"}]}
    sc = shortened("single_wall", world=world, waypoints=[[5.0, 0.3]],
                   start={"x_m": [0.2, 0.4], "y_m": [-0.1, 0.1], "heading_deg": [-5, 5]})
    # The side is kept while the heading stays blocked (no switch to a nearer side).
    on = ["guidance.slide_look_ahead_m=0.9", "guidance.turn_in_place_rad=1.2", "guidance.slide_switch_margin_rad=0"]
    r = afnav.run_scenario(S.load_scenario(sc, overrides=on), seed=1, fast=True, layout="2", timeout_s=90.0)
    assert r.outcome == "reached" and r.collisions == [], (r.outcome, r.collisions, r.end)
    slid = r.raw["slide_side"]
    assert np.any(slid != 0), "the wall blocked the waypoint's heading at some tick"
    # Where it slid, the robot was in front of the wall (x < 2.5) and on the side it slid to.
    side = np.sign(r.y_m[np.argmax(r.x_m > 2.5)])
    assert np.all(slid[(slid != 0) & (r.x_m < 2.3)] == side)
    # The guidance law alone (no controller, so no points) never slides.
    g = afnav.run_scenario(S.load_scenario(sc, overrides=on), seed=1, reactive=False, timeout_s=30.0)
    assert np.all(g.raw["slide_side"] == 0)


def test_recorded_obstacle_points_in_robot_and_world_frames():
    """record_obstacle_points: every tick's points, the world frame placed with the tick before's
    pose (checked by hand here), tick 0 empty, and the run unchanged by recording."""
    plain = afnav.run_scenario("straight_corridor", seed=2, fast=True, layout="4", timeout_s=6)
    r = afnav.run_scenario("straight_corridor", seed=2, fast=True, layout="4", timeout_s=6,
                           record_obstacle_points=True)
    assert np.array_equal(r.raw["x_m"], plain.raw["x_m"])
    offsets = r.raw["obstacle_point_offsets"]
    assert len(offsets) == len(r.raw["t_s"]) + 1 and offsets[1] == 0
    k = int(np.argmax(np.diff(offsets)))  # the tick with the most points
    q, w = r.obstacle_points(k, "robot"), r.obstacle_points(k)
    assert len(q) > 0 and q.shape == w.shape == (len(q), 2)
    x, y, h = (r.raw[c][k - 1] for c in ("x_m", "y_m", "heading_rad"))
    expect = np.column_stack([x + np.cos(h) * q[:, 0] - np.sin(h) * q[:, 1], y + np.sin(h) * q[:, 0] + np.cos(h) * q[:, 1]])
    assert np.allclose(w, expect)
    with pytest.raises(ValueError, match="record_obstacle_points"):
        plain.obstacle_points(3)
    with pytest.raises(ValueError, match="tick"):
        r.obstacle_points(len(offsets))
