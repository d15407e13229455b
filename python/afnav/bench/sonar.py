"""eRTIS sonar simulator: ms per energyscape (full chain, fast path), peak memory, where time goes.

One core (the C++ runs on the calling thread), 32 microphones, 1181 x 181 grid. Times are CPU
time of the calling thread (robust to other processes on the machine) with wall time alongside;
the median over --repeat calls after one warm-up call.
"""

from __future__ import annotations

import math

import resource
import time

import numpy as np


def add_arguments(parser) -> None:
    parser.add_argument("--reflectors", type=int, default=100, help="point reflectors per energyscape (default 100)")
    parser.add_argument("--repeat", type=int, default=30, help="timed calls per measurement (default 30)")
    parser.add_argument("--noise-std", type=float, default=0.01, help="noise per microphone sample (default 0.01)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the random reflectors")


def _time(fn, repeat: int) -> tuple[float, float]:
    fn()
    cpu, wall = [], []
    for _ in range(repeat):
        c0, w0 = time.thread_time(), time.perf_counter()
        fn()
        cpu.append(time.thread_time() - c0)
        wall.append(time.perf_counter() - w0)
    return 1e3 * float(np.median(cpu)), 1e3 * float(np.median(wall))


def _rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def main(args) -> int:
    from afnav import _core, layouts
    from afnav.sonar import CellDemand, ErtisSimulator, corridor_scene

    rss0 = _rss_mb()
    t0 = time.perf_counter()
    sim = ErtisSimulator(noise_std=args.noise_std)
    build_s = time.perf_counter() - t0
    rss1 = _rss_mb()

    rng = np.random.default_rng(args.seed)
    r = rng.uniform(0.6, 4.8, args.reflectors)
    a = rng.uniform(-np.radians(80), np.radians(80), args.reflectors)
    pos = np.column_stack([r * np.cos(a), r * np.sin(a), np.zeros_like(r)])
    strength = rng.uniform(0.05, 1.0, args.reflectors)
    scene, pose = corridor_scene(), (-1.0, 0.2, 0.1)
    n_scene = len(sim.reflectors(scene=scene, sensor_pose=pose)["kinds"])
    g = sim.grid
    # The cells the layered controller reads from layout 2's front sonar (the most of its three).
    ctrl = _core.control.LayeredController(layout=list(layouts.load("2")), grid=g)
    demand = CellDemand(g, ctrl.cells_read(0))
    dname = f"demand (controller cells of layout 2, sensor 0: {100 * demand.fraction:.1f} % of the grid)"

    rows = [
        ("full chain", lambda: sim.energyscape(positions_m=pos, strengths=strength, mode="full")),
        ("fast path", lambda: sim.energyscape(positions_m=pos, strengths=strength, mode="fast")),
        (f"full chain, {dname}",
         lambda: sim.energyscape(positions_m=pos, strengths=strength, mode="full", demand=demand)),
        (f"fast path, {dname}",
         lambda: sim.energyscape(positions_m=pos, strengths=strength, mode="fast", demand=demand)),
        (f"full chain, corridor scene ({n_scene} reflectors incl. extraction)",
         lambda: sim.energyscape(scene=scene, sensor_pose=pose, mode="full")),
        (f"fast path, corridor scene ({n_scene} reflectors incl. extraction)",
         lambda: sim.energyscape(scene=scene, sensor_pose=pose, mode="fast")),
        ("  part: reflector extraction + occlusion (corridor)", lambda: sim.reflectors(scene=scene, sensor_pose=pose)),
        ("  part: full chain with 0 reflectors (noise + delay-and-sum + envelope)",
         lambda: sim.energyscape(positions_m=np.zeros((0, 3)), mode="full")),
        ("  part: fast path with 0 reflectors (noise tiles + magnitudes)",
         lambda: sim.energyscape(positions_m=np.zeros((0, 3)), mode="fast")),
        ("  part: full chain with 0 reflectors, demand of layout 2 sensor 0",
         lambda: sim.energyscape(positions_m=np.zeros((0, 3)), mode="full", demand=demand)),
    ]
    rec = sim.mic_signals(positions_m=pos, strengths=strength)
    rows += [
        ("literal: mic_signals (time-domain, 32 channels)", lambda: sim.mic_signals(positions_m=pos, strengths=strength)),
        ("literal: process(recording) (FFT matched filter + DAS)", lambda: sim.process(rec)),
    ]
    print(f"afnav bench sonar: {sim.n_mics} mics, grid {g.n_ranges} x {g.n_azimuths}, {args.reflectors} point "
          f"reflectors, noise_std {args.noise_std}, median of {args.repeat}")
    print(f"{'what':<92} {'cpu ms':>8} {'wall ms':>8}")
    results = {}
    for name, fn in rows:
        cpu, wall = _time(fn, args.repeat)
        results[name] = cpu
        print(f"{name:<92} {cpu:8.2f} {wall:8.2f}")
    full, fast = results["full chain"], results["fast path"]
    fixed = results["  part: full chain with 0 reflectors (noise + delay-and-sum + envelope)"]
    print(f"budget: full chain 5 ms -> {'met' if full <= 5.0 else f'missed by {full - 5.0:.2f} ms'}; "
          f"fast path {full / fast:.1f}x faster than the full chain")
    print(f"where the full chain's time goes: {fixed:.2f} ms fixed (noise into the polyphase channels, "
          f"delay-and-sum of {g.n_ranges} x {g.n_azimuths} x {sim.n_mics} x 1-2 complex taps, envelope), "
          f"{(full - fixed) / max(args.reflectors, 1) * 1e3:.1f} us per reflector (32 pulses of "
          f"{2 * sim.params.processing.pulse_half_length_samples} complex samples)")
    dfull, dfast = results[f"full chain, {dname}"], results[f"fast path, {dname}"]
    print(f"demand-driven rendering ({demand.cell_count} of {g.n_ranges * g.n_azimuths} cells, the same values "
          f"there): full chain {full / dfull:.1f}x, fast path {fast / dfast:.1f}x faster than the whole grid")
    print(f"memory: tables and buffers {sim.memory_bytes / 1e6:.1f} MB; peak RSS {rss1:.0f} MB "
          f"(+{rss1 - rss0:.0f} MB building, {build_s:.2f} s); after the runs {_rss_mb():.0f} MB")
    print(f"FFT: KissFFT float ({_core.dependency_versions().split('; ')[-1]}); vectorisation: GCC vector "
          "extensions + auto-vectorised loops; delay-and-sum AVX2+FMA or SSE2 picked at load time by CPU feature, "
          "other hot loops AVX2/SSE2 multi-versioned (no -march needed)")
    one_tap_deg = math.degrees(sim.params.processing.single_tap_max_abs_azimuth_rad)
    print(f"steering: {sim.params.processing.steering.name} (2 complex taps per microphone and direction beyond "
          f"{one_tap_deg:.0f} deg of boresight, 1 within; whole_sample / carrier_phase: 1 tap); echo pulses cut below "
          f"{sim.params.processing.pulse_tail_noise_fraction:g} x the noise RMS")
    return 0
