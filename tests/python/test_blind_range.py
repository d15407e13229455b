"""The sonar's blind range as a scenario value ([sonar] blind_range_m, afnav.sonar.blind_range_grid):
the energyscape's first range moves, its step and last range stay, and the controller's masks are
made over the same grid. Truth: the default grid's own numbers, the geometry of a point reflector,
and a run with mismatched grids, which must be refused rather than read the wrong cells."""

import math

import numpy as np
import pytest

from afnav import _core
from afnav import scenario as S
from afnav.sonar import ErtisSimulator, blind_range_grid


def test_the_published_blind_range_gives_the_standard_grid_exactly():
    assert blind_range_grid(0.5) == _core.PolarGrid()


@pytest.mark.parametrize("blind_m", [0.0039, 0.05, 0.25, 0.3, 0.75, 2.0, 4.995])
def test_another_blind_range_keeps_the_step_and_the_bins_beyond_it(blind_m):
    std, g = _core.PolarGrid(), blind_range_grid(blind_m)
    assert abs(g.r_min_m - blind_m) <= std.range_step_m / 2 + 1e-12
    assert g.r_max_m == std.r_max_m and g.n_azimuths == std.n_azimuths
    assert g.az_min_rad == std.az_min_rad and g.az_max_rad == std.az_max_rad
    assert math.isclose(g.range_step_m, std.range_step_m, rel_tol=1e-12)
    # The last bins are the standard grid's bins, range for range.
    n = min(g.n_ranges, std.n_ranges)
    np.testing.assert_allclose(np.asarray(g.ranges_m)[-n:], np.asarray(std.ranges_m)[-n:], atol=1e-12)


@pytest.mark.parametrize("bad", [0.0, 0.001, -0.1, 5.0, 7.0, float("nan"), float("inf"), True, "0.3"])
def test_a_bad_blind_range_is_named(bad):
    with pytest.raises(ValueError, match="blind_range_m = "):
        blind_range_grid(bad)


@pytest.mark.parametrize("bad", [-0.2, 0.0, 6.0, "near"])
def test_a_bad_blind_range_in_a_scenario_is_named_where_it_came_from(bad):
    data = S.load_scenario("doors_corridor").data
    data = {**data, "sonar": {"blind_range_m": bad}}
    with pytest.raises(S.ScenarioError, match=r"sonar\.blind_range_m = "):
        S.load_scenario(data)


def test_a_reflector_inside_the_published_blind_range_is_seen_with_a_shorter_one():
    # A point 0.3 m out at 20 deg: nothing in the standard grid (it starts at 0.5 m); with the
    # first range at 0.25 m the peak is at the reflector's range and azimuth.
    r_m, az = 0.3, math.radians(20.0)
    pos = [[r_m * math.cos(az), r_m * math.sin(az), 0.0]]
    g = blind_range_grid(0.25)
    near = ErtisSimulator(grid=g, noise_std=0.0)
    std = ErtisSimulator(noise_std=0.0)
    for mode in ("full", "fast"):
        e = near.energyscape(positions_m=pos, mode=mode)
        i, k = np.unravel_index(int(np.argmax(e)), e.shape)
        assert abs(np.asarray(g.ranges_m)[i] - r_m) <= 2 * g.range_step_m, mode
        assert abs(np.asarray(g.azimuths_rad)[k] - az) <= math.radians(2.0), mode
        # 1 / r^2 spreading: far above the same reflector's peak at 1 m (1.0 on this energy scale).
        assert e.max() > 0.8 / r_m**2, mode
        assert std.energyscape(positions_m=pos, mode=mode).max() < 1e-3 * e.max(), mode


def test_the_runs_controller_works_on_the_sonars_grid():
    sc = S.load_scenario("doors_corridor", ["sonar.blind_range_m=0.3"])
    sim, ctl = S._reactive_parts(sc, sc.sensors("2"))
    assert sim.grid == blind_range_grid(0.3) and ctl.grid == sim.grid
    r = S.run_scenario(sc, seed=2, fast=True, layout="2", timeout_s=2.0)
    assert len(r.raw["t_s"]) == 20 and np.all(np.isfinite(r.raw["v_cmd_m_s"]))


def test_a_controller_over_another_grid_than_the_sonars_is_refused():
    sc = S.load_scenario("doors_corridor", ["sonar.blind_range_m=0.3"])
    sensors = sc.sensors("2")
    sim, _ = S._reactive_parts(sc, sensors)
    ctl = _core.control.LayeredController(layout=list(sensors), grid=_core.PolarGrid())  # 0.5 m
    with pytest.raises(ValueError, match=r"controller's grid \(r_min_m=0\.5.*is not the sonar's \(r_min_m=0\.30"):
        S._world.run_closed_loop(sc.world_spec(), sc.robot_params(), sc.start_zone(), sc.waypoints_m,
                                 sc.guidance_params(), sensors, sc.loop_params(), 1, reactive=True,
                                 sonar_mode="fast", mic_csv=S._mic_csv(), sonar=sim, controller=ctl)
