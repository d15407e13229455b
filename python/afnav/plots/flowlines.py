"""Flow lines of a sensor layout (the paper's Fig. 3): the robot with its sensors and two reflectors
A and B, then for every sensor the (theta, r) trajectories of static reflectors under linear motion
and under pure rotation, with arrows in the direction of positive V or omega."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from .. import flow, layouts
from .._core import PolarGrid
from . import _draw

# Example reflectors in the robot frame [m], as A and B in the paper's Fig. 3a.
REFLECTORS = {"A": (1.6, 1.1), "B": (2.2, -1.4)}


def add_arguments(p) -> None:
    p.add_argument("--layout", default="2", help="layout name (Table I: 1..10) [default: 2]")
    p.add_argument("--out", required=True, type=Path, help="output folder")
    p.add_argument("--v", type=float, default=0.3, help="linear speed for the arrows [m/s]")
    p.add_argument("--omega", type=float, default=0.5, help="turn rate for the arrows [rad/s]")


def rotation_family_range(m, rho_m: float, theta_rad: np.ndarray) -> np.ndarray:
    """Range at which the circle of radius rho about the robot's centre (a pure-rotation flow line) is
    seen at theta; NaN where it is not (the far intersection of the ray with the circle)."""
    px, py = m.position_m
    u = m.delta_rad + theta_rad
    pu = px * np.cos(u) + py * np.sin(u)
    disc = pu * pu - (px * px + py * py) + rho_m * rho_m
    with np.errstate(invalid="ignore"):
        r = -pu + np.sqrt(disc)
    return np.where((disc >= 0) & (r > 0), r, np.nan)


def _arrows(ax, m, grid, v, w):
    r, th = np.meshgrid(np.linspace(0.6, grid.r_max_m - 0.3, 7), np.radians(np.linspace(-80, 80, 11)), indexing="ij")
    dr, dth = flow.velocity(m, r_m=r, theta_rad=th, v_m_s=v, omega_rad_s=w)
    # Image axes: x = azimuth in degrees, y = range in metres. Every arrow gets the same length, 4 % of
    # the axes, in the direction of motion: normalise in axes units, then go back to data units.
    ux, uy = np.degrees(dth), dr
    n = np.hypot(ux / 180.0, uy / grid.r_max_m) + 1e-12
    length = 0.04
    ax.quiver(np.degrees(th), r, ux / n * length, uy / n * length, color="0.3", angles="xy", scale_units="xy",
              scale=1.0, width=0.006, headwidth=4, zorder=3)


def _reflector_tracks(ax, m, v, w, grid):
    for name, (x, y) in REFLECTORS.items():
        r0, th0 = _draw.visible_polar(m, x, y)
        if np.isnan(r0) or r0 > grid.r_max_m:
            continue
        line = flow.flowline(m, r0_m=float(r0), theta0_rad=float(th0), v_m_s=v, omega_rad_s=w, duration_s=20.0,
                             dt_s=0.02, r_stop_min_m=0.05, r_stop_max_m=grid.r_max_m, theta_stop_rad=math.pi / 2)
        ax.plot(np.degrees(line.theta_rad), line.r_m, color="crimson", lw=2.2, zorder=4)
        ax.plot(math.degrees(th0), r0, "o", color="crimson", ms=6, mec="k", zorder=5)
        ax.text(math.degrees(th0), r0 + 0.15, name, color="crimson", weight="bold", ha="center", zorder=6)


def draw(mounts, out_path: Path, layout_name: str = "", v: float = 0.3, w: float = 0.5) -> Path:
    grid = PolarGrid()
    n = len(mounts)
    th = np.radians(np.linspace(-90, 90, 721))
    fig = plt.figure(figsize=(4.2 + 3.6 * n, 7.6), layout="constrained")
    gs = fig.add_gridspec(2, n + 1, width_ratios=[1.25] + [1] * n)
    ax0 = fig.add_subplot(gs[:, 0])
    _draw.draw_robot(ax0, mounts)
    for name, (x, y) in REFLECTORS.items():
        ax0.plot(x, y, "o", color="crimson", ms=7, mec="k")
        ax0.text(x + 0.08, y + 0.08, name, color="crimson", weight="bold")
    ax0.set_xlim(-1.0, 2.6)
    ax0.set_ylim(-1.8, 1.8)
    ax0.grid(alpha=0.3)
    ax0.set_title(f"layout {layout_name}\n" + "\n".join(_draw.mount_label(j, m) for j, m in enumerate(mounts)),
                  fontsize=8, loc="left")
    for j, m in enumerate(mounts):
        c = _draw.sensor_colour(j)
        # (b) linear motion: the family r = C / sin(theta + delta).
        ax = fig.add_subplot(gs[0, j + 1])
        for cval in np.linspace(-4.8, 4.8, 25):
            if abs(cval) < 1e-9:
                continue
            ax.plot(np.degrees(th), flow.linear_flowline(m, cval, th), color=c, lw=0.7, alpha=0.7)
        _arrows(ax, m, grid, v, 0.0)
        _reflector_tracks(ax, m, v, 0.0, grid)
        _draw.image_axes(ax, grid, f"sensor {j + 1}: linear motion, V = {v:g} m/s")
        # (c) pure rotation: circles about the robot's centre.
        ax = fig.add_subplot(gs[1, j + 1])
        for rho in np.linspace(0.25, 5.2, 20):
            ax.plot(np.degrees(th), rotation_family_range(m, rho, th), color=c, lw=0.7, alpha=0.7)
        _arrows(ax, m, grid, 0.0, w)
        _reflector_tracks(ax, m, 0.0, w, grid)
        _draw.image_axes(ax, grid, f"sensor {j + 1}: rotation, ω = {w:g} rad/s")
    fig.suptitle("Acoustic flow lines: where static reflectors move in each sensor's image "
                 "(red: reflectors A and B; arrows: direction of motion)", fontsize=10)
    return _draw.save(fig, out_path)


def main(args) -> int:
    mounts = layouts.load(args.layout)
    args.out.mkdir(parents=True, exist_ok=True)
    path = draw(mounts, args.out / f"flowlines_layout{args.layout}.png", str(args.layout), args.v, args.omega)
    print(path)
    return 0
