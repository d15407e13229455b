"""afnav.control.LayeredController: the same behaviour as the C++ core, through numpy, on
hand-built energyscapes (point reflectors in the robot frame), for Table I layouts."""

import functools
import math

import numpy as np
import pytest

import afnav
from afnav import control

V_IN, OMEGA_IN = 0.25, 0.05


@functools.lru_cache(maxsize=None)
def controller(layout: str) -> control.LayeredController:
    return control.LayeredController(layout=layout)


def scene(ctrl, reflectors, noise_floor=1e-3):
    return [control.point_scene(m, reflectors, grid=ctrl.grid, noise_floor=noise_floor, seed=j)
            for j, m in enumerate(ctrl.layout)]


def tick(layout, reflectors, noise_floor=1e-3):
    c = controller(layout)
    c.reset()
    return c.step(energyscapes=scene(c, reflectors, noise_floor), v_in_m_s=V_IN, omega_in_rad_s=OMEGA_IN)


def test_params_from_a_partial_file_and_errors_name_the_field(tmp_path):
    path = tmp_path / "p.toml"
    path.write_text("[ca]\nreverse_after_ticks = 2\n[aff]\nmax_wall_jump_m = 0.3\n")
    p = control.load_params(path)
    assert p.ca.reverse_after_ticks == 2 and p.aff.max_wall_jump_m == 0.3
    assert p.oa.threshold == control.ControllerParams().oa.threshold
    path.write_text("[ca]\nreverse_after = 2\n")
    with pytest.raises(ValueError, match="ca.reverse_after: unknown"):
        control.load_params(path)
    path.write_text("[oa]\nthreshold = -1.0\n")
    with pytest.raises(ValueError, match="threshold = -1"):
        control.load_params(path)
    path.write_text("[ca]\nreverse_after_ticks = 2.5\n")
    with pytest.raises(ValueError, match="must be an integer"):
        control.load_params(path)
    with pytest.raises(ValueError, match="omega_rad_s"):
        control.LayeredController(layout="1", params={"ca": {"omega_rad_s": 5.0}})


def test_step_checks_its_arguments():
    c = controller("2")
    shape = c.grid.shape
    with pytest.raises(ValueError, match="3 sensors"):
        c.step(energyscapes=[np.zeros(shape)], v_in_m_s=0.1, omega_in_rad_s=0.0)
    with pytest.raises(ValueError, match=r"energyscapes\[1\] has shape \(10, 10\)"):
        c.step(energyscapes=[np.zeros(shape), np.zeros((10, 10)), None], v_in_m_s=0.1, omega_in_rad_s=0.0)
    with pytest.raises(ValueError, match="out of range"):
        c.mark_stale(sensor=3)


@pytest.mark.parametrize("layout", ["1", "2", "7", "9", "10"])
def test_empty_energyscapes_pass_the_input_through(layout):
    r = tick(layout, [])
    assert r.layer == "input" and r.status == "ok"
    assert (r.v_m_s, r.omega_rad_s) == (V_IN, OMEGA_IN)


@pytest.mark.parametrize("layout", ["1", "2", "7", "9", "10"])
def test_obstacle_ahead_left_turns_right_and_slows_down(layout):
    r = tick(layout, [(1.1, 0.15, 1.0)])
    assert r.layer == "obstacle_avoidance"
    assert r.omega_rad_s < OMEGA_IN - 0.2
    assert 0.0 <= r.v_m_s < V_IN
    assert r.layers["oa"].active and r.layers["oa"].signed_sum > 0


@pytest.mark.parametrize("layout", ["1", "2", "9", "10"])
def test_collision_stops_rotates_away_and_reverses_after_four(layout):
    c = controller(layout)
    c.reset()
    scapes = scene(c, [(0.7, -0.1, 1.0)])
    out = [c.step(energyscapes=scapes, v_in_m_s=V_IN, omega_in_rad_s=OMEGA_IN) for _ in range(5)]
    assert all(r.layer == "collision_avoidance" for r in out)
    assert [r.ca_consecutive for r in out] == [1, 2, 3, 4, 5]
    assert [r.v_m_s for r in out] == [0.0, 0.0, 0.0, -0.1, -0.1]
    assert all(r.omega_rad_s == 0.5 for r in out)  # away from the right-hand obstacle


@pytest.mark.parametrize("layout", ["1", "4", "7", "10"])
def test_corridor_law_steers_to_the_middle_and_is_quiet_there(layout):
    mid = tick(layout, control.wall_reflectors(1.2) + control.wall_reflectors(-1.2))
    assert mid.layer == "flow_corridor"
    assert mid.d_l_m == pytest.approx(1.2, abs=0.03) and mid.d_r_m == pytest.approx(1.2, abs=0.03)
    assert mid.omega_rad_s == pytest.approx(OMEGA_IN, abs=0.03)
    off = tick(layout, control.wall_reflectors(1.0) + control.wall_reflectors(-1.4))
    assert off.layer == "flow_corridor"
    assert off.omega_rad_s == pytest.approx(OMEGA_IN + off.d_l_m - off.d_r_m)
    assert off.omega_rad_s < OMEGA_IN - 0.3


def test_single_wall_drift_is_corrected():
    c = controller("7")
    c.reset()
    turns = []
    for k in range(6):
        r = c.step(energyscapes=scene(c, control.wall_reflectors(1.0 + 0.02 * k)), v_in_m_s=V_IN,
                   omega_in_rad_s=OMEGA_IN)
        assert r.layer == "flow_single_wall"
        assert (r.d_p_m is None) == (k == 0)
        turns.append(r.omega_rad_s - OMEGA_IN)
    assert turns[0] == 0.0 and sum(turns) > 0.05
    assert c.previous_wall_m == pytest.approx(1.1, abs=0.03)


def test_missing_and_stale_sensors():
    c = controller("4")
    c.reset()
    scapes = scene(c, [(1.2, 0.1, 1.0)])
    r = c.step(energyscapes=[scapes[0], None, scapes[2]], v_in_m_s=V_IN, omega_in_rad_s=0.0)
    assert r.status == "degraded" and r.sensors_used == (0, 2) and r.layer == "obstacle_avoidance"
    c.mark_stale(sensor=0)
    try:
        assert c.is_stale(sensor=0)
        r = c.step(energyscapes=scapes, v_in_m_s=V_IN, omega_in_rad_s=0.0)
        assert r.sensors_used == (1, 2) and r.n_sensors_missing == 1
    finally:
        c.mark_stale(sensor=0, stale=False)
    r = c.step(energyscapes=[None, None, None], v_in_m_s=V_IN, omega_in_rad_s=0.3)
    assert r.status == "blind" and r.layer == "blind" and (r.v_m_s, r.omega_rad_s) == (0.0, 0.0)


def test_same_situation_same_decision_across_layouts():
    for reflectors in ([(1.1, -0.2, 1.0)], control.wall_reflectors(-1.1),
                       control.wall_reflectors(0.9) + control.wall_reflectors(-1.3)):
        results = [tick(name, reflectors) for name in ("1", "2", "9", "10")]
        assert len({r.layer for r in results}) == 1, [r.layer for r in results]
        assert len({np.sign(round(r.omega_rad_s - OMEGA_IN, 3)) for r in results}) == 1


def test_gamma_and_lateral_distances():
    c = controller("1")
    r = tick("1", control.wall_reflectors(0.9))
    d = c.lateral_distances_m
    assert d.shape == r.gamma.shape == (70,)
    assert np.all(np.diff(d) > 0) and d[35] == pytest.approx(0.3)
    assert d[np.argmax(r.gamma)] == pytest.approx(0.9)
    assert r.peak_left[0] == pytest.approx(0.9, abs=0.03) and r.d_s_m == pytest.approx(0.9, abs=0.03)
    stats = c.mask_statistics(sensor=0)
    assert stats["aff_lines_seen"] == 70 and stats["oa_cells"] > 0


def test_invalid_frames_count_as_missing_and_say_so():
    """A NaN or inf in a cell the tick reads: that sensor is missing for the tick (the same command as
    None for it), named in sensor_state / sensors_invalid; every sensor invalid: blind, stopped."""
    c = control.LayeredController(layout="4")
    twin = control.LayeredController(layout="4")
    frames = scene(c, [(1.2, 0.1, 1.0)])  # ahead-left: only the front sensor sees it
    nan = np.full_like(frames[0], np.nan)
    r = c.step(energyscapes=[nan, nan, nan], v_in_m_s=0.3, omega_in_rad_s=0.0)
    assert (r.status, r.layer, r.v_m_s, r.omega_rad_s) == ("blind", "blind", 0.0, 0.0)
    assert r.sensor_state == ("invalid",) * 3 and r.sensors_invalid == (0, 1, 2)
    assert r.non_finite_cells == sum(len(c._c.cells_read(sensor=j)) for j in range(3))
    c.reset()
    broken = frames[1].copy()
    broken[tuple(np.unravel_index(c._c.cells_read(sensor=1)[100], broken.shape))] = np.inf
    r = c.step(energyscapes=[frames[0], broken, frames[2]], v_in_m_s=0.3, omega_in_rad_s=0.0)
    m = twin.step(energyscapes=[frames[0], None, frames[2]], v_in_m_s=0.3, omega_in_rad_s=0.0)
    assert r.sensor_state == ("used", "invalid", "used") and m.sensor_state == ("used", "missing", "used")
    assert (r.status, r.layer, r.v_m_s, r.omega_rad_s, r.sensors_used) == \
        ("degraded", "obstacle_avoidance", m.v_m_s, m.omega_rad_s, (0, 2))
    assert r.n_sensors_missing == 1 and r.non_finite_cells == 1 and r.sensors_invalid == (1,)
    # Negative cells are valid, read as 0 and counted (each cell read once).
    c.reset()
    r = c.step(energyscapes=[np.full_like(frames[0], -2.0)] * 3, v_in_m_s=0.3, omega_in_rad_s=0.0)
    assert (r.status, r.layer, r.v_m_s) == ("ok", "input", 0.3)
    assert r.negative_cells == sum(len(c._c.cells_read(sensor=j)) for j in range(3))
