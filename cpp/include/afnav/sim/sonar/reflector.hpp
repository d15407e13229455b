#pragma once
// A point reflector in the sensor frame, what every echo is made of.
#include <cstdint>

#include <Eigen/Core>

namespace afnav::sim {

enum class ReflectorKind : std::uint8_t { point = 0, specular = 1, diffuse = 2, edge = 3, corner = 4, circle = 5 };

struct PointReflector {
  Eigen::Vector3d position_m = Eigen::Vector3d(1.0, 0.0, 0.0);  // sensor frame [m]
  // Amplitude strength s: the echo at each microphone is s / (r_emitter * r_mic) times directivity
  // and absorption (two-way spherical spreading). s = 1 at 1 m on boresight is the energy scale's
  // reference (energyscape peak 1.0). Image-source reflectors (walls, corners) carry s = d / 2.
  double strength = 1.0;
  ReflectorKind kind = ReflectorKind::point;
};

}  // namespace afnav::sim
