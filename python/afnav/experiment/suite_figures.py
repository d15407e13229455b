"""Figures of a suite: per split, a sheet of floor thumbnails with every failing run's places
marked, and the metrics by difficulty level."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..plots.trajectory import draw_map  # noqa: E402
from ..plots._failure_map import failure_events  # noqa: E402
from .suite_report import failed  # noqa: E402

LEVEL_COLOURS = {"easy": "tab:green", "medium": "tab:orange", "hard": "tab:red"}


def floor_sheet(records: list[dict], scenarios: dict, floors: dict, split: str, path: Path, columns: int = 4) -> Path:
    """Every floor of ``split``: its map, and where its runs failed (x: contact, coloured by what
    was touched; square: a deadlock began; triangle: a run ended short of a waypoint)."""
    names = sorted(n for n, f in floors.items() if f["split"] == split)
    columns = max(min(columns, len(names)), 1)
    rows = math.ceil(len(names) / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(4.6 * columns, 4.4 * rows), squeeze=False)
    kinds = {"wall": "k", "circle": "tab:blue", "agent": "tab:purple"}
    kind_names = {"wall": "a wall or furniture", "circle": "a round object", "agent": "an agent"}
    for ax, name in zip(axes.flat, names):
        rs = [r for r in records if r["spec"]["floor"] == name]
        draw_map(ax, scenarios[name], agents=True, agent_labels=False)
        ev = failure_events(rs)
        for r in rs:
            for e in r.get("collision_events", []):
                ax.plot(e["x_m"], e["y_m"], "x", color=kinds.get(e.get("kind"), "tab:red"), ms=8, mew=2, zorder=8)
        for key, marker, colour in (("deadlocks", "s", "tab:red"), ("missed", "^", "tab:red")):
            if ev[key]:
                ax.plot([e["x_m"] for e in ev[key]], [e["y_m"] for e in ev[key]], marker, mfc="none", mec=colour,
                        ms=7, mew=1.4, zorder=8)
        f = floors[name]
        n_fail = sum(failed(r) for r in rs)
        ax.set_title(f"{name}\nindex {f['measured']['index']:.2f}, narrowest {f['measured']['narrowest_passage_m']:.2f} m:"
                     f" {n_fail} of {len(rs)} runs fail", fontsize=8, color=LEVEL_COLOURS.get(f["level"], "k"))
        ax.set_xlabel("")
        ax.set_ylabel("")
        ax.tick_params(labelsize=6)
    for ax in list(axes.flat)[len(names):]:
        ax.axis("off")
    handles = [plt.Line2D([], [], ls="", marker="x", color=c, mew=2, label=f"contact with {kind_names[k]}")
               for k, c in kinds.items()]
    handles += [plt.Line2D([], [], ls="", marker="s", mfc="none", mec="tab:red", label="deadlock began"),
                plt.Line2D([], [], ls="", marker="^", mfc="none", mec="tab:red", label="ended short of a waypoint")]
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=9, frameon=False)
    fig.suptitle(f"The suite's {split} split: {len(names)} floors, {len(records_of(records, names))} runs "
                 f"(title colour: easy, medium, hard)", fontsize=12)
    fig.tight_layout(rect=(0, 0.03, 1, 0.97))
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def records_of(records: list[dict], names) -> list[dict]:
    names = set(names)
    return [r for r in records if r["spec"]["floor"] in names]


def metrics_by_difficulty(summary: dict, path: Path) -> Path:
    """Per split and level: share of runs failing, with a contact (by kind), deadlocked, timed out,
    and the share of waypoints reached."""
    panels = [("failing_runs", "runs failing (any reason)", True), ("runs_with_collision", "runs with a contact", True),
              ("deadlocks", "runs with a deadlock", True), ("timeouts", "runs that timed out", True),
              ("waypoints_reached_fraction", "waypoints reached", False), ("contacts", "contacts per run, by kind", None)]
    splits = list(summary["splits"])
    levels = ["easy", "medium", "hard"]
    fig, axes = plt.subplots(2, 3, figsize=(13.0, 7.5), layout="constrained")
    axes = axes.ravel()
    width = 0.8 / max(len(splits), 1)
    for ax, (key, title, per_run) in zip(axes, panels):
        for i, split in enumerate(splits):
            pl = summary["splits"][split]["per_level"]
            xs = np.arange(len(levels)) + (i - (len(splits) - 1) / 2) * width
            if key == "contacts":
                bottom = np.zeros(len(levels))
                for k, c in (("contacts_wall", "0.3"), ("contacts_round", "tab:blue"), ("contacts_agent", "tab:purple")):
                    v = np.array([pl[lv][k] / pl[lv]["runs"] if lv in pl else 0.0 for lv in levels])
                    ax.bar(xs, v, width, bottom=bottom, color=c, edgecolor="w",
                           label=f"{k.split('_')[1]}" if i == 0 else None, hatch="//" if split == "test" else None)
                    bottom += v
                continue
            v = [(pl[lv][key] / pl[lv]["runs"] if per_run else pl[lv][key]) if lv in pl else 0.0 for lv in levels]
            ax.bar(xs, v, width, color=[LEVEL_COLOURS[lv] for lv in levels], edgecolor="k",
                   hatch="//" if split == "test" else None, label=split)
        ax.set_xticks(np.arange(len(levels)), levels)
        ax.set_title(title, fontsize=10)
        ax.grid(axis="y", alpha=0.3)
        if key != "contacts":
            ax.set_ylim(0, 1.05)
    axes[-1].legend(fontsize=8)
    axes[0].legend([plt.Rectangle((0, 0), 1, 1, fc="w", ec="k", hatch=h) for h in (None, "//")], ["train", "test"],
                   fontsize=8, loc="upper left")
    fig.suptitle(f"Suite by difficulty ({summary.get('sonar', '')}; plain bars train, hatched test)", fontsize=11)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def write_suite_figures(records, scenarios: dict, floors: dict, summary: dict, out_dir: Path) -> list[Path]:
    fig_dir = Path(out_dir) / "figures"
    fig_dir.mkdir(parents=True, exist_ok=True)
    written = [floor_sheet(records, scenarios, floors, split, fig_dir / f"floors_{split}.png")
               for split in summary["splits"]]
    written.append(metrics_by_difficulty(summary, fig_dir / "by_difficulty.png"))
    return written
