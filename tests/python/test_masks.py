"""afnav.ternary_mask from Python: cells against independent geometry, lateral lines on flow lines."""

import numpy as np
import pytest

import afnav


def cell_points(m, grid):
    r = grid.ranges_m[:, None]
    th = grid.azimuths_rad[None, :]
    x = m.position_m[0] + r * np.cos(m.delta_rad + th)
    y = m.position_m[1] + r * np.sin(m.delta_rad + th)
    return x, y


def test_disc_and_sector_masks_match_geometry(table1_sensors):
    grid = afnav.PolarGrid(n_ranges=226, n_azimuths=91)
    region = afnav.Region(include=[afnav.Disc(radius_m=1.0)], exclude=[afnav.Sector(angle_min_rad=-0.3, angle_max_rad=0.3, r_max_m=2.0)])
    for _, _, m in table1_sensors:
        mask = afnav.ternary_mask(region, m, grid)
        assert mask.dtype == np.int8 and mask.shape == (226, 91)
        x, y = cell_points(m, grid)
        inside = (np.hypot(x, y) <= 1.0) & ~(np.abs(np.arctan2(y, x)) <= 0.3)
        boundary = np.abs(np.hypot(x, y) - 1.0) < 1e-9
        want = np.where(inside, np.where(y >= 0, 1, -1), 0)
        assert np.array_equal(mask[~boundary], want[~boundary])


def test_primitive_accepted_in_place_of_region():
    m = afnav.SensorMount(alpha=0.0, beta=0.0, l=0.18)
    a = afnav.ternary_mask(afnav.Trapezoid(x_near_m=0.2, x_far_m=1.5, half_width_near_m=0.25, half_width_far_m=0.5), m)
    b = afnav.ternary_mask(afnav.Region(include=[afnav.Trapezoid(x_near_m=0.2, x_far_m=1.5, half_width_near_m=0.25,
                                                                  half_width_far_m=0.5)]), m)
    assert np.array_equal(a, b)
    assert set(np.unique(a)) == {-1, 0, 1}


def test_lateral_line_mask_is_the_flowline(table1_sensors):
    grid = afnav.PolarGrid()
    for _, _, m in table1_sensors:
        mask = afnav.ternary_mask(afnav.LateralLine(d_m=-0.9), m, grid)
        r = afnav.flow.lateral_flowline(m, d_m=-0.9, grid=grid)
        cols = np.flatnonzero(~np.isnan(r))
        rows = np.rint((r[cols] - grid.r_min_m) / grid.range_step_m).astype(int)
        want = np.zeros_like(mask)
        want[rows, cols] = -1
        assert np.array_equal(mask, want)


def test_bad_regions():
    with pytest.raises(ValueError, match="radius_m = -1"):
        afnav.Disc(radius_m=-1.0)
    with pytest.raises(ValueError, match="include is empty"):
        afnav.Region(include=[])
    with pytest.raises(ValueError, match="x_far_m = 0.1"):
        afnav.Trapezoid(x_near_m=0.5, x_far_m=0.1, half_width_near_m=0.2, half_width_far_m=0.2)
