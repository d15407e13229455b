#pragma once
// Angle helpers shared by the control code.
#include <cmath>

namespace afnav {

constexpr double kPiRad = 3.14159265358979323846;

// a wrapped to [-pi, pi) [rad].
inline double wrap_angle_rad(double a) {
  a = std::fmod(a + kPiRad, 2.0 * kPiRad);
  if (a < 0.0) a += 2.0 * kPiRad;
  return a - kPiRad;
}

}  // namespace afnav
