"""Demand-driven rendering from Python: the controller's cells, CellDemand, energyscape(demand=...),
LoopParams.render_only_read_cells."""

import numpy as np
import pytest

import afnav
from afnav import _core
from afnav.sonar import CellDemand, ErtisSimulator, corridor_scene


@pytest.fixture(scope="module")
def sim():
    return ErtisSimulator(noise_std=0.01)


def test_cells_read_are_sorted_unique_and_a_small_part(sim):
    ctrl = _core.control.LayeredController(layout=list(afnav.layouts.load("2")), grid=sim.grid)
    for j in range(3):
        cells = ctrl.cells_read(j)
        assert cells.dtype == np.uint32
        assert np.all(np.diff(cells.astype(np.int64)) > 0)
        assert 0 < len(cells) < 0.2 * sim.grid.n_ranges * sim.grid.n_azimuths
    with pytest.raises(ValueError, match="sensor = 3"):
        ctrl.cells_read(3)


def test_demand_render_equals_the_full_render_there_and_is_zero_elsewhere(sim):
    ctrl = _core.control.LayeredController(layout=list(afnav.layouts.load("2")), grid=sim.grid)
    demand = CellDemand(sim.grid, ctrl.cells_read(0))
    mask = demand.mask()
    assert mask.sum() == demand.cell_count == len(ctrl.cells_read(0))
    np.testing.assert_array_equal(demand.cells(), ctrl.cells_read(0))
    for mode in ("full", "fast"):
        full = sim.energyscape(scene=corridor_scene(), sensor_pose=(-0.5, -0.2, 0.1), noise_seed=4, mode=mode)
        part = sim.energyscape(scene=corridor_scene(), sensor_pose=(-0.5, -0.2, 0.1), noise_seed=4, mode=mode,
                               demand=demand)
        assert np.abs(part[mask] - full[mask]).max() <= 1e-6 * full.max()
        assert not part[~mask].any()


def test_demand_errors_name_the_bad_value(sim):
    n = sim.grid.n_ranges * sim.grid.n_azimuths
    with pytest.raises(ValueError, match=f"cells\\[1\\] = {n}"):
        CellDemand(sim.grid, [0, n])
    with pytest.raises(ValueError, match="cells\\[0\\] = -1"):
        CellDemand(sim.grid, [-1])
    small = afnav.PolarGrid(n_ranges=100)
    with pytest.raises(ValueError, match="100 x 181"):
        sim.energyscape(positions_m=[[1.0, 0.0, 0.0]], demand=CellDemand(small, [5]))


def test_loop_renders_only_read_cells_by_default():
    p = afnav.world.LoopParams()
    assert p.render_only_read_cells is True
    p.render_only_read_cells = False
    assert p.render_only_read_cells is False
