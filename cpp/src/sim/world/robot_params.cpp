#include "afnav/sim/world/robot_params.hpp"

#include <algorithm>
#include <cmath>

#include "afnav/control/error.hpp"

namespace afnav::sim {

void RobotParams::validate() const {
  require_positive("RobotParams", "radius_m", radius_m);
  require_positive("RobotParams", "v_max_m_s", v_max_m_s);
  require_finite("RobotParams", "v_min_m_s", v_min_m_s);
  if (v_min_m_s > 0.0) fail_argument("RobotParams", "v_min_m_s", v_min_m_s, "must be <= 0");
  require_positive("RobotParams", "omega_max_rad_s", omega_max_rad_s);
  require_positive("RobotParams", "accel_max_m_s2", accel_max_m_s2);
  require_positive("RobotParams", "angular_accel_max_rad_s2", angular_accel_max_rad_s2);
  require_positive("RobotParams", "mass_kg", mass_kg);
}

namespace {
double approach(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}
double finite_or_zero(double x) { return std::isfinite(x) ? x : 0.0; }
}  // namespace

DriveState limit_drive(const RobotParams& robot, const DriveState& current, const DriveState& command,
                       double dt_s) {
  const double v_target = std::clamp(finite_or_zero(command.v_m_s), robot.v_min_m_s, robot.v_max_m_s);
  const double w_target =
      std::clamp(finite_or_zero(command.omega_rad_s), -robot.omega_max_rad_s, robot.omega_max_rad_s);
  DriveState out;
  out.v_m_s = std::clamp(approach(current.v_m_s, v_target, robot.accel_max_m_s2 * dt_s), robot.v_min_m_s,
                         robot.v_max_m_s);
  out.omega_rad_s = std::clamp(approach(current.omega_rad_s, w_target, robot.angular_accel_max_rad_s2 * dt_s),
                               -robot.omega_max_rad_s, robot.omega_max_rad_s);
  return out;
}

}  // namespace afnav::sim
