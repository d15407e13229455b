"""What stands on a generated floor: furniture in the rooms and the hall (desks, cabinets,
shelving and racks against the walls; tables with chairs free-standing), pillars and bins, and
free-standing walls. Every piece keeps the level's gap from every other piece and stays out of
the space in front of each doorway; free-standing pieces keep the gap from the walls too, so a
room never closes up into slots narrower than the gap.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import shapely
from shapely.geometry import Point

from .geometry import box_polygon
from .levels import LevelDraw
from .spaces import Layout, Space, _r

WALL_OFFSET_M = 0.03  # furniture and bins stand this far off the wall they stand against [m]

# label: (length range [m], depth range [m], reflectivity, roughness): the pieces that stand against a wall.
AGAINST_WALL = {
    "desk": ((1.2, 1.6), (0.6, 0.8), 0.8, 1.0),
    "cabinet": ((0.8, 1.2), (0.45, 0.6), 1.0, 0.5),
    "shelving": ((1.5, 2.4), (0.35, 0.45), 0.9, 2.0),
    "rack": ((1.8, 2.7), (0.6, 0.9), 1.0, 1.5),
}
CHAIR_M = 0.45
CHAIR_GAP_M = 0.15  # a chair stands this far from its desk or table [m]


@dataclass
class Items:
    """What the floor holds, in the scenario's own tables (world.boxes, world.circles, world.thick_walls)."""

    boxes: list = field(default_factory=list)
    circles: list = field(default_factory=list)
    thick_walls: list = field(default_factory=list)
    shapes: list = field(default_factory=list)  # one shapely area per placed group (spacing checks)

    def count(self) -> int:
        return len(self.boxes) + len(self.circles) + len(self.thick_walls)


def _fits(area, room: Space, layout: Layout, items: Items, gap_m: float, free_standing: bool) -> bool:
    inner = room.poly.buffer(-0.02, join_style="mitre")
    if not inner.contains(area):
        return False
    if free_standing and area.distance(room.poly.exterior) < gap_m:
        return False
    if any(area.intersects(k) for k in layout.keepouts):
        return False
    return all(area.distance(s) >= gap_m for s in items.shapes)


def _box(center, length, width, heading_rad, label, refl, rough) -> dict:
    return {"center": [_r(center[0]), _r(center[1])], "length_m": _r(length), "width_m": _r(width),
            "heading_deg": _r(math.degrees(heading_rad)), "label": label, "reflectivity": refl, "roughness": rough}


def _against_wall(rng, room: Space):
    """A piece of furniture against one of ``room``'s walls (and, for a desk, its chair)."""
    label = str(rng.choice(sorted(AGAINST_WALL)))
    (l0, l1), (d0, d1), refl, rough = AGAINST_WALL[label]
    length, depth = _r(rng.uniform(l0, l1)), _r(rng.uniform(d0, d1))
    x0, y0, x1, y1 = room.rect
    side = int(rng.integers(4))  # 0 south wall, 1 east, 2 north, 3 west
    heading = (0.0, math.pi / 2, 0.0, math.pi / 2)[side]
    off = WALL_OFFSET_M + depth / 2
    if side in (0, 2):
        cx = rng.uniform(x0 + length / 2, x1 - length / 2) if x1 - x0 > length else None
        cy = y0 + off if side == 0 else y1 - off
        inward = np.array([0.0, 1.0 if side == 0 else -1.0])
    else:
        cy = rng.uniform(y0 + length / 2, y1 - length / 2) if y1 - y0 > length else None
        cx = x1 - off if side == 1 else x0 + off
        inward = np.array([-1.0 if side == 1 else 1.0, 0.0])
    if cx is None or cy is None:
        return None, []
    c = np.array([cx, cy])
    pieces = [_box(c, length, depth, heading, label, refl, rough)]
    if label == "desk":
        chair = c + inward * (depth / 2 + CHAIR_GAP_M + CHAIR_M / 2)
        pieces.append(_box(chair, CHAIR_M, CHAIR_M, heading, "chair", 0.5, 1.0))
    return pieces, []


def _table(rng, room: Space):
    length, width = _r(rng.uniform(1.2, 1.8)), _r(rng.uniform(0.7, 0.9))
    x0, y0, x1, y1 = room.rect
    heading = float(rng.choice([0.0, math.pi / 2]))
    c = np.array([rng.uniform(x0, x1), rng.uniform(y0, y1)])
    pieces = [_box(c, length, width, heading, "table", 0.6, 0.5)]
    u = np.array([math.cos(heading), math.sin(heading)])
    n = np.array([-u[1], u[0]])
    for k in range(int(rng.integers(2, 5))):
        along = (-0.25 if k < 2 else 0.25) * length
        side = 1.0 if k % 2 == 0 else -1.0
        pieces.append(_box(c + along * u + side * (width / 2 + CHAIR_GAP_M + CHAIR_M / 2) * n, CHAIR_M, CHAIR_M, heading,
                           "chair", 0.5, 1.0))
    return pieces, []


def _area(pieces: list, circles: list):
    parts = [box_polygon(p["center"], p["length_m"], p["width_m"], math.radians(p["heading_deg"])) for p in pieces]
    parts += [Point(c["center"]).buffer(c["radius_m"]) for c in circles]
    return shapely.union_all(parts)


def _try_place(rng, draw, rooms, layout, items, gap_m, free_standing, tries=40) -> bool:
    for _ in range(tries):
        room = rooms[int(rng.integers(len(rooms)))]
        pieces, circles = draw(rng, room)
        if pieces is None:
            continue
        area = _area(pieces, circles)
        if _fits(area, room, layout, items, gap_m, free_standing):
            items.boxes += pieces
            items.circles += circles
            items.shapes.append(area)
            return True
    return False


def _pillar(rng, room: Space):
    r = _r(rng.uniform(0.15, 0.4))
    x0, y0, x1, y1 = room.rect
    return [], [{"center": [_r(rng.uniform(x0, x1)), _r(rng.uniform(y0, y1))], "radius_m": r, "label": "pillar",
                 "reflectivity": 1.0}]


def _bin(rng, room: Space):
    r = _r(rng.uniform(0.1, 0.25))
    x0, y0, x1, y1 = room.rect
    off = WALL_OFFSET_M + r
    side = int(rng.integers(4))
    c = [(rng.uniform(x0 + off, x1 - off), y0 + off), (x1 - off, rng.uniform(y0 + off, y1 - off)),
         (rng.uniform(x0 + off, x1 - off), y1 - off), (x0 + off, rng.uniform(y0 + off, y1 - off))][side]
    return [], [{"center": [_r(c[0]), _r(c[1])], "radius_m": r, "label": "bin",
                 "reflectivity": _r(rng.uniform(0.5, 0.8))}]


def _place_round(rng, layout: Layout, items: Items, lv: LevelDraw) -> None:
    rooms = layout.of_kind("hall", "room")
    corridors = layout.of_kind("corridor")
    if rng.uniform() < 0.5 and rooms:
        _try_place(rng, _pillar, rooms, layout, items, lv.gap_m, free_standing=True)
        return
    # A bin against a wall, in a room or a corridor; a corridor keeps the gap beside it free.
    for _ in range(40):
        pool = rooms + corridors
        space = pool[int(rng.integers(len(pool)))]
        _, circles = _bin(rng, space)
        c = circles[0]
        area = Point(c["center"]).buffer(c["radius_m"])
        narrow = min(space.size_m)
        if space.kind == "corridor" and narrow - 2 * c["radius_m"] - WALL_OFFSET_M < max(lv.gap_m, 0.9):
            continue
        if space.kind == "corridor" and any(area.distance(o.poly) < 1.0 for o in corridors if o is not space):
            continue  # not at the junction
        if _fits(area, space, layout, items, lv.gap_m, free_standing=False):
            items.circles += circles
            items.shapes.append(area)
            return


def _place_free_wall(rng, layout: Layout, items: Items, lv: LevelDraw) -> None:
    rooms = sorted(layout.of_kind("hall", "room"), key=lambda s: -s.poly.area)[:1]
    if not rooms:
        return
    room = rooms[0]
    w, h = room.size_m
    along_x = w >= h
    span = (w if along_x else h) - 2 * lv.gap_m
    if span < 2.0:
        return
    for _ in range(40):
        length, thick = _r(rng.uniform(2.0, min(4.0, span))), _r(rng.uniform(0.1, 0.2))
        x0, y0, x1, y1 = room.rect
        c = np.array([rng.uniform(x0, x1), rng.uniform(y0, y1)])
        d = np.array([length / 2, 0.0]) if along_x else np.array([0.0, length / 2])
        a, b = c - d, c + d
        area = box_polygon(c, length, thick, 0.0 if along_x else math.pi / 2)
        if _fits(area, room, layout, items, lv.gap_m, free_standing=True):
            items.thick_walls.append({"a": [_r(a[0]), _r(a[1])], "b": [_r(b[0]), _r(b[1])], "thickness_m": thick,
                                      "label": "free-standing wall"})
            items.shapes.append(area)
            return


def furnish(rng: np.random.Generator, layout: Layout, lv: LevelDraw) -> Items:
    items = Items()
    for _ in range(int(rng.integers(lv.free_walls[0], lv.free_walls[1] + 1))):
        _place_free_wall(rng, layout, items, lv)
    rooms = layout.of_kind("hall", "room")
    for room in rooms:
        for _ in range(int(rng.integers(lv.furniture_per_room[0], lv.furniture_per_room[1] + 1))):
            draw = _table if rng.uniform() < 0.3 else _against_wall
            _try_place(rng, draw, [room], layout, items, lv.gap_m, free_standing=draw is _table)
    for _ in range(int(rng.integers(lv.round_objects[0], lv.round_objects[1] + 1))):
        _place_round(rng, layout, items, lv)
    return items
