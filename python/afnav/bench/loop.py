"""Closed-loop speed: simulated seconds per wall-clock second for a 3-sonar robot (Table I layout 2)
in the doors corridor, full chain and fast path, on one core (budget: 20 x real time, full chain).

By default the loop renders only the cells the layered controller reads (LoopParams
render_only_read_cells, docs/sonar.md "Demand-driven rendering"); --all-cells also times every mode
rendering the whole grid, and checks that the run is the same.

Each mode's run is timed --repeat times (the same run: the same seed gives the same result) and the
verdict is on the median: on a shared VM single wall-clock samples of the same binary spread by up
to ~1.4x (docs/world.md, "Measured")."""

from __future__ import annotations

import dataclasses
import json
import os
import time
from pathlib import Path

import numpy as np

BUDGET_REAL_TIME_FACTOR = 20.0


def add_arguments(p) -> None:
    p.add_argument("--scenario", default="doors_corridor", help="scenario [doors_corridor]")
    p.add_argument("--layout", default="2", help="sensor layout (3 sonars) [2]")
    p.add_argument("--seconds", type=float, default=20.0, help="simulated seconds per mode [20]")
    p.add_argument("--modes", default="full,fast", help="comma-separated: full, fast [full,fast]")
    p.add_argument("--out", type=Path, default=None, help="write bench_loop.json here")
    p.add_argument("--repeat", type=int, default=3, help="timed runs per mode; the verdict is on the median [3]")
    p.add_argument("--all-cells", action="store_true",
                   help="also run every mode rendering the whole grid (render_only_read_cells off)")


def _whole_grid(sc):
    """The scenario with LoopParams.render_only_read_cells off (every cell of every image rendered)."""
    sc = dataclasses.replace(sc)
    own = sc.loop_params

    def loop_params():
        p = own()
        p.render_only_read_cells = False
        return p

    sc.loop_params = loop_params
    return sc


def main(args) -> int:
    from ..scenario import load_scenario, run_scenario

    if args.repeat < 1:
        raise SystemExit(f"afnav bench loop: --repeat = {args.repeat}: must be >= 1")
    try:
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})  # one core
    except (AttributeError, OSError):
        pass
    sc = load_scenario(args.scenario)
    rows = []
    variants = [("read cells", sc)] + ([("all cells", _whole_grid(sc))] if args.all_cells else [])
    for mode in [m.strip() for m in args.modes.split(",") if m.strip()]:
        runs = {}
        for cells, scen in variants:
            # Warm-up: the first run in a process builds the eRTIS simulator's tables (~0.5 s, once per
            # process and [sonar] table); the real-time factor is the loop's steady state.
            run_scenario(scen, seed=1, fast=(mode == "fast"), layout=args.layout, timeout_s=0.2)
            samples = []
            for _ in range(args.repeat):
                t0 = time.perf_counter()
                cpu0 = time.process_time()
                r = run_scenario(scen, seed=1, fast=(mode == "fast"), layout=args.layout, timeout_s=args.seconds)
                samples.append((time.perf_counter() - t0, time.process_time() - cpu0))
            wall = float(np.median([w for w, _ in samples]))
            cpu = float(np.median([c for _, c in samples]))
            runs[cells] = r
            factors = [r.duration_s / w for w, _ in samples]
            row = {"mode": mode, "cells": cells, "scenario": sc.name, "layout": args.layout,
                   "sensors": len(r.sensors), "simulated_s": r.duration_s, "wall_s": wall, "cpu_s": cpu,
                   "real_time_factor": r.duration_s / wall, "real_time_factor_cpu": r.duration_s / cpu,
                   "real_time_factor_samples": factors,
                   "budget": BUDGET_REAL_TIME_FACTOR if mode == "full" else None}
            rows.append(row)
            verdict = ("" if mode != "full" else
                       f"  (budget {BUDGET_REAL_TIME_FACTOR:g}x: "
                       f"{'met' if row['real_time_factor'] >= BUDGET_REAL_TIME_FACTOR else 'NOT met'})")
            spread = " / ".join(f"{f:.1f}" for f in factors)
            print(f"{mode:>4}, {cells:<10}: {r.duration_s:.1f} s simulated in {wall:.2f} s wall ({cpu:.2f} s CPU), "
                  f"median of {args.repeat}: {row['real_time_factor']:.2f} x real time [{spread}]{verdict}")
        if len(runs) == 2:
            a, b = (runs[k].raw for k in ("read cells", "all cells"))
            same = all(np.array_equal(a[k], b[k]) for k in ("x_m", "y_m", "heading_rad", "layer_id"))
            print(f"{mode:>4}: the same run with only the read cells and with every cell: {'yes' if same else 'NO'}")
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "bench_loop.json").write_text(json.dumps(rows, indent=1))
    return 0
