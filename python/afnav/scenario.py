"""Scenario files (TOML) and ``run_scenario``: one seeded closed-loop run, in C++.

A scenario names the world (walls, corridors with doors, free-standing walls, boxes, polygons,
circles), the moving agents, the start zone (the start pose is drawn from the run's seed), the
waypoints, the robot, the sensor layout (a Table I name or explicit mounts), and the guidance, run,
sonar and controller parameters. The format is in docs/world.md. Every error names the file, the key
path and the bad value: ``ScenarioError: corridor.toml: world.corridors[0].width_m = -2: must be > 0``.

``run_scenario(scenario, seed=...)`` takes a path, the name of a shipped scenario
(``afnav.scenario.names()``) or a loaded ``Scenario``; the result is a ``RunResult`` of numpy arrays
(picklable, so it crosses process boundaries). The same seed gives bit-identical results.
"""

from __future__ import annotations

import copy
import functools
import json
import math
import tomllib
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from . import _core
from . import layouts as _layouts
from . import world as _world

# afnav::ActiveLayer, in order (layer ids of RunResult.layer_id).
LAYER_NAMES = ("input", "CA", "OA", "RCF", "AFF_single", "AFF_corridor", "blind")


class ScenarioError(ValueError):
    """A malformed scenario: the message names the file, the key path and the bad value."""


# --- reading values ----------------------------------------------------------------------------------------------

class _Reader:
    def __init__(self, source: str):
        self.source = source

    def fail(self, path: str, value: Any, what: str):
        shown = f" = {value!r}" if value is not _MISSING else ""
        raise ScenarioError(f"{self.source}: {path}{shown}: {what}")

    def table(self, parent: dict, key: str, path: str, required: bool = False) -> dict:
        v = parent.get(key, _MISSING)
        if v is _MISSING:
            if required:
                self.fail(path, _MISSING, "missing")
            return {}
        if not isinstance(v, dict):
            self.fail(path, v, "must be a table")
        return v

    def array(self, parent: dict, key: str, path: str, required: bool = False) -> list:
        v = parent.get(key, _MISSING)
        if v is _MISSING:
            if required:
                self.fail(path, _MISSING, "missing")
            return []
        if not isinstance(v, list):
            self.fail(path, v, "must be an array")
        return v

    def number(self, parent: dict, key: str, path: str, default: Any = None, *,
               required: bool = False, positive: bool = False, non_negative: bool = False) -> float | None:
        v = parent.get(key, _MISSING)
        if v is _MISSING:
            if required:
                self.fail(path, _MISSING, "missing")
            return default
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            self.fail(path, v, "must be a finite number")
        if positive and not v > 0:
            self.fail(path, v, "must be > 0")
        if non_negative and not v >= 0:
            self.fail(path, v, "must be >= 0")
        return float(v)

    def integer(self, parent: dict, key: str, path: str, default=None, minimum: int | None = None):
        v = parent.get(key, _MISSING)
        if v is _MISSING:
            return default
        if isinstance(v, bool) or not isinstance(v, int):
            self.fail(path, v, "must be an integer")
        if minimum is not None and v < minimum:
            self.fail(path, v, f"must be >= {minimum}")
        return v

    def boolean(self, parent: dict, key: str, path: str, default=None):
        v = parent.get(key, _MISSING)
        if v is _MISSING:
            return default
        if not isinstance(v, bool):
            self.fail(path, v, "must be true or false")
        return v

    def string(self, parent: dict, key: str, path: str, default=None, choices=None, required=False):
        v = parent.get(key, _MISSING)
        if v is _MISSING:
            if required:
                self.fail(path, _MISSING, "missing")
            return default
        if not isinstance(v, str):
            self.fail(path, v, "must be a string")
        if choices is not None and v not in choices:
            self.fail(path, v, f"must be one of {', '.join(map(repr, choices))}")
        return v

    def point(self, parent: dict, key: str, path: str, required: bool = True):
        v = parent.get(key, _MISSING)
        if v is _MISSING:
            if required:
                self.fail(path, _MISSING, "missing")
            return None
        if (not isinstance(v, list) or len(v) != 2
                or any(isinstance(c, bool) or not isinstance(c, (int, float)) or not math.isfinite(c) for c in v)):
            self.fail(path, v, "must be a point [x_m, y_m] of two finite numbers")
        return (float(v[0]), float(v[1]))

    def points(self, parent: dict, key: str, path: str, minimum: int = 1) -> list:
        arr = self.array(parent, key, path, required=True)
        if len(arr) < minimum:
            self.fail(path, arr, f"needs at least {minimum} points")
        return [self.point({"p": p}, "p", f"{path}[{i}]") for i, p in enumerate(arr)]

    def range_pair(self, parent: dict, key: str, path: str):
        v = parent.get(key, _MISSING)
        if v is _MISSING:
            self.fail(path, _MISSING, "missing")
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            v = [v, v]
        if (not isinstance(v, list) or len(v) != 2
                or any(isinstance(c, bool) or not isinstance(c, (int, float)) or not math.isfinite(c) for c in v)):
            self.fail(path, v, "must be a number or a range [min, max] of two finite numbers")
        if v[1] < v[0]:
            self.fail(path, v, "must have min <= max")
        return (float(v[0]), float(v[1]))

    def no_unknown(self, table: dict, known: set, path: str):
        for k in table:
            if k not in known:
                self.fail(f"{path}.{k}" if path else k, table[k], f"unknown key (expected one of {', '.join(sorted(known))})")


class _Missing:
    def __repr__(self):
        return "<missing>"


_MISSING = _Missing()

_SURFACE = {"reflectivity", "roughness", "label"}
_ROBOT_FIELDS = ("radius_m", "v_max_m_s", "v_min_m_s", "omega_max_rad_s", "accel_max_m_s2",
                 "angular_accel_max_rad_s2", "mass_kg")
# The guidance's share of the robot's turn-rate limit unless [guidance] sets omega_max_rad_s.
GUIDANCE_TURN_SHARE = 0.5
_GUIDANCE_FIELDS = ("v_max_m_s", "omega_max_rad_s", "accel_max_m_s2", "angular_accel_max_rad_s2",
                    "acceptance_radius_m", "gamma_1_s", "k_1_s", "detour_after_s", "detour_progress_m",
                    "detour_angle_rad", "detour_max_s",
                    "slide_look_ahead_m", "slide_half_width_m", "slide_step_rad",
                    "slide_switch_margin_rad", "turn_stall_s", "turn_stall_rate_rad_s", "turn_stall_speed_m_s",
                    "turn_stall_exit_rad", "turn_stall_max_s",
                    "turn_in_place_rad")
_GUIDANCE_FLAGS = ("detour_follows_slide",)
_RUN_KEYS = {"tick_s", "physics_substeps", "timeout_s", "stop_on_collision", "odometry", "sonar"}
_TOP_KEYS = {"name", "description", "waypoints", "world", "agents", "start", "robot", "guidance", "run", "sensors",
             "sonar", "controller", "floor", "faults"}


# --- the scenario object -----------------------------------------------------------------------------------------

@dataclass
class Scenario:
    """A parsed, validated scenario: plain data (picklable). Build its C++ parts with the methods."""

    name: str
    source: str
    data: dict = field(repr=False)

    # -- parts --
    def world_spec(self) -> _world.WorldSpec:
        return _build_world(_Reader(self.source), self.data)

    def robot_params(self) -> _world.RobotParams:
        return _fill(_Reader(self.source), _world.RobotParams(), self.data.get("robot", {}), _ROBOT_FIELDS, "robot")

    def guidance_params(self) -> _world.GuidanceParams:
        g = _fill(_Reader(self.source), _world.GuidanceParams(), self.data.get("guidance", {}), _GUIDANCE_FIELDS,
                  "guidance", _GUIDANCE_FLAGS)
        r = self.robot_params()
        # Unless given, the guidance shares the robot's limits, but turns at most GUIDANCE_TURN_SHARE
        # of the robot's turn rate (the reactive layers keep the rest, docs/world.md).
        given = self.data.get("guidance", {})
        for k in ("v_max_m_s", "accel_max_m_s2", "angular_accel_max_rad_s2"):
            if k not in given:
                setattr(g, k, getattr(r, k))
        if "omega_max_rad_s" not in given:
            g.omega_max_rad_s = GUIDANCE_TURN_SHARE * r.omega_max_rad_s
        return g

    def start_zone(self) -> _world.StartZone:
        rd = _Reader(self.source)
        st = rd.table(self.data, "start", "start", required=True)
        z = _world.StartZone()
        z.x_min_m, z.x_max_m = rd.range_pair(st, "x_m", "start.x_m")
        z.y_min_m, z.y_max_m = rd.range_pair(st, "y_m", "start.y_m")
        h = rd.range_pair(st, "heading_deg", "start.heading_deg") if "heading_deg" in st else (0.0, 0.0)
        z.heading_min_rad, z.heading_max_rad = math.radians(h[0]), math.radians(h[1])
        z.min_clearance_m = rd.number(st, "min_clearance_m", "start.min_clearance_m", 0.05, non_negative=True)
        return z

    @property
    def waypoints_m(self) -> np.ndarray:
        return np.array(_Reader(self.source).points(self.data, "waypoints", "waypoints"), dtype=float)

    def loop_params(self) -> _world.LoopParams:
        rd = _Reader(self.source)
        run = self.data.get("run", {})
        p = _world.LoopParams()
        p.tick_s = rd.number(run, "tick_s", "run.tick_s", p.tick_s, positive=True)
        p.physics_substeps = rd.integer(run, "physics_substeps", "run.physics_substeps", p.physics_substeps, 1)
        p.timeout_s = rd.number(run, "timeout_s", "run.timeout_s", p.timeout_s, positive=True)
        p.stop_on_collision = rd.boolean(run, "stop_on_collision", "run.stop_on_collision", p.stop_on_collision)
        p.odometry = rd.boolean(run, "odometry", "run.odometry", p.odometry)
        return p

    @property
    def sonar_mode(self) -> str:
        return _Reader(self.source).string(self.data.get("run", {}), "sonar", "run.sonar", "full", ("full", "fast"))

    @property
    def layout_name(self) -> str:
        s = self.data.get("sensors", {})
        return str(s["layout"]) if "layout" in s else "explicit"

    def sensors(self, layout=None) -> list:
        """The sensor mounts: ``layout`` (a Table I name, or a list of SensorMounts) overrides the file."""
        if layout is not None:
            if isinstance(layout, (list, tuple)):
                return list(layout)
            if str(layout) == "none":
                return []
            return _layouts.load(str(layout))
        return _sensors(_Reader(self.source), self.data)

    def faults(self, n_sensors: int | None = None) -> list:
        """The [[faults]] entries as ``afnav.world.SensorFault``s; ``n_sensors``: the run's sensor
        count (a layout may replace the file's), every fault's sensor must be below it."""
        return _faults(_Reader(self.source), self.data, n_sensors)

    @property
    def sonar_params(self) -> dict:
        return copy.deepcopy(self.data.get("sonar", {}))

    @property
    def controller_params(self) -> dict:
        return copy.deepcopy(self.data.get("controller", {}))


def _fill(rd: _Reader, obj, table: dict, fields, path: str, flags=()):
    if not isinstance(table, dict):
        rd.fail(path, table, "must be a table")
    rd.no_unknown(table, set(fields) | set(flags), path)
    for k in fields:
        v = rd.number(table, k, f"{path}.{k}")
        if v is not None:
            setattr(obj, k, v)
    for k in flags:
        v = rd.boolean(table, k, f"{path}.{k}")
        if v is not None:
            setattr(obj, k, v)
    try:
        obj.validate()
    except ValueError as e:
        # C++ names the field and value ("RobotParams: v_max_m_s = -1 must be > 0").
        msg = str(e)
        key = next((k for k in fields if f" {k} = " in msg), None)
        where = f"{path}.{key}" + (f" = {table[key]!r}" if key in table else f" = {getattr(obj, key)!r}") if key else path
        raise ScenarioError(f"{rd.source}: {where}: {msg}") from None
    return obj


def _surface(rd: _Reader, t: dict, path: str, default_label: str) -> dict:
    out = {"label": rd.string(t, "label", f"{path}.label", default_label)}
    refl = rd.number(t, "reflectivity", f"{path}.reflectivity", 1.0, non_negative=True)
    if refl > 1:
        rd.fail(f"{path}.reflectivity", t["reflectivity"], "must be <= 1")
    out["reflectivity"] = refl
    out["roughness"] = rd.number(t, "roughness", f"{path}.roughness", 1.0, non_negative=True)
    return out


def _items(rd: _Reader, world: dict, key: str) -> list:
    arr = rd.array(world, key, f"world.{key}")
    for i, t in enumerate(arr):
        if not isinstance(t, dict):
            rd.fail(f"world.{key}[{i}]", t, "must be a table")
    return arr


def _build_world(rd: _Reader, data: dict) -> _world.WorldSpec:
    w = rd.table(data, "world", "world", required=True)
    rd.no_unknown(w, {"walls", "corridors", "thick_walls", "boxes", "polygons", "circles"}, "world")
    spec = _world.WorldSpec()
    for i, t in enumerate(_items(rd, w, "walls")):
        p = f"world.walls[{i}]"
        rd.no_unknown(t, {"a", "b"} | _SURFACE, p)
        a, b = rd.point(t, "a", f"{p}.a"), rd.point(t, "b", f"{p}.b")
        if a == b:
            rd.fail(f"{p}.b", t["b"], "must differ from a")
        spec.add_wall(a, b, **_surface(rd, t, p, "wall"))
    for i, t in enumerate(_items(rd, w, "corridors")):
        p = f"world.corridors[{i}]"
        rd.no_unknown(t, {"start", "end", "width_m", "doors", "closed_start", "closed_end"} | _SURFACE, p)
        start, end = rd.point(t, "start", f"{p}.start"), rd.point(t, "end", f"{p}.end")
        if start == end:
            rd.fail(f"{p}.end", t["end"], "must differ from start")
        width = rd.number(t, "width_m", f"{p}.width_m", required=True, positive=True)
        doors = []
        for j, d in enumerate(rd.array(t, "doors", f"{p}.doors")):
            q = f"{p}.doors[{j}]"
            if not isinstance(d, dict):
                rd.fail(q, d, "must be a table")
            rd.no_unknown(d, {"side", "at_m", "width_m", "depth_m"}, q)
            doors.append(_world.Door(rd.string(d, "side", f"{q}.side", required=True, choices=("left", "right")),
                                     rd.number(d, "at_m", f"{q}.at_m", required=True),
                                     rd.number(d, "width_m", f"{q}.width_m", required=True, positive=True),
                                     rd.number(d, "depth_m", f"{q}.depth_m", 0.0, non_negative=True)))
        surf = _surface(rd, t, p, "corridor wall")
        try:
            _world.corridor(spec, start, end, width, doors, rd.boolean(t, "closed_start", f"{p}.closed_start", False),
                            rd.boolean(t, "closed_end", f"{p}.closed_end", False), **surf)
        except ValueError as e:
            raise ScenarioError(f"{rd.source}: {p}.doors = {t.get('doors')!r}: {e}") from None
    for i, t in enumerate(_items(rd, w, "thick_walls")):
        p = f"world.thick_walls[{i}]"
        rd.no_unknown(t, {"a", "b", "thickness_m"} | _SURFACE, p)
        a, b = rd.point(t, "a", f"{p}.a"), rd.point(t, "b", f"{p}.b")
        if a == b:
            rd.fail(f"{p}.b", t["b"], "must differ from a")
        spec.add_thick_wall(a, b, rd.number(t, "thickness_m", f"{p}.thickness_m", 0.1, positive=True),
                            **_surface(rd, t, p, "single wall"))
    for i, t in enumerate(_items(rd, w, "boxes")):
        p = f"world.boxes[{i}]"
        rd.no_unknown(t, {"center", "length_m", "width_m", "heading_deg"} | _SURFACE, p)
        spec.add_box(rd.point(t, "center", f"{p}.center"), rd.number(t, "length_m", f"{p}.length_m", required=True,
                                                                      positive=True),
                     rd.number(t, "width_m", f"{p}.width_m", required=True, positive=True),
                     math.radians(rd.number(t, "heading_deg", f"{p}.heading_deg", 0.0)), **_surface(rd, t, p, "box"))
    for i, t in enumerate(_items(rd, w, "polygons")):
        p = f"world.polygons[{i}]"
        rd.no_unknown(t, {"vertices"} | _SURFACE, p)
        v = rd.points(t, "vertices", f"{p}.vertices", minimum=3)
        try:
            spec.add_polygon(np.array(v), **_surface(rd, t, p, "polygon"))
        except ValueError as e:
            raise ScenarioError(f"{rd.source}: {p}.vertices = {t['vertices']!r}: {e}") from None
    for i, t in enumerate(_items(rd, w, "circles")):
        p = f"world.circles[{i}]"
        rd.no_unknown(t, {"center", "radius_m", "reflectivity", "label"}, p)
        s = _surface(rd, t, p, "circle")
        spec.add_circle(rd.point(t, "center", f"{p}.center"),
                        rd.number(t, "radius_m", f"{p}.radius_m", required=True, positive=True), s["label"],
                        s["reflectivity"])
    for i, t in enumerate(rd.array(data, "agents", "agents")):
        p = f"agents[{i}]"
        if not isinstance(t, dict):
            rd.fail(p, t, "must be a table")
        rd.no_unknown(t, {"label", "shape", "waypoints", "speed_m_s", "radius_m", "length_m", "width_m",
                          "turn_rate_rad_s", "start_delay_s", "loop", "reflectivity", "yield_distance_m", "yield_side_margin_m",
                          "yield_patience_s", "sidestep_max_m"}, p)
        wps = rd.points(t, "waypoints", f"{p}.waypoints", minimum=2)
        for j in range(len(wps)):
            if wps[j] == wps[(j + 1) % len(wps)]:
                rd.fail(f"{p}.waypoints[{(j + 1) % len(wps)}]", t["waypoints"][(j + 1) % len(wps)],
                        "repeats the waypoint before it")
        refl = rd.number(t, "reflectivity", f"{p}.reflectivity", 1.0, non_negative=True)
        if refl > 1:
            rd.fail(f"{p}.reflectivity", t["reflectivity"], "must be <= 1")
        spec.add_agent(_world.AgentSpec(
            label=rd.string(t, "label", f"{p}.label", f"agent {i}"),
            shape=rd.string(t, "shape", f"{p}.shape", "circle", ("circle", "box")), waypoints_m=np.array(wps),
            speed_m_s=rd.number(t, "speed_m_s", f"{p}.speed_m_s", 1.0, positive=True),
            radius_m=rd.number(t, "radius_m", f"{p}.radius_m", 0.25, positive=True),
            length_m=rd.number(t, "length_m", f"{p}.length_m", 0.8, positive=True),
            width_m=rd.number(t, "width_m", f"{p}.width_m", 0.5, positive=True),
            turn_rate_rad_s=rd.number(t, "turn_rate_rad_s", f"{p}.turn_rate_rad_s", 3.0, positive=True),
            start_delay_s=rd.number(t, "start_delay_s", f"{p}.start_delay_s", 0.0, non_negative=True),
            loop=rd.boolean(t, "loop", f"{p}.loop", True), reflectivity=refl,
            yield_distance_m=rd.number(t, "yield_distance_m", f"{p}.yield_distance_m",
                                       _world.AgentSpec.DEFAULT_YIELD_DISTANCE_M, non_negative=True),
            yield_side_margin_m=rd.number(t, "yield_side_margin_m", f"{p}.yield_side_margin_m",
                                          _world.AgentSpec.DEFAULT_YIELD_SIDE_MARGIN_M, non_negative=True),
            yield_patience_s=rd.number(t, "yield_patience_s", f"{p}.yield_patience_s",
                                       _world.AgentSpec.DEFAULT_YIELD_PATIENCE_S, non_negative=True),
            sidestep_max_m=rd.number(t, "sidestep_max_m", f"{p}.sidestep_max_m",
                                     _world.AgentSpec.DEFAULT_SIDESTEP_MAX_M, positive=True)))
    return spec


def _sensors(rd: _Reader, data: dict) -> list:
    s = rd.table(data, "sensors", "sensors", required=True)
    rd.no_unknown(s, {"layout", "mounts"}, "sensors")
    if ("layout" in s) == ("mounts" in s):
        rd.fail("sensors", s, "give exactly one of layout (a Table I name) or mounts (explicit)")
    if "layout" in s:
        name = s["layout"]
        if isinstance(name, bool) or not isinstance(name, (str, int)):
            rd.fail("sensors.layout", name, "must be a layout name such as \"4\"")
        if str(name) not in _layouts.names():
            rd.fail("sensors.layout", name, f"no such layout (known: {', '.join(_layouts.names())})")
        return _layouts.load(str(name))
    try:
        return _layouts.mounts_from_table(s["mounts"], "sensors.mounts")
    except ValueError as e:
        raise ScenarioError(f"{rd.source}: {e}") from None


FAULT_KINDS = ("dead", "nan", "stale", "noise", "delay")


def _faults(rd: _Reader, data: dict, n_sensors: int | None) -> list:
    """[[faults]]: sensor (index in the layout), kind, from_s, to_s (optional), factor (noise),
    delay_ticks (delay); docs/world.md "Sensor faults"."""
    out = []
    for i, t in enumerate(rd.array(data, "faults", "faults")):
        p = f"faults[{i}]"
        if not isinstance(t, dict):
            rd.fail(p, t, "must be a table")
        rd.no_unknown(t, {"sensor", "kind", "from_s", "to_s", "factor", "delay_ticks"}, p)
        if "sensor" not in t:
            rd.fail(f"{p}.sensor", _MISSING, "missing")
        sensor = rd.integer(t, "sensor", f"{p}.sensor", minimum=0)
        if n_sensors is not None and sensor >= n_sensors:
            rd.fail(f"{p}.sensor", t["sensor"], f"must be < the number of sensors ({n_sensors})")
        kind = rd.string(t, "kind", f"{p}.kind", required=True, choices=FAULT_KINDS)
        from_s = rd.number(t, "from_s", f"{p}.from_s", 0.0, non_negative=True)
        to_s = rd.number(t, "to_s", f"{p}.to_s", math.inf)
        if not to_s > from_s:
            rd.fail(f"{p}.to_s", t["to_s"], f"must be > from_s ({from_s:g})")
        for key, only in (("factor", "noise"), ("delay_ticks", "delay")):
            if key in t and kind != only:
                rd.fail(f"{p}.{key}", t[key], f"is only for kind = {only!r}")
        if kind == "noise" and "factor" not in t:
            rd.fail(f"{p}.factor", _MISSING, "missing (kind = 'noise': the noise's factor)")
        if kind == "delay" and "delay_ticks" not in t:
            rd.fail(f"{p}.delay_ticks", _MISSING, "missing (kind = 'delay': how many ticks late)")
        factor = rd.number(t, "factor", f"{p}.factor", 1.0, non_negative=True)
        delay = rd.integer(t, "delay_ticks", f"{p}.delay_ticks", 1, minimum=1)
        if delay > _world.SensorFault.MAX_DELAY_TICKS:
            rd.fail(f"{p}.delay_ticks", delay, f"must be <= {_world.SensorFault.MAX_DELAY_TICKS}")
        for k, f in enumerate(out):
            if f.sensor == sensor and f.from_s < to_s and from_s < f.to_s:
                rd.fail(f"{p}.from_s", from_s, f"overlaps faults[{k}] of the same sensor in time")
        out.append(_world.SensorFault(sensor=sensor, kind=kind, from_s=from_s, to_s=to_s, factor=factor,
                                      delay_ticks=delay))
    return out


# --- loading -----------------------------------------------------------------------------------------------------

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
    sc.robot_params(), sc.guidance_params(), sc.loop_params(), sc.sonar_mode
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
    from . import control as _control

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
    from .floors.feasibility import placement_problems
    from .floors.geometry import StaticMap

    static = StaticMap.from_scenario(sc)
    if not len(static.segments_m) and not len(static.circles_m):
        return  # an open floor: nothing to be inside of or too near to
    problems = placement_problems(sc, static, margin_m=0.0, agents_vs_round_objects=False)
    if problems:
        raise ScenarioError(f"{sc.source}: " + "; ".join(problems))


def parse_override(text: str) -> tuple[list[str], object]:
    """``"controller.memory.horizon_s=0"`` -> (["controller", "memory", "horizon_s"], 0): a dotted key
    path and a TOML value (a number, true/false, a quoted string, an array or an inline table)."""
    key, sep, value = str(text).partition("=")
    path = [k.strip() for k in key.split(".")]
    if not sep or not all(path):
        raise ScenarioError(f"--set {text!r}: expected KEY.PATH=VALUE, e.g. controller.memory.horizon_s=0")
    try:
        return path, tomllib.loads(f"v = {value.strip()}")["v"]
    except tomllib.TOMLDecodeError:
        raise ScenarioError(f"--set {text!r}: the value {value.strip()!r} is not a TOML value "
                            "(quote strings: name=\"x\")") from None


def apply_overrides(data: dict, overrides, source: str = "scenario") -> dict:
    """A copy of the scenario table ``data`` with every override (``"a.b.c=value"`` strings or
    (path, value) pairs) set; missing tables are created. A key path through a non-table fails."""
    out = copy.deepcopy(data)
    for item in overrides:
        path, value = parse_override(item) if isinstance(item, str) else item
        table = out
        for i, k in enumerate(path[:-1]):
            nxt = table.setdefault(k, {})
            if not isinstance(nxt, dict):
                raise ScenarioError(f"{source}: --set {'.'.join(path)}: {'.'.join(path[:i + 1])} = {nxt!r} is not a table")
            table = nxt
        table[path[-1]] = value
    return out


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


# --- running -----------------------------------------------------------------------------------------------------

@dataclass
class RunResult:
    """One run: per-tick arrays (``series()``), collisions, reached waypoints, outcome (``summary()``)."""

    scenario: str
    seed: int
    layout: str
    sonar: str          # "full", "fast" or "none"
    reactive: bool
    sensors: list       # (alpha_rad, beta_rad, l_m) per sensor
    waypoints_m: np.ndarray
    raw: dict = field(repr=False)

    def __getattr__(self, name):
        raw = self.__dict__.get("raw")
        if raw is not None and name in raw:
            return raw[name]
        raise AttributeError(name)

    def __getstate__(self):
        return self.__dict__

    def __setstate__(self, state):
        self.__dict__.update(state)

    @property
    def layer(self) -> np.ndarray:
        return np.array([LAYER_NAMES[i] if 0 <= i < len(LAYER_NAMES) else str(i) for i in self.raw["layer_id"]])

    def series(self) -> dict:
        """Columns over time (equal length): t, pose, speeds, command, input, layer, clearance."""
        keys = ("t_s", "x_m", "y_m", "heading_rad", "v_m_s", "omega_rad_s", "v_cmd_m_s", "omega_cmd_rad_s",
                "v_in_m_s", "omega_in_rad_s", "layer_id", "waypoint_index", "detour_side", "slide_side",
                "stalled_turn", "arc_guarded", "clearance_m")
        out = {k: np.asarray(self.raw[k]) for k in keys}
        out["layer"] = self.layer
        return out

    def obstacle_points(self, tick: int, frame: str = "world") -> np.ndarray:
        """(n, 2) obstacle points the guidance got at ``tick`` (run with record_obstacle_points):
        ``frame="robot"`` as recorded (the robot frame of tick - 1, x forward, y left [m]), or
        ``"world"`` [m] (placed with tick - 1's pose)."""
        offsets = np.asarray(self.raw["obstacle_point_offsets"])
        if offsets.size == 0:
            raise ValueError("obstacle_points: the run was made without record_obstacle_points=True")
        if not 0 <= tick < offsets.size - 1:
            raise ValueError(f"obstacle_points: tick = {tick} outside [0, {offsets.size - 1})")
        q = np.asarray(self.raw["obstacle_points_m"])[offsets[tick]:offsets[tick + 1]]
        if frame == "robot" or len(q) == 0:
            return q.copy()
        if frame != "world":
            raise ValueError(f"obstacle_points: frame = {frame!r}: must be 'robot' or 'world'")
        k = max(tick - 1, 0)  # the pose the points were placed from (tick 0 has none: no step before it)
        x, y, h = (float(self.raw[c][k]) for c in ("x_m", "y_m", "heading_rad"))
        c, s = np.cos(h), np.sin(h)
        return np.column_stack([x + c * q[:, 0] - s * q[:, 1], y + s * q[:, 0] + c * q[:, 1]])

    def summary(self) -> dict:
        """JSON-ready: outcome, collisions, reached waypoints, clearance, time, path length."""
        r = self.raw
        return {
            "scenario": self.scenario, "seed": self.seed, "layout": self.layout, "sonar": self.sonar,
            "reactive": self.reactive, "outcome": r["outcome"], "collisions": list(r["collisions"]),
            "reached_waypoints": list(r["reached_waypoints"]), "waypoints_total": int(len(self.waypoints_m)),
            "waypoints_m": self.waypoints_m.tolist(), "start": list(r["start"]), "end": list(r["end"]),
            "duration_s": r["duration_s"], "min_clearance_m": r["min_clearance_m"],
            "mean_clearance_m": r["mean_clearance_m"], "path_length_m": r["path_length_m"],
            "sensors": [list(s) for s in self.sensors],
        }


def _mic_csv() -> str:
    return str(resources.files("afnav.data").joinpath("ertis_v3d1_microphones_m.csv"))


_SONAR_KEYS = ("noise_std", "fs_hz", "f_start_hz", "f_end_hz", "duration_s", "taper_fraction", "speed_of_sound_m_s",
               "emitter_directivity_p", "mic_directivity_p", "blind_range_m")


def _sonar_settings(rd: "_Reader", table: dict) -> tuple:
    """The [sonar] table as sorted (key, number) pairs, every value checked; blind_range_m (the
    energyscape's first range, afnav.sonar.blind_range_grid) also against the grid."""
    from . import sonar as _sonar

    rd.no_unknown(table, set(_SONAR_KEYS), "sonar")
    settings = tuple(sorted((k, rd.number(table, k, f"sonar.{k}", required=True)) for k in table))
    if "blind_range_m" in table:
        try:
            _sonar.blind_range_grid(table["blind_range_m"])
        except ValueError as e:
            rd.fail("sonar.blind_range_m", table["blind_range_m"], str(e).split(": ", 1)[-1])
    return settings


@functools.lru_cache(maxsize=4)
def _simulator(settings: tuple):
    """One eRTIS simulator per distinct [sonar] table and process: building one takes ~0.5 s of
    tables; energyscape() is stateless given its noise seed, so runs can share it."""
    from . import sonar as _sonar

    kwargs = dict(settings)
    blind = kwargs.pop("blind_range_m", None)
    grid = _sonar.blind_range_grid(blind) if blind is not None else None
    return _sonar.ErtisSimulator(microphones_csv=_mic_csv(), grid=grid, **kwargs)


def _reactive_parts(sc: Scenario, sensors: list):
    """The eRTIS simulator (from the [sonar] table) and the layered controller (from the
    [controller] table, the shape of afnav/presets/controller.toml; missing keys keep the defaults)."""
    from . import control as _control

    rd = _Reader(sc.source)
    table = sc.data.get("sonar", {})
    settings = _sonar_settings(rd, table)
    try:
        sim = _simulator(settings)
    except ValueError as e:
        raise ScenarioError(f"{sc.source}: sonar = {table!r}: {e}") from None
    table = _with_sidelobe_envelope(sc.data.get("controller", {}), settings)
    mounts = tuple((float(m.alpha_rad), float(m.beta_rad), float(m.l_m)) for m in sensors)
    try:
        key = json.dumps(table, sort_keys=True)
    except (TypeError, ValueError):
        key = None  # not JSON-able: no cache, params_from_dict reports what is wrong
    grid = tuple(sim.grid.__getstate__())  # the controller's masks must be over the sonar's grid
    try:
        if key is None:
            controller = _new_controller(mounts, table, grid)
        else:
            controller = copy.copy(_controller_prototype(mounts, key, grid))
    except ValueError as e:
        raise ScenarioError(f"{sc.source}: {e}") from None
    return sim, controller


@functools.lru_cache(maxsize=4)
def _sidelobe_envelope(settings: tuple) -> tuple:
    """The simulated sonar's sidelobe envelope (ErtisSimulator.sidelobe_envelope, ~0.3 s), per
    [sonar] table and process."""
    return tuple(float(g) for g in _simulator(settings).sidelobe_envelope())


def _with_sidelobe_envelope(table, settings: tuple):
    """The [controller] table with memory.sidelobe_envelope filled in from the simulated sonar
    when the echo memory's ghost test is on (memory.ghost_margin > 0; on by default) and the table
    gives no envelope of its own: the envelope belongs to the sonar, which the scenario's [sonar]
    table defines (docs/controller.md, "Sidelobe ghosts")."""
    if not isinstance(table, dict):
        return table  # params_from_dict reports it
    memory = table.get("memory", {})
    if not isinstance(memory, dict) or "sidelobe_envelope" in memory:
        return table
    margin = memory.get("ghost_margin", _core.control.ControllerParams().memory.ghost_margin)
    if isinstance(margin, bool) or not isinstance(margin, (int, float)) or not margin > 0:
        return table
    out = dict(table)
    out["memory"] = {**memory, "sidelobe_envelope": list(_sidelobe_envelope(settings))}
    return out


def _new_controller(mounts: tuple, table: dict, grid: tuple):
    """A layered controller for these sensor mounts ((alpha_rad, beta_rad, l_m) each) from a
    [controller] table, over the sonar's grid (PolarGrid's fields as a tuple), built afresh (its
    region and flow-line masks: ~40 ms for 3 sensors)."""
    from . import control as _control

    params = _control.params_from_dict(table, where="controller")
    layout = [_core.SensorMount(*m) for m in mounts]
    return _core.control.LayeredController(layout=layout, grid=_core.PolarGrid(*grid), params=params)


@functools.lru_cache(maxsize=16)
def _controller_prototype(mounts: tuple, table_json: str, grid: tuple):
    """A never-stepped controller per distinct (mounts, [controller] table as sorted JSON) and
    process. Runs get copies of it (LayeredController.__copy__), so each starts from exactly the
    state a new one has; the prototype itself is never run."""
    return _new_controller(mounts, json.loads(table_json), grid)


def run_scenario(scenario, seed: int = 0, *, fast: bool | None = None, layout=None, reactive: bool = True,
                 timeout_s: float | None = None, stop_on_collision: bool | None = None,
                 record_every_ticks: int = 0, record_range_pool: int = 8,
                 record_obstacle_points: bool = False) -> RunResult:
    """One closed-loop run of ``scenario`` (path, shipped name, dict or Scenario) from ``seed``.

    fast: the sonar's fast path instead of the full chain (default: the scenario's run.sonar).
    layout: a Table I name (or list of SensorMounts, or "none") replacing the scenario's sensors.
    reactive: False runs the guidance law alone (no sonar, no layers: the baseline).
    timeout_s, stop_on_collision: override the scenario's [run] table.
    record_every_ticks: keep every n-th tick's energyscapes (max-pooled over record_range_pool range
    bins) in ``result.frames`` for videos.
    record_obstacle_points: keep every tick's obstacle points the guidance slides on (the echo
    memory): :meth:`RunResult.obstacle_points` gives those of one tick.
    """
    sc = load_scenario(scenario)
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"run_scenario: seed = {seed!r}: must be an integer >= 0")
    sensors = sc.sensors(layout)
    loop = sc.loop_params()
    if timeout_s is not None:
        loop.timeout_s = float(timeout_s)
    if stop_on_collision is not None:
        loop.stop_on_collision = bool(stop_on_collision)
    loop.record_every_ticks = int(record_every_ticks)
    loop.record_range_pool = int(record_range_pool)
    loop.record_obstacle_points = bool(record_obstacle_points)
    mode = ("fast" if fast else "full") if fast is not None else sc.sonar_mode
    run_sensors = sensors if (reactive and sensors) else []
    faults = sc.faults(len(run_sensors)) if run_sensors else []  # the guidance alone has no sensor to fail
    sonar, controller = _reactive_parts(sc, run_sensors) if run_sensors else (None, None)
    raw = _world.run_closed_loop(sc.world_spec(), sc.robot_params(), sc.start_zone(), sc.waypoints_m,
                                 sc.guidance_params(), run_sensors, loop, int(seed), reactive=bool(run_sensors),
                                 sonar_mode=mode, mic_csv=_mic_csv(), sonar=sonar, controller=controller,
                                 faults=faults)
    if layout is None:
        layout_name = sc.layout_name
    elif isinstance(layout, (list, tuple)):
        layout_name = "explicit"
    else:
        layout_name = str(layout)
    return RunResult(scenario=sc.name, seed=int(seed), layout=layout_name if reactive else "none",
                     sonar=mode if run_sensors else "none", reactive=bool(reactive and sensors),
                     sensors=[(m.alpha_rad, m.beta_rad, m.l_m) for m in run_sensors],
                     waypoints_m=sc.waypoints_m, raw=raw)
