"""Write a CHIRP HDF5 recording of a simulated drive, to try `afnav replay` without a real file.

    python examples/replay_demo/replay_demo.py --out demo.h5 [--frames 60]
    afnav replay demo.h5 --out replay-demo --mcap --video

An eRTIS (v3D1 array, the eRTIS call, 450 kHz) on a robot driving at 0.25 m/s, 5 captures a second,
down a 2 m corridor with a door gap on the left and a pillar ahead (afnav.sonar.corridor_scene);
each capture is the simulator's 32 microphone signals of the scene seen from the robot's pose, and
the robot's odometry is recorded beside them, in the layout Cosys-Lab's datasets use.
"""

import argparse
import math
import sys
from pathlib import Path

import numpy as np

import afnav
from afnav import recordings


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", type=Path, required=True, help="the .h5 file to write")
    p.add_argument("--frames", type=int, default=60, help="captures, 5 a second [60]")
    args = p.parse_args(argv)
    sim = afnav.sonar.ErtisSimulator(noise_std=0.01)
    scene = afnav.sonar.corridor_scene()
    n, period, speed = args.frames, 0.2, 0.25
    t = 1_767_225_600.0 + period * np.arange(n)          # Unix time
    x = -2.0 + speed * period * np.arange(n)
    y = np.full(n, -0.3)
    signals = np.stack([sim.mic_signals(scene=scene, sensor_pose=(x[k], y[k], 0.0), noise_seed=k).T for k in range(n)])
    odometry = {"t_s": t, "position": np.column_stack([x, y, np.zeros(n)]),
                "orientation": np.tile([0.0, 0.0, math.sin(0.0), math.cos(0.0)], (n, 1))}
    recordings.write_chirp(args.out, signals, t, afnav.sonar.load_microphones(), sim.call, sim.fs_hz,
                           odometry=odometry)
    print(f"{args.out}: {n} captures of {signals.shape[2]} channels x {signals.shape[1]} samples, "
          f"{args.out.stat().st_size / 1e6:.0f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
