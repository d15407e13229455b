"""Figures of an experiment: the heat map of all trajectories (the paper's Fig. 7), one trajectory
figure per layout, a map of where the runs failed (afnav.plots._failure_map), and a comparison of
the layouts' (and baselines') metrics."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402
import pyarrow.parquet as pq  # noqa: E402

from ..plots._failure_map import failure_map  # noqa: E402
from ..plots.trajectory import draw_map, map_axes  # noqa: E402
from .plan import PAPER  # noqa: E402

HEAT_CELL_M = 0.1


def _xy(record: dict, out_dir: Path):
    t = pq.read_table(Path(out_dir) / record["series"], columns=["x_m", "y_m"])
    return t.column("x_m").to_numpy(), t.column("y_m").to_numpy()


def heat_map(records, scenario, out_dir: Path, path: Path) -> Path:
    """How many runs passed through each 10 cm cell (each run counts once per cell, so standing
    still does not dominate), over the map with start zone and numbered waypoints."""
    fig, ax, (x0, x1, y0, y1) = map_axes(scenario)
    xe = np.arange(x0, x1 + HEAT_CELL_M, HEAT_CELL_M)
    ye = np.arange(y0, y1 + HEAT_CELL_M, HEAT_CELL_M)
    counts = np.zeros((len(xe) - 1, len(ye) - 1))
    for r in records:
        x, y = _xy(r, out_dir)
        # Densify the path to 2 cm so fast segments leave no gaps between cells.
        s = np.r_[0, np.cumsum(np.hypot(np.diff(x), np.diff(y)))]
        q = np.arange(0, s[-1] + 1e-9, 0.02) if s[-1] > 0 else np.zeros(1)
        h, _, _ = np.histogram2d(np.interp(q, s, x), np.interp(q, s, y), bins=[xe, ye])
        counts += h > 0
    shown = np.ma.masked_equal(counts.T, 0)
    im = ax.pcolormesh(xe, ye, shown, cmap="inferno_r", vmin=1, vmax=max(len(records), 1), zorder=1)
    draw_map(ax, scenario, agents=True)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    fig.colorbar(im, ax=ax, shrink=0.8, label="runs through the cell")
    layouts = sorted({r["spec"]["layout"] for r in records}, key=lambda s: (len(s), s))
    n_coll = sum(r["collisions"] > 0 for r in records)
    ax.set_title(f"Heat map of {len(records)} trajectories ({len(layouts)} layouts x "
                 f"{len(records) // max(len(layouts), 1)} runs): {n_coll} runs with a collision, "
                 f"{sum(bool(r['deadlock']) for r in records)} with a deadlock", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


def layout_trajectories(records, scenario, out_dir: Path, layout: str, path: Path) -> Path:
    fig, ax, (x0, x1, y0, y1) = map_axes(scenario)
    draw_map(ax, scenario, agents=True)
    colours = plt.get_cmap("viridis")(np.linspace(0, 1, max(len(records), 1)))
    for c, r in zip(colours, records):
        x, y = _xy(r, out_dir)
        ax.plot(x, y, color=c, lw=1.0, alpha=0.8, zorder=5)
        for e in r["collision_events"]:
            ax.plot(e["x_m"], e["y_m"], "x", color="tab:red", ms=9, mew=2.2, zorder=8)
        if r["outcome"] != "reached":
            ax.plot(x[-1], y[-1], "s", mfc="none", mec="tab:red", ms=8, zorder=8)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ok = sum(r["outcome"] == "reached" for r in records)
    ax.set_title(f"layout {layout}: {len(records)} runs, {ok} reached every waypoint, "
                 f"{sum(r['collisions'] > 0 for r in records)} with a collision "
                 f"(x: collision, square: where an unfinished run ended)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def metrics_comparison(summary: dict, path: Path) -> Path:
    groups = [(f"L{p['layout']}", p) for p in summary["per_layout"]]
    groups += [(name, g) for name, g in summary["baselines"].items()]
    names = [g[0] for g in groups]
    xs = np.arange(len(groups))
    fig, axes = plt.subplots(2, 4, figsize=(19, 7.5), layout="constrained")
    panels = [("runs_with_collision", "runs with a collision"), ("deadlocks", "runs with a deadlock"),
              ("timeouts", "runs that timed out"), ("waypoints_reached_fraction", "waypoints reached"),
              ("min_clearance_m", "minimum clearance [m]"), ("mean_clearance_m", "mean clearance [m]"),
              ("mean_time_s", "mean run time [s]")]
    for ax, (key, label) in zip(axes.flat, panels):
        vals = [g[1][key] for g in groups]
        colours = ["tab:blue" if n.startswith("L") else "tab:gray" for n in names]
        ax.bar(xs, vals, color=colours)
        ax.set_xticks(xs, names, rotation=45, fontsize=8)
        ax.set_title(label, fontsize=10)
        ax.grid(axis="y", alpha=0.3)
        if key in ("runs_with_collision", "deadlocks", "timeouts"):  # counts: from 0, whole numbers
            ax.set_ylim(0, max(1.0, 1.1 * max(vals, default=0)))
            ax.yaxis.set_major_locator(MaxNLocator(integer=True))
        else:
            ax.set_ylim(bottom=0)
    ax = axes.flat[7]
    bottom = np.zeros(len(groups))
    for key, colour in (("CA", "tab:red"), ("OA", "tab:orange"), ("RCF", "tab:green"), ("AFF", "tab:blue"),
                        ("input", "0.6"), ("blind", "k")):
        vals = np.array([g[1][f"mean_share_{key}"] for g in groups])
        ax.bar(xs, vals, bottom=bottom, color=colour, label=key)
        bottom += vals
    ax.set_xticks(xs, names, rotation=45, fontsize=8)
    ax.set_title("share of time each layer acted", fontsize=10)
    ax.legend(fontsize=7, ncol=1, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    sonar = f", {summary['sonar']}" if summary.get("sonar") else ""
    fig.suptitle(f"{summary.get('scenario', '')}: layouts (blue) and baselines (grey){sonar}", fontsize=11)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_figures(records: list[dict], scenario, out_dir: Path, sonar: str = "") -> list[Path]:
    from ..scenario import load_scenario
    from .report import summarise

    scenario = load_scenario(scenario)
    out_dir = Path(out_dir)
    fig_dir = out_dir / "figures"
    fig_dir.mkdir(parents=True, exist_ok=True)
    paper = [r for r in records if r["spec"]["variant"] == PAPER]
    written = [heat_map(paper, scenario, out_dir, fig_dir / "heatmap.png"),
               failure_map(paper, scenario, fig_dir / "failures.png")] if paper else []
    for lay in sorted({r["spec"]["layout"] for r in paper}, key=lambda s: (len(s), s)):
        rs = [r for r in paper if r["spec"]["layout"] == lay]
        written.append(layout_trajectories(rs, scenario, out_dir, lay, fig_dir / f"trajectories_layout-{lay}.png"))
    for variant in sorted({r["spec"]["variant"] for r in records} - {PAPER}):
        rs = [r for r in records if r["spec"]["variant"] == variant]
        written.append(layout_trajectories(rs, scenario, out_dir, variant, fig_dir / f"trajectories_{variant}.png"))
    written.append(metrics_comparison(summarise(records, {"scenario": scenario.name, "sonar": sonar}),
                                      fig_dir / "metrics.png"))
    return written
