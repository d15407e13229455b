"""Control regions and their ternary masks (the paper's Fig. 6): the regions of every layer around
the robot with the lateral distances of acoustic-flow following, then for every sensor each
region's mask in that sensor's (theta, r) image (+1 left blue, -1 right red) and the AFF flow lines."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from .. import flow, layouts
from .._core import PolarGrid
from ..masks import ternary_mask
from . import _draw

LAYER_COLOURS = {"CA": "tab:red", "OA": "tab:orange", "RCF": "tab:green", "AFF": "tab:blue"}


def add_arguments(p) -> None:
    p.add_argument("--layout", default="2", help="layout name (Table I: 1..10) [default: 2]")
    p.add_argument("--out", required=True, type=Path, help="output folder")


def layer_regions(params=None):
    """(regions by layer, AFF lateral distances [m]) of the controller's parameters (default: the
    shipped python/afnav/presets/controller.toml, equal to the C++ defaults)."""
    from .. import control

    params = params if params is not None else control.load_params()
    r = params.regions()
    regions = {"CA": r.ca, "OA": r.oa, "RCF": r.rcf}
    aff_d = [float(d) for d in control.LayeredController(layout="1", params=params).lateral_distances_m]
    return regions, aff_d


def draw_regions(ax, mounts, regions, aff_d, extent=(-2.0, 3.0, -2.2, 2.2), step_m: float = 0.02):
    """Each layer's region as it is (includes minus excludes), rasterised on a fine robot-frame grid,
    with its outline; the AFF lateral lines dashed."""
    from matplotlib.colors import to_rgba

    xs = np.arange(extent[0], extent[1] + step_m / 2, step_m)
    ys = np.arange(extent[2], extent[3] + step_m / 2, step_m)
    for name, region in regions.items():
        inside = np.array([[region.contains(x_m=float(x), y_m=float(y)) for x in xs] for y in ys], dtype=float)
        colour = to_rgba(LAYER_COLOURS.get(name, "0.4"))
        rgba = np.zeros(inside.shape + (4,))
        rgba[..., :3] = colour[:3]
        rgba[..., 3] = 0.35 * inside
        ax.imshow(rgba, origin="lower", extent=(xs[0], xs[-1], ys[0], ys[-1]), interpolation="nearest", zorder=1)
        ax.contour(xs, ys, inside, levels=[0.5], colors=[colour[:3]], linewidths=1.2, zorder=2)
    for d in aff_d[::2]:
        ax.axhline(d, color=LAYER_COLOURS["AFF"], lw=0.5, ls="--", alpha=0.6, zorder=0)
    _draw.draw_robot(ax, mounts, fov_m=0.3)
    handles = [plt.Line2D([], [], color=c, lw=6, alpha=0.5, label=n) for n, c in LAYER_COLOURS.items()]
    ax.legend(handles=handles, loc="upper left", fontsize=8, title="layer regions (AFF: every 2nd d)",
              title_fontsize=8)


def draw(mounts, out_path: Path, layout_name: str = "", regions=None, aff_d=None) -> Path:
    if regions is None:
        regions, aff_d = layer_regions()
    grid = PolarGrid()
    n, layers = len(mounts), list(regions)
    fig = plt.figure(figsize=(5.0 + 2.6 * (len(layers) + 1), 2.9 * max(n, 2) + 0.6), layout="constrained")
    gs = fig.add_gridspec(max(n, 2), len(layers) + 2, width_ratios=[2.0] + [1] * (len(layers) + 1))
    ax0 = fig.add_subplot(gs[:, 0])
    draw_regions(ax0, mounts, regions, aff_d)
    ax0.set_xlim(-2.0, 3.0)
    ax0.set_ylim(-2.2, 2.2)
    ax0.grid(alpha=0.3)
    ax0.set_title(f"layout {layout_name}: control regions (robot frame)\n"
                  + "\n".join(_draw.mount_label(j, m) for j, m in enumerate(mounts)), fontsize=8, loc="left")
    extent = _draw.image_extent(grid)
    th = grid.azimuths_rad
    for j, m in enumerate(mounts):
        for c, name in enumerate(layers):
            ax = fig.add_subplot(gs[j, c + 1])
            mask = ternary_mask(regions[name], m, grid)
            ax.imshow(mask, origin="lower", extent=extent, aspect="auto", cmap=_draw.MASK_CMAP, vmin=-1, vmax=1,
                      interpolation="nearest")
            _draw.image_axes(ax, grid, f"sensor {j + 1}: M_{name}")
            ax.set_xlim(extent[1], extent[0])
            if c:
                ax.set_ylabel("")
        ax = fig.add_subplot(gs[j, len(layers) + 1])
        for d in aff_d[::2]:
            r = flow.lateral_flowline(m, d_m=d, grid=grid)
            ax.plot(np.degrees(th), r, color="#1f77b4" if d >= 0 else "#d62728", lw=0.8)
        _draw.image_axes(ax, grid, f"sensor {j + 1}: AFF flow lines F_d")
        ax.set_ylabel("")
    fig.suptitle("Control regions and their ternary masks per sensor (blue +1: left of the robot, red -1: right)",
                 fontsize=10)
    return _draw.save(fig, out_path)


def main(args) -> int:
    mounts = layouts.load(args.layout)
    args.out.mkdir(parents=True, exist_ok=True)
    path = draw(mounts, args.out / f"masks_layout{args.layout}.png", str(args.layout))
    print(path)
    return 0
