"""One source of truth per parameter: the C++ structs' in-class defaults. Every bound parameter
struct exposes every scalar field of its header with the header's default, field by field (read
from the header text, the independent truth), and the scenario reader's defaults and keys are
those C++ defaults and fields (the controller's have their own test, tests/python/test_control*)."""

from __future__ import annotations

import inspect
import re
from pathlib import Path

import pytest

import afnav
from afnav import world
from afnav._core import sonar as core_sonar
from afnav.scenario import GUIDANCE_TURN_SHARE, parse_scenario
from afnav.scenario.spec import _GUIDANCE_FIELDS, _GUIDANCE_FLAGS, _ROBOT_FIELDS, _ROBOT_FLAGS, _RUN_KEYS, _SONAR_KEYS
from afnav.scenario.world_build import AGENT_KEYS, _surface
from afnav.scenario.reader import _Reader

INCLUDE = Path(__file__).resolve().parents[2] / "cpp" / "include" / "afnav"
SCALAR = r"(?:double|float|int|bool|std::size_t|std::uint64_t)"


def header_fields(header: str, struct: str) -> dict:
    """The scalar fields of ``struct`` in ``header``: name -> default (a number or bool), or None
    when the default is not a literal."""
    text = (INCLUDE / header).read_text()
    m = re.search(rf"struct {struct} \{{(.*?)\n\}};", text, re.S)
    assert m, f"{header}: no struct {struct}"
    out = {}
    for line in m.group(1).split("\n"):
        code = line.split("//")[0].strip()
        d = re.match(rf"^{SCALAR}\s+(.+);$", code)
        if not d or "(" in d.group(1) or "[" in d.group(1):  # a member function or an array
            continue
        for decl in d.group(1).split(","):
            name, _, value = (s.strip() for s in decl.partition("="))
            out[name] = literal(value)
    return out


def literal(text: str):
    if text in ("true", "false"):
        return text == "true"
    try:
        return float(text)
    except ValueError:
        return None


def bound_fields(cls) -> dict:
    """The read-write scalar properties of a bound struct: name -> default."""
    d = cls()
    return {k: getattr(d, k) for k, v in vars(cls).items()
            if isinstance(v, property) and v.fset is not None and isinstance(getattr(d, k), (bool, int, float))}


STRUCTS = [
    ("sim/world/robot_params.hpp", "RobotParams", world.RobotParams),
    ("control/guidance/guidance_params.hpp", "GuidanceParams", world.GuidanceParams),
    ("sim/loop/loop_setup.hpp", "LoopParams", world.LoopParams),
    ("sim/loop/loop_setup.hpp", "StartZone", world.StartZone),
    ("sim/sonar/array.hpp", "ArrayParams", core_sonar.ArrayParams),
    ("sim/sonar/call.hpp", "CallParams", core_sonar.CallParams),
    ("sim/sonar/medium.hpp", "MediumParams", core_sonar.MediumParams),
    ("sim/sonar/scene_reflectors.hpp", "ReflectorModelParams", core_sonar.ReflectorModelParams),
    ("sim/sonar/ertis_params.hpp", "ProcessingParams", core_sonar.ProcessingParams),
    ("sim/sonar/ertis_params.hpp", "FastPathParams", core_sonar.FastPathParams),
    ("sim/sonar/ertis_params.hpp", "ErtisParams", core_sonar.ErtisParams),
]


@pytest.mark.parametrize("header, struct, cls", STRUCTS, ids=[s[1] for s in STRUCTS])
def test_every_scalar_field_is_bound_with_the_headers_default(header, struct, cls):
    declared, bound = header_fields(header, struct), bound_fields(cls)
    assert declared, f"{struct}: no scalar field found in {header}"
    assert set(declared) == set(bound), (f"{struct}: only in the header {sorted(set(declared) - set(bound))}, "
                                         f"only bound {sorted(set(bound) - set(declared))}")
    for name, value in declared.items():
        if value is not None:
            assert bound[name] == value, f"{struct}.{name}: bound {bound[name]!r}, header {value!r}"


def test_the_readers_robot_and_guidance_keys_are_the_structs_fields():
    assert set(_ROBOT_FIELDS) | set(_ROBOT_FLAGS) == set(header_fields("sim/world/robot_params.hpp", "RobotParams"))
    guidance = header_fields("control/guidance/guidance_params.hpp", "GuidanceParams")
    assert set(_GUIDANCE_FIELDS) | set(_GUIDANCE_FLAGS) == set(guidance)
    assert set(_GUIDANCE_FLAGS) == {k for k, v in guidance.items() if isinstance(v, bool)}
    loop = header_fields("sim/loop/loop_setup.hpp", "LoopParams")
    assert _RUN_KEYS - {"sonar"} <= set(loop)


MINIMAL = {"waypoints": [[3.0, 0.0]], "start": {"x_m": 0.0, "y_m": 0.0}, "sensors": {"layout": "1"},
           "world": {"corridors": [{"start": [-1, 0], "end": [5, 0], "width_m": 2.0, "closed_start": True,
                                    "closed_end": True}]}}


def test_a_scenario_without_tables_gets_the_cpp_defaults():
    sc = parse_scenario(MINIMAL, "minimal.toml")
    robot = header_fields("sim/world/robot_params.hpp", "RobotParams")
    r = sc.robot_params()
    assert {k: getattr(r, k) for k in robot} == robot
    loop = header_fields("sim/loop/loop_setup.hpp", "LoopParams")
    p = sc.loop_params()
    assert {k: getattr(p, k) for k in loop} == loop
    assert sc.start_zone().min_clearance_m == header_fields("sim/loop/loop_setup.hpp", "StartZone")["min_clearance_m"]
    # The guidance: its own defaults, but the robot's speed and acceleration limits and the share of
    # its turn rate that the C++ defaults give (0.5 rad/s of 1 rad/s).
    guidance = header_fields("control/guidance/guidance_params.hpp", "GuidanceParams")
    g = sc.guidance_params()
    shared = {"v_max_m_s", "accel_max_m_s2", "angular_accel_max_rad_s2"}
    for k, v in guidance.items():
        want = robot[k] if k in shared else (GUIDANCE_TURN_SHARE * robot[k] if k == "omega_max_rad_s" else v)
        assert getattr(g, k) == want, k
    assert GUIDANCE_TURN_SHARE == guidance["omega_max_rad_s"] / robot["omega_max_rad_s"] == 0.5


def test_an_agent_without_keys_gets_the_agentspecs_defaults():
    declared = header_fields("sim/world/world_spec.hpp", "AgentSpec")
    assert set(world.AgentSpec.DEFAULTS) == set(declared)
    assert world.AgentSpec.DEFAULTS == declared
    assert AGENT_KEYS == set(declared) | {"label", "shape", "waypoints"}
    data = {**MINIMAL, "agents": [{"waypoints": [[1.0, -0.5], [4.0, -0.5]]}]}
    a = parse_scenario(data, "agent.toml").world_spec().agents[0]
    for k, v in declared.items():
        assert getattr(a, k) == v, k


def test_walls_and_circles_without_keys_get_the_scenes_defaults():
    wall = header_fields("sim/scene.hpp", "WallSegment")
    circle = header_fields("sim/scene.hpp", "CircleObstacle")
    assert world.WorldSpec.WALL_DEFAULTS == {k: wall[k] for k in ("reflectivity", "roughness")}
    assert world.WorldSpec.CIRCLE_DEFAULTS == {"reflectivity": circle["reflectivity"]}
    rd = _Reader("x.toml")
    assert _surface(rd, {}, "world.walls[0]", "wall") == {"label": "wall", **world.WorldSpec.WALL_DEFAULTS}
    assert _surface(rd, {}, "world.circles[0]", "circle", world.WorldSpec.CIRCLE_DEFAULTS) == {
        "label": "circle", **world.WorldSpec.CIRCLE_DEFAULTS}
    signature = inspect.signature(world.corridor).parameters
    assert {k: signature[k].default for k in ("reflectivity", "roughness")} == world.WorldSpec.WALL_DEFAULTS


def test_the_sonar_tables_keys_are_the_simulators_settings():
    # [sonar] keys are ErtisSimulator's keyword settings (their defaults: ErtisParams, None in Python)
    # and the grid's blind range.
    params = inspect.signature(afnav.sonar.ErtisSimulator.__init__).parameters
    settings = {k for k, p in params.items() if p.kind is p.KEYWORD_ONLY} - {
        "mic_positions_m", "microphones_csv", "emitter_position_m", "grid", "params"}
    assert all(params[k].default is None for k in settings)
    assert set(_SONAR_KEYS) == settings | {"blind_range_m"}
