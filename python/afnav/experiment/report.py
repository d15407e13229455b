"""Tables and summary of an experiment: per-run table, per-layout table, summary.json."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np

from .failures import explain, failures_markdown
from .plan import PAPER

RUN_COLUMNS = ["variant", "layout", "seed", "outcome", "collisions", "min_clearance_m", "mean_clearance_m",
               "waypoints_reached", "waypoints_total", "time_s", "path_length_m", "deadlock", "stalled",
               "share_CA", "share_OA", "share_RCF", "share_AFF", "share_input", "share_blind"]


def run_rows(records: list[dict]) -> list[dict]:
    return [{"variant": r["spec"]["variant"], "layout": r["spec"]["layout"], "seed": r["spec"]["seed"],
             **{k: r[k] for k in RUN_COLUMNS[3:]}} for r in records]


def group_figures(records: list[dict]) -> dict:
    """The summary figures of a group of runs."""
    n = len(records)
    wp_reached = sum(r["waypoints_reached"] for r in records)
    wp_total = sum(r["waypoints_total"] for r in records)
    clear = [r["min_clearance_m"] for r in records if math.isfinite(r["min_clearance_m"])]
    return {
        "runs": n,
        "runs_with_collision": sum(r["collisions"] > 0 for r in records),
        "collisions": sum(r["collisions"] for r in records),
        "deadlocks": sum(bool(r["deadlock"]) for r in records),
        "stalls": sum(bool(r["stalled"]) for r in records),
        "timeouts": sum(r["outcome"] == "timeout" for r in records),
        "runs_all_waypoints": sum(r["waypoints_reached"] == r["waypoints_total"] for r in records),
        "waypoints_reached_fraction": wp_reached / wp_total if wp_total else float("nan"),
        "min_clearance_m": min(clear) if clear else float("nan"),
        "mean_clearance_m": float(np.mean([r["mean_clearance_m"] for r in records])) if n else float("nan"),
        "mean_time_s": float(np.mean([r["time_s"] for r in records])) if n else float("nan"),
        "mean_path_length_m": float(np.mean([r["path_length_m"] for r in records])) if n else float("nan"),
        **{f"mean_share_{k}": float(np.mean([r[f"share_{k}"] for r in records])) if n else float("nan")
           for k in ("CA", "OA", "RCF", "AFF", "input", "blind")},
    }


def summarise(records: list[dict], meta: dict) -> dict:
    paper = [r for r in records if r["spec"]["variant"] == PAPER]
    layouts = sorted({r["spec"]["layout"] for r in paper}, key=lambda s: (len(s), s))
    per_layout = [{"layout": lay, **group_figures([r for r in paper if r["spec"]["layout"] == lay])} for lay in layouts]
    baselines = {}
    for variant in sorted({r["spec"]["variant"] for r in records} - {PAPER}):
        baselines[variant] = group_figures([r for r in records if r["spec"]["variant"] == variant])
    failing = [{"key": r["key"], "outcome": r["outcome"], "collisions": r["collisions"], "deadlock": r["deadlock"],
                "waypoints_reached": r["waypoints_reached"], "waypoints_total": r["waypoints_total"],
                "collision_events": r["collision_events"][:5], "why": explain(r)}
               for r in paper if r["collisions"] or r["deadlock"] or r["waypoints_reached"] < r["waypoints_total"]]
    return {**meta, **group_figures(paper), "per_layout": per_layout, "baselines": baselines, "failing_runs": failing}


def bar_verdict(summary: dict, failures_path: str, max_listed: int = 10) -> list[str]:
    """The paper's bar (no collision, no deadlock, every waypoint reached) as printed lines: met by
    every run, or how many runs fail and, for the first max_listed of them, what failed."""
    n, failing = summary["runs"], summary["failing_runs"]
    head = "the paper's bar (no collision, no deadlock, every waypoint reached):"
    if not failing:
        return [f"{head} met by all {n} runs"]
    lines = [f"{head} {len(failing)} of {n} runs fail; why, run by run: {failures_path}"]
    for f in failing[:max_listed]:
        what = []
        if f["collisions"]:
            what.append(f"{f['collisions']} contact{'s' if f['collisions'] != 1 else ''}")
        if f["deadlock"]:
            what.append("a deadlock")
        if f["waypoints_reached"] < f["waypoints_total"]:
            what.append(f"{f['waypoints_reached']} of {f['waypoints_total']} waypoints ({f['outcome']})")
        lines.append(f"  {f['key']}: {', '.join(what)}")
    if len(failing) > max_listed:
        lines.append(f"  ... and {len(failing) - max_listed} more")
    return lines


def _fmt(v) -> str:
    if isinstance(v, float):
        return "nan" if math.isnan(v) else f"{v:.3g}" if abs(v) < 1000 else f"{v:.0f}"
    return str(v)


def markdown_table(rows: list[dict], columns: list[str]) -> str:
    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(_fmt(r[c]) for c in columns) + " |" for r in rows]
    return "\n".join(lines) + "\n"


LAYOUT_COLUMNS = ["layout", "runs", "runs_with_collision", "collisions", "deadlocks", "timeouts",
                  "waypoints_reached_fraction", "min_clearance_m", "mean_clearance_m", "mean_time_s",
                  "mean_path_length_m", "mean_share_CA", "mean_share_OA", "mean_share_RCF", "mean_share_AFF",
                  "mean_share_input", "mean_share_blind"]


def write_run_table(rows: list[dict], columns: list[str], out_dir: Path) -> list[Path]:
    """The per-run table as runs.csv and, the same table typed, runs.parquet."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    with open(out_dir / "runs.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=columns)
        w.writeheader()
        w.writerows(rows)
    pq.write_table(pa.Table.from_pylist(rows), out_dir / "runs.parquet")
    return [out_dir / "runs.csv", out_dir / "runs.parquet"]


def write_tables(records: list[dict], summary: dict, out_dir: Path) -> list[Path]:
    out_dir = Path(out_dir)
    rows = run_rows(records)
    write_run_table(rows, RUN_COLUMNS, out_dir)
    (out_dir / "summary.json").write_text(json.dumps(summary, indent=1))
    md = ["# Per-layout results\n", markdown_table(summary["per_layout"], LAYOUT_COLUMNS)]
    if summary["baselines"]:
        md += ["\n# Baselines (same scenario and seeds)\n",
               markdown_table([{"layout": k, **v} for k, v in summary["baselines"].items()], LAYOUT_COLUMNS)]
    md += ["\n# All paper-variant runs\n", markdown_table([r for r in rows if r["variant"] == PAPER], RUN_COLUMNS)]
    (out_dir / "per_layout.md").write_text("".join(md))
    (out_dir / "failures.md").write_text(failures_markdown([r for r in records if r["spec"]["variant"] == PAPER]))
    return [out_dir / "runs.csv", out_dir / "runs.parquet", out_dir / "summary.json", out_dir / "per_layout.md",
            out_dir / "failures.md"]
