"""The feasibility check against hand-built maps with known answers: a waypoint in a wall, a door
narrower than the robot, a start zone in a pillar or outside the map, an agent walking through a
wall are refused, each naming the key; a feasible map's route and difficulty match its geometry."""

import math

import numpy as np
import pytest

from afnav.floors.feasibility import FeasibilityParams, check, require_feasible
from afnav.floors.grid import Grid, Router
from afnav.floors.geometry import StaticMap
from afnav.scenario import ScenarioError, parse_scenario


def room_and_corridor(door_width_m=1.0, waypoints=((2.0, 0.0), (2.0, 3.0)), start=None, circles=(), agents=(),
                      thick_walls=()):
    """A corridor x 0..6, y -0.75..0.75 and a room x 0..6, y 1.0..5.0 above it, joined by a door of
    ``door_width_m`` centred at x = 3 (as free space rectangles' outlines)."""
    h = door_width_m / 2
    ring_points = [(0, -0.75), (6, -0.75), (6, 0.75), (3 + h, 0.75), (3 + h, 1.0), (6, 1.0), (6, 5.0), (0, 5.0),
                   (0, 1.0), (3 - h, 1.0), (3 - h, 0.75), (0, 0.75)]
    walls = [{"a": list(a), "b": list(b)} for a, b in zip(ring_points, ring_points[1:] + ring_points[:1])]
    return {"name": "hand-built", "waypoints": [list(p) for p in waypoints],
            "world": {"walls": walls, "circles": list(circles), "thick_walls": list(thick_walls)},
            "agents": list(agents), "start": start or {"x_m": [0.5, 1.0], "y_m": [-0.2, 0.2]},
            "sensors": {"layout": "1"}}


def test_a_feasible_map_has_a_route_and_its_difficulty_is_its_geometry():
    res = check(parse_scenario(room_and_corridor(door_width_m=1.0), "room.toml"))
    assert res.ok, res.problems
    d = res.difficulty
    # The route leaves the start zone's centre (0.75, 0), follows the corridor, passes the door
    # (1.0 m, the narrowest place) and ends at (2, 3): measured on a 5 cm grid, so within two cells.
    assert d.narrowest_passage_m == pytest.approx(1.0, abs=0.1)
    straight = 1.25 + 3.0  # start centre -> (2, 0) -> (2, 3)
    via_door = 1.25 + math.hypot(3 - 2.0, 0.875) + math.hypot(3 - 2.0, 3.0 - 0.875)
    assert d.route_length_m > via_door  # it must go round through the door at x = 3
    # An 8-connected grid path is at most 8.2 % longer than the straight line it stands for (a
    # 22.5 degree heading), and the route keeps to the middle of the corridor and the door.
    assert d.route_length_m < 1.12 * via_door
    assert d.tortuosity == pytest.approx(d.route_length_m / straight, rel=1e-9)
    assert d.agents == 0 and d.level in ("easy", "medium", "hard")


def test_a_waypoint_in_a_wall_is_refused_naming_it():
    data = room_and_corridor(waypoints=((2.0, 0.0), (3.0, 2.0), (5.0, 0.88)),
                             thick_walls=[{"a": [1.0, 2.0], "b": [5.0, 2.0], "thickness_m": 0.6}])
    # Inside a solid, and in the 0.25 m between corridor and room (0.12 m from both walls): the
    # scenario reader refuses both, before anything runs.
    with pytest.raises(ScenarioError, match=r"wall.toml: waypoints\[1\] = \[3.0, 2.0\]: 0.000 m from the nearest "
                                            r"obstacle; .*; waypoints\[2\] = \[5.0, 0.88\]: 0.120 m"):
        parse_scenario(data, "wall.toml")
    # 0.22 m clear: enough for the robot's disc (0.2 m), not for the margin the check keeps.
    data = room_and_corridor(waypoints=((2.0, 0.0), (5.0, 0.53)))
    res = check(parse_scenario(data, "near.toml"))
    assert res.problems == ["waypoints[1] = [5.0, 0.53]: 0.220 m from the nearest obstacle; the robot needs "
                            "0.250 m (radius + margin 0.05 m)"]
    with pytest.raises(ScenarioError, match=r"near.toml: infeasible: waypoints\[1\]"):
        require_feasible(parse_scenario(data, "near.toml"))


def test_a_door_narrower_than_the_robot_leaves_no_route(tmp_path, capsys):
    # A 0.45 m door: the robot's disc (radius 0.2 m) needs 0.5 m with the 0.05 m margin.
    res = check(parse_scenario(room_and_corridor(door_width_m=0.45), "narrow.toml"))
    assert res.problems == [res.problems[0]] and "waypoints[1] = [2.0, 3.0]: no route" in res.problems[0]
    # 0.65 m passes (the grid's clearance is within about a cell, 0.05 m, of the exact one).
    assert check(parse_scenario(room_and_corridor(door_width_m=0.65), "ok.toml")).ok
    # `afnav scenario check` says so and fails.
    import tomlkit

    from afnav.cli import main

    path = tmp_path / "narrow.toml"
    path.write_text(tomlkit.dumps(room_and_corridor(door_width_m=0.45)))
    assert main(["scenario", "check", str(path)]) == 1
    assert "infeasible: waypoints[1] = [2.0, 3.0]: no route" in capsys.readouterr().out


def test_a_start_zone_in_a_pillar_or_outside_the_map_is_refused():
    pillar = {"center": [1.4, 0.0], "radius_m": 0.3}
    with pytest.raises(ScenarioError, match=r"pillar.toml: start = \{x_m = \[0.5, 1.2\], y_m = \[-0.3, 0.3\]\}: "
                                            r"0.000 m from the nearest obstacle"):
        parse_scenario(room_and_corridor(circles=[pillar], start={"x_m": [0.5, 1.2], "y_m": [-0.3, 0.3]}),
                       "pillar.toml")
    with pytest.raises(ScenarioError, match=r"out.toml: start = \{x_m = \[-3.0, -2.0\].*outside the map"):
        parse_scenario(room_and_corridor(start={"x_m": [-3.0, -2.0], "y_m": [0.0, 0.5]}), "out.toml")


def test_an_agent_walking_through_a_wall_is_refused():
    person = {"label": "p", "waypoints": [[1.0, 0.0], [1.0, 3.0]], "radius_m": 0.25}
    with pytest.raises(ScenarioError, match=r"agent.toml: agents\[0\].waypoints = \[\[1.0, 0.0\], \[1.0, 3.0\]\]: "
                                            r"the leg \[1.0, 0.0\] -> \[1.0, 3.0\] passes 0.000 m"):
        parse_scenario(room_and_corridor(agents=[person]), "agent.toml")
    person["waypoints"] = [[1.0, 0.0], [5.0, 0.0]]  # along the corridor: 0.75 m from its walls
    assert check(parse_scenario(room_and_corridor(agents=[person]), "agent.toml")).ok
    # Brushing a round object is the reader's to accept (the office's person 3 passes a bin), the
    # generator's check refuses it.
    bin_ = {"center": [3.0, 0.3], "radius_m": 0.2}
    res = check(parse_scenario(room_and_corridor(agents=[person], circles=[bin_]), "bin.toml"))
    assert len(res.problems) == 2 and all(p.startswith("agents[0].waypoints") for p in res.problems)


def test_static_map_clearance_is_the_exact_distance():
    sm = StaticMap.from_scenario(parse_scenario(room_and_corridor(circles=[{"center": [4.0, 3.0], "radius_m": 0.5}]),
                                                "c.toml"))
    pts = np.array([[1.0, 0.0], [4.0, 4.0], [4.0, 3.2], [2.0, 0.5]])
    np.testing.assert_allclose(sm.clearance_m(pts), [0.75, 0.5, 0.0, 0.25], atol=1e-12)


def test_router_keeps_the_clearance_and_finds_the_detour():
    sm = StaticMap.from_scenario(parse_scenario(room_and_corridor(), "r.toml"))
    grid = Grid.of(sm, 0.05)
    route = Router(grid, 0.25).route(np.array([0.75, 0.0]), np.array([2.0, 3.0]))
    assert route is not None
    assert sm.clearance_m(route).min() >= 0.25 - 0.05  # the grid's clearance is within one cell
    # It passes the door: through the wall line y = 0.875 between x = 2.5 and 3.5.
    k = np.argmin(np.abs(route[:, 1] - 0.875))
    assert 2.5 < route[k, 0] < 3.5
    with pytest.raises(ValueError, match="outside the map"):
        Router(grid, 0.25).route(np.array([-5.0, 0.0]), np.array([2.0, 3.0]))


def test_params_are_validated():
    with pytest.raises(ValueError, match=r"FeasibilityParams.cell_m = 0"):
        FeasibilityParams(cell_m=0).validate()
    with pytest.raises(ValueError, match=r"FeasibilityParams.margin_m = -1"):
        FeasibilityParams(margin_m=-1).validate()
