"""Run one scenario from a seed: time series, summary, trajectory figure, optional video and MCAP.

Writes to --out: series.parquet (one row per 0.1 s tick: t, pose, speeds, command, guidance input,
active layer, clearance, the agents' poses), summary.json (outcome, collisions, reached waypoints,
clearance, time, path length), scenario.json (the scenario as run), trajectory.png (the run over the
map); with --video, run.mp4 (map, robot, sensors, agents, active layer and every sonar's
energyscape; --video-format gif for run.gif); with --mcap, run.mcap (ROS 2 messages for Foxglove,
docs/ecosystem.md) and energyscapes.npz (the sonar images it was made from)."""

from __future__ import annotations

import dataclasses
import json
import math
import time
from pathlib import Path

import numpy as np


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
    p.add_argument("--video", action="store_true", help="also write run.mp4")
    p.add_argument("--video-every", type=int, default=5, help="one video frame every N ticks [5]")
    p.add_argument("--video-format", choices=("mp4", "gif"), default="mp4", help="video container [mp4]")
    p.add_argument("--mcap", action="store_true", help="also write run.mcap (ROS 2 messages, for Foxglove)")
    p.add_argument("--energyscapes-every", type=int, default=2, metavar="N",
                   help="with --mcap: the sonar topics (energyscapes, images, echoes) every N ticks; 0 = none [2]")
    p.add_argument("--mcap-no-energyscapes", action="store_true",
                   help="with --mcap: leave out the energyscape and image topics (keep the echoes): a far smaller file")


def echo_threshold(sc) -> float:
    """T_OA of the scenario's controller: the echo topics show the cells above it."""
    from ..control import params_from_dict

    return float(params_from_dict(sc.controller_params, where="controller").oa.threshold)


def sonar_grid(sc):
    """The energyscape grid of the scenario's sonar (its blind range, if set)."""
    from .. import _core
    from ..sonar import blind_range_grid

    blind = sc.sonar_params.get("blind_range_m")
    return blind_range_grid(blind) if blind is not None else _core.PolarGrid()


def _frames_every(result, every: int):
    """The recorded frames whose tick is a multiple of ``every``: (ticks, frames)."""
    ticks = np.asarray(result.raw["frame_ticks"], dtype=np.int64)
    frames = np.asarray(result.raw["frames"])
    keep = ticks % every == 0 if len(ticks) else np.zeros(0, bool)
    if keep.all():
        return ticks, frames  # no copy: the frames are the bulk of a run's memory
    return ticks[keep], frames[keep]


def main(args) -> int:
    from ..export import run_dir
    from ..plots import trajectory
    from ..scenario import load_scenario, run_scenario

    if args.video and args.video_every < 1:
        raise ValueError(f"--video-every = {args.video_every}: must be >= 1")
    if args.energyscapes_every < 0:
        raise ValueError(f"--energyscapes-every = {args.energyscapes_every}: must be >= 0 (0: no sonar topics)")
    sc = load_scenario(args.scenario, args.overrides)
    es_every = args.energyscapes_every if args.mcap else 0
    record_every = math.gcd(args.video_every if args.video else 0, es_every)
    pool = 8
    t0 = time.perf_counter()
    result = run_scenario(sc, seed=args.seed, fast=args.fast, layout=args.layout, reactive=not args.guidance_only,
                          timeout_s=args.timeout, stop_on_collision=args.stop_on_collision,
                          record_every_ticks=record_every, record_range_pool=pool)
    wall_s = time.perf_counter() - t0
    out: Path = args.out
    out.mkdir(parents=True, exist_ok=True)
    series = result.series()
    agents = run_dir.agent_columns(result.agent_series())
    written = [run_dir.write_series(out, {**series, **agents})]
    summary = result.summary()
    summary["scenario_source"] = sc.source
    summary["wall_clock_s"] = wall_s
    summary["real_time_factor"] = result.duration_s / wall_s if wall_s > 0 else None
    (out / run_dir.SUMMARY).write_text(json.dumps(summary, indent=1))
    (out / run_dir.SCENARIO).write_text(json.dumps({"name": sc.name, **sc.data}, indent=1))
    written += [out / run_dir.SUMMARY, out / run_dir.SCENARIO,
                trajectory.figure(sc, series, summary, out / "trajectory.png")]
    if args.video:
        from ..plots._video import write_video

        ticks, frames = _frames_every(result, args.video_every)
        view = dataclasses.replace(result, raw={**result.raw, "frame_ticks": ticks, "frames": frames})
        written.append(write_video(sc, view, out / f"run.{args.video_format}"))
    recorded = None
    if args.mcap and es_every and result.sensors:
        ticks, frames = _frames_every(result, es_every)
        grid = sonar_grid(sc)
        recorded = run_dir.Frames(ticks=ticks, images=frames, ranges_m=run_dir.pooled_ranges_m(grid.ranges_m, pool),
                                  azimuths_rad=np.asarray(grid.azimuths_rad), echo_threshold=echo_threshold(sc),
                                  range_pool=pool)
        written.append(run_dir.write_frames(out, recorded))
    else:
        (out / run_dir.ENERGYSCAPES).unlink(missing_ok=True)  # an earlier run's: afnav export must not use it
    if args.mcap:
        from ..export.mcap_writer import write_mcap

        run = run_dir.load_run(out, frames=False)  # the frames are in memory already: not read again
        run.frames = recorded
        counts = write_mcap(out / "run.mcap", run, energyscapes=not args.mcap_no_energyscapes)
        written.append(out / "run.mcap")
        print(f"run.mcap: {sum(counts.values())} messages on {len(counts)} topics, "
              f"{(out / 'run.mcap').stat().st_size / 1e6:.1f} MB")
    print(f"{sc.name} seed {args.seed}: {result.outcome}, {len(result.collisions)} collisions, "
          f"{len(result.reached_waypoints)}/{len(sc.waypoints_m)} waypoints, {result.duration_s:.1f} s simulated in "
          f"{wall_s:.1f} s, min clearance {result.min_clearance_m:.3f} m")
    for p in written:
        print(p)
    return 0
