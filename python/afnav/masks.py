"""Control regions turned into ternary masks in a sensor's energyscape grid."""

from __future__ import annotations

import numpy as np

from . import _core


def ternary_mask(region, mount, grid=None) -> np.ndarray:
    """Ternary mask of ``region`` (robot frame, metres) in the grid of the sensor at ``mount``.

    Returns an int8 array of shape ``(grid.n_ranges, grid.n_azimuths)``: +1 where a cell's point lies
    in the region left of the robot's x axis (y >= 0), -1 right (y < 0), 0 outside. A primitive
    (``Disc``, ``Rectangle``, ...) is accepted in place of a ``Region``. ``grid`` defaults to the
    standard eRTIS grid (181 azimuths, 1181 ranges, 0.5..5 m).
    """
    if not isinstance(region, _core.Region):
        region = _core.Region(include=[region])
    return _core._ternary_mask(region=region, mount=mount, grid=grid if grid is not None else _core.PolarGrid())
