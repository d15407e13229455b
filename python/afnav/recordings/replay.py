"""Replay a recording through the layered controller: every frame of every acoustic sensor through
``process`` into an energyscape, the controller stepped on them at the recording's frame rate.

Pose: the odometry (if the file has it) at each frame's time, relative to the first frame's pose;
the controller's echo memory moves by it (``set_odometry``). Input to the controller: by default
the odometry's own motion over the frame before (what the robot did: the controller's command then
shows how its layers would have changed it), else a constant ``v_in_m_s`` straight ahead.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..export.run_dir import Frames, pool_ranges, pooled_ranges_m
from .chirp_hdf5 import ACOUSTIC, ChirpRecording, RecordingError

# afnav::ActiveLayer names (StepResult.layer) -> the layer ids and short names of a run's series.
_LAYER_IDS = {"input": 0, "collision_avoidance": 1, "obstacle_avoidance": 2, "reactive_corridor": 3,
              "flow_single_wall": 4, "flow_corridor": 5, "blind": 6}


@dataclass
class Replay:
    series: dict            # the columns of a run's series.parquet
    mounts: list            # (alpha_rad, beta_rad, l_m) per sensor
    t0_unix_s: float        # the first frame's time
    frames: Frames          # the recorded energyscapes (pooled), every energyscapes_every frames
    sensors: list           # the acoustic sensors' group names, in mount order
    frame_period_s: float


def mount_from_pose(x_m: float, y_m: float, yaw_rad: float) -> tuple:
    """A sensor at (x, y) looking along yaw, as a mount (alpha_rad, beta_rad, l_m)."""
    l_m = math.hypot(x_m, y_m)
    alpha = math.atan2(y_m, x_m) if l_m > 1e-9 else 0.0
    return alpha, yaw_rad - alpha, l_m


def open_sensors(path, sensors=None) -> list:
    """Every acoustic sensor of the file (or those named), as ChirpRecordings with equal frame counts."""
    first = ChirpRecording(path)
    names = list(sensors) if sensors else first._by_type(ACOUSTIC)
    recs = [first] if names == [first.sensor_name] else []
    if not recs:
        first.close()
        recs = [ChirpRecording(path, sensor=n) for n in names]
    n = {r.sensor_name: len(r) for r in recs}
    if len(set(n.values())) > 1:
        for r in recs:
            r.close()
        raise RecordingError(f"{recs[0].path.name}: /sensors: the acoustic sensors have different frame counts {n}")
    return recs


def _run_columns(known: dict) -> dict:
    """A replay's series as a run's columns (RUN_SERIES, then ``layer``): no guidance (no waypoint,
    detour, slide or stalled turn) and no map (clearance NaN)."""
    from ..scenario import LAYER_NAMES, RUN_SERIES

    n = len(known["t_s"])
    none = np.zeros(n, dtype=np.int32)
    known = {"waypoint_index": np.full(n, -1, dtype=np.int32), "detour_side": none, "slide_side": none,
             "stalled_turn": none, "clearance_m": np.full(n, np.nan), **known}
    series = {k: known[k] for k in RUN_SERIES}
    series["layer"] = np.array([LAYER_NAMES[i] for i in known["layer_id"]])
    return series


def replay(path, layout: str = "recording", sensors=None, controller: dict | None = None, v_in_m_s: float | None = None,
           use_odometry: bool = True, energyscapes_every: int = 1, range_pool: int = 8,
           progress: bool = False) -> Replay:
    """Replay the CHIRP recording at ``path``. layout: "recording" (each sensor's mount from its
    calibration/to_origin) or a layout name of afnav.layouts with one mount per acoustic sensor;
    controller: a [controller] table (the shape of afnav/presets/controller.toml)."""
    from tqdm.auto import tqdm

    from .. import _core, layouts
    from ..control import LayeredController, params_from_dict

    recs = open_sensors(path, sensors)
    try:
        if layout == "recording":
            mounts = [mount_from_pose(*r.mount) for r in recs]
        else:
            lay = layouts.load(str(layout))
            if len(lay) != len(recs):
                raise RecordingError(f"{recs[0].path.name}: --layout {layout} has {len(lay)} sensors, the recording "
                                     f"{len(recs)} acoustic sensor{'s' if len(recs) != 1 else ''} "
                                     f"({', '.join(r.sensor_name for r in recs)})")
            mounts = [(m.alpha_rad, m.beta_rad, m.l_m) for m in lay]
        sims = [r.simulator() for r in recs]
        ref = recs[0]
        period = ref.frame_period_s
        table = dict(controller or {})
        memory = dict(table.get("memory", {}))
        memory.setdefault("tick_period_s", period)
        margin = memory.get("ghost_margin", _core.control.ControllerParams().memory.ghost_margin)
        if margin > 0 and "sidelobe_envelope" not in memory:
            memory["sidelobe_envelope"] = [float(g) for g in sims[0].sidelobe_envelope()]
        table["memory"] = memory
        params = params_from_dict(table, where="controller")
        ctl = LayeredController(layout=[_core.SensorMount(*m) for m in mounts], grid=sims[0].grid, params=params)

        t = ref.timestamps_s
        n = len(t)
        odo = ref.odometry if use_odometry else None
        if odo is not None:
            x_w, y_w, h_w = odo.at(t)
            c, s = math.cos(h_w[0]), math.sin(h_w[0])
            dx, dy = x_w - x_w[0], y_w - y_w[0]
            x, y, h = c * dx + s * dy, -s * dx + c * dy, h_w - h_w[0]
        else:
            x = y = h = np.zeros(n)
        # the motion over each frame interval, in the robot frame at its start
        dt = np.diff(t) if n > 1 else np.array([period])
        step_v = (np.diff(x) * np.cos(h[:-1]) + np.diff(y) * np.sin(h[:-1])) / dt if n > 1 else np.zeros(1)
        step_w = np.diff(h) / dt if n > 1 else np.zeros(1)
        v_meas = np.concatenate([[step_v[0]], step_v]) if n > 1 else np.zeros(n)
        w_meas = np.concatenate([[step_w[0]], step_w]) if n > 1 else np.zeros(n)
        if v_in_m_s is None and odo is not None:
            v_in, w_in = v_meas, w_meas
        else:
            v_in, w_in = np.full(n, 0.2 if v_in_m_s is None else float(v_in_m_s)), np.zeros(n)

        cols = {k: np.zeros(n) for k in ("v_cmd_m_s", "omega_cmd_rad_s")}
        layer_id, arc_guarded, sensors_used = (np.zeros(n, dtype=np.int32) for _ in range(3))
        kept_ticks, kept = [], []
        for k in tqdm(range(n), desc="replay", unit="frame", disable=not progress):
            images = [sim.process(r[k].signals) for sim, r in zip(sims, recs)]
            if k > 0 and odo is not None:
                ctl.set_odometry(v_meas[k], w_meas[k])
            out = ctl.step(images, v_in_m_s=v_in[k], omega_in_rad_s=w_in[k])
            cols["v_cmd_m_s"][k], cols["omega_cmd_rad_s"][k] = out.v_m_s, out.omega_rad_s
            layer_id[k] = _LAYER_IDS[out.layer]
            arc_guarded[k] = int(out.arc_guarded)
            sensors_used[k] = sum(1 << j for j in out.sensors_used)
            if energyscapes_every > 0 and k % energyscapes_every == 0:
                kept_ticks.append(k)
                kept.append(pool_ranges(np.stack(images), range_pool))
    finally:
        for r in recs:
            r.close()
    grid = sims[0].grid
    series = _run_columns({"t_s": t - t[0], "x_m": x, "y_m": y, "heading_rad": h, "v_m_s": v_meas,
                           "omega_rad_s": w_meas, **cols, "v_in_m_s": v_in, "omega_in_rad_s": w_in,
                           "layer_id": layer_id, "arc_guarded": arc_guarded, "sensors_used": sensors_used})
    shape = (0, len(recs), len(pooled_ranges_m(grid.ranges_m, range_pool)), grid.n_azimuths)
    frames = Frames(ticks=np.asarray(kept_ticks, dtype=np.int64),
                    images=np.stack(kept) if kept else np.zeros(shape, np.float32),
                    ranges_m=pooled_ranges_m(grid.ranges_m, range_pool), azimuths_rad=np.asarray(grid.azimuths_rad),
                    echo_threshold=float(params.oa.threshold), range_pool=range_pool)
    return Replay(series=series, mounts=mounts, t0_unix_s=float(t[0]), frames=frames,
                  sensors=[r.sensor_name for r in recs], frame_period_s=period)
