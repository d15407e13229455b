"""afnav.flow from Python: vectorised, checked against exact geometry and the paper's invariant."""

import math

import numpy as np
import pytest

import afnav
from afnav import flow


def exact_polar(m, r0, th0, v, w, t):
    """(r, theta) at time t of a static point seen at (r0, th0) at t = 0 (robot on a circular arc)."""
    x0 = m.l_m * np.cos(m.alpha_rad) + r0 * np.cos(m.delta_rad + th0)
    y0 = m.l_m * np.sin(m.alpha_rad) + r0 * np.sin(m.delta_rad + th0)
    psi = w * t
    cx = v / w * np.sin(psi) if w else v * t
    cy = v / w * (1 - np.cos(psi)) if w else 0.0
    dx, dy = x0 - cx, y0 - cy
    qx, qy = np.cos(psi) * dx + np.sin(psi) * dy, -np.sin(psi) * dx + np.cos(psi) * dy
    px, py = qx - m.position_m[0], qy - m.position_m[1]
    d = m.delta_rad
    sx, sy = np.cos(d) * px + np.sin(d) * py, -np.sin(d) * px + np.cos(d) * py
    return np.hypot(sx, sy), np.arctan2(sy, sx)


@pytest.mark.parametrize("v,w", [(0.3, 0.0), (0.0, 0.7), (0.2, -0.5)])
def test_velocity_matches_finite_differences_vectorised(table1_sensors, v, w):
    r = np.linspace(0.4, 4.8, 12)[:, None]
    th = np.radians(np.linspace(-85, 85, 18))[None, :]
    h = 1e-5
    for _, _, m in table1_sensors:
        dr, dth = flow.velocity(m, r_m=r, theta_rad=th, v_m_s=v, omega_rad_s=w)
        assert dr.shape == (12, 18)
        rp, tp = exact_polar(m, r, th, v, w, h)
        rm, tm = exact_polar(m, r, th, v, w, -h)
        fd_r = (rp - rm) / (2 * h)
        fd_t = np.angle(np.exp(1j * (tp - tm))) / (2 * h)
        np.testing.assert_allclose(dr, fd_r, rtol=1e-6, atol=1e-9)
        np.testing.assert_allclose(dth, fd_t, rtol=1e-6, atol=1e-9)


def test_velocity_scalar_in_scalar_out():
    m = afnav.SensorMount(alpha=0.0, beta=0.0, l=0.0)
    dr, dth = flow.velocity(m, r_m=2.0, theta_rad=0.0, v_m_s=0.3, omega_rad_s=0.0)
    assert isinstance(dr, float) and dr == pytest.approx(-0.3)
    assert dth == pytest.approx(0.0)
    # Pure rotation of a centred sensor: everything turns the other way at -omega.
    _, dth = flow.velocity(m, r_m=2.0, theta_rad=0.4, v_m_s=0.0, omega_rad_s=0.5)
    assert dth == pytest.approx(-0.5)


def test_linear_invariant_constant_along_flowline(table1_sensors):
    for _, _, m in table1_sensors:
        line = flow.flowline(m, r0_m=3.0, theta0_rad=0.5, v_m_s=0.3, omega_rad_s=0.0, duration_s=6.0, r_stop_min_m=0.2)
        c = flow.linear_invariant(m, line.r_m, line.theta_rad)
        assert len(c) > 100
        np.testing.assert_allclose(c, c[0], atol=1e-9)
        np.testing.assert_allclose(flow.linear_flowline(m, c[0], line.theta_rad), line.r_m, atol=1e-8)


def test_rotation_flowline_keeps_distance_to_centre(table1_sensors):
    for _, _, m in table1_sensors:
        line = flow.flowline(m, r0_m=2.0, theta0_rad=-0.2, v_m_s=0.0, omega_rad_s=0.8, duration_s=1.5)
        px, py = m.position_m
        x = px + line.r_m * np.cos(m.delta_rad + line.theta_rad)
        y = py + line.r_m * np.sin(m.delta_rad + line.theta_rad)
        rho = np.hypot(x, y)
        np.testing.assert_allclose(rho, rho[0], atol=1e-8)


def test_lateral_flowline_sees_the_line_y_equals_d(table1_sensors):
    grid = afnav.PolarGrid()
    for _, _, m in table1_sensors:
        r = flow.lateral_flowline(m, d_m=0.8, grid=grid)
        ok = ~np.isnan(r)
        th = grid.azimuths_rad[ok]
        y = m.position_m[1] + r[ok] * np.sin(m.delta_rad + th)
        np.testing.assert_allclose(y, 0.8, atol=1e-12)
        assert np.all((r[ok] >= 0.5) & (r[ok] <= 5.0))


@pytest.mark.parametrize(
    "call,needle",
    [
        (lambda: afnav.SensorMount(alpha=0.0, beta=0.0, l=-0.1), "l_m = -0.1"),
        (lambda: afnav.SensorMount(alpha=math.nan, beta=0.0, l=0.1), "alpha_rad = nan"),
        (lambda: afnav.PolarGrid(r_min_m=5.0, r_max_m=0.5), "r_max_m = 0.5"),
        (lambda: afnav.PolarGrid(n_azimuths=0), "n_azimuths = 0"),
        (lambda: afnav.PolarGrid(r_min_m=-1.0), "r_min_m = -1"),
        (lambda: flow.velocity(afnav.SensorMount(alpha=0, beta=0, l=0), r_m=[1.0, -1.0], theta_rad=0, v_m_s=0.3,
                               omega_rad_s=0), "r_m = -1"),
        (lambda: flow.velocity(afnav.SensorMount(alpha=0, beta=0, l=0), r_m=1.0, theta_rad=np.nan, v_m_s=0.3,
                               omega_rad_s=0), "theta_rad = nan"),
        (lambda: flow.flowline(afnav.SensorMount(alpha=0, beta=0, l=0), r0_m=1.0, theta0_rad=0.0, dt_s=0.0), "dt_s = 0"),
    ],
)
def test_bad_input_raises_value_error_naming_the_value(call, needle):
    with pytest.raises(ValueError, match=needle.replace(".", r"\.")):
        call()
