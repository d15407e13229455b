"""Closed-loop speed: simulated seconds per wall-clock second for a 3-sonar robot (Table I layout 2)
in the doors corridor, full chain and fast path, on one core (budget: 20 x real time, full chain)."""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

BUDGET_REAL_TIME_FACTOR = 20.0


def add_arguments(p) -> None:
    p.add_argument("--scenario", default="doors_corridor", help="scenario [doors_corridor]")
    p.add_argument("--layout", default="2", help="sensor layout (3 sonars) [2]")
    p.add_argument("--seconds", type=float, default=20.0, help="simulated seconds per mode [20]")
    p.add_argument("--modes", default="full,fast", help="comma-separated: full, fast [full,fast]")
    p.add_argument("--out", type=Path, default=None, help="write bench_loop.json here")


def main(args) -> int:
    from ..scenario import load_scenario, run_scenario

    try:
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})  # one core
    except (AttributeError, OSError):
        pass
    sc = load_scenario(args.scenario)
    rows = []
    for mode in [m.strip() for m in args.modes.split(",") if m.strip()]:
        t0 = time.perf_counter()
        cpu0 = time.process_time()
        r = run_scenario(sc, seed=1, fast=(mode == "fast"), layout=args.layout, timeout_s=args.seconds)
        wall, cpu = time.perf_counter() - t0, time.process_time() - cpu0
        row = {"mode": mode, "scenario": sc.name, "layout": args.layout, "sensors": len(r.sensors),
               "simulated_s": r.duration_s, "wall_s": wall, "cpu_s": cpu,
               "real_time_factor": r.duration_s / wall, "real_time_factor_cpu": r.duration_s / cpu,
               "budget": BUDGET_REAL_TIME_FACTOR if mode == "full" else None}
        rows.append(row)
        verdict = ("" if mode != "full" else
                   f"  (budget {BUDGET_REAL_TIME_FACTOR:g}x: {'met' if row['real_time_factor'] >= 20 else 'NOT met'})")
        print(f"{mode:>4}: {r.duration_s:.1f} s simulated in {wall:.2f} s wall ({cpu:.2f} s CPU): "
              f"{row['real_time_factor']:.2f} x real time{verdict}")
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "bench_loop.json").write_text(json.dumps(rows, indent=1))
    return 0
