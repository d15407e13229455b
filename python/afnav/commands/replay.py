"""Replay a real eRTIS recording (CHIRP HDF5) through the layered controller.

Every frame of every acoustic sensor goes through the eRTIS processing (matched filter with the
recording's call, delay-and-sum over its microphones, envelope) into an energyscape; the
controller is stepped on them at the recording's frame rate, with the recorded odometry where the
file has it. Writes to --out what afnav run writes: series.parquet, summary.json, energyscapes.npz,
replay.png, and with --video run.mp4, with --mcap run.mcap (docs/ecosystem.md)."""

from __future__ import annotations

import json
import time
from pathlib import Path


def add_arguments(p) -> None:
    p.add_argument("recording", type=Path, help="a CHIRP HDF5 file (.h5)")
    p.add_argument("--out", required=True, type=Path, help="output folder")
    p.add_argument("--layout", default="recording",
                   help="the sensors' mounts: 'recording' (from each sensor's calibration/to_origin) or a layout "
                        "name with one mount per acoustic sensor [recording]")
    p.add_argument("--sensors", default=None, help="comma-separated acoustic sensor groups [all, by name]")
    p.add_argument("--v-in", type=float, default=None, dest="v_in_m_s",
                   help="constant input speed [m/s] instead of the odometry's motion (default without odometry: 0.2)")
    p.add_argument("--no-odometry", action="store_true", help="ignore the file's odometry")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="controller.KEY.PATH=VALUE",
                   help="change one controller value, e.g. --set controller.oa.threshold=0.08; repeatable")
    p.add_argument("--energyscapes-every", type=int, default=1, metavar="N",
                   help="keep every N-th frame's energyscapes (for the MCAP file and the video) [1]")
    p.add_argument("--video", action="store_true", help="also write run.mp4")
    p.add_argument("--mcap", action="store_true", help="also write run.mcap (ROS 2 messages, for Foxglove)")
    p.add_argument("--mcap-no-energyscapes", action="store_true", help="with --mcap: leave out energyscapes and images")


def _controller_table(overrides) -> dict:
    from ..scenario import apply_overrides, parse_override

    table: dict = {}
    for item in overrides:
        path, _ = parse_override(item)
        if path[0] != "controller" or len(path) < 2:
            raise ValueError(f"--set {item!r}: replay takes controller.* values only")
    return apply_overrides({"controller": table}, overrides).get("controller", {}) if overrides else table


def _video(rep, out: Path) -> Path:
    import types

    import numpy as np

    from .. import _core, world
    from ..plots._video import write_video

    class _NoMap:  # what the video's map panel asks of a scenario: nothing is known but the path
        def world_spec(self):
            return world.WorldSpec()

        def sensors(self):
            return [_core.SensorMount(0.0, 0.0, 0.0)]

        def start_zone(self):
            z = world.StartZone()
            z.x_min_m = z.x_max_m = z.y_min_m = z.y_max_m = 0.0
            return z

        def guidance_params(self):
            return world.GuidanceParams()

        waypoints_m = np.zeros((0, 2))

    s = rep.series
    raw = {"frames": rep.frames.images, "frame_ticks": rep.frames.ticks, "agent_x_m": np.zeros((len(s["t_s"]), 0)),
           "agent_y_m": np.zeros((len(s["t_s"]), 0)), "agent_heading_rad": np.zeros((len(s["t_s"]), 0))}
    result = types.SimpleNamespace(series=lambda: s, raw=raw, collisions=[], sensors=rep.mounts)
    pad = 1.5
    extent = (s["x_m"].min() - pad, s["x_m"].max() + pad, s["y_m"].min() - pad, s["y_m"].max() + pad)
    return write_video(_NoMap(), result, out / "run.mp4", fps=max(1, int(round(1.0 / rep.frame_period_s))),
                       extent_m=extent)


def main(args) -> int:
    import numpy as np

    from ..export import run_dir
    from ..plots import _replay
    from ..recordings.replay import replay

    if args.energyscapes_every < 0:
        raise ValueError(f"--energyscapes-every = {args.energyscapes_every}: must be >= 0")
    t0 = time.perf_counter()
    rep = replay(args.recording, layout=args.layout, sensors=args.sensors.split(",") if args.sensors else None,
                 controller=_controller_table(args.overrides), v_in_m_s=args.v_in_m_s,
                 use_odometry=not args.no_odometry, energyscapes_every=args.energyscapes_every, progress=True)
    wall_s = time.perf_counter() - t0
    out: Path = args.out
    out.mkdir(parents=True, exist_ok=True)
    s = rep.series
    layer = np.asarray(s["layer"]).astype(str)
    summary = {"recording": str(args.recording), "sensors": [list(m) for m in rep.mounts],
               "acoustic_sensors": rep.sensors, "layout": args.layout, "frames": int(len(s["t_s"])),
               "frame_period_s": rep.frame_period_s, "t0_unix_s": rep.t0_unix_s,
               "duration_s": float(s["t_s"][-1]) if len(s["t_s"]) else 0.0, "odometry": not args.no_odometry,
               "layer_shares": {k: float(np.mean(layer == k)) for k in sorted(set(layer))}, "wall_clock_s": wall_s,
               "waypoints_m": []}
    written = [run_dir.write_series(out, s)]
    (out / run_dir.SUMMARY).write_text(json.dumps(summary, indent=1))
    (out / run_dir.SCENARIO).unlink(missing_ok=True)  # no map: nothing of a scenario is known
    written.append(out / run_dir.SUMMARY)
    written.append(run_dir.write_frames(out, rep.frames))
    written.append(_replay.figure(s, rep.frames, rep.mounts, out / "replay.png",
                                  f"{args.recording.name}: {summary['frames']} frames at "
                                  f"{1 / rep.frame_period_s:.1f} Hz, {len(rep.sensors)} sonar(s), layout {args.layout}"))
    if args.video:
        written.append(_video(rep, out))
    if args.mcap:
        from ..export.mcap_writer import write_mcap

        run = run_dir.load_run(out, frames=False)  # the frames are in memory already
        run.frames = rep.frames
        counts = write_mcap(out / "run.mcap", run, energyscapes=not args.mcap_no_energyscapes)
        written.append(out / "run.mcap")
        print(f"run.mcap: {sum(counts.values())} messages on {len(counts)} topics")
    print(f"{args.recording.name}: {summary['frames']} frames replayed in {wall_s:.1f} s; layers "
          + ", ".join(f"{k} {v:.0%}" for k, v in summary["layer_shares"].items()))
    for p in written:
        print(p)
    return 0
