"""Where the runs of one or more `afnav experiment` folders failed, over the map.

    afnav plot failures out/paper out/paper-16 --out figures/failures.png

The paper variant's records of every folder (their runs/paper/*/*.json) drawn by
afnav.plots._failure_map.failure_map: every contact by what was touched, where every deadlock
episode began, where every run that missed a waypoint ended. The folders must be of one scenario
(their summary.json says which, with its --set changes); a run in several folders counts once.
"""

from __future__ import annotations

import json
from pathlib import Path


def add_arguments(p) -> None:
    p.add_argument("dirs", nargs="+", type=Path, help="experiment folders (each with summary.json and runs/)")
    p.add_argument("--out", required=True, type=Path, help="output PNG")


def read_records(dirs) -> tuple[list[dict], str, list[str]]:
    """The paper variant's records of every folder (one per run key, the first folder's if several
    have it), the scenario's name and its --set changes; a folder that is not an experiment, or
    folders of different scenarios, raise naming the folder."""
    records: dict[str, dict] = {}
    scenario = None
    for d in dirs:
        path = Path(d) / "summary.json"
        if not path.is_file():
            raise FileNotFoundError(f"{d}: no summary.json (not an `afnav experiment` folder, or not reported yet)")
        s = json.loads(path.read_text())
        this = (s.get("scenario", "?"), tuple(s.get("overrides") or []))
        if scenario is not None and this[0] != scenario[0]:
            raise ValueError(f"{d}: scenario {this[0]!r}, but {dirs[0]} has {scenario[0]!r}: one map per scenario")
        scenario = scenario or this
        for f in sorted((Path(d) / "runs" / "paper").glob("*/seed-*.json")):
            r = json.loads(f.read_text())
            records.setdefault(r["key"], r)
    return list(records.values()), scenario[0], list(scenario[1])


def main(args) -> int:
    from ._failure_map import failure_map
    from ..scenario import load_scenario

    records, name, overrides = read_records(args.dirs)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    failure_map(records, load_scenario(name, overrides), args.out)
    print(f"{len(records)} runs of {name}; wrote {args.out}")
    return 0
