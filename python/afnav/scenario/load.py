"""Loading and checking a scenario: from a file, a shipped name, a table or a Scenario, with
``--set`` overrides; every check before anything runs (placement included)."""

from __future__ import annotations

import copy
import tomllib
from importlib import resources
from pathlib import Path

from .. import world as _world
from .faults import _faults
from .overrides import apply_overrides
from .reader import ScenarioError, _Reader
from .spec import _RUN_KEYS, _TOP_KEYS, Scenario, _sonar_settings


def names() -> list[str]:
    """The shipped scenarios (python/afnav/scenarios/*.toml)."""
    return sorted(p.name[:-5] for p in resources.files("afnav.scenarios").iterdir() if p.name.endswith(".toml"))


def parse_scenario(data: dict, source: str = "<scenario>") -> Scenario:
    """Validate a scenario given as the dict a TOML file parses to."""
    rd = _Reader(source)
    if not isinstance(data, dict):
        raise ScenarioError(f"{source}: the scenario must be a table, got {data!r}")
    rd.no_unknown(data, _TOP_KEYS, "")
    for k in ("world", "start", "robot", "guidance", "run", "sensors", "sonar", "controller"):
        rd.table(data, k, k)  # each a table, before any part reads it (afnav bench fuzz found `run = []`)
    name = rd.string(data, "name", "name", Path(source).stem)
    sc = Scenario(name=name, source=source, data=copy.deepcopy(data))
    spec = sc.world_spec()
    try:
        spec.validate()
    except ValueError as e:
        raise ScenarioError(f"{source}: world: {e}") from None
    sc.robot_params(), sc.guidance_params(), sc.route, sc.loop_params(), sc.sonar_mode
    wps = sc.waypoints_m
    zone = sc.start_zone()
    try:
        _world.draw_start_pose(zone, spec, sc.robot_params().radius_m, 0)
    except ValueError as e:
        raise ScenarioError(f"{source}: start = {data['start']!r}: {e}") from None
    _faults(rd, data, len(sc.sensors()))
    for k in ("sonar", "controller", "floor"):  # floor: a generated floor's record (afnav.floors), not read
        rd.table(data, k, k)
    _sonar_settings(rd, data.get("sonar", {}))
    rd.no_unknown(data.get("run", {}), _RUN_KEYS, "run")
    from .. import control as _control

    try:
        _control.params_from_dict(data.get("controller", {}), where="controller")
    except ValueError as e:
        raise ScenarioError(f"{source}: {e}") from None
    del wps
    _check_placement(sc)
    return sc


def _check_placement(sc: Scenario) -> None:
    """The start zone and every waypoint inside the map and at least the robot's radius from every
    obstacle, and no agent's path through a wall or solid (afnav.floors.feasibility; an agent may
    brush a round object). Whether a route exists is ``afnav scenario check``'s question."""
    from ..floors.feasibility import placement_problems
    from ..floors.geometry import StaticMap

    static = StaticMap.from_scenario(sc)
    if not len(static.segments_m) and not len(static.circles_m):
        return  # an open floor: nothing to be inside of or too near to
    problems = placement_problems(sc, static, margin_m=0.0, agents_vs_round_objects=False)
    if problems:
        raise ScenarioError(f"{sc.source}: " + "; ".join(problems))


def load_scenario(scenario, overrides=()) -> Scenario:
    """A Scenario from a path, the name of a shipped scenario, a dict, or a Scenario (returned as is).
    ``overrides``: ``"key.path=value"`` strings (TOML values) set on the file's table before it is
    checked, as ``afnav run/experiment --set`` does; every error then names the key path."""
    if isinstance(scenario, Scenario):
        if not overrides:
            return scenario
        return parse_scenario(apply_overrides(scenario.data, overrides, scenario.source),
                              f"{scenario.source} with --set {' '.join(map(str, overrides))}")
    if isinstance(scenario, dict):
        return parse_scenario(apply_overrides(scenario, overrides) if overrides else scenario)
    text = str(scenario)
    path = Path(text)
    if not path.suffix and not path.exists():
        if text not in names():
            raise ScenarioError(f"{text}: no such scenario file or shipped scenario (shipped: {', '.join(names())})")
        res = resources.files("afnav.scenarios").joinpath(f"{text}.toml")
        source = f"afnav/scenarios/{text}.toml"
        raw = res.read_bytes()
    else:
        source = str(path)
        raw = path.read_bytes()
    try:
        data = tomllib.loads(raw.decode("utf-8"))
    except tomllib.TOMLDecodeError as e:
        raise ScenarioError(f"{source}: not valid TOML: {e}") from None
    if overrides:
        data = apply_overrides(data, overrides, source)
        source = f"{source} with --set {' '.join(map(str, overrides))}"
    return parse_scenario(data, source)
