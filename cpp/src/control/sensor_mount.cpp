#include "afnav/control/sensor_mount.hpp"

#include <cmath>

#include "afnav/control/error.hpp"

namespace afnav {

void SensorMount::validate() const {
  require_finite("SensorMount", "alpha_rad", alpha_rad);
  require_finite("SensorMount", "beta_rad", beta_rad);
  require_non_negative("SensorMount", "l_m", l_m);
}

Eigen::Vector2d SensorMount::position_m() const {
  return {l_m * std::cos(alpha_rad), l_m * std::sin(alpha_rad)};
}

Eigen::Vector2d SensorMount::to_robot(double r_m, double theta_rad) const {
  const double heading = delta_rad() + theta_rad;
  return position_m() + Eigen::Vector2d(r_m * std::cos(heading), r_m * std::sin(heading));
}

Eigen::Vector2d SensorMount::to_sensor(const Eigen::Vector2d& robot_point_m) const {
  const Eigen::Vector2d d = robot_point_m - position_m();
  const double c = std::cos(delta_rad()), s = std::sin(delta_rad());
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

}  // namespace afnav
