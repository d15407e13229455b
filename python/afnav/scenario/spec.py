"""The parsed scenario (``Scenario``): plain data, and the C++ parts it builds (world, robot,
guidance, start zone, loop, sensors, faults); the [sonar] table's settings."""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field

import numpy as np

from .. import layouts as _layouts
from .. import world as _world
from .faults import _faults
from .reader import ScenarioError, _Reader
from .world_build import _build_world


def _fields(cls) -> tuple:
    """The fields of a bound C++ parameter struct (its read-write properties), in declaration order."""
    return tuple(k for k, v in vars(cls).items() if isinstance(v, property) and v.fset is not None)


def _numbers_and_flags(cls) -> tuple:
    """(numeric fields, bool fields) of a bound C++ parameter struct, by its defaults' types."""
    d = cls()
    fields = _fields(cls)
    return (tuple(k for k in fields if not isinstance(getattr(d, k), bool)),
            tuple(k for k in fields if isinstance(getattr(d, k), bool)))


# A [robot] and a [guidance] table's keys: every field of RobotParams and GuidanceParams.
_ROBOT_FIELDS, _ROBOT_FLAGS = _numbers_and_flags(_world.RobotParams)
_GUIDANCE_FIELDS, _GUIDANCE_FLAGS = _numbers_and_flags(_world.GuidanceParams)
# The guidance's share of the robot's turn-rate limit unless [guidance] sets omega_max_rad_s: the
# ratio of the C++ defaults (GuidanceParams::omega_max_rad_s to RobotParams::omega_max_rad_s).
GUIDANCE_TURN_SHARE = _world.GuidanceParams().omega_max_rad_s / _world.RobotParams().omega_max_rad_s
ROUTES = ("sparse", "planned")  # [guidance] route
_RUN_KEYS = {"tick_s", "physics_substeps", "timeout_s", "stop_on_collision", "odometry", "sonar"}
_TOP_KEYS = {"name", "description", "waypoints", "world", "agents", "start", "robot", "guidance", "run", "sensors",
             "sonar", "controller", "floor", "faults"}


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
        return _fill(_Reader(self.source), _world.RobotParams(), self.data.get("robot", {}), _ROBOT_FIELDS, "robot",
                     _ROBOT_FLAGS)

    @property
    def route(self) -> str:
        """[guidance] route: "sparse" (the paper's waypoint guidance, the default) or "planned" (routes
        planned on the static floor plan and followed, docs/world.md "Planned routes")."""
        table = self.data.get("guidance", {})
        table = table if isinstance(table, dict) else {}
        return _Reader(self.source).string(table, "route", "guidance.route", "sparse", ROUTES)

    def guidance_params(self) -> _world.GuidanceParams:
        table = self.data.get("guidance", {})
        if isinstance(table, dict):
            table = {k: v for k, v in table.items() if k != "route"}  # read by .route
        g = _fill(_Reader(self.source), _world.GuidanceParams(), table, _GUIDANCE_FIELDS, "guidance", _GUIDANCE_FLAGS)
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
        z.min_clearance_m = rd.number(st, "min_clearance_m", "start.min_clearance_m", z.min_clearance_m,
                                      non_negative=True)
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


_SONAR_KEYS = ("noise_std", "fs_hz", "f_start_hz", "f_end_hz", "duration_s", "taper_fraction", "speed_of_sound_m_s",
               "emitter_directivity_p", "mic_directivity_p", "blind_range_m")


def _sonar_settings(rd: "_Reader", table: dict) -> tuple:
    """The [sonar] table as sorted (key, number) pairs, every value checked; blind_range_m (the
    energyscape's first range, afnav.sonar.blind_range_grid) also against the grid."""
    from .. import sonar as _sonar

    rd.no_unknown(table, set(_SONAR_KEYS), "sonar")
    settings = tuple(sorted((k, rd.number(table, k, f"sonar.{k}", required=True)) for k in table))
    if "blind_range_m" in table:
        try:
            _sonar.blind_range_grid(table["blind_range_m"])
        except ValueError as e:
            rd.fail("sonar.blind_range_m", table["blind_range_m"], str(e).split(": ", 1)[-1])
    return settings
