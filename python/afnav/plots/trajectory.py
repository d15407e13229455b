"""Trajectory of a run over the map: walls, doors, circles, agents' paths, start zone, numbered
waypoints, the robot's path coloured by the layer that acted, and collisions (reads a folder that
`afnav run` wrote)."""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import patheffects  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.patches import Circle, Rectangle  # noqa: E402

# One colour per layer name of afnav.scenario.LAYER_NAMES.
LAYER_COLOURS = {"input": "0.35", "CA": "tab:red", "OA": "tab:orange", "RCF": "tab:green",
                 "AFF_single": "tab:cyan", "AFF_corridor": "tab:blue", "blind": "k"}


def draw_map(ax, scenario, agents: bool = True, waypoints: bool = True, start_zone: bool = True,
             agent_labels: bool = True) -> None:
    """The scenario's static world, agents' paths (dotted, labelled unless agent_labels is False),
    start zone (dashed) and numbered waypoints."""
    spec = scenario.world_spec()
    walls = spec.walls_m
    labels = spec.wall_labels
    if len(walls):
        colours = ["tab:brown" if lab.startswith("door") else "k" for lab in labels]
        ax.add_collection(LineCollection(walls.reshape(-1, 2, 2), colors=colours, linewidths=1.6, zorder=3))
    for cx, cy, r in spec.circles_m:
        ax.add_patch(Circle((cx, cy), r, fc="0.6", ec="k", lw=1.0, zorder=3))
    if agents:
        for a in spec.agents:
            w = a.waypoints_m
            ax.plot(w[:, 0], w[:, 1], ":", color="tab:purple", lw=1.0, zorder=2)
            ax.plot(w[0, 0], w[0, 1], "o", color="tab:purple", ms=4, zorder=2)
            if agent_labels:
                ax.annotate(a.label, (w[0, 0], w[0, 1]), fontsize=7, color="tab:purple", xytext=(3, 3),
                            textcoords="offset points")
    if start_zone:
        z = scenario.start_zone()
        ax.add_patch(Rectangle((z.x_min_m, z.y_min_m), max(z.x_max_m - z.x_min_m, 0.02),
                               max(z.y_max_m - z.y_min_m, 0.02), fill=False, ls="--", ec="tab:green", lw=1.2,
                               zorder=4))
    if waypoints:
        acc = scenario.guidance_params().acceptance_radius_m
        for i, (x, y) in enumerate(scenario.waypoints_m):
            ax.add_patch(Circle((x, y), acc, fill=False, ec="tab:red", lw=0.8, ls="-", zorder=4))
            # A white halo keeps the number readable over a dark path or heat-map cell.
            ax.text(x, y, str(i + 1), color="tab:red", ha="center", va="center", fontsize=9, weight="bold", zorder=5,
                    path_effects=[patheffects.withStroke(linewidth=2.5, foreground="white")])
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")


def map_bounds(scenario):
    """(x0, x1, y0, y1) [m]: the walls' extent and half a metre round it."""
    w = scenario.world_spec().walls_m
    return w[:, [0, 2]].min() - 0.5, w[:, [0, 2]].max() + 0.5, w[:, [1, 3]].min() - 0.5, w[:, [1, 3]].max() + 0.5


def map_axes(scenario, width_in: float = 11.0):
    """A figure and axes shaped like the map: (fig, ax, (x0, x1, y0, y1))."""
    x0, x1, y0, y1 = map_bounds(scenario)
    fig, ax = plt.subplots(figsize=(width_in, width_in * (y1 - y0) / (x1 - x0) + 0.8))
    return fig, ax, (x0, x1, y0, y1)


def draw_path(ax, x, y, layer, lw: float = 2.0) -> None:
    """The robot's path, each piece coloured by the layer acting there."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    layer = np.asarray(layer).astype(str)
    if len(x) < 2:
        return
    seg = np.stack([np.column_stack([x[:-1], y[:-1]]), np.column_stack([x[1:], y[1:]])], axis=1)
    colours = [LAYER_COLOURS.get(l, "m") for l in layer[:-1]]
    ax.add_collection(LineCollection(seg, colors=colours, linewidths=lw, zorder=6))


def layer_legend(ax, layers_present) -> None:
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color=LAYER_COLOURS.get(l, "m"), lw=2.5, label=l) for l in LAYER_COLOURS
               if l in set(layers_present)]
    handles.append(Line2D([], [], color="tab:red", marker="x", ls="", ms=8, label="collision"))
    ax.legend(handles=handles, loc="upper left", fontsize=7, framealpha=0.85, ncol=2)


def figure(scenario, series: dict, summary: dict, path: Path, title: str | None = None) -> Path:
    """Write the trajectory figure of one run to ``path`` (PNG)."""
    spec = scenario.world_spec()
    walls = spec.walls_m
    xs = np.concatenate([walls[:, [0, 2]].ravel(), np.asarray(series["x_m"])]) if len(walls) else series["x_m"]
    ys = np.concatenate([walls[:, [1, 3]].ravel(), np.asarray(series["y_m"])]) if len(walls) else series["y_m"]
    span_x, span_y = np.ptp(xs) + 1.0, np.ptp(ys) + 1.0
    fig, ax = plt.subplots(figsize=(min(14, 1.0 + 0.75 * span_x), min(10, 1.2 + 0.75 * span_y)))
    draw_map(ax, scenario)
    draw_path(ax, series["x_m"], series["y_m"], series["layer"])
    sx, sy, sh = summary["start"]
    ax.annotate("", xy=(sx + 0.4 * np.cos(sh), sy + 0.4 * np.sin(sh)), xytext=(sx, sy),
                arrowprops=dict(arrowstyle="-|>", color="tab:green"), zorder=7)
    for e in summary["collisions"]:
        ax.plot(e["x_m"], e["y_m"], "x", color="tab:red", ms=10, mew=2.5, zorder=8)
    ex, ey, _ = summary["end"]
    ax.add_patch(Circle((ex, ey), 0.2, fill=False, ec="k", lw=1.0, zorder=7))
    layer_legend(ax, series["layer"])
    ax.set_xlim(xs.min() - 0.5, xs.max() + 0.5)
    ax.set_ylim(ys.min() - 0.5, ys.max() + 0.5)
    ax.set_title(title or (f"{summary['scenario']} seed {summary['seed']} layout {summary['layout']} "
                           f"({summary['sonar']}): {summary['outcome']}, {len(summary['collisions'])} collisions, "
                           f"min clearance {summary['min_clearance_m']:.2f} m"), fontsize=9)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def add_arguments(p) -> None:
    p.add_argument("--run", required=True, type=Path, help="a folder written by `afnav run`")
    p.add_argument("--out", required=True, type=Path, help="output folder")


def main(args) -> int:
    import pyarrow.parquet as pq

    from ..scenario import load_scenario

    summary = json.loads((args.run / "summary.json").read_text())
    series = {k: np.asarray(v) for k, v in pq.read_table(args.run / "series.parquet").to_pydict().items()}
    scenario = load_scenario(summary["scenario_source"])
    out = figure(scenario, series, summary, args.out / "trajectory.png")
    print(out)
    return 0
