"""Run one scenario from a seed: time series, summary, trajectory figure, optional video.

Writes to --out: series.parquet (one row per 0.1 s tick: t, pose, speeds, command, guidance input,
active layer, clearance), summary.json (outcome, collisions, reached waypoints, clearance, time,
path length), trajectory.png (the run over the map) and, with --video, run.gif (map, robot, sensors,
agents, active layer and every sonar's energyscape)."""

from __future__ import annotations

import json
import time
from pathlib import Path


def add_arguments(p) -> None:
    p.add_argument("scenario", help="scenario: a shipped name (straight_corridor, t_junction, ...) or a TOML path")
    p.add_argument("--seed", type=int, default=0, help="seed of the start pose and the sonar noise [0]")
    p.add_argument("--out", required=True, type=Path, help="output folder")
    p.add_argument("--fast", action="store_true", default=None, help="fast sonar path instead of the full chain")
    p.add_argument("--layout", default=None, help="sensor layout (Table I name) instead of the scenario's")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY.PATH=VALUE",
                   help="change one scenario value (TOML), e.g. --set controller.memory.horizon_s=0; repeatable")
    p.add_argument("--guidance-only", action="store_true", help="the guidance law alone: no sonar, no layers")
    p.add_argument("--timeout", type=float, default=None, help="simulated-time limit [s] (default: the scenario's)")
    p.add_argument("--stop-on-collision", action="store_true", default=None, help="end the run at its first collision")
    p.add_argument("--video", action="store_true", help="also write run.gif")
    p.add_argument("--video-every", type=int, default=5, help="one video frame every N ticks [5]")


def main(args) -> int:
    import numpy as np
    import pyarrow as pa
    import pyarrow.parquet as pq

    from ..plots import trajectory
    from ..scenario import load_scenario, run_scenario

    sc = load_scenario(args.scenario, args.overrides)
    t0 = time.perf_counter()
    result = run_scenario(sc, seed=args.seed, fast=args.fast, layout=args.layout, reactive=not args.guidance_only,
                          timeout_s=args.timeout, stop_on_collision=args.stop_on_collision,
                          record_every_ticks=args.video_every if args.video else 0)
    wall_s = time.perf_counter() - t0
    out: Path = args.out
    out.mkdir(parents=True, exist_ok=True)
    series = result.series()
    pq.write_table(pa.table({k: np.asarray(v) for k, v in series.items()}), out / "series.parquet")
    summary = result.summary()
    summary["scenario_source"] = sc.source
    summary["wall_clock_s"] = wall_s
    summary["real_time_factor"] = result.duration_s / wall_s if wall_s > 0 else None
    (out / "summary.json").write_text(json.dumps(summary, indent=1))
    written = [out / "series.parquet", out / "summary.json", trajectory.figure(sc, series, summary, out / "trajectory.png")]
    if args.video:
        from ..plots._video import write_video

        written.append(write_video(sc, result, out / "run.gif"))
    print(f"{sc.name} seed {args.seed}: {result.outcome}, {len(result.collisions)} collisions, "
          f"{len(result.reached_waypoints)}/{len(sc.waypoints_m)} waypoints, {result.duration_s:.1f} s simulated in "
          f"{wall_s:.1f} s, min clearance {result.min_clearance_m:.3f} m")
    for p in written:
        print(p)
    return 0
