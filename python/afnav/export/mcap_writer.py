"""A run as an MCAP file with ROS 2 message encodings (CDR), for Foxglove and ROS 2 tools.

Frames (REP-103: x forward, y left, z up; REP-105 names): ``map`` -> ``odom`` (identity: the
simulator's odometry is exact) -> ``base_link`` (the robot) -> ``sonar_<i>`` (mount i of the
layout, 0-based: at l (cos alpha, sin alpha), yaw alpha + beta). Stamps are the run's time in
nanoseconds: simulated time from 0, or a recording's Unix time.

Topics, every tick unless said: ``/tf`` (tf2_msgs/TFMessage: all four links), ``/tf_static`` (once,
map -> odom and the mounts), ``/odom`` (nav_msgs/Odometry: pose in odom, twist in base_link),
``/cmd_vel`` (geometry_msgs/Twist, the controller's command), ``/guidance`` (geometry_msgs/Twist,
the guidance's input to the controller), ``/layer`` (std_msgs/String, the acting layer),
``/agents`` (visualization_msgs/MarkerArray, when there are agents), once at the start: ``/map``
(nav_msgs/OccupancyGrid, 5 cm), ``/map_markers`` (MarkerArray: walls, circles), ``/waypoints``
(MarkerArray: acceptance discs and the route); and at each recorded energyscape, per sensor:
``/sonar_<i>/energyscape`` (rtis_msgs/msg/Energyscape, dB), ``/sonar_<i>/image``
(sensor_msgs/Image 32FC1, amplitude; row 0 the farthest range, column 0 +90 deg: a view from
behind the sensor) and ``/sonar_<i>/echoes`` (sensor_msgs/PointCloud2 x, y, z, intensity in
``sonar_<i>``: every cell above the echo threshold, T_OA).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from . import ros_types as rt
from .run_dir import RunData

DB_FLOOR_AMPLITUDE = 1e-6   # amplitude of 0 and below is written as -120 dB
MAP_RESOLUTION_M = 0.05
_MARKER = {"cube": 1, "cylinder": 3, "line_strip": 4, "line_list": 5}


class RosMcapWriter:
    """Writes ROS 2 messages (rosbags dataclasses) to an MCAP file, registering each topic's schema
    (its concatenated message definition) and channel on first use; zstd-compressed chunks."""

    def __init__(self, path):
        from mcap.writer import CompressionType, Writer

        from importlib.metadata import PackageNotFoundError, version

        try:
            lib = f"afnav {version('afnav')}"
        except PackageNotFoundError:
            lib = "afnav"
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._fh = open(self.path, "wb")
        self._w = Writer(self._fh, chunk_size=4 * 1024 * 1024, compression=CompressionType.ZSTD)
        self._w.start(profile="ros2", library=lib)
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self.counts: dict[str, int] = {}

    def write(self, topic: str, typename: str, msg, t_ns: int) -> None:
        ch = self._channels.get(topic)
        if ch is None:
            sid = self._schemas.get(typename)
            if sid is None:
                sid = self._schemas[typename] = self._w.register_schema(typename, "ros2msg", rt.msgdef(typename).encode())
            ch = self._channels[topic] = self._w.register_channel(topic, "cdr", sid)
        seq = self.counts.get(topic, 0)
        self._w.add_message(ch, log_time=int(t_ns), publish_time=int(t_ns), data=rt.serialize(msg, typename),
                            sequence=seq)
        self.counts[topic] = seq + 1

    def close(self) -> None:
        self._w.finish()
        self._fh.close()


def occupancy_cells(walls_m: np.ndarray, circles_m: np.ndarray, resolution_m: float = MAP_RESOLUTION_M,
                    margin_m: float = 0.5):
    """The walls (segments) and circles rasterised: (cells int8 [y, x], 100 occupied / 0 free, origin_xy_m)."""
    walls = np.asarray(walls_m, dtype=float).reshape(-1, 4)
    circles = np.asarray(circles_m, dtype=float).reshape(-1, 3)
    pts = [walls[:, :2], walls[:, 2:], circles[:, :2] - circles[:, 2:3], circles[:, :2] + circles[:, 2:3]]
    allp = np.concatenate(pts) if any(len(p) for p in pts) else np.zeros((1, 2))
    lo, hi = allp.min(axis=0) - margin_m, allp.max(axis=0) + margin_m
    shape = np.ceil((hi - lo) / resolution_m).astype(int)[::-1]  # rows (y), columns (x)
    cells = np.zeros(shape, dtype=np.int8)
    for ax, ay, bx, by in walls:  # points every half cell along each segment
        n = int(math.ceil(math.hypot(bx - ax, by - ay) / (0.5 * resolution_m))) + 1
        s = np.linspace(0.0, 1.0, n)
        ix = np.floor((ax + s * (bx - ax) - lo[0]) / resolution_m).astype(int)
        iy = np.floor((ay + s * (by - ay) - lo[1]) / resolution_m).astype(int)
        cells[np.clip(iy, 0, shape[0] - 1), np.clip(ix, 0, shape[1] - 1)] = 100
    if len(circles):
        yc = lo[1] + (np.arange(shape[0]) + 0.5) * resolution_m
        xc = lo[0] + (np.arange(shape[1]) + 0.5) * resolution_m
        for cx, cy, r in circles:
            inside = (xc[None, :] - cx) ** 2 + (yc[:, None] - cy) ** 2 <= (r + 0.5 * resolution_m) ** 2
            cells[inside] = 100
    return cells, (float(lo[0]), float(lo[1]))


def to_db(amplitude: np.ndarray) -> np.ndarray:
    """Energyscape amplitude as the rtis_msgs dB scale: 10 log10(power) = 20 log10(amplitude)."""
    return (20.0 * np.log10(np.maximum(np.asarray(amplitude, dtype=np.float32), DB_FLOOR_AMPLITUDE))).astype(np.float32)


def viewer_image(amplitude: np.ndarray) -> np.ndarray:
    """[range, azimuth] ascending -> the /sonar_<i>/image layout: farthest range on row 0, +90 deg
    (left) in column 0, so a generic image viewer shows it as seen from behind the sensor."""
    return np.ascontiguousarray(np.asarray(amplitude, dtype=np.float32)[::-1, ::-1])


def echo_points(amplitude: np.ndarray, ranges_m: np.ndarray, azimuths_rad: np.ndarray, threshold: float):
    """Cells above ``threshold`` as points in the sensor frame: (xyz (n, 3) [m], amplitude (n,))."""
    ri, ai = np.nonzero(np.asarray(amplitude) > threshold)
    r, th = np.asarray(ranges_m)[ri], np.asarray(azimuths_rad)[ai]
    xyz = np.column_stack([r * np.cos(th), r * np.sin(th), np.zeros(len(r))])
    return xyz, np.asarray(amplitude)[ri, ai]


def _static(m: rt.Msgs, run: RunData, t_ns: int) -> list:
    out = [m.transform(t_ns, "map", "odom")]
    for i, (alpha, beta, l_m) in enumerate(run.mounts):
        out.append(m.transform(t_ns, "base_link", f"sonar_{i}", l_m * math.cos(alpha), l_m * math.sin(alpha),
                               alpha + beta))
    return out


def _map_markers(m: rt.Msgs, run: RunData, t_ns: int):
    markers = []
    if len(run.walls_m):
        pts = [p for w in run.walls_m for p in ((w[0], w[1], 0.0), (w[2], w[3], 0.0))]
        markers.append(m.marker(t_ns, "map", "walls", 0, _MARKER["line_list"], scale=(0.03, 0, 0),
                                color=(0.2, 0.2, 0.2, 1.0), points=pts))
    for k, (cx, cy, r) in enumerate(run.circles_m):
        markers.append(m.marker(t_ns, "map", "circles", k, _MARKER["cylinder"], pose=m.pose(cx, cy, 0.0, 0.25),
                                scale=(2 * r, 2 * r, 0.5), color=(0.45, 0.45, 0.45, 1.0)))
    return m.marker_array(markers)


def _waypoint_markers(m: rt.Msgs, run: RunData, t_ns: int):
    wps = np.asarray(run.waypoints_m).reshape(-1, 2)
    markers = [m.marker(t_ns, "map", "acceptance", k, _MARKER["cylinder"], pose=m.pose(x, y, 0.0, 0.01),
                        scale=(2 * max(run.acceptance_radius_m, 0.05), 2 * max(run.acceptance_radius_m, 0.05), 0.02),
                        color=(0.1, 0.7, 0.2, 0.35)) for k, (x, y) in enumerate(wps)]
    if len(wps) > 1:
        markers.append(m.marker(t_ns, "map", "route", 0, _MARKER["line_strip"], scale=(0.02, 0, 0),
                                color=(0.1, 0.6, 0.2, 0.9), points=[(x, y, 0.02) for x, y in wps]))
    return m.marker_array(markers)


def _agent_markers(m: rt.Msgs, run: RunData, k: int, t_ns: int):
    markers = []
    for i, a in enumerate(run.agents):
        x, y, h = run.agent_poses[k, i]
        if a["shape"] == "circle":
            markers.append(m.marker(t_ns, "map", "agents", i, _MARKER["cylinder"], pose=m.pose(x, y, h, 0.85),
                                    scale=(2 * a["radius_m"], 2 * a["radius_m"], 1.7), color=(0.55, 0.25, 0.7, 0.9),
                                    text=a["label"]))
        else:
            markers.append(m.marker(t_ns, "map", "agents", i, _MARKER["cube"], pose=m.pose(x, y, h, 0.5),
                                    scale=(a["length_m"], a["width_m"], 1.0), color=(0.55, 0.25, 0.7, 0.9),
                                    text=a["label"]))
    return m.marker_array(markers)


def write_mcap(path, run: RunData, energyscapes: bool = True, progress: bool = False) -> dict:
    """Write ``run`` to ``path``; ``energyscapes=False`` leaves out /sonar_<i>/energyscape and
    /sonar_<i>/image (the bulk of the file) and keeps the echoes. Returns messages per topic."""
    from tqdm.auto import tqdm

    s = run.series
    t_s = np.asarray(s["t_s"], dtype=float)
    stamps = run.t0_ns + np.round(t_s * 1e9).astype(np.int64)
    if len(stamps) and np.any(np.diff(stamps) <= 0):
        raise ValueError(f"write_mcap: series t_s must increase strictly (tick {int(np.argmin(np.diff(stamps)))})")
    m = rt.Msgs()
    w = RosMcapWriter(path)
    frames = run.frames
    by_tick = {int(t): f for f, t in enumerate(frames.ticks)} if frames is not None else {}
    layers = np.asarray(s["layer"]).astype(str) if "layer" in s else None
    try:
        for k in tqdm(range(len(t_s)), desc="mcap", unit="tick", disable=not progress):
            t_ns = int(stamps[k])
            x, y, h = float(s["x_m"][k]), float(s["y_m"][k]), float(s["heading_rad"][k])
            if k == 0:
                w.write("/tf_static", "tf2_msgs/msg/TFMessage", m.tf(_static(m, run, t_ns)), t_ns)
                if len(run.walls_m) or len(run.circles_m):
                    cells, origin = occupancy_cells(run.walls_m, run.circles_m)
                    w.write("/map", "nav_msgs/msg/OccupancyGrid",
                            m.occupancy_grid(t_ns, "map", MAP_RESOLUTION_M, origin, cells), t_ns)
                    w.write("/map_markers", "visualization_msgs/msg/MarkerArray", _map_markers(m, run, t_ns), t_ns)
                if len(run.waypoints_m):
                    w.write("/waypoints", "visualization_msgs/msg/MarkerArray", _waypoint_markers(m, run, t_ns), t_ns)
            links = _static(m, run, t_ns)
            links.insert(1, m.transform(t_ns, "odom", "base_link", x, y, h))
            w.write("/tf", "tf2_msgs/msg/TFMessage", m.tf(links), t_ns)
            w.write("/odom", "nav_msgs/msg/Odometry",
                    m.odometry(t_ns, x, y, h, float(s["v_m_s"][k]), float(s["omega_rad_s"][k])), t_ns)
            w.write("/cmd_vel", "geometry_msgs/msg/Twist", m.twist(s["v_cmd_m_s"][k], s["omega_cmd_rad_s"][k]), t_ns)
            w.write("/guidance", "geometry_msgs/msg/Twist", m.twist(s["v_in_m_s"][k], s["omega_in_rad_s"][k]), t_ns)
            if layers is not None:
                w.write("/layer", "std_msgs/msg/String", m.string(layers[k]), t_ns)
            if run.agents:
                w.write("/agents", "visualization_msgs/msg/MarkerArray", _agent_markers(m, run, k, t_ns), t_ns)
            f = by_tick.get(k)
            if f is None:
                continue
            for i in range(frames.images.shape[1]):
                img = frames.images[f, i]
                frame = f"sonar_{i}"
                if energyscapes:
                    w.write(f"/{frame}/energyscape", rt.ENERGYSCAPE_TYPE,
                            m.energyscape(t_ns, frame, frames.ranges_m, frames.azimuths_rad, to_db(img)), t_ns)
                    w.write(f"/{frame}/image", "sensor_msgs/msg/Image", m.image_32fc1(t_ns, frame, viewer_image(img)),
                            t_ns)
                xyz, amp = echo_points(img, frames.ranges_m, frames.azimuths_rad, frames.echo_threshold)
                w.write(f"/{frame}/echoes", "sensor_msgs/msg/PointCloud2", m.point_cloud_xyzi(t_ns, frame, xyz, amp),
                        t_ns)
    finally:
        w.close()
    return dict(w.counts)
