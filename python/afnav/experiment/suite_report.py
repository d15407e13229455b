"""Tables and summary of a suite: runs.csv and runs.parquet, per_floor.md, per_layout.md, failures.md, summary.json
(the same totals as ``experiment paper``, per split, per difficulty level and per layout)."""

from __future__ import annotations

import json
from pathlib import Path

from .failures import explain, failures_markdown
from .report import LAYOUT_COLUMNS, group_figures, markdown_table, write_run_table

SUITE_COLUMNS = ["split", "floor", "level", "layout", "seed", "outcome", "collisions", "contacts_wall",
                 "contacts_round", "contacts_agent", "deadlock", "waypoints_reached", "waypoints_total",
                 "min_clearance_m", "mean_clearance_m", "time_s", "path_length_m", "share_CA", "share_OA",
                 "share_RCF", "share_AFF", "share_input", "share_blind"]
FLOOR_COLUMNS = ["floor", "level", "index", "narrowest_passage_m", "tortuosity", "agents", "doors", "runs",
                 "runs_with_collision", "contacts_wall", "contacts_round", "contacts_agent", "deadlocks", "timeouts",
                 "waypoints_reached_fraction"]


def failed(r: dict) -> bool:
    return bool(r["collisions"] or r["deadlock"] or r["waypoints_reached"] < r["waypoints_total"])


def _figures(records: list[dict]) -> dict:
    g = group_figures(records)
    for k in ("contacts_wall", "contacts_round", "contacts_agent"):
        g[k] = sum(r[k] for r in records)
    g["failing_runs"] = sum(failed(r) for r in records)
    return g


def summarise_suite(records: list[dict], floors: dict, meta: dict) -> dict:
    """``floors``: floor name -> {"split", "level", "measured"} (its difficulty record)."""
    def of(rs, key, value):
        return [r for r in rs if floors[r["spec"]["floor"]][key] == value]

    splits = {}
    order = ("train", "test", "added")
    for split in sorted({f["split"] for f in floors.values()}, key=lambda s: (order.index(s) if s in order else 9, s)):
        rs = of(records, "split", split)
        if not rs:
            continue
        layouts = sorted({r["spec"]["layout"] for r in rs}, key=lambda s: (len(s), s))
        names = sorted({r["spec"]["floor"] for r in rs})
        splits[split] = {
            **_figures(rs),
            "per_level": {lv: _figures(of(rs, "level", lv)) for lv in ("easy", "medium", "hard") if of(rs, "level", lv)},
            "per_layout": [{"layout": lay, **_figures([r for r in rs if r["spec"]["layout"] == lay])} for lay in layouts],
            "per_floor": [{"floor": n, "level": floors[n]["level"], **floors[n]["measured"],
                           **_figures([r for r in rs if r["spec"]["floor"] == n])} for n in names],
        }
    failing = [{"key": r["key"], "outcome": r["outcome"], "collisions": r["collisions"],
                "contacts_wall": r["contacts_wall"], "contacts_round": r["contacts_round"],
                "contacts_agent": r["contacts_agent"], "deadlock": r["deadlock"],
                "waypoints_reached": r["waypoints_reached"], "waypoints_total": r["waypoints_total"], "why": explain(r)}
               for r in records if failed(r)]
    return {**meta, **_figures(records), "per_level": {lv: _figures([r for r in records if floors[r["spec"]["floor"]]["level"] == lv])
                                                      for lv in ("easy", "medium", "hard")
                                                      if any(floors[r["spec"]["floor"]]["level"] == lv for r in records)},
            "splits": splits, "failing_runs": failing}


def run_rows(records: list[dict], floors: dict) -> list[dict]:
    rows = []
    for r in records:
        f = floors[r["spec"]["floor"]]
        rows.append({"split": f["split"], "floor": r["spec"]["floor"], "level": f["level"],
                     "layout": r["spec"]["layout"], "seed": r["spec"]["seed"],
                     **{k: r[k] for k in SUITE_COLUMNS[5:]}})
    return rows


def write_suite_tables(records: list[dict], floors: dict, summary: dict, out_dir: Path) -> list[Path]:
    out_dir = Path(out_dir)
    tables = write_run_table(run_rows(records, floors), SUITE_COLUMNS, out_dir)
    (out_dir / "summary.json").write_text(json.dumps(summary, indent=1))
    floor_md, layout_md = [], []
    level_cols = ["level"] + [c for c in LAYOUT_COLUMNS[1:7]] + ["contacts_wall", "contacts_round", "contacts_agent"]
    for split, s in summary["splits"].items():
        floor_md += [f"# {split} split: per floor\n\n", markdown_table(s["per_floor"], FLOOR_COLUMNS),
                     f"\n# {split} split: per difficulty level\n\n",
                     markdown_table([{"level": k, **v} for k, v in s["per_level"].items()], level_cols), "\n"]
        layout_md += [f"# {split} split: per layout\n\n",
                      markdown_table(s["per_layout"], LAYOUT_COLUMNS[:7] + ["contacts_wall", "contacts_round",
                                                                            "contacts_agent"] + LAYOUT_COLUMNS[7:]),
                      "\n"]
    (out_dir / "per_floor.md").write_text("".join(floor_md))
    (out_dir / "per_layout.md").write_text("".join(layout_md))
    (out_dir / "failures.md").write_text(failures_markdown(records))
    return tables + [out_dir / n for n in ("summary.json", "per_floor.md", "per_layout.md", "failures.md")]
