"""Who and what moves on a generated floor, and the task: the start zone, 4-8 sparse numbered
waypoints, people (some yielding, some not) and AGVs walking their own paths.
"""

from __future__ import annotations

import math

import numpy as np
from shapely.geometry import LineString

from .geometry import StaticMap
from .levels import LevelDraw
from .spaces import Layout, Space, _r

WAYPOINT_CLEARANCE_M = 0.5   # a waypoint keeps this far from every obstacle [m]
WAYPOINT_SPACING_M = 3.0     # consecutive waypoints (and the start and the first) at least this far apart [m]
START_CLEARANCE_M = 0.4      # the start zone keeps this far from every obstacle [m]
START_ZONE_M = (1.0, 0.5)    # start zone along and across its corridor [m]


def _points_in(rng, space: Space, n: int) -> np.ndarray:
    x0, y0, x1, y1 = space.rect
    return np.column_stack([rng.uniform(x0, x1, n), rng.uniform(y0, y1, n)])


def start_zone(rng, layout: Layout, static: StaticMap):
    """A start zone near an end of corridor A, heading along it into the floor: (table, centre)."""
    x0, y0, x1, y1 = layout.spaces[0].rect
    along, across = START_ZONE_M
    for _ in range(40):
        cx = rng.uniform(x0 + 0.5, x0 + 3.0)
        cy = rng.uniform(-0.3, 0.3) * (y1 - y0 - across) + 0.5 * (y0 + y1)
        corners = np.array([[cx - along / 2, cy - across / 2], [cx + along / 2, cy - across / 2],
                            [cx + along / 2, cy + across / 2], [cx - along / 2, cy + across / 2], [cx, cy]])
        edges = np.vstack([np.linspace(corners[k], corners[(k + 1) % 4], 8) for k in range(4)])
        if static.clearance_m(edges).min() >= START_CLEARANCE_M:
            return ({"x_m": [_r(cx - along / 2), _r(cx + along / 2)], "y_m": [_r(cy - across / 2), _r(cy + across / 2)],
                     "heading_deg": [-30.0, 30.0]}, np.array([cx, cy]))
    return None, None


def waypoints(rng, layout: Layout, static: StaticMap, start_m: np.ndarray, lv: LevelDraw):
    """4-8 waypoints, the level's number of them in distinct rooms (or the hall), the rest in the
    corridors, visited as a round from the start (always on to the nearest waypoint not yet
    visited that lies at least WAYPOINT_SPACING_M away, straight-line): an (n, 2) array, or None."""
    n = int(rng.integers(lv.waypoints[0], lv.waypoints[1] + 1))
    rooms, corridors = layout.of_kind("hall", "room"), layout.of_kind("corridor")
    n_rooms = min(int(rng.integers(lv.room_waypoints[0], lv.room_waypoints[1] + 1)), len(rooms), n)
    for _ in range(30):
        order = [rooms[int(k)] for k in rng.permutation(len(rooms))[:n_rooms]]
        order += [corridors[int(rng.integers(len(corridors)))] for _ in range(n - n_rooms)]
        picked = []
        for space in order:
            cand = _points_in(rng, space, 24)
            ok = np.flatnonzero(static.clearance_m(cand) >= WAYPOINT_CLEARANCE_M)
            if ok.size == 0:
                break
            picked.append(cand[ok[0]])
        if len(picked) < n:
            continue
        tour, prev, left = [], start_m, list(range(n))
        while left:
            far = [j for j in left if np.hypot(*(picked[j] - prev)) >= WAYPOINT_SPACING_M]
            if not far:
                break
            k = min(far, key=lambda j: float(np.hypot(*(picked[j] - prev))))
            tour.append(picked[k])
            prev = picked[k]
            left.remove(k)
        if len(tour) == n:
            return np.round(np.array(tour), 3)
    return None


NON_YIELDING_MIN_WIDTH_M = 2.4  # a person who does not yield walks only in spaces this wide [m]
AGENT_LANES_APART_M = 1.0  # agents' paths at least this far apart (they walk through each other) [m]


def _agent_path(rng, space: Space, body_m: float, geom, start_m, others: list) -> list | None:
    """Two points along ``space``'s long axis that its body can walk between, clear of the static
    map by 0.05 m and of the other agents' paths by AGENT_LANES_APART_M, starting at least 2 m
    from the robot's start."""
    x0, y0, x1, y1 = space.rect
    w, h = space.size_m
    along_x = w >= h
    lo, hi = (x0, x1) if along_x else (y0, y1)
    c0, c1 = (y0, y1) if along_x else (x0, x1)
    half = 0.5 * (c1 - c0)
    for _ in range(20):
        lateral = 0.5 * (c0 + c1) + rng.uniform(-0.5, 0.5) * max(half - body_m - 0.1, 0.0)
        s0 = rng.uniform(lo + body_m + 0.3, lo + 0.4 * (hi - lo))
        s1 = rng.uniform(lo + 0.6 * (hi - lo), hi - body_m - 0.3)
        if s1 - s0 < 3.0:
            continue
        p, q = ([s0, lateral], [s1, lateral]) if along_x else ([lateral, s0], [lateral, s1])
        if geom.distance(LineString([p, q])) < body_m + 0.05:
            continue
        if min(np.hypot(*(np.array(p) - start_m)), np.hypot(*(np.array(q) - start_m))) < 2.0:
            continue
        if any(LineString([p, q]).distance(LineString(o["waypoints"])) < AGENT_LANES_APART_M for o in others):
            continue
        return [[_r(p[0]), _r(p[1])], [_r(q[0]), _r(q[1])]]
    return None


def agents(rng, layout: Layout, static: StaticMap, start_m: np.ndarray, lv: LevelDraw) -> list:
    """People in the corridors and the hall; AGVs in corridors at least 1.6 m wide and the hall."""
    geom = static.geometry()
    out = []
    walkable = layout.of_kind("corridor", "hall")
    for k in range(int(rng.integers(lv.people[0], lv.people[1] + 1))):
        space = walkable[int(rng.integers(len(walkable)))]
        path = _agent_path(rng, space, 0.25, geom, start_m, out)
        if path is None:
            continue
        # A person who does not stop for the robot walks only where the robot can get out of its
        # way: a space at least NON_YIELDING_MIN_WIDTH_M wide.
        yields = rng.uniform() >= lv.non_yielding_share or min(space.size_m) < NON_YIELDING_MIN_WIDTH_M
        out.append({"label": f"person {len(out) + 1} ({space.name}{'' if yields else ', not yielding'})",
                    "shape": "circle", "radius_m": 0.25, "speed_m_s": _r(rng.uniform(0.3, 1.3)),
                    "start_delay_s": _r(rng.uniform(0.0, 20.0)), "waypoints": path, "reflectivity": 0.6,
                    "yield_distance_m": 0.5 if yields else 0.0})
    wide = [s for s in walkable if min(s.size_m) >= 1.6]
    for k in range(int(rng.integers(lv.agvs[0], lv.agvs[1] + 1))):
        if not wide:
            break
        space = wide[int(rng.integers(len(wide)))]
        path = _agent_path(rng, space, 0.5 * math.hypot(0.8, 0.5), geom, start_m, out)
        if path is None:
            continue
        out.append({"label": f"AGV {k + 1} ({space.name})", "shape": "box", "length_m": 0.8, "width_m": 0.5,
                    "speed_m_s": _r(rng.uniform(0.3, 0.8)), "waypoints": path, "reflectivity": 1.0})
    return out
