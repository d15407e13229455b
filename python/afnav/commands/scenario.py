"""Make and check scenario files: generate a floor, import a ROS map, check a scenario, rasterise one.

  afnav scenario generate --seed S --out FILE.toml [--difficulty easy|medium|hard]
  afnav scenario import-map MAP.yaml --out FILE.toml [--start x,y[,heading_deg]] [--waypoints "x,y;x,y"]
  afnav scenario check FILE.toml             (feasibility and measured difficulty)
  afnav scenario to-map FILE.toml --out MAP.yaml [--resolution 0.05]

Generated and imported floors are checked feasible before they are written (docs/suite.md)."""

from __future__ import annotations

import json
from pathlib import Path


def add_arguments(p) -> None:
    sub = p.add_subparsers(dest="action", required=True, metavar="ACTION")
    g = sub.add_parser("generate", help="write a procedurally generated floor (feasible, same seed = same file)")
    g.add_argument("--seed", type=int, required=True, help="generator seed (>= 0)")
    g.add_argument("--difficulty", default="medium", choices=["easy", "medium", "hard"], help="level [medium]")
    g.add_argument("--out", required=True, type=Path, help="scenario file to write (.toml)")
    m = sub.add_parser("import-map", help="turn a ROS map_server map (YAML + PGM/PNG) into a scenario")
    m.add_argument("map", type=Path, help="the map's YAML file")
    m.add_argument("--out", required=True, type=Path, help="scenario file to write (.toml)")
    m.add_argument("--start", default=None, help="start zone centre x,y[,heading_deg] (default: MAP.route.toml)")
    m.add_argument("--waypoints", default=None, help='waypoints "x,y;x,y;..." (default: MAP.route.toml)')
    m.add_argument("--route", type=Path, default=None, help="TOML with waypoints and [start] [MAP.route.toml]")
    m.add_argument("--tolerance", type=float, default=None, help="wall simplification tolerance [m] [half a cell]")
    m.add_argument("--layout", default="2", help="sensor layout written into the scenario [2]")
    c = sub.add_parser("check", help="is the scenario's task possible? its measured difficulty")
    c.add_argument("scenario", help="scenario name or TOML path")
    t = sub.add_parser("to-map", help="rasterise a scenario's static map as a ROS map_server map")
    t.add_argument("scenario", help="scenario name or TOML path")
    t.add_argument("--out", required=True, type=Path, help="map YAML to write (a PGM is written beside it)")
    t.add_argument("--resolution", type=float, default=0.05, help="cell size [m] [0.05]")


def _write(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)


def main(args) -> int:
    from ..floors import feasibility, rosmap
    from ..floors.generate import generate, to_toml
    from ..floors.import_map import import_map, parse_start, parse_waypoints
    from ..floors.toml_out import dumps
    from ..scenario import load_scenario

    if args.action == "generate":
        data = generate(args.seed, args.difficulty)
        _write(args.out, to_toml(data))
        print(f"{args.out}: {data['description']}")
        print(json.dumps(data["floor"]["measured"]))
    elif args.action == "import-map":
        data = import_map(args.map, start=parse_start(args.start) if args.start else None,
                          waypoints=parse_waypoints(args.waypoints) if args.waypoints else None,
                          route_toml=args.route, tolerance_m=args.tolerance, layout=args.layout)
        _write(args.out, dumps(data, [f"Imported by: afnav scenario import-map {args.map.name}"]))
        print(f"{args.out}: {len(data['world']['walls'])} walls, {len(data['waypoints'])} waypoints")
        print(json.dumps(data["floor"]["measured"]))
    elif args.action == "check":
        res = feasibility.check(load_scenario(args.scenario))
        if not res.ok:
            print("\n".join(f"infeasible: {p}" for p in res.problems))
            return 1
        print(f"{args.scenario}: feasible")
        print(json.dumps(res.difficulty.as_dict()))
    else:
        paths = rosmap.write_map(rosmap.from_scenario(load_scenario(args.scenario), args.resolution), args.out)
        print("\n".join(map(str, paths)))
    return 0
