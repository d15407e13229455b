"""Where an experiment's runs failed, drawn on the map: contacts, deadlocks, runs short of a
waypoint, each labelled with its run (used by `afnav plot failures` and the experiment's figures)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .trajectory import draw_map, map_axes  # noqa: E402


def failure_events(records) -> dict:
    """Where the runs failed, from their records alone: every contact's point (`collision_events`,
    by what was touched), where every deadlock episode began (`deadlock_details`), and where every
    run that missed a waypoint ended (`missed_leg`). Each event carries its run's layout and seed."""
    out = {"contacts": [], "deadlocks": [], "missed": []}
    for r in records:
        run = f"L{r['spec']['layout']} s{r['spec']['seed']}"
        for e in r.get("collision_events", []):
            out["contacts"].append({"x_m": e["x_m"], "y_m": e["y_m"], "what": e.get("what", e.get("kind", "?")),
                                    "run": run})
        for d in r.get("deadlock_details", []):
            out["deadlocks"].append({"x_m": d["x_m"], "y_m": d["y_m"], "run": run})
        m = r.get("missed_leg")
        if m and r["waypoints_reached"] < r["waypoints_total"]:
            out["missed"].append({"x_m": m["x_m"], "y_m": m["y_m"], "run": run})
    return out


def labelled_events(ev: dict, spacing_m: float) -> list[dict]:
    """The events of failure_events that get a label: a run's contacts, then deadlocks, then its end
    short of a waypoint, each unless one of that run's labelled events lies within spacing_m, so a
    run that fails at two places is labelled at both."""
    labelled = []
    for key in ("contacts", "deadlocks", "missed"):
        for e in ev[key]:
            if all(o["run"] != e["run"] or np.hypot(o["x_m"] - e["x_m"], o["y_m"] - e["y_m"]) > spacing_m
                   for o in labelled):
                labelled.append(e)
    return labelled


def failure_map(records, scenario, path: Path, max_labels: int = 40, label_spacing_m: float = 0.6) -> Path:
    """The map with every failure of the runs where it happened: contacts (x, coloured by what was
    touched), the start of every deadlock episode (square), the end of every run that missed a
    waypoint (triangle), each labelled with its run (once per place: events of a run within
    label_spacing_m of one already labelled share its label) while at most max_labels runs failed."""
    ev = failure_events(records)
    fig, ax, (x0, x1, y0, y1) = map_axes(scenario)
    draw_map(ax, scenario, agents=True)
    whats = sorted({e["what"] for e in ev["contacts"]})
    colours = dict(zip(whats, plt.get_cmap("tab10")(np.arange(len(whats)) % 10)))
    for w in whats:
        pts = [e for e in ev["contacts"] if e["what"] == w]
        ax.plot([e["x_m"] for e in pts], [e["y_m"] for e in pts], "x", color=colours[w], ms=9, mew=2.2, zorder=8,
                label=f"contact with {w} ({len(pts)})")
    for key, marker, colour, label in (("deadlocks", "s", "tab:purple", "deadlock began"),
                                       ("missed", "^", "k", "run ended short of a waypoint")):
        if ev[key]:
            ax.plot([e["x_m"] for e in ev[key]], [e["y_m"] for e in ev[key]], marker, mfc="none", mec=colour,
                    ms=10, mew=1.8, zorder=8, label=f"{label} ({len(ev[key])})")
    labelled = labelled_events(ev, label_spacing_m)
    runs_failed = {e["run"] for e in labelled}
    if len(runs_failed) <= max_labels:
        # Each label goes to the lowest of the slots above its point whose box (about 0.8 x 0.22 m
        # at this size) overlaps none placed before it.
        placed = []
        for e in labelled:
            run = e["run"]
            lx = e["x_m"] + 0.08
            ly = next(e["y_m"] + 0.06 + 0.24 * k for k in range(50)
                      if all(abs(lx - px) > 0.85 or abs(e["y_m"] + 0.06 + 0.24 * k - py) > 0.23 for px, py in placed))
            placed.append((lx, ly))
            lifted = ly - e["y_m"] > 0.2  # a leader line back to its mark
            ax.annotate(run, (e["x_m"], e["y_m"]), xytext=(lx, ly), textcoords="data", fontsize=7, zorder=9,
                        bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.7},
                        arrowprops={"arrowstyle": "-", "lw": 0.5, "color": "0.45"} if lifted else None)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    if labelled:
        ax.legend(loc="lower right", fontsize=8, framealpha=0.9)
    failing = len({r["key"] for r in records if r["collisions"] > 0 or r["deadlock"]
                   or r["waypoints_reached"] < r["waypoints_total"]})
    ax.set_title(f"Where the runs failed: {failing} of {len(records)} runs, {len(ev['contacts'])} contacts, "
                 f"{len(ev['deadlocks'])} deadlock episodes, {len(ev['missed'])} runs short of a waypoint"
                 if failing else f"Where the runs failed: none of {len(records)} runs failed", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
