#include "afnav/sim/loop/odometry.hpp"

#include <cmath>

namespace afnav::sim {

Odometry arc_odometry(const Pose2D& from, const Pose2D& to, double dt_s) {
  Odometry o;
  if (!(dt_s > 0.0)) return o;
  const double dtheta = std::remainder(to.heading_rad - from.heading_rad, 2.0 * M_PI);
  // Displacement in the start frame.
  const double dx = to.x_m - from.x_m, dy = to.y_m - from.y_m;
  const double c = std::cos(from.heading_rad), s = std::sin(from.heading_rad);
  const double fx = c * dx + s * dy, fy = -s * dx + c * dy;
  // An arc of angle dtheta and length L has its chord at dtheta / 2 from the start heading, of
  // length L sinc(dtheta / 2); project the displacement onto that direction.
  const double half = 0.5 * dtheta;
  const double along = std::cos(half) * fx + std::sin(half) * fy;
  const double sinc = std::abs(half) < 1e-8 ? 1.0 : std::sin(half) / half;
  o.v_m_s = along / sinc / dt_s;
  o.omega_rad_s = dtheta / dt_s;
  return o;
}

}  // namespace afnav::sim
