"""ROS 2 message types for afnav's MCAP files, without a ROS installation.

The standard types (tf2_msgs, nav_msgs, geometry_msgs, sensor_msgs, visualization_msgs, std_msgs)
come from rosbags' ROS 2 Humble type store, which also serialises them to CDR (numpy arrays stay
numpy) and writes their concatenated message definitions for the MCAP schema records. The eRTIS
energyscape message ``rtis_msgs/msg/Energyscape`` (Cosys-Lab/RTISSLAM, ``ros/rtis_msgs``) is
registered from its field list below, so its definition travels inside every file that uses it.
"""

from __future__ import annotations

import functools
import math

import numpy as np

# rtis_msgs/msg/Energyscape: a 2D eRTIS energyscape, range x azimuth. header.frame_id is the sensor
# frame (x forward, y left, z up); method names the beamformer (afnav: "das", delay-and-sum);
# ranges [m, cell centres, R], azimuths [rad, + left, D], data [R x D, range-major, dB].
ENERGYSCAPE_TYPE = "rtis_msgs/msg/Energyscape"
ENERGYSCAPE_MSG = """std_msgs/Header header
string method
float32[] ranges
float32[] azimuths
float32[] data
"""


@functools.lru_cache(maxsize=1)
def typestore():
    """rosbags' ROS 2 Humble type store with rtis_msgs/msg/Energyscape registered."""
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    ts = get_typestore(Stores.ROS2_HUMBLE)
    ts.register(get_types_from_msg(ENERGYSCAPE_MSG, ENERGYSCAPE_TYPE))
    return ts


def msgdef(typename: str) -> str:
    """The concatenated ROS 2 message definition of ``typename`` (the MCAP ros2msg schema text)."""
    return typestore().generate_msgdef(typename, ros_version=2)[0]


def serialize(msg, typename: str) -> bytes:
    """``msg`` as little-endian CDR bytes (with the 4-byte encapsulation header), as ROS 2 sends it."""
    return bytes(typestore().serialize_cdr(msg, typename))


class Msgs:
    """Constructors of the messages afnav writes (rosbags dataclasses), in afnav's units: metres,
    radians, nanoseconds of simulated (or recorded) time."""

    def __init__(self):
        self.T = typestore().types

    def _t(self, name):
        return self.T[name]

    def time(self, t_ns: int):
        t_ns = int(t_ns)
        return self._t("builtin_interfaces/msg/Time")(sec=t_ns // 1_000_000_000, nanosec=t_ns % 1_000_000_000)

    def header(self, t_ns: int, frame_id: str):
        return self._t("std_msgs/msg/Header")(stamp=self.time(t_ns), frame_id=frame_id)

    def vector3(self, x=0.0, y=0.0, z=0.0):
        return self._t("geometry_msgs/msg/Vector3")(x=float(x), y=float(y), z=float(z))

    def point(self, x=0.0, y=0.0, z=0.0):
        return self._t("geometry_msgs/msg/Point")(x=float(x), y=float(y), z=float(z))

    def quaternion_yaw(self, yaw_rad: float):
        """Rotation by yaw about +z (REP-103: counter-clockwise seen from above)."""
        h = 0.5 * float(yaw_rad)
        return self._t("geometry_msgs/msg/Quaternion")(x=0.0, y=0.0, z=math.sin(h), w=math.cos(h))

    def pose(self, x=0.0, y=0.0, yaw_rad=0.0, z=0.0):
        return self._t("geometry_msgs/msg/Pose")(position=self.point(x, y, z), orientation=self.quaternion_yaw(yaw_rad))

    def transform(self, t_ns, parent: str, child: str, x=0.0, y=0.0, yaw_rad=0.0, z=0.0):
        tr = self._t("geometry_msgs/msg/Transform")(translation=self.vector3(x, y, z),
                                                     rotation=self.quaternion_yaw(yaw_rad))
        return self._t("geometry_msgs/msg/TransformStamped")(header=self.header(t_ns, parent), child_frame_id=child,
                                                             transform=tr)

    def tf(self, transforms: list):
        return self._t("tf2_msgs/msg/TFMessage")(transforms=transforms)

    def twist(self, v_m_s: float, omega_rad_s: float):
        return self._t("geometry_msgs/msg/Twist")(linear=self.vector3(v_m_s), angular=self.vector3(0.0, 0.0, omega_rad_s))

    def odometry(self, t_ns, x, y, yaw_rad, v_m_s, omega_rad_s):
        """base_link in odom; the twist in base_link (REP-105)."""
        cov = np.zeros(36, dtype=np.float64)
        pwc = self._t("geometry_msgs/msg/PoseWithCovariance")(pose=self.pose(x, y, yaw_rad), covariance=cov)
        twc = self._t("geometry_msgs/msg/TwistWithCovariance")(twist=self.twist(v_m_s, omega_rad_s), covariance=cov.copy())
        return self._t("nav_msgs/msg/Odometry")(header=self.header(t_ns, "odom"), child_frame_id="base_link",
                                                pose=pwc, twist=twc)

    def string(self, text: str):
        return self._t("std_msgs/msg/String")(data=str(text))

    def color(self, r, g, b, a=1.0):
        return self._t("std_msgs/msg/ColorRGBA")(r=float(r), g=float(g), b=float(b), a=float(a))

    def marker(self, t_ns, frame_id, ns, marker_id, marker_type, pose=None, scale=(1.0, 1.0, 1.0), color=(1, 1, 1, 1),
               points=(), text="", action=0):
        M = self._t("visualization_msgs/msg/Marker")
        return M(header=self.header(t_ns, frame_id), ns=ns, id=int(marker_id), type=int(marker_type), action=int(action),
                 pose=pose if pose is not None else self.pose(), scale=self.vector3(*scale), color=self.color(*color),
                 lifetime=self._t("builtin_interfaces/msg/Duration")(sec=0, nanosec=0), frame_locked=False,
                 points=[self.point(*p) for p in points], colors=[], texture_resource="",
                 texture=self._t("sensor_msgs/msg/CompressedImage")(header=self.header(t_ns, frame_id), format="",
                                                                    data=np.zeros(0, dtype=np.uint8)),
                 uv_coordinates=[], text=text, mesh_resource="",
                 mesh_file=self._t("visualization_msgs/msg/MeshFile")(filename="", data=np.zeros(0, dtype=np.uint8)),
                 mesh_use_embedded_materials=False)

    def marker_array(self, markers: list):
        return self._t("visualization_msgs/msg/MarkerArray")(markers=markers)

    def image_32fc1(self, t_ns, frame_id, image: np.ndarray):
        img = np.ascontiguousarray(image, dtype="<f4")
        h, w = img.shape
        return self._t("sensor_msgs/msg/Image")(header=self.header(t_ns, frame_id), height=h, width=w, encoding="32FC1",
                                                is_bigendian=0, step=4 * w, data=img.view(np.uint8).ravel())

    def point_cloud_xyzi(self, t_ns, frame_id, xyz: np.ndarray, intensity: np.ndarray):
        """An unordered cloud of float32 x, y, z [m] and intensity (16 bytes a point)."""
        n = len(xyz)
        pts = np.zeros((n, 4), dtype="<f4")
        pts[:, :3] = xyz
        pts[:, 3] = intensity
        F = self._t("sensor_msgs/msg/PointField")
        fields = [F(name=k, offset=4 * i, datatype=7, count=1) for i, k in enumerate(("x", "y", "z", "intensity"))]
        return self._t("sensor_msgs/msg/PointCloud2")(header=self.header(t_ns, frame_id), height=1, width=n,
                                                      fields=fields, is_bigendian=False, point_step=16,
                                                      row_step=16 * n, data=pts.view(np.uint8).ravel(), is_dense=True)

    def occupancy_grid(self, t_ns, frame_id, resolution_m, origin_xy_m, cells: np.ndarray):
        """``cells`` int8 [row = y, column = x] (0 free, 100 occupied), row 0 at origin_xy_m's y."""
        c = np.ascontiguousarray(cells, dtype=np.int8)
        info = self._t("nav_msgs/msg/MapMetaData")(map_load_time=self.time(t_ns), resolution=float(resolution_m),
                                                   width=c.shape[1], height=c.shape[0],
                                                   origin=self.pose(origin_xy_m[0], origin_xy_m[1]))
        return self._t("nav_msgs/msg/OccupancyGrid")(header=self.header(t_ns, frame_id), info=info, data=c.ravel())

    def energyscape(self, t_ns, frame_id, ranges_m, azimuths_rad, data_db, method="das"):
        return self._t(ENERGYSCAPE_TYPE)(header=self.header(t_ns, frame_id), method=method,
                                         ranges=np.asarray(ranges_m, dtype=np.float32),
                                         azimuths=np.asarray(azimuths_rad, dtype=np.float32),
                                         data=np.ascontiguousarray(data_db, dtype=np.float32).ravel())
