"""Procedurally generated indoor floors in the scenario format (``afnav scenario generate``).

A floor: corridors 1.2-3 m wide meeting at an L-, T- or X-junction; a hall and rooms beside them
joined by doorways 0.8-1.2 m wide, and recessed doors (spaces.py); furniture, pillars, bins and
free-standing walls (furnish.py); a start zone, 4-8 sparse numbered waypoints, people and AGVs
on their own paths (populate.py). The whole floor is then mirrored and turned by a multiple of
90 degrees, so corridors run every way.

Each draw is checked before it is kept (feasibility.check: start zone and waypoints clear by the
robot's radius + margin, agents' paths clear, a route for the robot's disc between consecutive
waypoints) and its difficulty measured (difficulty.py); a draw that is infeasible, or whose
measured level is not the one asked for, is drawn again from the next sub-seed. The same seed and
level give the same file byte for byte (numpy's PCG64 seeded with (seed, level, draw); values in
millimetres).
"""

from __future__ import annotations

import math

import numpy as np
import shapely

from .difficulty import LEVELS
from .feasibility import FeasibilityParams, check
from .furnish import furnish
from .geometry import StaticMap, box_polygon, thick_wall_polygon
from .levels import DRAWS
from .populate import agents, start_zone, waypoints
from .spaces import Layout, _r, draw_spaces
from .toml_out import dumps

MAX_DRAWS = 400      # draws tried before giving up on a (seed, level)
TIMEOUT_BASE_S = 30.0  # a run's time limit: this plus TIMEOUT_FACTOR x the route at full speed [s]
TIMEOUT_FACTOR = 2.0
ROBOT_V_MAX_M_S = 0.3  # the robot's default top speed (RobotParams), for the time limit [m/s]


class GenerationError(ValueError):
    """No feasible floor of the asked level was found within MAX_DRAWS draws."""


def _label(mid: np.ndarray, layout: Layout) -> str:
    order = ("doorway", "recess", "hall", "room", "corridor")
    for kind in order:
        for s in layout.of_kind(kind):
            if s.poly.exterior.distance(shapely.Point(mid)) < 1e-6:
                return s.name if kind in ("doorway", "recess") else f"{s.name} wall"
    return "wall"


def _walls(layout: Layout) -> list | None:
    free = layout.free()
    if free.geom_type != "Polygon":
        return None
    free = shapely.simplify(free, 1e-4)
    out = []
    for ring in (free.exterior, *free.interiors):
        c = np.asarray(ring.coords)
        for a, b in zip(c[:-1], c[1:]):
            out.append({"a": [_r(a[0]), _r(a[1])], "b": [_r(b[0]), _r(b[1])], "label": _label(0.5 * (a + b), layout)})
    return out


def _static(walls: list, items) -> StaticMap:
    """The static map of a floor being drawn (what StaticMap.from_scenario gives for the finished file)."""
    circ = np.array([[*c["center"], c["radius_m"]] for c in items.circles], float).reshape(-1, 3)
    solids = [box_polygon(b["center"], b["length_m"], b["width_m"], math.radians(b["heading_deg"])) for b in items.boxes]
    solids += [thick_wall_polygon(t["a"], t["b"], t["thickness_m"]) for t in items.thick_walls]
    seg = [[*w["a"], *w["b"]] for w in walls]
    for s in solids:
        c = np.asarray(s.exterior.coords)
        seg += [[*a, *b] for a, b in zip(c[:-1], c[1:])]
    return StaticMap(np.array(seg, float), circ, solids, [w["label"] for w in walls], [c["label"] for c in items.circles])


class _Turn:
    """Mirror in x (optionally), then turn by k x 90 degrees: exact on millimetre coordinates."""

    def __init__(self, mirror: bool, quarter_turns: int):
        self.mirror, self.k = mirror, quarter_turns % 4

    def p(self, q) -> list:
        x, y = float(q[0]), (-float(q[1]) if self.mirror else float(q[1]))
        for _ in range(self.k):
            x, y = -y, x
        return [_r(x) + 0.0, _r(y) + 0.0]  # + 0.0: no -0.0 in the file

    def heading_deg(self, h: float) -> float:
        h = -h if self.mirror else h
        return _r(((h + 90.0 * self.k + 180.0) % 360.0) - 180.0) + 0.0


def _turned(t: _Turn, data: dict) -> dict:
    w = data["world"]
    for wall in w["walls"] + w.get("thick_walls", []):
        wall["a"], wall["b"] = t.p(wall["a"]), t.p(wall["b"])
    for b in w.get("boxes", []):
        b["center"], b["heading_deg"] = t.p(b["center"]), t.heading_deg(b["heading_deg"])
    for c in w.get("circles", []):
        c["center"] = t.p(c["center"])
    for a in data.get("agents", []):
        a["waypoints"] = [t.p(p) for p in a["waypoints"]]
    data["waypoints"] = [t.p(p) for p in data["waypoints"]]
    st = data["start"]
    corners = np.array([t.p((x, y)) for x in st["x_m"] for y in st["y_m"]])
    st["x_m"] = [float(corners[:, 0].min()), float(corners[:, 0].max())]
    st["y_m"] = [float(corners[:, 1].min()), float(corners[:, 1].max())]
    half = 0.5 * (st["heading_deg"][1] - st["heading_deg"][0])
    centre = t.heading_deg(0.5 * sum(st["heading_deg"]))  # (a range about it: no wrap at +-180)
    st["heading_deg"] = [_r(centre - half) + 0.0, _r(centre + half) + 0.0]
    return data


def _draw(seed: int, level: str, draw: int) -> dict | None:
    """One draw of a floor as a scenario table, or None if this draw failed to place its parts."""
    rng = np.random.default_rng([int(seed), list(LEVELS).index(level), int(draw)])
    lv = DRAWS[level]
    layout = draw_spaces(rng, lv)
    walls = _walls(layout)
    if walls is None:
        return None
    items = furnish(rng, layout, lv)
    static = _static(walls, items)
    start, start_m = start_zone(rng, layout, static)
    if start is None:
        return None
    wps = waypoints(rng, layout, static, start_m, lv)
    if wps is None:
        return None
    people = agents(rng, layout, static, start_m, lv)
    data = {
        "name": f"floor-{seed:04d}-{level}",
        "description": f"Generated floor (afnav scenario generate --seed {seed} --difficulty {level}): "
                       f"{layout.junction}-junction, {len(layout.of_kind('hall', 'room'))} rooms, {layout.doors} doors, "
                       f"{items.count()} objects, {len(people)} agents, {len(wps)} waypoints",
        "waypoints": wps.tolist(),
        "floor": {"generator_seed": int(seed), "difficulty": level, "draw": int(draw), "junction": layout.junction,
                  "rooms": len(layout.of_kind("hall", "room")), "doors": layout.doors},
        "world": {"walls": walls, "thick_walls": items.thick_walls, "boxes": items.boxes, "circles": items.circles},
        "agents": people,
        "start": start,
        "run": {"sonar": "fast"},
        "sensors": {"layout": "2"},
    }
    return _turned(_Turn(bool(rng.integers(2)), int(rng.integers(4))), data)


def generate(seed: int, difficulty: str = "medium", feasibility: FeasibilityParams = FeasibilityParams()) -> dict:
    """The scenario table of the floor of ``seed`` at level ``difficulty`` (easy, medium, hard),
    checked feasible, with its measured difficulty in ``floor.measured``."""
    from ..scenario import ScenarioError, parse_scenario

    if difficulty not in LEVELS:
        raise ValueError(f"difficulty = {difficulty!r}: must be one of {', '.join(LEVELS)}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed = {seed!r}: must be an integer >= 0")
    DRAWS[difficulty].validate()
    for draw in range(MAX_DRAWS):
        data = _draw(int(seed), difficulty, draw)
        if data is None:
            continue
        try:
            sc = parse_scenario(data, f"generated floor (seed {seed}, draw {draw})")
        except ScenarioError:
            continue  # placed wrong: drawn again
        res = check(sc, feasibility)
        if not res.ok or res.difficulty.level != difficulty or \
                res.difficulty.route_length_m > DRAWS[difficulty].max_route_m:
            continue
        d = res.difficulty.as_dict()
        data["floor"]["measured"] = {k: (_r(v) if isinstance(v, float) else v) for k, v in d.items()}
        data["run"]["timeout_s"] = float(10 * math.ceil(
            (TIMEOUT_BASE_S + TIMEOUT_FACTOR * d["route_length_m"] / ROBOT_V_MAX_M_S) / 10))
        return data
    raise GenerationError(f"seed = {seed}, difficulty = {difficulty!r}: no feasible floor of that level in "
                          f"{MAX_DRAWS} draws")


def to_toml(data: dict) -> str:
    """A generated floor's scenario table as TOML (toml_out.dumps), with how it was made on top."""
    f = data["floor"]
    return dumps(data, [f"Generated by: afnav scenario generate --seed {f['generator_seed']} --difficulty {f['difficulty']}",
                        "Runs as it is (afnav run FILE.toml); docs/suite.md says how floors are made."])
