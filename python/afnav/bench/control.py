"""Layered controller: microseconds per tick for 1, 2 and 3 sensors, and where the time goes.

Default grid 1181 x 181, one core (the C++ loop runs on the calling thread with the GIL released),
a busy scene (two walls, a post ahead, noise floor 1e-3) so every layer's masks are read. Times:
CPU time of the calling thread per tick (robust to other processes on the machine), median over
--batches batches of --ticks ticks; wall time per tick (median, 90th percentile) alongside; and the
mean time of a tick's parts (region sums, flow-line sums, decision). Budget: 100 us per tick for
3 sensors.
"""

from __future__ import annotations

import time

import numpy as np

BUDGET_US = 100.0
DEFAULT_LAYOUTS = ("1", "6", "2", "4")  # 1, 2, 3, 3 sensors (Table I)


def add_arguments(parser) -> None:
    parser.add_argument("--layouts", nargs="+", default=list(DEFAULT_LAYOUTS),
                        help="Table I layouts to time (default: 1 6 2 4 = 1, 2, 3, 3 sensors)")
    parser.add_argument("--ticks", type=int, default=200, help="ticks per batch (default 200)")
    parser.add_argument("--batches", type=int, default=10, help="timed batches per layout (default 10)")


def _scene(control, ctrl):
    reflectors = control.wall_reflectors(0.9) + control.wall_reflectors(-1.1) + [(1.3, 0.1, 1.0)]
    return [control.point_scene(m, reflectors, grid=ctrl.grid, noise_floor=1e-3, seed=j)
            for j, m in enumerate(ctrl.layout)]


def main(args) -> int:
    from afnav import control

    print(f"afnav bench control: grid 1181 x 181, {args.batches} batches x {args.ticks} ticks per layout")
    print(f"{'layout':>6} {'sensors':>7} {'cpu us':>8} {'wall us':>8} {'wall p90':>8} {'regions':>8} "
          f"{'lines':>8} {'decide':>7} {'region cells':>12} {'runs':>6} {'line cells':>10}")
    worst3 = 0.0
    for name in args.layouts:
        ctrl = control.LayeredController(layout=name)
        scapes = _scene(control, ctrl)
        ctrl.bench(scapes, n_ticks=max(args.ticks // 4, 1))  # warm-up
        cpu, wall, parts = [], [], np.zeros(3)
        for _ in range(args.batches):
            c0 = time.thread_time()
            b = ctrl.bench(scapes, n_ticks=args.ticks)  # n timed ticks + n profiled ticks
            cpu.append((time.thread_time() - c0) / (2 * args.ticks) * 1e6)
            wall.append(b["tick_us"])
            parts += (b["regions_us"], b["lines_us"], b["decide_us"])
        wall = np.concatenate(wall)
        parts /= args.batches
        stats = [ctrl.mask_statistics(sensor=j) for j in range(ctrl.sensor_count)]
        region_cells = sum(s["ca_cells"] + s["ca_rear_cells"] + s["oa_cells"] + s["rcf_cells"] for s in stats)
        runs = sum(s["region_runs"] for s in stats)
        line_cells = sum(s["aff_cells"] for s in stats)
        cpu_us = float(np.median(cpu))
        if ctrl.sensor_count == 3:
            worst3 = max(worst3, cpu_us)
        print(f"{name:>6} {ctrl.sensor_count:>7} {cpu_us:8.1f} {np.median(wall):8.1f} {np.percentile(wall, 90):8.1f} "
              f"{parts[0]:8.1f} {parts[1]:8.1f} {parts[2]:7.2f} {region_cells:>12} {runs:>6} {line_cells:>10}")
    if worst3 > 0:
        verdict = "met" if worst3 <= BUDGET_US else f"missed by {worst3 - BUDGET_US:.1f} us"
        print(f"budget: {BUDGET_US:.0f} us per tick for 3 sensors -> {verdict} (worst 3-sensor layout {worst3:.1f} us cpu)")
    print("where the time goes: 'regions' sums the CA, CA-rear, OA and RCF masks stored as runs of consecutive "
          "azimuth cells in one range row (contiguous memory, 4-lane SIMD, ~0.5 ns per cell); 'lines' gathers "
          "the AFF flow-line cells (one per azimuth per lateral distance, 70 distances; scattered reads, ~2 ns "
          "per cell); 'decide' is fusion over sensors, Gamma peak finding and the laws (< 1 us). The energyscapes "
          "themselves (0.86 MB per sensor) are never read in full: only masked cells are.")
    return 0
