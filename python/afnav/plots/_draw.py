"""Drawing pieces shared by the figures: the robot with its sensors, sensor images, mask colours."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.patches import Circle, Wedge  # noqa: E402

from ..world import RobotParams  # noqa: E402

SENSOR_COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown"]
# Ternary masks: -1 right (red), 0 outside (white), +1 left (blue).
MASK_CMAP = ListedColormap(["#d62728", "#ffffff", "#1f77b4"])
ROBOT_RADIUS_M = RobotParams().radius_m  # the robot drawn: RobotParams' default body [m]


def sensor_colour(j: int) -> str:
    return SENSOR_COLOURS[j % len(SENSOR_COLOURS)]


def draw_robot(ax, mounts, radius_m: float = ROBOT_RADIUS_M, fov_m: float = 0.45, label: bool = True):
    """Top view in the robot frame: body, heading arrow, each sensor with its boresight and field of view."""
    ax.add_patch(Circle((0, 0), radius_m, fc="#eeeeee", ec="k", lw=1.2, zorder=2))
    ax.annotate("", xy=(radius_m * 1.6, 0), xytext=(0, 0),
                arrowprops=dict(arrowstyle="-|>", color="k", lw=1.2), zorder=3)
    ax.text(radius_m * 1.65, 0.0, "V", va="center", fontsize=9)
    for j, m in enumerate(mounts):
        px, py = m.position_m
        c = sensor_colour(j)
        d = math.degrees(m.delta_rad)
        ax.add_patch(Wedge((px, py), fov_m, d - 90, d + 90, fc=c, alpha=0.12, ec=c, lw=0.6, zorder=1))
        ax.plot([px, px + 0.12 * math.cos(m.delta_rad)], [py, py + 0.12 * math.sin(m.delta_rad)], color=c, lw=2.5,
                zorder=4)
        ax.plot(px, py, "o", color=c, ms=6, mec="k", zorder=5)
        if label:
            ax.text(px + 0.05, py + 0.05, f"{j + 1}", color=c, fontsize=10, weight="bold", zorder=6)
    ax.set_aspect("equal")
    ax.set_xlabel("x (forward) [m]")
    ax.set_ylabel("y (left) [m]")


def mount_label(j: int, m) -> str:
    return (f"sensor {j + 1}: α={math.degrees(m.alpha_rad):.0f}°, β={math.degrees(m.beta_rad):.0f}°, "
            f"l={m.l_m * 100:.0f} cm")


def image_axes(ax, grid, title: str | None = None):
    """A sensor image: azimuth [deg] across (left of boresight on the left), range [m] up."""
    ax.set_xlim(math.degrees(grid.az_max_rad), math.degrees(grid.az_min_rad))
    ax.set_ylim(0.0, grid.r_max_m)
    ax.set_xlabel("azimuth θ [deg] (+ left)")
    ax.set_ylabel("range r [m]")
    if title:
        ax.set_title(title, fontsize=9)


def image_extent(grid):
    """imshow extent for [range, azimuth] arrays drawn with image_axes (origin='lower')."""
    da = math.degrees(grid.azimuth_step_rad) / 2
    dr = grid.range_step_m / 2
    return [math.degrees(grid.az_min_rad) - da, math.degrees(grid.az_max_rad) + da, grid.r_min_m - dr,
            grid.r_max_m + dr]


def save(fig, path):
    fig.savefig(path, dpi=130, bbox_inches="tight")
    plt.close(fig)
    return path


def visible_polar(m, x, y):
    """Sensor polar (r, theta) of robot-frame points, with NaN where outside the 180° field of view."""
    px, py = m.position_m
    dx, dy = np.asarray(x) - px, np.asarray(y) - py
    c, s = math.cos(m.delta_rad), math.sin(m.delta_rad)
    sx, sy = c * dx + s * dy, -s * dx + c * dy
    r, th = np.hypot(sx, sy), np.arctan2(sy, sx)
    bad = np.abs(th) > math.pi / 2
    return np.where(bad, np.nan, r), np.where(bad, np.nan, th)
