"""The simulated world: Box2D walls, circles, moving agents and a dynamic differential-drive robot
that really collides; FCL clearance; the waypoint guidance law; the closed loop (all in C++).

Geometry is in the world frame, metres. Walls are zero-thickness segments; polygons, boxes and
free-standing walls become their counter-clockwise edges. ``corridor`` turns a corridor with doors
(openings or recesses) into walls. See docs/world.md.
"""

from __future__ import annotations

import math

import numpy as np

from ._core import world as _w

AgentSpec = _w.AgentSpec
GuidanceParams = _w.GuidanceParams
LoopParams = _w.LoopParams
RobotParams = _w.RobotParams
SensorFault = _w.SensorFault
StartZone = _w.StartZone
WaypointGuidance = _w.WaypointGuidance
World = _w.World
WorldSpec = _w.WorldSpec
draw_start_pose = _w.draw_start_pose
run_closed_loop = _w.run_closed_loop

__all__ = ["AgentSpec", "Door", "GuidanceParams", "LoopParams", "RobotParams", "SensorFault", "StartZone",
           "WaypointGuidance",
           "World", "WorldSpec", "corridor", "draw_start_pose", "run_closed_loop"]


class Door:
    """A door in a corridor wall: an opening of ``width_m`` centred ``at_m`` along the corridor from
    its start, on ``side`` ("left" or "right" of the start -> end direction); with ``depth_m`` > 0 it is
    a recess (a closed door set back into the wall) instead of an opening."""

    def __init__(self, side: str, at_m: float, width_m: float, depth_m: float = 0.0):
        if side not in ("left", "right"):
            raise ValueError(f"Door.side = {side!r}: must be 'left' or 'right'")
        for name, v, lo in (("at_m", at_m, None), ("width_m", width_m, 0.0), ("depth_m", depth_m, -1.0)):
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v):
                raise ValueError(f"Door.{name} = {v!r}: must be a finite number")
        if width_m <= 0:
            raise ValueError(f"Door.width_m = {width_m!r}: must be > 0")
        if depth_m < 0:
            raise ValueError(f"Door.depth_m = {depth_m!r}: must be >= 0")
        self.side, self.at_m, self.width_m, self.depth_m = side, float(at_m), float(width_m), float(depth_m)


def corridor(spec: WorldSpec, start_m, end_m, width_m: float, doors=(), closed_start: bool = False,
             closed_end: bool = False, label: str = "corridor wall",
             reflectivity: float = WorldSpec.WALL_DEFAULTS["reflectivity"],
             roughness: float = WorldSpec.WALL_DEFAULTS["roughness"]) -> None:
    """Add the walls of a straight corridor whose centre line runs from ``start_m`` to ``end_m``.

    Each wall is cut where a door is; a door with depth becomes a recess of three walls. The walls are
    oriented so that their right-hand normal (the Scene's outward normal) faces into the corridor. Raises ValueError for doors that
    overlap each other or the corridor's ends."""
    p0, p1 = np.asarray(start_m, float), np.asarray(end_m, float)
    length = float(np.hypot(*(p1 - p0)))
    if not (length > 0):
        raise ValueError(f"corridor: start_m = {tuple(p0)} and end_m = {tuple(p1)} must differ")
    if not (width_m > 0):
        raise ValueError(f"corridor: width_m = {width_m!r}: must be > 0")
    u = (p1 - p0) / length
    n = np.array([-u[1], u[0]])  # left
    half = width_m / 2.0

    def at(s, lateral):
        return tuple(p0 + s * u + lateral * n)

    def wall(a, b, lab=label):
        spec.add_wall(a, b, label=lab, reflectivity=reflectivity, roughness=roughness)

    def side_wall(s0, s1, sign):
        # The right-hand normal faces into the corridor: the left wall runs start -> end, the right
        # wall end -> start.
        a, b = at(s0, sign * half), at(s1, sign * half)
        wall(a, b) if sign > 0 else wall(b, a)

    for side, sign in (("left", 1.0), ("right", -1.0)):
        cuts = sorted((d for d in doors if d.side == side), key=lambda d: d.at_m)
        s = 0.0
        for i, d in enumerate(cuts):
            a, b = d.at_m - d.width_m / 2, d.at_m + d.width_m / 2
            if a < s - 1e-12 or b > length + 1e-12:
                raise ValueError(f"corridor: door {i} on the {side} at at_m = {d.at_m} with width_m = {d.width_m} "
                                 f"overlaps the corridor's end or another door")
            if a > s:
                side_wall(s, a, sign)
            if d.depth_m > 0:
                lab = f"door ({side}, {d.at_m:g} m)"
                back = sign * (half + d.depth_m)
                pts = [at(a, sign * half), at(a, back), at(b, back), at(b, sign * half)]
                if sign < 0:
                    pts = pts[::-1]
                for q0, q1 in zip(pts[:-1], pts[1:]):
                    wall(q0, q1, lab)
            s = b
        if s < length:
            side_wall(s, length, sign)
    if closed_start:
        wall(at(0.0, -half), at(0.0, half), f"{label} (start)")
    if closed_end:
        wall(at(length, half), at(length, -half), f"{label} (end)")
