"""Is a scenario's task possible on its static map? Checked before a floor is written or run.

- the start zone (its whole rectangle) and every waypoint lie inside the map and at least the
  robot's radius + ``margin_m`` from every obstacle (exact distances);
- every moving agent's path keeps its body off the static map (exact distances);
- a route for the robot's disc, with that clearance, exists from the start zone's centre to the
  first waypoint and between consecutive waypoints (a grid search, ``grid.Router``).

``check`` returns every problem found (each naming the key and value), the routes and the
floor's measured difficulty; ``require_feasible`` raises ``ScenarioError`` listing them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from shapely.geometry import LineString, box

from ..scenario import ScenarioError
from ..world import AgentSpec
from .difficulty import Difficulty, measure
from .geometry import StaticMap
from .grid import Grid, Router


@dataclass(frozen=True)
class FeasibilityParams:
    cell_m: float = 0.05    # grid cell of the route search [m]
    margin_m: float = 0.05  # clearance beyond the robot's radius kept by start zone, waypoints and routes [m]

    def validate(self) -> None:
        if not (math.isfinite(self.cell_m) and 0 < self.cell_m <= 0.5):
            raise ValueError(f"FeasibilityParams.cell_m = {self.cell_m!r}: must be in (0, 0.5]")
        if not (math.isfinite(self.margin_m) and self.margin_m >= 0):
            raise ValueError(f"FeasibilityParams.margin_m = {self.margin_m!r}: must be >= 0")


@dataclass
class Feasibility:
    problems: list = field(default_factory=list)  # one message per problem, naming key and value
    legs_m: list = field(default_factory=list)     # per leg: (n, 2) route [m], or None without one
    difficulty: Difficulty | None = None           # measured when every leg has a route

    @property
    def ok(self) -> bool:
        return not self.problems


def _doors(sc) -> int:
    floor = sc.data.get("floor", {})
    if "doors" in floor:
        return int(floor["doors"])
    return sum(len(c.get("doors", [])) for c in sc.data.get("world", {}).get("corridors", []))


def _agent_problems(sc, geom) -> list:
    out = []
    for i, a in enumerate(sc.data.get("agents", [])):
        d = AgentSpec.DEFAULTS  # what the reader fills in for a key left out (the C++ defaults)
        if a.get("shape", "circle") == "circle":
            body_m = float(a.get("radius_m", d["radius_m"]))
        else:
            body_m = 0.5 * math.hypot(float(a.get("length_m", d["length_m"])), float(a.get("width_m", d["width_m"])))
        wps = np.asarray(a["waypoints"], float)
        legs = list(zip(wps[:-1], wps[1:])) + ([(wps[-1], wps[0])] if a.get("loop", d["loop"]) else [])
        for p, q in legs:
            d = geom.distance(LineString([p, q]))
            if d < body_m:
                out.append(f"agents[{i}].waypoints = {wps.round(3).tolist()}: the leg {p.round(3).tolist()} -> "
                           f"{q.round(3).tolist()} passes {d:.3f} m from a static obstacle; the agent's body "
                           f"needs {body_m:.3f} m")
    return out


def placement_problems(sc, static: StaticMap, margin_m: float, agents_vs_round_objects: bool = True) -> list:
    """What is placed wrong, exact distances: the start zone (its whole rectangle) and the
    waypoints outside the map or nearer than the robot's radius + ``margin_m`` to an obstacle, and
    agents' paths through the static map (through walls and solids only, unless
    ``agents_vs_round_objects``). One message per problem, naming the key and the value."""
    geom = static.geometry()
    need = sc.robot_params().radius_m + margin_m
    x_min, y_min, x_max, y_max = static.bounds_m()
    extent = f"(x {x_min:g}..{x_max:g}, y {y_min:g}..{y_max:g} m)"
    out = []
    zone = sc.start_zone()
    rect = box(zone.x_min_m, zone.y_min_m, zone.x_max_m, zone.y_max_m)
    where = f"start = {{x_m = {[zone.x_min_m, zone.x_max_m]}, y_m = {[zone.y_min_m, zone.y_max_m]}}}"
    if not (x_min <= zone.x_min_m and zone.x_max_m <= x_max and y_min <= zone.y_min_m and zone.y_max_m <= y_max):
        out.append(f"{where}: outside the map {extent}")
    elif (d := geom.distance(rect)) < need:
        out.append(f"{where}: {d:.3f} m from the nearest obstacle; the robot needs {need:.3f} m "
                   f"(radius + margin {margin_m:g} m) everywhere in the zone")
    wps = sc.waypoints_m
    for k, (p, d) in enumerate(zip(wps, static.clearance_m(wps))):
        if not (x_min <= p[0] <= x_max and y_min <= p[1] <= y_max):
            out.append(f"waypoints[{k}] = {p.round(3).tolist()}: outside the map {extent}")
        elif d < need:
            out.append(f"waypoints[{k}] = {p.round(3).tolist()}: {d:.3f} m from the nearest obstacle; "
                       f"the robot needs {need:.3f} m (radius + margin {margin_m:g} m)")
    walls = geom if agents_vs_round_objects else \
        StaticMap(static.segments_m, np.zeros((0, 3)), static.solids, static.segment_labels, []).geometry()
    return out + _agent_problems(sc, walls)


def check(sc, params: FeasibilityParams = FeasibilityParams()) -> Feasibility:
    """Every problem of scenario ``sc`` (an ``afnav.scenario.Scenario``), its routes and its difficulty."""
    params.validate()
    static = StaticMap.from_scenario(sc)
    need = sc.robot_params().radius_m + params.margin_m
    res = Feasibility(problems=placement_problems(sc, static, params.margin_m))
    wps = sc.waypoints_m
    zone = sc.start_zone()
    if res.problems:
        return res
    grid = Grid.of(static, params.cell_m)
    router = Router(grid, need)
    start = np.array([0.5 * (zone.x_min_m + zone.x_max_m), 0.5 * (zone.y_min_m + zone.y_max_m)])
    stops = [start, *wps]
    for k in range(len(wps)):
        leg = router.route(stops[k], stops[k + 1])
        res.legs_m.append(leg)
        if leg is None:
            frm = "the start zone's centre" if k == 0 else f"waypoints[{k - 1}] = {stops[k].round(3).tolist()}"
            res.problems.append(f"waypoints[{k}] = {stops[k + 1].round(3).tolist()}: no route for the robot's disc "
                                f"(clearance {need:.3f} m) from {frm}")
    if res.problems:
        return res
    route = np.vstack([leg if k == 0 else leg[1:] for k, leg in enumerate(res.legs_m)])
    chord = float(sum(np.hypot(*(b - a)) for a, b in zip(stops[:-1], stops[1:])))
    cells = np.array([grid.cell_of(*p) for p in route])
    res.difficulty = measure(route, grid.clearance_m[cells[:, 0], cells[:, 1]],
                             grid.passage_clearance_m()[cells[:, 0], cells[:, 1]], chord,
                             len(sc.data.get("agents", [])), _doors(sc))
    return res


def require_feasible(sc, params: FeasibilityParams = FeasibilityParams()) -> Feasibility:
    """``check``, raising ScenarioError (naming the file and every problem) unless feasible."""
    res = check(sc, params)
    if res.problems:
        raise ScenarioError(f"{sc.source}: infeasible: " + "; ".join(res.problems))
    return res
