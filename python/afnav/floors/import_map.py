"""A ROS map_server floor plan as a scenario (``afnav scenario import-map``).

The walls are the boundary of the map's free space, traced along the edges between free and
non-free cells: scikit-image's marching squares (``find_contours`` at level 0.5) on the free mask
upsampled two to one (so a corner is cut by a quarter cell at most) and padded with non-free
cells (so every contour closes). A surface lies inside its boundary cell, so each wall is within
one cell of the surface it stands for; Douglas-Peucker (``approximate_polygon``) then simplifies
the contours within ``tolerance_m`` (default half a cell). Unknown cells count as not free, as the robot
must not plan through them: a frontier between free and unknown becomes a wall. Free islands
smaller than ``min_free_area_m2`` (specks of noise inside walls) are dropped. The start zone and
the waypoints come from the command line or a TOML beside the map, and the result is checked
feasible (feasibility.py) before it is written.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from shapely.geometry import Polygon
from skimage.measure import approximate_polygon, find_contours

from ..scenario import ScenarioError, parse_scenario
from .feasibility import FeasibilityParams, require_feasible
from .generate import ROBOT_V_MAX_M_S, TIMEOUT_BASE_S, TIMEOUT_FACTOR
from .rosmap import OccupancyMap, read_map

MIN_FREE_AREA_M2 = 0.05  # free islands smaller than this are noise, not rooms [m^2]


def wall_rings(m: OccupancyMap, tolerance_m: float | None = None,
               min_free_area_m2: float = MIN_FREE_AREA_M2) -> list[np.ndarray]:
    """The free space's boundary as closed rings, each (n, 2) world points [m] (first = last);
    ``tolerance_m`` (default half a cell) is the simplification's largest deviation."""
    tol = 0.5 * m.resolution_m if tolerance_m is None else float(tolerance_m)
    if not (math.isfinite(tol) and tol >= 0):
        raise ValueError(f"tolerance_m = {tolerance_m!r}: must be >= 0")
    fine = np.pad(np.kron(m.free, np.ones((2, 2))), 1, constant_values=0.0)
    rings = []
    for c in find_contours(fine, 0.5):
        # Upsampled, padded pixel (r, c) -> image pixel ((r - 1) / 2 - 0.25, ...).
        c = approximate_polygon(c, tolerance=2.0 * tol / m.resolution_m)
        c = (c - 1.0) / 2.0 - 0.25
        if len(c) < 4:
            continue
        pts = m.cell_to_world(c[:, 0], c[:, 1])
        if Polygon(pts).area < min_free_area_m2:
            continue
        rings.append(pts)
    return rings


def _parse_point(text: str, what: str, n: tuple[int, ...]) -> list[float]:
    try:
        v = [float(x) for x in str(text).split(",")]
    except ValueError:
        raise ScenarioError(f"{what} = {text!r}: must be numbers separated by commas") from None
    if len(v) not in n or not all(math.isfinite(x) for x in v):
        raise ScenarioError(f"{what} = {text!r}: must be {' or '.join(map(str, n))} finite numbers")
    return v


def parse_start(text: str) -> dict:
    """``"x,y[,heading_deg]"`` -> a start table: a 0.4 x 0.4 m zone round (x, y), heading +-15 deg."""
    v = _parse_point(text, "--start", (2, 3))
    h = v[2] if len(v) == 3 else 0.0
    return {"x_m": [round(v[0] - 0.2, 3), round(v[0] + 0.2, 3)], "y_m": [round(v[1] - 0.2, 3), round(v[1] + 0.2, 3)],
            "heading_deg": [h - 15.0, h + 15.0]}


def parse_waypoints(text: str) -> list:
    """``"x,y;x,y;..."`` -> [[x, y], ...]."""
    return [_parse_point(p, f"--waypoints[{k}]", (2,)) for k, p in enumerate(str(text).split(";")) if p.strip()]


def import_map(map_yaml, start: dict | None = None, waypoints: list | None = None, route_toml=None,
               tolerance_m: float | None = None, layout: str = "2",
               feasibility: FeasibilityParams = FeasibilityParams()) -> dict:
    """The scenario table of a map_server map. ``start`` (a [start] table) and ``waypoints``
    override those of ``route_toml`` (default: MAP.route.toml beside the map, if it exists)."""
    import tomllib

    map_yaml = Path(map_yaml)
    m = read_map(map_yaml)
    route_path = Path(route_toml) if route_toml else map_yaml.with_suffix(".route.toml")
    route = {}
    if route_toml or route_path.exists():
        try:
            route = tomllib.loads(route_path.read_text())
        except FileNotFoundError:
            raise ScenarioError(f"{route_path}: no such route file") from None
        except tomllib.TOMLDecodeError as e:
            raise ScenarioError(f"{route_path}: not valid TOML: {e}") from None
    start = start if start is not None else route.get("start")
    waypoints = waypoints if waypoints is not None else route.get("waypoints")
    if start is None:
        raise ScenarioError(f"{map_yaml}: no start zone: give --start x,y[,heading_deg] or [start] in {route_path}")
    if not waypoints:
        raise ScenarioError(f"{map_yaml}: no waypoints: give --waypoints \"x,y;x,y\" or waypoints in {route_path}")
    walls = []
    for ring in wall_rings(m, tolerance_m):
        for a, b in zip(ring[:-1], ring[1:]):
            if np.hypot(*(b - a)) > 1e-9:
                walls.append({"a": [round(float(a[0]), 3), round(float(a[1]), 3)],
                              "b": [round(float(b[0]), 3), round(float(b[1]), 3)], "label": "map wall"})
    tol = 0.5 * m.resolution_m if tolerance_m is None else float(tolerance_m)
    data = {"name": map_yaml.stem,
            "description": f"Imported from the ROS map {map_yaml.name} ({m.occupied.shape[1]} x {m.occupied.shape[0]} "
                           f"cells of {m.resolution_m:g} m; walls within {tol:g} m of the free space's boundary)",
            "waypoints": [list(map(float, p)) for p in waypoints],
            "floor": {"map": map_yaml.name, "resolution_m": m.resolution_m, "tolerance_m": tol, "doors": 0},
            "world": {"walls": walls}, "start": start, "run": {"sonar": "fast"}, "sensors": {"layout": layout}}
    source = str(map_yaml)
    res = require_feasible(parse_scenario(data, source), feasibility)
    d = res.difficulty.as_dict()
    data["floor"]["measured"] = {k: (round(v, 3) if isinstance(v, float) else v) for k, v in d.items()}
    data["run"]["timeout_s"] = float(10 * math.ceil(
        (TIMEOUT_BASE_S + TIMEOUT_FACTOR * d["route_length_m"] / ROBOT_V_MAX_M_S) / 10))
    return data
