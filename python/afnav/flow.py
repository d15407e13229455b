"""The acoustic flow model: how static reflectors move in a sensor's (r, theta) image.

All functions broadcast over numpy arrays; loops run in C++. Units: metres, radians, seconds.
See docs/flow-model.md for the derivation and the sign convention.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from . import _core

_k = _core.flow


def velocity(mount, r_m, theta_rad, v_m_s, omega_rad_s):
    """Velocity field (dr/dt [m/s], dtheta/dt [rad/s]) at (r_m, theta_rad) for robot motion
    (v_m_s, omega_rad_s). Arguments broadcast; r_m must be > 0 and every value finite."""
    r, t, v, w = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (r_m, theta_rad, v_m_s, omega_rad_s)))
    dr, dth = _k.velocity_arrays(mount, r.ravel(), t.ravel(), v.ravel(), w.ravel())
    return dr.reshape(r.shape)[()], dth.reshape(r.shape)[()]


def linear_invariant(mount, r_m, theta_rad):
    """Linear-motion invariant C = r sin(theta + delta) [m] (broadcasts)."""
    r, t = np.broadcast_arrays(np.asarray(r_m, dtype=float), np.asarray(theta_rad, dtype=float))
    return _k.invariant_arrays(mount, r.ravel(), t.ravel()).reshape(r.shape)[()]


def lateral_distance(mount, c_m: float) -> float:
    """Robot-frame lateral distance d = C + l sin(alpha) [m] of the flow line with invariant c_m."""
    return _k.lateral_distance(mount, c_m)


def invariant_of_lateral_distance(mount, d_m: float) -> float:
    """Invariant C [m] of the linear flow line on which the robot-frame lateral line y = d_m is seen."""
    return _k.invariant_of_lateral_distance(mount, d_m)


def linear_flowline(mount, c_m: float, theta_rad):
    """Closed-form linear flow line r(theta) = C / sin(theta + delta) [m]; NaN where not seen."""
    t = np.asarray(theta_rad, dtype=float)
    return _k.linear_range_arrays(mount, float(c_m), t.ravel()).reshape(t.shape)[()]


class Flowline(NamedTuple):
    t_s: np.ndarray
    r_m: np.ndarray
    theta_rad: np.ndarray


def flowline(mount, r0_m: float, theta0_rad: float, v_m_s: float = 0.0, omega_rad_s: float = 0.0,
             duration_s: float = 10.0, dt_s: float = 0.01, r_stop_min_m: float = 1e-3,
             r_stop_max_m: float = 1e9, theta_stop_rad: float = np.pi) -> Flowline:
    """Flow line from (r0_m, theta0_rad) for constant (v_m_s, omega_rad_s), integrated by RK4 with
    step dt_s for at most duration_s; it stops when the reflector leaves
    [r_stop_min_m, r_stop_max_m] or |theta| > theta_stop_rad. Works for linear motion, pure rotation
    and combined motion."""
    t, r, th = _k.integrate_flowline(mount, r0_m, theta0_rad, v_m_s, omega_rad_s, duration_s, dt_s,
                                     r_stop_min_m, r_stop_max_m, theta_stop_rad)
    return Flowline(t, r, th)


def lateral_flowline(mount, d_m: float, grid=None) -> np.ndarray:
    """Range [m] at every azimuth of ``grid`` at which the robot-frame lateral line y = d_m is seen
    under linear motion; NaN where it is not seen or falls outside the grid's ranges."""
    return _k.lateral_flowline(mount, d_m, grid if grid is not None else _core.PolarGrid())
