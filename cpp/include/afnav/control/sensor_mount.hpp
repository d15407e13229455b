#pragma once
// Where a sonar sits on the robot: the paper's (alpha, beta, l), in the frame of ARCHITECTURE.md.
// Robot frame: x forward (direction of V), y left, z up; omega > 0 turns left.
// The sensor sits at l (cos alpha, sin alpha) and looks along delta = alpha + beta.
#include <Eigen/Core>

namespace afnav {

struct SensorMount {
  double alpha_rad = 0.0;  // bearing of the mounting point from the robot's centre [rad]
  double beta_rad = 0.0;   // rotation of the sensor about its own pivot [rad]
  double l_m = 0.0;        // distance of the mounting point from the robot's centre [m], >= 0

  SensorMount() = default;
  SensorMount(double alpha, double beta, double l) : alpha_rad(alpha), beta_rad(beta), l_m(l) {}

  // Throws InvalidArgument naming the field and value when a field is not finite or l < 0.
  void validate() const;

  // Boresight heading in the robot frame, delta = alpha + beta [rad].
  double delta_rad() const { return alpha_rad + beta_rad; }
  // Mounting point in the robot frame [m].
  Eigen::Vector2d position_m() const;

  // Sensor polar (r [m], theta [rad, from boresight, + left]) -> robot-frame point [m].
  Eigen::Vector2d to_robot(double r_m, double theta_rad) const;
  // Robot-frame point [m] -> sensor-frame Cartesian point [m] (x = boresight, y = left).
  Eigen::Vector2d to_sensor(const Eigen::Vector2d& robot_point_m) const;
};

}  // namespace afnav
