"""What a run folder holds (``afnav run``, ``afnav replay``) and how it is read back.

    series.parquet     one row per tick: the series of afnav.scenario.RUN_SERIES (t_s from 0, pose,
                       speeds, command, guidance input, layer id, ...), layer (its name), and per
                       moving agent i those of AGENT_SERIES as agent_<i>_x_m, agent_<i>_y_m, ...
    summary.json       outcome, collisions, waypoints, sensors (alpha_rad, beta_rad, l_m), ...;
                       t0_unix_s for a replayed recording (its first frame's time)
    scenario.json      the scenario as run (every --set applied): the map for the MCAP file
    energyscapes.npz   when recorded: frame_ticks (n,) int, frames (n, sensors, R, A) float32
                       amplitude, max-pooled over range_pool range bins, ranges_m (R, the pooled
                       cells' centres), azimuths_rad (A), echo_threshold (T_OA, the echo topics')

``load_run(run_dir)`` gives a :class:`RunData`, what the MCAP writer needs.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

SERIES, SUMMARY, SCENARIO, ENERGYSCAPES = "series.parquet", "summary.json", "scenario.json", "energyscapes.npz"


@dataclass
class Frames:
    """Recorded energyscapes: ``images[f, j]`` is sensor j's [range, azimuth] amplitude at tick ``ticks[f]``."""

    ticks: np.ndarray
    images: np.ndarray
    ranges_m: np.ndarray
    azimuths_rad: np.ndarray
    echo_threshold: float
    range_pool: int = 1


@dataclass
class RunData:
    """A run as plain arrays: series columns (equal length), the sensors, the map and the agents."""

    series: dict
    mounts: list                      # (alpha_rad, beta_rad, l_m) per sensor
    t0_ns: int = 0                    # the stamp of t_s = 0: 0 for simulated time
    waypoints_m: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    acceptance_radius_m: float = 0.0
    walls_m: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))
    circles_m: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    agents: list = field(default_factory=list)          # dicts: shape, radius_m, length_m, width_m, label
    agent_poses: np.ndarray = field(default_factory=lambda: np.zeros((0, 0, 3)))  # (ticks, agents, x/y/heading)
    frames: Frames | None = None


def pooled_ranges_m(ranges_m: np.ndarray, pool: int) -> np.ndarray:
    """The centres of range cells max-pooled ``pool`` bins at a time (the last group may be shorter)."""
    r = np.asarray(ranges_m, dtype=float)
    starts = np.arange(0, len(r), int(pool))
    return np.add.reduceat(r, starts) / np.diff(np.append(starts, len(r)))


def pool_ranges(images: np.ndarray, pool: int) -> np.ndarray:
    """Max-pool the range axis (axis -2) of ``images`` over ``pool`` bins, as the closed loop records."""
    a = np.asarray(images, dtype=np.float32)
    starts = np.arange(0, a.shape[-2], int(pool))
    return np.maximum.reduceat(a, starts, axis=-2)


def agent_columns(agents: dict) -> dict:
    """Per-agent series (name -> (ticks, agents) array, e.g. ``RunResult.agent_series()``) as
    columns agent_<i>_x_m, agent_<i>_y_m, ... (``agent_x_m`` of agent i is ``agent_<i>_x_m``)."""
    cols = {}
    for name, a in agents.items():
        a = np.asarray(a)
        for i in range(a.shape[1] if a.ndim == 2 else 0):
            cols[name.replace("agent_", f"agent_{i}_", 1)] = a[:, i]
    return cols


def write_series(out: Path, series: dict) -> Path:
    import pyarrow as pa
    import pyarrow.parquet as pq

    path = Path(out) / SERIES
    pq.write_table(pa.table({k: np.asarray(v) for k, v in series.items()}), path)
    return path


def write_frames(out: Path, frames: Frames) -> Path:
    path = Path(out) / ENERGYSCAPES
    np.savez(path, frame_ticks=np.asarray(frames.ticks, dtype=np.int64), frames=np.asarray(frames.images, np.float32),
             ranges_m=np.asarray(frames.ranges_m, float), azimuths_rad=np.asarray(frames.azimuths_rad, float),
             echo_threshold=float(frames.echo_threshold), range_pool=int(frames.range_pool))
    return path


def read_frames(path: Path) -> Frames:
    with np.load(path) as z:
        return Frames(ticks=z["frame_ticks"], images=z["frames"], ranges_m=z["ranges_m"],
                      azimuths_rad=z["azimuths_rad"], echo_threshold=float(z["echo_threshold"]),
                      range_pool=int(z["range_pool"]))


def load_run(run_dir, frames: bool = True) -> RunData:
    """A run folder as :class:`RunData` (``frames=False``: without its energyscapes); a missing
    series or summary is an error naming the file."""
    import pyarrow.parquet as pq

    d = Path(run_dir)
    for name in (SERIES, SUMMARY):
        if not (d / name).is_file():
            raise FileNotFoundError(f"{d / name}: missing (a run folder of afnav run or afnav replay has "
                                    f"{SERIES} and {SUMMARY})")
    table = pq.read_table(d / SERIES)
    series = {k: table.column(k).to_numpy(zero_copy_only=False) for k in table.column_names}
    summary = json.loads((d / SUMMARY).read_text())
    run = RunData(series=series, mounts=[tuple(s) for s in summary.get("sensors", [])],
                  t0_ns=int(round(float(summary.get("t0_unix_s", 0.0)) * 1e9)),
                  waypoints_m=np.asarray(summary.get("waypoints_m", []), dtype=float).reshape(-1, 2))
    if (d / SCENARIO).is_file():
        from ..scenario import load_scenario

        sc = load_scenario(json.loads((d / SCENARIO).read_text()))
        spec = sc.world_spec()
        run.walls_m = np.asarray(spec.walls_m, dtype=float).reshape(-1, 4)
        run.circles_m = np.asarray(spec.circles_m, dtype=float).reshape(-1, 3)
        run.acceptance_radius_m = float(sc.guidance_params().acceptance_radius_m)
        run.agents = [{"shape": a.shape, "radius_m": a.radius_m, "length_m": a.length_m, "width_m": a.width_m,
                       "label": a.label} for a in spec.agents]
    n_agents = len(run.agents)
    if n_agents and all(f"agent_{i}_x_m" in series for i in range(n_agents)):
        run.agent_poses = np.stack([np.column_stack([series[f"agent_{i}_{c}"] for c in ("x_m", "y_m", "heading_rad")])
                                    for i in range(n_agents)], axis=1)
    else:
        run.agents = []
    if frames and (d / ENERGYSCAPES).is_file():
        run.frames = read_frames(d / ENERGYSCAPES)
    return run
