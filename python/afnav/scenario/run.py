"""``run_scenario``: one seeded closed-loop run in C++, its ``RunResult``, and the per-process
caches of the eRTIS simulator and the controller's prototype."""

from __future__ import annotations

import copy
import functools
import json
from dataclasses import dataclass, field
from importlib import resources

import numpy as np

from .. import _core
from .. import world as _world
from .load import load_scenario
from .reader import ScenarioError, _Reader
from .spec import Scenario, _sonar_settings

# The run's per-tick series, listed once in C++ (cpp/include/afnav/sim/loop/run_series.hpp): one
# value per tick, and one per tick and agent.
RUN_SERIES = _core.world.RUN_SERIES
AGENT_SERIES = _core.world.AGENT_SERIES

# afnav::ActiveLayer, in order (layer ids of RunResult.layer_id).
LAYER_NAMES = ("input", "CA", "OA", "RCF", "AFF_single", "AFF_corridor", "blind")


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
        """Columns over time (equal length): every series of ``RUN_SERIES`` (t, pose, speeds, command,
        input, layer id, guidance states, sensors used, clearance), and ``layer``, the layer's name."""
        out = {k: np.asarray(self.raw[k]) for k in RUN_SERIES}
        out["layer"] = self.layer
        return out

    def agent_series(self) -> dict:
        """Every series of ``AGENT_SERIES``, a (ticks, agents) array each."""
        return {k: np.asarray(self.raw[k]) for k in AGENT_SERIES}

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


@functools.lru_cache(maxsize=4)
def _simulator(settings: tuple):
    """One eRTIS simulator per distinct [sonar] table and process: building one takes ~0.5 s of
    tables; energyscape() is stateless given its noise seed, so runs can share it."""
    from .. import sonar as _sonar

    kwargs = dict(settings)
    blind = kwargs.pop("blind_range_m", None)
    grid = _sonar.blind_range_grid(blind) if blind is not None else None
    return _sonar.ErtisSimulator(microphones_csv=_mic_csv(), grid=grid, **kwargs)


def _reactive_parts(sc: Scenario, sensors: list):
    """The eRTIS simulator (from the [sonar] table) and the layered controller (from the
    [controller] table, the shape of afnav/presets/controller.toml; missing keys keep the defaults)."""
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
    from .. import control as _control

    params = _control.params_from_dict(table, where="controller")
    layout = [_core.SensorMount(*m) for m in mounts]
    return _core.control.LayeredController(layout=layout, grid=_core.PolarGrid(*grid), params=params)


@functools.lru_cache(maxsize=16)
def _controller_prototype(mounts: tuple, table_json: str, grid: tuple):
    """A never-stepped controller per distinct (mounts, [controller] table as sorted JSON) and
    process. Runs get copies of it (LayeredController.__copy__), so each starts from exactly the
    state a new one has; the prototype itself is never run."""
    return _new_controller(mounts, json.loads(table_json), grid)


# Planned routes keep this much beyond the robot's radius from every static obstacle [m] (a 0.8 m
# doorway still passes: 0.4 m >= 0.2 + 0.1).
ROUTE_MARGIN_M = 0.1
ROUTE_CELL_M = 0.05  # the route grid's cell [m]


_route_cache: dict = {}


def _route_costs(world_key: str, sc: Scenario):
    """The static map's route cost grid for the robot's disc (afnav.floors.grid): (costs [row = y,
    column = x], (x0_m, y0_m), cell_m), per world table and robot radius and process."""
    from ..floors.geometry import StaticMap
    from ..floors.grid import Grid

    radius = sc.robot_params().radius_m
    key = (world_key, radius)
    if key not in _route_cache:
        if len(_route_cache) > 8:
            _route_cache.clear()
        grid = Grid.of(StaticMap.from_scenario(sc), ROUTE_CELL_M)
        _route_cache[key] = (grid.costs(radius + ROUTE_MARGIN_M), (grid.x0_m, grid.y0_m), grid.cell_m)
    return _route_cache[key]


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
    route = {}
    if sc.route == "planned":
        costs, origin, cell = _route_costs(json.dumps(sc.data["world"], sort_keys=True), sc)
        route = {"route_costs": costs, "route_origin_m": origin, "route_cell_m": cell}
    raw = _world.run_closed_loop(sc.world_spec(), sc.robot_params(), sc.start_zone(), sc.waypoints_m,
                                 sc.guidance_params(), run_sensors, loop, int(seed), reactive=bool(run_sensors),
                                 sonar_mode=mode, mic_csv=_mic_csv(), sonar=sonar, controller=controller,
                                 faults=faults, **route)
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
