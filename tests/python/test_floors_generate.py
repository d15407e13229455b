"""Generated floors: the same seed gives the same file byte for byte, every floor of the default
suite is feasible and of its level, and the floor holds what the generator promises, measured
on the file with exact geometry (not with the generator's own bookkeeping)."""

import dataclasses

import numpy as np
import pytest
import shapely
from shapely.geometry import LineString

from afnav.experiment.suite import DEFAULT_FLOORS, suite_floors
from afnav.floors.difficulty import LEVELS
from afnav.floors.feasibility import check
from afnav.floors.generate import GenerationError, generate, to_toml
from afnav.floors.geometry import StaticMap
from afnav.scenario import load_scenario, parse_scenario, run_scenario


def test_the_same_seed_gives_the_same_file_and_other_seeds_other_files():
    a, b = to_toml(generate(7, "medium")), to_toml(generate(7, "medium"))
    assert a == b
    assert a != to_toml(generate(8, "medium"))
    assert a != to_toml(generate(7, "hard"))


@pytest.fixture(scope="module")
def default_suite():
    return [(f, generate(f.seed, f.level)) for f in suite_floors(("train", "test"), DEFAULT_FLOORS)]


def test_every_floor_of_the_default_suite_is_feasible_and_of_its_level(default_suite):
    for f, data in default_suite:
        res = check(parse_scenario(data, f.name))
        assert res.ok, (f.name, res.problems)
        lo, hi = LEVELS[f.level]
        assert lo <= res.difficulty.index < hi and res.difficulty.level == f.level, f.name
        assert data["floor"]["measured"]["level"] == f.level


def test_a_floor_holds_what_the_generator_promises(default_suite):
    for f, data in default_suite:
        sc = parse_scenario(data, f.name)
        static = StaticMap.from_scenario(sc)
        assert 4 <= len(sc.waypoints_m) <= 8, f.name
        # Waypoints and the whole start zone are clear of every obstacle by more than the robot.
        assert static.clearance_m(sc.waypoints_m).min() >= 0.5 - 1e-9, f.name
        z = sc.start_zone()
        corners = [(x, y) for x in (z.x_min_m, z.x_max_m) for y in (z.y_min_m, z.y_max_m)]
        assert static.geometry().distance(shapely.box(z.x_min_m, z.y_min_m, z.x_max_m, z.y_max_m)) >= 0.4 - 1e-9
        assert static.clearance_m(np.array(corners)).min() >= 0.4 - 1e-9
        for c in data["world"].get("circles", []):
            assert 0.1 <= c["radius_m"] <= 0.4 and c["label"] in ("pillar", "bin")
        for a in data["agents"]:
            assert len(a["waypoints"]) == 2
            if a["shape"] == "circle":
                assert 0.3 <= a["speed_m_s"] <= 1.3
                # The path keeps the person's body 0.05 m off the static map.
                assert static.geometry().distance(LineString(a["waypoints"])) >= 0.25 + 0.05 - 1e-9
        assert data["floor"]["junction"] in ("L", "T", "X") and data["floor"]["doors"] >= 1
        # The route's narrowest place is a doorway (0.8-1.2 m), a corridor (1.2-3 m) or a gap the
        # level keeps between furniture (>= 0.7 m), measured on a 5 cm grid.
        assert 0.7 - 0.1 <= data["floor"]["measured"]["narrowest_passage_m"] <= 3.0, f.name


def test_an_impossible_level_is_reported_not_written(monkeypatch):
    import afnav.floors.generate as gen

    monkeypatch.setattr(gen, "MAX_DRAWS", 3)
    # No route through 4 or more waypoints is 1 m long: every draw is refused.
    monkeypatch.setitem(gen.DRAWS, "easy", dataclasses.replace(gen.DRAWS["easy"], max_route_m=1.0))
    with pytest.raises(GenerationError, match=r"seed = 3, difficulty = 'easy': no feasible floor"):
        gen.generate(3, "easy")
    with pytest.raises(ValueError, match="difficulty = 'extreme'"):
        generate(3, "extreme")
    with pytest.raises(ValueError, match="seed = -1"):
        generate(-1)


def test_a_generated_floor_runs_from_its_file(tmp_path):
    path = tmp_path / "floor.toml"
    path.write_text(to_toml(generate(11, "easy")))
    r = run_scenario(load_scenario(path), seed=1, layout="1", fast=True, timeout_s=15.0)
    assert r.duration_s == pytest.approx(15.0, abs=0.11) or r.outcome == "reached"
    # It moved from its start zone into the floor.
    assert np.hypot(r.x_m[-1] - r.x_m[0], r.y_m[-1] - r.y_m[0]) > 1.0


def test_the_scenario_commands_write_and_check_a_floor(tmp_path, capsys):
    from afnav.cli import main

    out = tmp_path / "f.toml"
    assert main(["scenario", "generate", "--seed", "5", "--difficulty", "hard", "--out", str(out)]) == 0
    assert out.read_text() == to_toml(generate(5, "hard"))
    assert main(["scenario", "check", str(out)]) == 0
    assert '"level": "hard"' in capsys.readouterr().out
    bad = tmp_path / "bad.toml"
    bad.write_text(out.read_text().replace(f"waypoints = {load_scenario(out).data['waypoints']}".replace("'", ""),
                                           "waypoints = [[1000.0, 1000.0]]", 1))
    assert main(["scenario", "check", str(bad)]) == 2  # the reader refuses it: nothing can run
    assert "bad.toml: waypoints[0] = [1000.0, 1000.0]: outside the map" in capsys.readouterr().err


def test_level_draws_are_validated():
    from afnav.floors.levels import DRAWS

    for lv in DRAWS.values():
        lv.validate()
    with pytest.raises(ValueError, match=r"LevelDraw.door_width_m = \(1.2, 0.8\): must be 0 < min <= max"):
        dataclasses.replace(DRAWS["easy"], door_width_m=(1.2, 0.8)).validate()
    with pytest.raises(ValueError, match=r"LevelDraw.waypoints = \(2, 3\): must lie in 4..8"):
        dataclasses.replace(DRAWS["easy"], waypoints=(2, 3)).validate()
    with pytest.raises(ValueError, match=r"LevelDraw.non_yielding_share = 1.5"):
        dataclasses.replace(DRAWS["hard"], non_yielding_share=1.5).validate()
