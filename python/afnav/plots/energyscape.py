"""Energyscape of a corridor next to the scene that made it: the scene from above with the sonar,
its field of view and the reflectors it sees (by kind), then the full-chain and the fast-path
energyscapes of that view (dB on the energy scale: 0 dB = a unit reflector at 1 m)."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Circle, Wedge

from . import _draw

KIND_STYLE = {"specular": ("tab:red", 30), "diffuse": ("tab:gray", 6), "edge": ("tab:orange", 30),
              "corner": ("tab:purple", 45), "circle": ("tab:green", 30), "point": ("k", 10)}


def add_arguments(p) -> None:
    p.add_argument("--out", required=True, type=Path, help="output folder")
    p.add_argument("--x", type=float, default=-0.5, help="sonar x in the world [m] (default -0.5)")
    p.add_argument("--y", type=float, default=-0.2, help="sonar y in the world [m] (default -0.2)")
    p.add_argument("--heading-deg", type=float, default=10.0, help="sonar boresight heading [deg] (default 10)")
    p.add_argument("--noise-std", type=float, default=0.01, help="noise per microphone sample (default 0.01)")
    p.add_argument("--floor-db", type=float, default=-60.0, help="lowest level drawn [dB] (default -60)")


def _scene_panel(ax, scene, pose, seen):
    x, y, h = pose
    for ax_, ay, bx, by in scene.segments_m:
        ax.plot([ax_, bx], [ay, by], color="k", lw=2.5, solid_capstyle="round")
    for cx, cy, r in scene.circles_m:
        ax.add_patch(Circle((cx, cy), r, facecolor="0.7", edgecolor="k", lw=1.5))
    ax.add_patch(Wedge((x, y), 5.0, np.degrees(h) - 90, np.degrees(h) + 90, facecolor="tab:blue", alpha=0.07))
    ch, sh = np.cos(h), np.sin(h)
    pos = seen["positions_m"]
    wx, wy = x + ch * pos[:, 0] - sh * pos[:, 1], y + sh * pos[:, 0] + ch * pos[:, 1]
    kinds = np.array(seen["kinds"])
    for kind, (colour, size) in KIND_STYLE.items():
        sel = kinds == kind
        if sel.any():
            ax.scatter(wx[sel], wy[sel], s=size, color=colour, label=f"{kind} ({sel.sum()})", zorder=3)
    ax.plot(x, y, marker="o", ms=9, color="tab:blue", zorder=4)
    ax.annotate("", xy=(x + 0.6 * ch, y + 0.6 * sh), xytext=(x, y),
                arrowprops=dict(arrowstyle="->", color="tab:blue", lw=2))
    ax.set_aspect("equal")
    ax.set_xlim(-4.3, 4.6)
    ax.set_ylim(-2.2, 2.2)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("Corridor seen by the sonar (blue: field of view)")
    ax.legend(loc="lower left", fontsize=8, ncol=2, framealpha=0.9)


def _image_panel(ax, img, grid, floor_db, title):
    db = 20 * np.log10(np.maximum(img, 10 ** (floor_db / 20)))
    im = ax.imshow(db, origin="lower", aspect="auto", cmap="magma", vmin=floor_db, vmax=0.0,
                   extent=_draw.image_extent(grid))
    _draw.image_axes(ax, grid, title)
    return im


def main(args) -> int:
    from ..sonar import ErtisSimulator, corridor_scene

    sim = ErtisSimulator(noise_std=args.noise_std)
    scene = corridor_scene()
    pose = (args.x, args.y, np.radians(args.heading_deg))
    seen = sim.reflectors(scene=scene, sensor_pose=pose)
    full = sim.energyscape(scene=scene, sensor_pose=pose, mode="full", noise_seed=1)
    fast = sim.energyscape(scene=scene, sensor_pose=pose, mode="fast", noise_seed=1)
    corr = float(np.corrcoef(full.ravel(), fast.ravel())[0, 1])

    fig = plt.figure(figsize=(17, 6.2), constrained_layout=True)
    gs = fig.add_gridspec(1, 3, width_ratios=[1.35, 1, 1])
    _scene_panel(fig.add_subplot(gs[0]), scene, pose, seen)
    _image_panel(fig.add_subplot(gs[1]), full, sim.grid, args.floor_db, "Full chain (32 mics, DAS)")
    im = _image_panel(fig.add_subplot(gs[2]), fast, sim.grid, args.floor_db, f"Fast path (PSF), corr {corr:.3f}")
    fig.colorbar(im, ax=fig.axes[1:], label="level [dB re unit reflector at 1 m]", shrink=0.9)
    fig.suptitle("eRTIS simulator: corridor and its energyscapes", fontsize=14)
    args.out.mkdir(parents=True, exist_ok=True)
    path = args.out / "energyscape_corridor.png"
    _draw.save(fig, path)
    print(f"wrote {path}")
    return 0
