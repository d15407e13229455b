"""Scenario files: the shipped ones load; malformed ones fail naming file, key path and value;
guidance-only runs are reproducible and picklable."""

import pickle

import numpy as np
import pytest

import afnav
from afnav import scenario as S

GOOD = """
waypoints = [[5.0, 0.0]]
[world]
corridors = [{ start = [0.0, 0.0], end = [8.0, 0.0], width_m = 2.0, closed_start = true }]
[start]
x_m = [0.5, 1.0]
y_m = [-0.2, 0.2]
heading_deg = [-10, 10]
[sensors]
layout = "4"
"""


def write(tmp_path, text, name="s.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_shipped_scenarios_load():
    names = S.names()
    for required in ("straight_corridor", "t_junction", "doors_corridor", "single_wall", "pillars",
                     "people_corridor"):
        assert required in names
    for n in names:
        sc = S.load_scenario(n)
        assert len(sc.waypoints_m) >= 1
        assert sc.sensors()
        sc.world_spec().validate()


@pytest.mark.parametrize("edit, key, value", [
    (("width_m = 2.0", "width_m = -2.0"), "world.corridors[0].width_m", "-2.0"),
    (("x_m = [0.5, 1.0]", "x_m = [1.0, 0.5]"), "start.x_m", "[1.0, 0.5]"),
    (('layout = "4"', 'layout = "42"'), "sensors.layout", "'42'"),
    (("[sensors]", "[robot]\nv_max_m_s = -0.3\n[sensors]"), "robot.v_max_m_s", "-0.3"),
    (("[sensors]", "[robot]\nspeed = 1\n[sensors]"), "robot.speed", "1"),
    (("waypoints = [[5.0, 0.0]]", "waypoints = [[5.0, \"a\"]]"), "waypoints[0]", "[5.0, 'a']"),
    (("[sensors]", "[[agents]]\nwaypoints = [[1.0, 0.0], [2.0, 0.0]]\nspeed_m_s = 0\n[sensors]"),
     "agents[0].speed_m_s", "0"),
    (("closed_start = true", "closed_start = true, doors = [{ side = \"up\", at_m = 2.0, width_m = 1.0 }]"),
     "world.corridors[0].doors[0].side", "'up'"),
    (("[sensors]", "[run]\nsonar = \"slow\"\n[sensors]"), "run.sonar", "'slow'"),
    (("[sensors]", "[guidance]\ndetour_follows_slide = 1\n[sensors]"), "guidance.detour_follows_slide", "1"),
])
def test_malformed_scenario_names_file_key_and_value(tmp_path, edit, key, value):
    p = write(tmp_path, GOOD.replace(*edit), "bad.toml")
    with pytest.raises(S.ScenarioError) as err:
        S.load_scenario(p)
    msg = str(err.value)
    assert msg.startswith(f"{p}: {key} = {value}"), msg


def test_guidance_flags_are_read_as_booleans(tmp_path):
    p = write(tmp_path, GOOD.replace("[sensors]", "[guidance]\ndetour_follows_slide = false\n[sensors]"), "flag.toml")
    assert S.load_scenario(p).guidance_params().detour_follows_slide is False
    assert S.load_scenario(p, ["guidance.detour_follows_slide=true"]).guidance_params().detour_follows_slide is True
    assert S.load_scenario(write(tmp_path, GOOD, "plain.toml")).guidance_params().detour_follows_slide is True  # the default


def test_missing_and_unparsable(tmp_path):
    with pytest.raises(S.ScenarioError, match=r"bad\.toml: start: missing"):
        S.load_scenario(write(tmp_path, GOOD.replace("[start]\nx_m = [0.5, 1.0]\ny_m = [-0.2, 0.2]\n"
                                                     "heading_deg = [-10, 10]\n", ""), "bad.toml"))
    with pytest.raises(S.ScenarioError, match=r"bad\.toml: elsewhere = .*unknown key"):
        S.load_scenario(write(tmp_path, GOOD.replace("[start]", "[elsewhere]"), "bad.toml"))
    with pytest.raises(S.ScenarioError, match="not valid TOML"):
        S.load_scenario(write(tmp_path, "waypoints = [", "broken.toml"))
    with pytest.raises(S.ScenarioError, match="no such scenario"):
        S.load_scenario("no_such_scenario")
    p = write(tmp_path, GOOD.replace("y_m = [-0.2, 0.2]", "y_m = [0.95, 1.0]"), "blocked.toml")
    with pytest.raises(S.ScenarioError, match=r"blocked\.toml: start = "):
        S.load_scenario(p)


def test_guidance_only_runs_are_reproducible_and_picklable(tmp_path):
    sc = S.load_scenario(write(tmp_path, GOOD))
    a = afnav.run_scenario(sc, seed=3, reactive=False)
    b = afnav.run_scenario(str(tmp_path / "s.toml"), seed=3, reactive=False)
    c = afnav.run_scenario(sc, seed=4, reactive=False)
    assert a.outcome == "reached" and not a.collisions
    for k, v in a.series().items():
        assert np.array_equal(v, b.series()[k]), k
    assert a.start != c.start
    r = pickle.loads(pickle.dumps(a))
    assert np.array_equal(r.series()["x_m"], a.series()["x_m"]) and r.summary() == a.summary()
    assert pickle.loads(pickle.dumps(sc)).world_spec().walls_m.shape == sc.world_spec().walls_m.shape
    s = a.series()
    assert len({len(v) for v in s.values()}) == 1
    assert set(s["layer"]) == {"input"}
    assert a.summary()["waypoints_total"] == 1


AGENT = "[[agents]]\nwaypoints = [[1.0, 0.0], [2.0, 0.0]]\n"


def test_agent_patience_and_sidestep_keys(tmp_path):
    sc = S.load_scenario(write(tmp_path, GOOD.replace("[sensors]", AGENT + "[sensors]")))
    a = sc.world_spec().agents[0]
    assert a.yield_patience_s == afnav.world.AgentSpec.DEFAULTS["yield_patience_s"] == 3.0
    assert a.sidestep_max_m == afnav.world.AgentSpec.DEFAULTS["sidestep_max_m"] == 1.0
    sc = S.load_scenario(write(tmp_path, GOOD.replace(
        "[sensors]", AGENT + "yield_patience_s = 0\nsidestep_max_m = 0.8\n[sensors]")))
    a = sc.world_spec().agents[0]
    assert (a.yield_patience_s, a.sidestep_max_m) == (0.0, 0.8)
    # The shipped blind walkers never yield, so they never step aside either.
    for agent in S.load_scenario("people_corridor").world_spec().agents:
        assert agent.yield_distance_m == 0.0


@pytest.mark.parametrize("line, key, value", [
    ("yield_patience_s = -1.0", "agents[0].yield_patience_s", "-1.0"),
    ("yield_patience_s = \"long\"", "agents[0].yield_patience_s", "'long'"),
    ("sidestep_max_m = 0.0", "agents[0].sidestep_max_m", "0.0"),
    ("sidestep_max_m = -0.5", "agents[0].sidestep_max_m", "-0.5"),
])
def test_bad_agent_patience_and_sidestep_name_file_key_and_value(tmp_path, line, key, value):
    p = write(tmp_path, GOOD.replace("[sensors]", AGENT + line + "\n[sensors]"), "bad.toml")
    with pytest.raises(S.ScenarioError) as err:
        S.load_scenario(p)
    assert str(err.value).startswith(f"{p}: {key} = {value}"), str(err.value)


def test_agent_spec_validates_patience_and_sidestep():
    with pytest.raises(ValueError, match="yield_patience_s = -2"):
        afnav.world.AgentSpec("p", "circle", np.array([[0.0, 0.0], [1.0, 0.0]]), yield_patience_s=-2.0)
    with pytest.raises(ValueError, match="sidestep_max_m = 0"):
        afnav.world.AgentSpec("p", "circle", np.array([[0.0, 0.0], [1.0, 0.0]]), sidestep_max_m=0.0)


def test_narrow_passages_has_the_passages_its_name_promises():
    """narrow_passages: a 0.8 m doorway, 1.2 m corridors with a 90 degree turn, one person (exact
    distances between the walls' faces, from the file's 0.15 m thick wall centre lines)."""
    import shapely
    from shapely.geometry import LineString, Point

    sc = S.load_scenario("narrow_passages")
    walls = sc.data["world"]["thick_walls"]
    solid = {i: LineString([w["a"], w["b"]]).buffer(w["thickness_m"] / 2, cap_style="flat") for i, w in enumerate(walls)}
    by_label = lambda label: shapely.union_all([solid[i] for i, w in enumerate(walls) if w["label"] == label])  # noqa: E731
    assert by_label("door jamb").geoms[0].distance(by_label("door jamb").geoms[1]) == pytest.approx(0.8)
    corridor = [solid[i] for i, w in enumerate(walls) if w["label"] == "corridor wall"]
    # Along x (y = 0) and along y (x = 12): 1.2 m between the faces.
    for line in (LineString([(8.0, -2.0), (8.0, 2.0)]), LineString([(10.0, 4.0), (14.0, 4.0)])):
        hits = [s for s in corridor if s.intersects(line)]
        assert len(hits) == 2 and hits[0].distance(hits[1]) == pytest.approx(1.2)
    assert len(sc.world_spec().agents) == 1
    # The route turns 90 degrees: waypoints along x, then along y.
    wp = sc.waypoints_m
    assert wp[1][1] == wp[0][1] and wp[2][0] == wp[1][0]
    assert all(Point(p).distance(shapely.union_all(list(solid.values()))) >= 0.4 for p in wp)
