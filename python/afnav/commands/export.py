"""Export a run folder (afnav run, afnav replay) to the robotics ecosystem: an MCAP file for Foxglove.

The file has ROS 2 message encodings (no ROS installation needed), REP-103 frames and REP-105
names (map -> odom -> base_link -> sonar_<i>): /tf, /odom, /cmd_vel, /guidance, /layer, /agents,
/map, /map_markers, /waypoints and, when the run recorded energyscapes, /sonar_<i>/energyscape
(rtis_msgs/msg/Energyscape), /sonar_<i>/image (32FC1) and /sonar_<i>/echoes (PointCloud2).
See docs/ecosystem.md."""

from __future__ import annotations

from pathlib import Path


def add_arguments(p) -> None:
    p.add_argument("run_dir", type=Path, help="a run folder (series.parquet, summary.json, ...)")
    p.add_argument("--mcap", required=True, type=Path, metavar="FILE.mcap", help="the MCAP file to write")
    p.add_argument("--no-energyscapes", action="store_true",
                   help="leave out the energyscape and image topics (keep the echoes): a far smaller file")


def main(args) -> int:
    from ..export.mcap_writer import write_mcap
    from ..export.run_dir import load_run

    run = load_run(args.run_dir)
    counts = write_mcap(args.mcap, run, energyscapes=not args.no_energyscapes, progress=True)
    size_mb = args.mcap.stat().st_size / 1e6
    print(f"{args.mcap}: {sum(counts.values())} messages on {len(counts)} topics, {size_mb:.1f} MB")
    for topic, n in counts.items():
        print(f"  {topic}: {n}")
    return 0
