"""The static map on a grid: occupancy, clearance (distance to the nearest obstacle) and routes
for the robot's disc between two points (a minimum-cost search, scikit-image's MCP).

Cells are ``cell_m`` squares over the map's extent plus one blocked cell all round, so a route
never leaves the map. A cell is occupied when its centre lies within 0.75 cell of a wall segment
(a zero-thickness wall becomes a solid line of cells), inside a circle grown by half a cell, or
inside a solid. Clearance is the Euclidean distance transform (SciPy) from the occupied cells'
centres, less half a cell: within half a cell of the exact distance.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from scipy import ndimage
from skimage.graph import MCP_Geometric

from .geometry import StaticMap

# A route keeps to the middle of a passage: a cell costs 1 + CENTRE_WEIGHT * (1 - clearance /
# CENTRE_REF_M) where its clearance is below CENTRE_REF_M, so between two walls 2 x CENTRE_REF_M
# apart or less the cheapest route runs down the middle (what a careful robot drives, and where
# the narrowest passage of a route is measured).
CENTRE_WEIGHT = 3.0
CENTRE_REF_M = 1.0
# Reach of the passage width measured at a route's cell (Grid.passage_clearance_m) [m].
PASSAGE_REACH_M = 0.4


@dataclass
class Grid:
    """``occupied`` and ``clearance_m`` are [row = y, column = x] arrays; cell (i, j) has its centre
    at (x0_m + (j + 0.5) cell_m, y0_m + (i + 0.5) cell_m)."""

    x0_m: float
    y0_m: float
    cell_m: float
    occupied: np.ndarray
    clearance_m: np.ndarray

    @classmethod
    def of(cls, static: StaticMap, cell_m: float = 0.05, line_reach_cells: float = 0.75,
           margin_cells: int = 1) -> "Grid":
        """``static`` on a grid of ``cell_m`` cells reaching ``margin_cells`` beyond its extent (the
        outermost ring of cells blocked); a wall occupies the cells whose centres lie within
        ``line_reach_cells`` cells of it."""
        if not cell_m > 0:
            raise ValueError(f"Grid: cell_m = {cell_m!r}: must be > 0")
        x_min, y_min, x_max, y_max = static.bounds_m()
        x0, y0 = x_min - margin_cells * cell_m, y_min - margin_cells * cell_m
        x_max, y_max = x_max + (margin_cells - 1) * cell_m, y_max + (margin_cells - 1) * cell_m
        nx = int(np.ceil((x_max - x0) / cell_m)) + 1
        ny = int(np.ceil((y_max - y0) / cell_m)) + 1
        occ = np.zeros((ny, nx), bool)
        occ[[0, -1], :] = True
        occ[:, [0, -1]] = True
        reach = line_reach_cells * cell_m
        for ax, ay, bx, by in static.segments_m:
            j0, j1 = (int(np.floor((min(ax, bx) - reach - x0) / cell_m)), int(np.ceil((max(ax, bx) + reach - x0) / cell_m)))
            i0, i1 = (int(np.floor((min(ay, by) - reach - y0) / cell_m)), int(np.ceil((max(ay, by) + reach - y0) / cell_m)))
            j0, i0, j1, i1 = max(j0, 0), max(i0, 0), min(j1, nx - 1), min(i1, ny - 1)
            xs = x0 + (np.arange(j0, j1 + 1) + 0.5) * cell_m
            ys = y0 + (np.arange(i0, i1 + 1) + 0.5) * cell_m
            px, py = np.meshgrid(xs, ys)
            ex, ey = bx - ax, by - ay
            t = np.clip(((px - ax) * ex + (py - ay) * ey) / max(ex * ex + ey * ey, 1e-300), 0.0, 1.0)
            d = np.hypot(px - (ax + t * ex), py - (ay + t * ey))
            occ[i0:i1 + 1, j0:j1 + 1] |= d <= reach
        xs = x0 + (np.arange(nx) + 0.5) * cell_m
        ys = y0 + (np.arange(ny) + 0.5) * cell_m
        for cx, cy, r in static.circles_m:
            sl_i = slice(max(int((cy - r - y0) / cell_m) - 1, 0), min(int((cy + r - y0) / cell_m) + 2, ny))
            sl_j = slice(max(int((cx - r - x0) / cell_m) - 1, 0), min(int((cx + r - x0) / cell_m) + 2, nx))
            px, py = np.meshgrid(xs[sl_j], ys[sl_i])
            occ[sl_i, sl_j] |= np.hypot(px - cx, py - cy) <= r + 0.5 * cell_m
        if static.solids:
            px, py = np.meshgrid(xs, ys)
            for s in static.solids:
                occ |= shapely.contains_xy(s, px, py)
        clearance = ndimage.distance_transform_edt(~occ) * cell_m - 0.5 * cell_m
        clearance[occ] = 0.0
        return cls(x0, y0, cell_m, occ, np.maximum(clearance, 0.0))

    def passage_clearance_m(self, reach_m: float = PASSAGE_REACH_M) -> np.ndarray:
        """Per cell, the largest clearance within ``reach_m`` of it [m]: half the free width of
        the passage a route through the cell could have used (a route that cuts a doorway's
        corner still passes a doorway as wide as the doorway)."""
        r = int(round(reach_m / self.cell_m))
        yy, xx = np.mgrid[-r:r + 1, -r:r + 1]
        return ndimage.maximum_filter(self.clearance_m, footprint=xx * xx + yy * yy <= r * r, mode="nearest")

    @property
    def shape(self) -> tuple[int, int]:
        return self.occupied.shape

    def cell_of(self, x_m: float, y_m: float) -> tuple[int, int]:
        """(row, column) of the cell holding a point; raises ValueError outside the grid."""
        j, i = int(np.floor((x_m - self.x0_m) / self.cell_m)), int(np.floor((y_m - self.y0_m) / self.cell_m))
        if not (0 <= i < self.shape[0] and 0 <= j < self.shape[1]):
            raise ValueError(f"({x_m:g}, {y_m:g}) lies outside the map")
        return i, j

    def centres_m(self, cells) -> np.ndarray:
        c = np.asarray(cells, float).reshape(-1, 2)
        return np.column_stack([self.x0_m + (c[:, 1] + 0.5) * self.cell_m, self.y0_m + (c[:, 0] + 0.5) * self.cell_m])

    def costs(self, min_clearance_m: float) -> np.ndarray:
        """Per-cell cost of the route search: infinite where the clearance is below
        ``min_clearance_m`` (the robot's disc does not fit), else the centring cost above."""
        c = 1.0 + CENTRE_WEIGHT * np.clip(1.0 - self.clearance_m / CENTRE_REF_M, 0.0, 1.0)
        c[self.clearance_m < min_clearance_m] = np.inf
        return c


class Router:
    """Routes for a disc that keeps ``min_clearance_m`` from every obstacle, on one grid."""

    def __init__(self, grid: Grid, min_clearance_m: float):
        self.grid = grid
        self.min_clearance_m = float(min_clearance_m)
        self._costs = grid.costs(self.min_clearance_m)

    def route(self, a_m, b_m) -> np.ndarray | None:
        """The route from ``a_m`` to ``b_m`` as (n, 2) cell centres [m] (ends replaced by the two
        points), or None when no route exists."""
        ia, ib = self.grid.cell_of(*a_m), self.grid.cell_of(*b_m)
        if not (np.isfinite(self._costs[ia]) and np.isfinite(self._costs[ib])):
            return None
        mcp = MCP_Geometric(self._costs, fully_connected=True)
        cum, _ = mcp.find_costs([ia], [ib])
        if not np.isfinite(cum[ib]):
            return None
        pts = self.grid.centres_m(mcp.traceback(ib))
        pts[0], pts[-1] = a_m, b_m
        return pts
