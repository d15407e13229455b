"""The free space of a generated floor: corridors meeting at an L-, T- or X-junction, a hall and
rooms beside them behind walls WALL_THICKNESS_M thick, each room joined to its corridor by one
doorway, and recessed (closed) doors in the corridor walls. Every space is an axis-aligned
rectangle; the floor's walls are the boundary of their union.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import shapely
from shapely.geometry import box

from .levels import WALL_THICKNESS_M, LevelDraw

RECESS_DEPTH_M = 0.25  # a closed door set back into the corridor wall [m]
DOOR_CLEAR_M = 1.0     # kept free of furniture in front of a doorway, on both sides [m]


def _r(v: float) -> float:
    """Coordinates in millimetres: files stay readable and shared edges stay exactly equal."""
    return round(float(v), 3)


@dataclass
class Space:
    name: str
    kind: str  # "corridor", "hall", "room", "doorway", "recess"
    rect: tuple[float, float, float, float]  # x0, y0, x1, y1 [m]
    corridor: str = ""  # doorway / recess: the corridor it opens from

    @property
    def poly(self):
        return box(*self.rect)

    @property
    def size_m(self) -> tuple[float, float]:
        return self.rect[2] - self.rect[0], self.rect[3] - self.rect[1]


@dataclass
class Layout:
    junction: str
    spaces: list = field(default_factory=list)
    keepouts: list = field(default_factory=list)  # shapely areas kept free of furniture (before doorways)

    def of_kind(self, *kinds) -> list:
        return [s for s in self.spaces if s.kind in kinds]

    def free(self):
        return shapely.union_all([s.poly for s in self.spaces])

    @property
    def doors(self) -> int:
        return len(self.of_kind("doorway", "recess"))


def _clear_of(layout: Layout, cand, skip=()) -> bool:
    """``cand`` keeps a wall's thickness from every space but those named in ``skip``."""
    grown = cand.buffer(WALL_THICKNESS_M * 0.99, join_style="mitre")
    return not any(grown.intersects(s.poly) for s in layout.spaces if s.name not in skip)


def _corridors(rng, lv: LevelDraw) -> Layout:
    junction = str(rng.choice(["L", "T", "X"]))
    w1, w2 = (_r(rng.uniform(*lv.corridor_width_m)) for _ in range(2))
    length = _r(rng.uniform(10.0, 15.0))
    a = (0.0, _r(-w1 / 2), length, _r(w1 / 2))
    if junction == "L":
        b = (_r(length - w2), a[1], length, _r(a[3] + rng.uniform(5.0, 7.0)))
    else:
        xb = rng.uniform(0.35, 0.65) * length
        y0 = a[1] if junction == "T" else _r(-rng.uniform(4.0, 6.0))
        b = (_r(xb - w2 / 2), y0, _r(xb + w2 / 2), _r(a[3] + rng.uniform(4.0, 6.0)))
    return Layout(junction, [Space("corridor A", "corridor", a), Space("corridor B", "corridor", b)])


def _room_beside(rng, corr: Space, side: str, along_m: float, depth_m: float):
    """A room rectangle beside corridor ``corr`` on ``side`` (n, s, e, w), one wall thick away."""
    x0, y0, x1, y1 = corr.rect
    t = WALL_THICKNESS_M
    if side in ("n", "s"):
        lo = rng.uniform(x0 - 0.5 * along_m, x1 - 0.5 * along_m)
        ys = (_r(y1 + t), _r(y1 + t + depth_m)) if side == "n" else (_r(y0 - t - depth_m), _r(y0 - t))
        return (_r(lo), ys[0], _r(lo + along_m), ys[1])
    lo = rng.uniform(y0 - 0.5 * along_m, y1 - 0.5 * along_m)
    xs = (_r(x1 + t), _r(x1 + t + depth_m)) if side == "e" else (_r(x0 - t - depth_m), _r(x0 - t))
    return (xs[0], _r(lo), xs[1], _r(lo + along_m))


def _long_sides(corr: Space) -> tuple[str, str]:
    w, h = corr.size_m
    return ("n", "s") if w >= h else ("e", "w")


def _doorway(rng, corr: Space, room: Space, side: str, width_m: float):
    """The doorway through the wall between ``corr`` and ``room`` (None if they share too little)."""
    if side in ("n", "s"):
        lo, hi = max(corr.rect[0], room.rect[0]) + 0.3, min(corr.rect[2], room.rect[2]) - 0.3
    else:
        lo, hi = max(corr.rect[1], room.rect[1]) + 0.3, min(corr.rect[3], room.rect[3]) - 0.3
    if hi - lo < width_m:
        return None
    s = _r(rng.uniform(lo, hi - width_m))
    e = _r(s + width_m)
    if side == "n":
        return (s, corr.rect[3], e, room.rect[1])
    if side == "s":
        return (s, room.rect[3], e, corr.rect[1])
    if side == "e":
        return (corr.rect[2], s, room.rect[0], e)
    return (room.rect[2], s, corr.rect[0], e)


def _door_keepout(rect, side: str):
    x0, y0, x1, y1 = rect
    c = DOOR_CLEAR_M
    if side in ("n", "s"):
        return box(x0 - 0.2, y0 - c, x1 + 0.2, y1 + c)
    return box(x0 - c, y0 - 0.2, x1 + c, y1 + 0.2)


def _add_room(rng, layout: Layout, lv: LevelDraw, name: str, kind: str, along, depth) -> bool:
    corridors = layout.of_kind("corridor")
    for _ in range(40):
        corr = corridors[int(rng.integers(len(corridors)))]
        side = str(rng.choice(_long_sides(corr)))
        rect = _room_beside(rng, corr, side, _r(rng.uniform(*along)), _r(rng.uniform(*depth)))
        room = Space(name, kind, rect)
        if not _clear_of(layout, room.poly):
            continue
        door = _doorway(rng, corr, room, side, _r(rng.uniform(*lv.door_width_m)))
        if door is None:
            continue
        layout.spaces += [room, Space(f"door ({name})", "doorway", door, corr.name)]
        layout.keepouts.append(_door_keepout(door, side))
        return True
    return False


def _add_recess(rng, layout: Layout) -> None:
    for _ in range(30):
        corr = layout.of_kind("corridor")[int(rng.integers(2))]
        side = str(rng.choice(_long_sides(corr)))
        width = _r(rng.uniform(0.8, 1.0))
        x0, y0, x1, y1 = corr.rect
        if side in ("n", "s"):
            s = _r(rng.uniform(x0 + 0.3, x1 - 0.3 - width))
            rect = (s, y1, _r(s + width), _r(y1 + RECESS_DEPTH_M)) if side == "n" else \
                (s, _r(y0 - RECESS_DEPTH_M), _r(s + width), y0)
        else:
            s = _r(rng.uniform(y0 + 0.3, y1 - 0.3 - width))
            rect = (x1, s, _r(x1 + RECESS_DEPTH_M), _r(s + width)) if side == "e" else \
                (_r(x0 - RECESS_DEPTH_M), s, x0, _r(s + width))
        rec = Space(f"door ({corr.name}, closed)", "recess", rect, corr.name)
        if _clear_of(layout, rec.poly, skip=(corr.name,)):
            layout.spaces.append(rec)
            return


def draw_spaces(rng: np.random.Generator, lv: LevelDraw) -> Layout:
    """Corridors, an optional hall, rooms with their doorways, and recessed doors."""
    layout = _corridors(rng, lv)
    if rng.uniform() < lv.hall_chance:
        _add_room(rng, layout, lv, "hall", "hall", (6.0, 8.0), (5.0, 6.5))
    for k in range(int(rng.integers(lv.rooms[0], lv.rooms[1] + 1))):
        _add_room(rng, layout, lv, f"room {k + 1}", "room", (3.0, 5.0), (3.0, 4.5))
    for _ in range(int(rng.integers(lv.recesses[0], lv.recesses[1] + 1))):
        _add_recess(rng, layout)
    return layout
