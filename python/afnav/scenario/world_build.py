"""The [world] and [[agents]] tables as an ``afnav.world.WorldSpec``: walls, corridors with doors,
free-standing walls, boxes, polygons, circles, moving agents."""

from __future__ import annotations

import math

import numpy as np

from .. import world as _world
from .reader import ScenarioError, _Reader

_SURFACE = {"reflectivity", "roughness", "label"}
# What a key left out means: the C++ defaults (WallSegment, CircleObstacle, AgentSpec).
_WALL = _world.WorldSpec.WALL_DEFAULTS
_CIRCLE = _world.WorldSpec.CIRCLE_DEFAULTS
_AGENT = _world.AgentSpec.DEFAULTS


# An [[agents]] entry's numbers and how each is checked; every other AgentSpec field is a key too.
_AGENT_NUMBERS = {"speed_m_s": {"positive": True}, "radius_m": {"positive": True}, "length_m": {"positive": True},
                  "width_m": {"positive": True}, "turn_rate_rad_s": {"positive": True},
                  "start_delay_s": {"non_negative": True}, "yield_distance_m": {"non_negative": True},
                  "yield_side_margin_m": {"non_negative": True}, "yield_patience_s": {"non_negative": True},
                  "sidestep_max_m": {"positive": True}}
AGENT_KEYS = {"label", "shape", "waypoints", "loop", "reflectivity", *_AGENT_NUMBERS}


def _surface(rd: _Reader, t: dict, path: str, default_label: str, defaults: dict = _WALL) -> dict:
    """label, reflectivity and (when ``defaults`` has it, as a wall's do) roughness."""
    out = {"label": rd.string(t, "label", f"{path}.label", default_label)}
    refl = rd.number(t, "reflectivity", f"{path}.reflectivity", defaults["reflectivity"], non_negative=True)
    if refl > 1:
        rd.fail(f"{path}.reflectivity", t["reflectivity"], "must be <= 1")
    out["reflectivity"] = refl
    if "roughness" in defaults:
        out["roughness"] = rd.number(t, "roughness", f"{path}.roughness", defaults["roughness"], non_negative=True)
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
        s = _surface(rd, t, p, "circle", _CIRCLE)
        spec.add_circle(rd.point(t, "center", f"{p}.center"),
                        rd.number(t, "radius_m", f"{p}.radius_m", required=True, positive=True), s["label"],
                        s["reflectivity"])
    for i, t in enumerate(rd.array(data, "agents", "agents")):
        p = f"agents[{i}]"
        if not isinstance(t, dict):
            rd.fail(p, t, "must be a table")
        rd.no_unknown(t, AGENT_KEYS, p)
        wps = rd.points(t, "waypoints", f"{p}.waypoints", minimum=2)
        for j in range(len(wps)):
            if wps[j] == wps[(j + 1) % len(wps)]:
                rd.fail(f"{p}.waypoints[{(j + 1) % len(wps)}]", t["waypoints"][(j + 1) % len(wps)],
                        "repeats the waypoint before it")
        refl = rd.number(t, "reflectivity", f"{p}.reflectivity", _AGENT["reflectivity"], non_negative=True)
        if refl > 1:
            rd.fail(f"{p}.reflectivity", t["reflectivity"], "must be <= 1")
        spec.add_agent(_world.AgentSpec(
            label=rd.string(t, "label", f"{p}.label", f"agent {i}"),
            shape=rd.string(t, "shape", f"{p}.shape", "circle", ("circle", "box")), waypoints_m=np.array(wps),
            loop=rd.boolean(t, "loop", f"{p}.loop", _AGENT["loop"]), reflectivity=refl,
            **{k: rd.number(t, k, f"{p}.{k}", _AGENT[k], **check) for k, check in _AGENT_NUMBERS.items()}))
    return spec
