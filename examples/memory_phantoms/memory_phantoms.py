"""How many of the echo memory's points are phantoms: points more than 0.1 m off every wall, circle
and agent of the office floor (docs/controller.md, "Sidelobe ghosts"), over a window of one run.

    python examples/memory_phantoms/memory_phantoms.py --layout 8 --seed 7 --from 125 --to 150
    python examples/memory_phantoms/memory_phantoms.py --layout 8 --seed 7 --from 125 --to 150 \\
        --set controller.memory.ghost_margin=1.5

Prints the share and a histogram of the points' distance to the nearest object (0.1 m bins).
Truth: the map's exact geometry (segments, circles, agents' poses of that tick; agents as discs of
their radius, an AGV of its half diagonal).
"""

import argparse

import numpy as np

from afnav.scenario import load_scenario, run_scenario


def distance_to_map(points, walls, circles, agents):
    """Distance [m] of each point (n, 2) to the nearest wall segment, circle or agent disc."""
    a, b = walls[:, :2], walls[:, 2:]
    ab = b - a
    t = np.clip(((points[:, None] - a[None]) * ab[None]).sum(-1) / (ab * ab).sum(-1)[None], 0.0, 1.0)
    d = np.linalg.norm(points[:, None] - (a[None] + t[..., None] * ab[None]), axis=-1).min(axis=1)
    if len(circles):
        d = np.minimum(d, (np.linalg.norm(points[:, None] - circles[None, :, :2], axis=-1) - circles[None, :, 2]).min(1))
    for (x, y, r) in agents:
        d = np.minimum(d, np.linalg.norm(points - [x, y], axis=1) - r)
    return d


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--layout", default="8")
    p.add_argument("--seed", type=int, default=7)
    p.add_argument("--from", dest="t0", type=float, default=125.0, help="window start [s]")
    p.add_argument("--to", dest="t1", type=float, default=150.0, help="window end [s]")
    p.add_argument("--fast", action="store_true", help="the sonar's fast path")
    p.add_argument("--set", action="append", default=[], help="KEY=VALUE scenario override")
    args = p.parse_args()
    sc = load_scenario("office", args.set)
    r = run_scenario(sc, seed=args.seed, layout=args.layout, fast=args.fast, timeout_s=args.t1,
                     record_obstacle_points=True)
    ws = sc.world_spec()
    walls, circles = np.asarray(ws.walls_m), np.asarray(ws.circles_m)
    radii = [a.radius_m if a.shape == "circle" else 0.5 * np.hypot(a.length_m, a.width_m) for a in ws.agents]
    t = np.asarray(r.raw["t_s"])
    ax, ay = np.asarray(r.raw["agent_x_m"]), np.asarray(r.raw["agent_y_m"])
    hist = np.zeros(12, dtype=int)
    for tick in range(1, len(t) - 1):
        if t[tick] < args.t0:
            continue
        q = r.obstacle_points(tick, "world")  # placed with the pose of tick - 1
        if len(q):
            k = tick - 1
            d = distance_to_map(q, walls, circles, [(ax[k, i], ay[k, i], radii[i]) for i in range(len(radii))])
            hist += np.histogram(np.clip(d, 0.0, 1.19), bins=12, range=(0.0, 1.2))[0]
    n = hist.sum()
    print(f"layout {args.layout} seed {args.seed} {args.t0:g}-{args.t1:g} s {' '.join(args.set)}: {n} points, "
          f"{hist[1:].sum()} more than 0.1 m off the map ({hist[1:].sum() / max(n, 1):.0%}); outcome {r.raw['outcome']}")
    print("points per 0.1 m of distance to the map:", " ".join(map(str, hist)))


if __name__ == "__main__":
    main()
