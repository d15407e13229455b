"""[guidance] route = "planned": routes planned on the static map and followed. A waypoint behind
a wall that the straight line runs into is reached with the route and not without it (guidance
alone, so the test is about the guidance, not the reactive layers); the key is checked."""

import numpy as np
import pytest

from afnav.scenario import ScenarioError, load_scenario, parse_scenario, run_scenario


def wall_between():
    """A closed room 10 x 6 m with a wall x = 5 from y = -3 to 1.5 between the start and the waypoint."""
    ring = [(0, -3), (10, -3), (10, 3), (0, 3)]
    walls = [{"a": list(a), "b": list(b)} for a, b in zip(ring, ring[1:] + ring[:1])]
    walls.append({"a": [5.0, -3.0], "b": [5.0, 1.5]})
    return {"name": "wall between", "waypoints": [[8.0, -1.0]], "world": {"walls": walls},
            "start": {"x_m": [1.0, 1.2], "y_m": [-1.1, -0.9], "heading_deg": [-5, 5]},
            "sensors": {"layout": "1"}, "run": {"timeout_s": 90.0}}


def test_a_planned_route_goes_round_the_wall_the_straight_line_runs_into():
    data = wall_between()
    sparse = run_scenario(parse_scenario(data, "sparse"), seed=1, reactive=False)
    data["guidance"] = {"route": "planned"}
    planned = run_scenario(parse_scenario(data, "planned"), seed=1, reactive=False)
    assert planned.outcome == "reached" and len(planned.collisions) == 0
    assert planned.route_plans >= 1 and sparse.route_plans == 0
    # Round the wall's free end (y > 1.5 at x = 5), 0.3 m clear of it (radius + the route's margin).
    near = np.abs(planned.x_m - 5.0) < 0.1
    assert near.any() and planned.y_m[near].min() > 1.5 + 0.2
    assert sparse.outcome != "reached"  # the waypoint guidance alone stays at the wall


def test_the_route_key_is_checked():
    data = wall_between()
    data["guidance"] = {"route": "shortest"}
    with pytest.raises(ScenarioError, match=r"x.toml: guidance.route = 'shortest': must be one of 'sparse', 'planned'"):
        parse_scenario(data, "x.toml").route
    assert load_scenario("office").route == "sparse"
    assert load_scenario("office", ['guidance.route="planned"']).route == "planned"


def _every_kind_of_scenario(tmp_path):
    from pathlib import Path

    from afnav.cli import main
    from afnav.floors.generate import generate, to_toml
    from afnav.scenario import names

    out = [load_scenario(n) for n in names()]
    floor = tmp_path / "floor.toml"
    floor.write_text(to_toml(generate(2001, "hard")))
    out.append(load_scenario(floor))
    lab = tmp_path / "lab.toml"
    example = Path(__file__).parents[2] / "examples" / "ros_map" / "lab_floor.yaml"
    assert main(["scenario", "import-map", str(example), "--out", str(lab)]) == 0
    out.append(load_scenario(lab))
    return out


def test_planned_routes_work_on_every_shipped_scenario_a_generated_floor_and_an_imported_map(tmp_path):
    for sc in _every_kind_of_scenario(tmp_path):
        planned = load_scenario(sc, ['guidance.route="planned"'])
        r = run_scenario(planned, seed=1, reactive=False, timeout_s=20.0)
        assert r.route_plans >= 1, sc.name
        # It drives: the guidance has a route from the start zone to the first waypoint.
        assert np.hypot(r.x_m[-1] - r.x_m[0], r.y_m[-1] - r.y_m[0]) > 1.0, sc.name
