"""ROS map_server maps: a YAML file (image, resolution, origin, negate, occupied_thresh,
free_thresh, mode) beside a PGM or PNG occupancy image, read and written (PyYAML, Pillow).

A pixel's occupancy probability is (255 - v) / 255, or v / 255 with ``negate: 1`` (mode
``trinary`` and ``scale``; mode ``raw`` reads v / 100): above ``occupied_thresh`` it is occupied,
below ``free_thresh`` free, otherwise unknown. Image row 0 is the map's top (largest y); the
lower-left pixel's corner is at ``origin`` (x [m], y [m], yaw [rad]), as map_server defines it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml
from PIL import Image
from scipy import ndimage

from .geometry import StaticMap
from .grid import Grid


class MapError(ValueError):
    """A map that cannot be read: the message names the file, the field and the value."""


@dataclass
class OccupancyMap:
    occupied: np.ndarray     # bool [row, column], row 0 = top of the map
    free: np.ndarray         # bool [row, column]; neither occupied nor free = unknown
    resolution_m: float      # cell size [m]
    origin: tuple            # (x_m, y_m, yaw_rad) of the lower-left pixel's corner
    source: str = "<map>"

    def cell_to_world(self, rows, cols) -> np.ndarray:
        """World (x, y) [m] of fractional pixel coordinates (row, column; pixel centres at .0)."""
        h = self.occupied.shape[0]
        lx = (np.asarray(cols, float) + 0.5) * self.resolution_m
        ly = (h - np.asarray(rows, float) - 0.5) * self.resolution_m
        x0, y0, yaw = self.origin
        c, s = math.cos(yaw), math.sin(yaw)
        return np.column_stack([x0 + c * lx - s * ly, y0 + s * lx + c * ly])


def _field(doc: dict, key: str, source: str, kind, default=None):
    if key not in doc:
        if default is not None:
            return default
        raise MapError(f"{source}: {key}: missing")
    v = doc[key]
    ok = isinstance(v, kind) and not isinstance(v, bool) if kind is not bool else isinstance(v, (bool, int))
    if not ok:
        raise MapError(f"{source}: {key} = {v!r}: must be {getattr(kind, '__name__', kind)}")
    return v


def read_map(path) -> OccupancyMap:
    """Read a map_server YAML and its image; raises MapError for a missing or bad field, a missing
    image, or a map with no occupied or no free cell."""
    path = Path(path)
    source = str(path)
    try:
        doc = yaml.safe_load(path.read_text())
    except FileNotFoundError:
        raise MapError(f"{source}: no such map file") from None
    except yaml.YAMLError as e:
        raise MapError(f"{source}: not valid YAML: {e}") from None
    if not isinstance(doc, dict):
        raise MapError(f"{source}: must be a YAML mapping, got {doc!r}")
    image = _field(doc, "image", source, str)
    res = _field(doc, "resolution", source, (int, float))
    if not (math.isfinite(res) and res > 0):
        raise MapError(f"{source}: resolution = {res!r}: must be > 0")
    origin = _field(doc, "origin", source, list)
    if len(origin) != 3 or not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
                                   for v in origin):
        raise MapError(f"{source}: origin = {origin!r}: must be [x, y, yaw] of three finite numbers")
    negate = _field(doc, "negate", source, int, 0)
    occ_t = float(_field(doc, "occupied_thresh", source, (int, float), 0.65))
    free_t = float(_field(doc, "free_thresh", source, (int, float), 0.196))
    if not 0 <= free_t <= occ_t <= 1:
        raise MapError(f"{source}: free_thresh = {free_t!r}, occupied_thresh = {occ_t!r}: "
                       "must be 0 <= free_thresh <= occupied_thresh <= 1")
    mode = _field(doc, "mode", source, str, "trinary")
    if mode not in ("trinary", "scale", "raw"):
        raise MapError(f"{source}: mode = {mode!r}: must be one of 'trinary', 'scale', 'raw'")
    image_path = (path.parent / image) if not Path(image).is_absolute() else Path(image)
    try:
        with Image.open(image_path) as im:
            pix = np.asarray(im.convert("L"), dtype=float)
    except FileNotFoundError:
        raise MapError(f"{source}: image = {image!r}: no such file ({image_path})") from None
    except OSError as e:
        raise MapError(f"{source}: image = {image!r}: not a readable image ({e})") from None
    if mode == "raw":
        p = pix / 100.0
    else:
        p = pix / 255.0 if negate else (255.0 - pix) / 255.0
    occupied, free = p > occ_t, p < free_t
    if not occupied.any():
        raise MapError(f"{source}: image = {image!r}: the map is empty (no occupied cell at occupied_thresh = {occ_t:g})")
    if not free.any():
        raise MapError(f"{source}: image = {image!r}: the map has no free cell (all occupied or unknown at "
                       f"free_thresh = {free_t:g})")
    return OccupancyMap(occupied, free, float(res), (float(origin[0]), float(origin[1]), float(origin[2])), source)


def write_map(m: OccupancyMap, path) -> tuple[Path, Path]:
    """Write ``m`` as ``path`` (YAML) and a PGM beside it (occupied 0, free 254, unknown 205, as
    map_server's map_saver does); returns both paths."""
    path = Path(path)
    pgm = path.with_suffix(".pgm")
    pix = np.full(m.occupied.shape, 205, np.uint8)
    pix[m.free] = 254
    pix[m.occupied] = 0
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(pix, mode="L").save(pgm)
    doc = {"image": pgm.name, "resolution": m.resolution_m, "origin": list(m.origin), "negate": 0,
           "occupied_thresh": 0.65, "free_thresh": 0.196, "mode": "trinary"}
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path, pgm


def from_scenario(sc, resolution_m: float = 0.05) -> OccupancyMap:
    """A scenario's static map rasterised: a cell is occupied when its centre lies within half a
    cell of a wall, inside a circle grown by half a cell, or inside a solid. Free space that
    reaches the map's edge (outside the building) is unknown, as a map built by a robot inside
    has it; the rest is free. Agents are not drawn."""
    grid = Grid.of(StaticMap.from_scenario(sc), resolution_m, line_reach_cells=0.5, margin_cells=4)
    occ = grid.occupied.copy()
    occ[[0, -1], :] = occ[:, [0, -1]] = False  # Grid's blocked frame is not part of the map
    labels, _ = ndimage.label(~occ)
    outside = np.unique(np.concatenate([labels[[0, -1], :].ravel(), labels[:, [0, -1]].ravel()]))
    free = ~occ & ~np.isin(labels, outside[outside > 0])
    # Image row 0 = top of the map.
    return OccupancyMap(occ[::-1].copy(), free[::-1].copy(), resolution_m, (grid.x0_m, grid.y0_m, 0.0), sc.source)
