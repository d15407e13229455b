"""A scenario's static map as plain geometry: wall segments, circles and solid polygons [m].

What the robot must keep off: every wall segment of the world (corridor walls, free-standing
walls, the edges of boxes and polygons), every circle (pillars, bins), and the inside of every
closed solid (boxes, free-standing walls, polygons), so that a point inside a desk counts as
inside an obstacle, not as free space 0.4 m from its edges. Agents are not part of it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import LineString, Point, Polygon


def box_polygon(center_m, length_m: float, width_m: float, heading_rad: float) -> Polygon:
    """The rectangle of a box: ``length_m`` along ``heading_rad``, ``width_m`` across (as the
    world builds it, cpp/src/sim/world/builders.cpp)."""
    c = np.asarray(center_m, float)
    u = np.array([math.cos(heading_rad), math.sin(heading_rad)])
    n = np.array([-u[1], u[0]])
    hl, hw = 0.5 * length_m * u, 0.5 * width_m * n
    return Polygon([c - hl - hw, c + hl - hw, c + hl + hw, c - hl + hw])


def thick_wall_polygon(a_m, b_m, thickness_m: float) -> Polygon:
    a, b = np.asarray(a_m, float), np.asarray(b_m, float)
    d = b - a
    return box_polygon(0.5 * (a + b), float(np.hypot(*d)), thickness_m, math.atan2(d[1], d[0]))


@dataclass
class StaticMap:
    """Static obstacles: ``segments_m`` (n, 4) rows (ax, ay, bx, by), ``circles_m`` (m, 3) rows
    (cx, cy, r), ``solids`` closed shapes (shapely Polygons), with their labels."""

    segments_m: np.ndarray
    circles_m: np.ndarray
    solids: list
    segment_labels: list
    circle_labels: list

    @classmethod
    def from_scenario(cls, sc) -> "StaticMap":
        spec = sc.world_spec()
        world = sc.data.get("world", {})
        solids = [box_polygon(t["center"], float(t["length_m"]), float(t["width_m"]),
                              math.radians(float(t.get("heading_deg", 0.0)))) for t in world.get("boxes", [])]
        solids += [thick_wall_polygon(t["a"], t["b"], float(t.get("thickness_m", 0.1)))
                   for t in world.get("thick_walls", [])]
        solids += [Polygon(t["vertices"]) for t in world.get("polygons", [])]
        return cls(np.asarray(spec.walls_m, float).reshape(-1, 4), np.asarray(spec.circles_m, float).reshape(-1, 3),
                   solids, list(spec.wall_labels), list(spec.circle_labels))

    def bounds_m(self) -> tuple[float, float, float, float]:
        """(x_min, y_min, x_max, y_max) of every obstacle [m]: the map's extent."""
        xs = [self.segments_m[:, [0, 2]].ravel(), (self.circles_m[:, 0] - self.circles_m[:, 2]),
              (self.circles_m[:, 0] + self.circles_m[:, 2])]
        ys = [self.segments_m[:, [1, 3]].ravel(), (self.circles_m[:, 1] - self.circles_m[:, 2]),
              (self.circles_m[:, 1] + self.circles_m[:, 2])]
        x, y = np.concatenate(xs), np.concatenate(ys)
        if x.size == 0:
            raise ValueError("the map has no static obstacle")
        return float(x.min()), float(y.min()), float(x.max()), float(y.max())

    def geometry(self):
        """Every obstacle as one shapely geometry (segments as lines, circles and solids as areas)."""
        parts = [LineString([(s[0], s[1]), (s[2], s[3])]) for s in self.segments_m]
        parts += [Point(c[0], c[1]).buffer(c[2], quad_segs=16) for c in self.circles_m]
        parts += list(self.solids)
        return shapely.union_all(parts)

    def clearance_m(self, points_m) -> np.ndarray:
        """Exact distance [m] of each point (n, 2) to the nearest obstacle: 0 inside a solid or a
        circle."""
        p = np.asarray(points_m, float).reshape(-1, 2)
        d = np.full(len(p), np.inf)
        if len(self.segments_m):
            a, b = self.segments_m[:, :2], self.segments_m[:, 2:]
            e = b - a
            ee = np.maximum(np.einsum("ij,ij->i", e, e), 1e-300)
            t = np.clip(np.einsum("kij,ij->ki", p[:, None, :] - a[None], e) / ee, 0.0, 1.0)
            q = a[None] + t[..., None] * e[None]
            d = np.minimum(d, np.hypot(*(p[:, None, :] - q).transpose(2, 0, 1)).min(axis=1))
        if len(self.circles_m):
            dc = np.hypot(p[:, None, 0] - self.circles_m[None, :, 0], p[:, None, 1] - self.circles_m[None, :, 1])
            d = np.minimum(d, np.maximum(dc - self.circles_m[None, :, 2], 0.0).min(axis=1))
        if self.solids:
            inside = np.zeros(len(p), bool)
            for s in self.solids:
                inside |= shapely.contains_xy(s, p[:, 0], p[:, 1])
            d[inside] = 0.0
        return d
