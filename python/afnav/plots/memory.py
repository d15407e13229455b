"""Echo memory at work (docs/controller.md "Echo memory"): a robot with one forward sonar drives past
a post, which it sees until the post leaves the field of view, then the input turns it left into the
post. Drawn in the world frame: the path without the memory (it drives into the post), the path with
it (it keeps off), and the remembered echoes at a few ticks. The images are hand-built
(afnav.control.point_scene), rendered each tick from the true pose."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from . import _draw

POST_M = (1.5, 0.72)    # world frame; the robot starts at the origin heading along +x
TICK_S = 0.1
V_IN_M_S, OMEGA_TURN_RAD_S = 0.3, 0.75


def add_arguments(p) -> None:
    p.add_argument("--layout", default="1", help="layout name (Table I: 1..10) [default: 1]")
    p.add_argument("--ticks", type=int, default=100, help="ticks to simulate [100]")
    p.add_argument("--out", required=True, type=Path, help="output folder")


def simulate(layout: str, horizon_s: float, ticks: int) -> dict:
    """The post scene: poses, layers and (robot-frame) remembered echoes of every tick."""
    from .. import control, layouts

    params = control.load_params()
    params.memory.horizon_s = float(horizon_s)
    mounts = layouts.load(layout)
    ctl = control.LayeredController(mounts, params=params)
    x = y = th = 0.0
    poses, layer, echoes = [], [], []
    abeam = False
    for _ in range(ticks):
        c, s = math.cos(th), math.sin(th)
        dx, dy = POST_M[0] - x, POST_M[1] - y
        px, py = c * dx + s * dy, -s * dx + c * dy
        abeam = abeam or px <= 0.0
        images = [control.point_scene(m, [(px, py, 0.3)], noise_floor=1e-3) for m in mounts]
        out = ctl.step(images, V_IN_M_S, OMEGA_TURN_RAD_S if abeam else 0.0)
        poses.append((x, y, th))
        layer.append(out.layer)
        mem = ctl.remembered_echoes()
        echoes.append(np.column_stack([x + c * mem[:, 0] - s * mem[:, 1], y + s * mem[:, 0] + c * mem[:, 1]])
                      if len(mem) else np.zeros((0, 2)))
        # The robot executes the command for one tick (exact arc).
        v, w = out.v_m_s, out.omega_rad_s
        if abs(w) < 1e-9:
            x, y = x + v * TICK_S * c, y + v * TICK_S * s
        else:
            x += v / w * (math.sin(th + w * TICK_S) - s)
            y -= v / w * (math.cos(th + w * TICK_S) - c)
        th += w * TICK_S
    return {"poses": np.array(poses), "layer": layer, "echoes": echoes, "mounts": mounts}


def figure(layout: str, ticks: int, path: Path) -> Path:
    runs = {"without memory": simulate(layout, 0.0, ticks), "with memory (3 s)": simulate(layout, 3.0, ticks)}
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.2), sharex=True, sharey=True)
    for ax, (title, run) in zip(axes, runs.items()):
        p = run["poses"]
        d = np.hypot(p[:, 0] - POST_M[0], p[:, 1] - POST_M[1])
        ax.plot(*POST_M, "kx", ms=10, mew=2, zorder=5)
        ax.annotate("post", POST_M, xytext=(6, 6), textcoords="offset points")
        ax.plot(p[:, 0], p[:, 1], "-", color="0.4", lw=1.2, label="robot centre")
        for k in range(0, len(p), 10):
            ax.add_patch(plt.Circle(p[k, :2], 0.2, fill=False, color="0.6", lw=0.6))
        acting = [k for k, l in enumerate(run["layer"]) if l in ("collision_avoidance", "obstacle_avoidance")]
        if acting:
            ax.plot(p[acting, 0], p[acting, 1], "o", ms=3, color="tab:red", label="CA or OA acting")
        shown = False
        for k in range(0, len(p), 6):
            e = run["echoes"][k]
            if len(e):
                ax.plot(e[:, 0], e[:, 1], "o", ms=5, mfc="none", color="tab:purple", alpha=0.7,
                        label=None if shown else "remembered echoes (every 6th tick)")
                shown = True
        closest = int(np.argmin(d))
        ax.add_patch(plt.Circle(p[closest, :2], 0.2, fill=False, color="tab:red" if d[closest] < 0.2 else "tab:green",
                                lw=1.6))
        verdict = "hits it" if d[closest] < 0.2 else "keeps off"
        ax.set_title(f"{title}: closest {d[closest]:.2f} m centre to post ({verdict})")
        ax.set_aspect("equal")
        ax.grid(alpha=0.3)
        ax.set_xlabel("x [m]")
        ax.legend(loc="lower left", fontsize=8)
    axes[0].set_ylabel("y [m]")
    fig.suptitle(f"Echo memory: layout {layout}, input {V_IN_M_S} m/s straight, then a {OMEGA_TURN_RAD_S} rad/s "
                 "left turn once the post is abeam (robot radius 0.2 m, drawn every 10 ticks)", y=0.98)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    return _draw.save(fig, path)


def main(args) -> int:
    Path(args.out).mkdir(parents=True, exist_ok=True)
    path = figure(args.layout, args.ticks, Path(args.out) / f"echo_memory_layout{args.layout}.png")
    print(path)
    return 0
