#include "afnav/control/guidance/stalled_turn.hpp"

#include <cmath>

#include "afnav/control/angle.hpp"

namespace afnav {

void StalledTurn::reset() {
  in_window_ = false;
  window_s_ = 0.0;
  turning_ = false;
  side_ = 0;
  turning_s_ = 0.0;
}

bool StalledTurn::update(const Eigen::Vector2d& position_m, double heading_rad, double dt_s, double alpha_rad,
                         double asked_omega_rad_s, double omega_max_rad_s, const StalledTurnParams& p) {
  if (!(p.stall_s > 0.0) || !(dt_s > 0.0)) {
    reset();
    return false;
  }
  const int side = alpha_rad >= 0.0 ? 1 : -1;
  if (turning_) {
    turning_s_ += dt_s;
    if (std::abs(alpha_rad) <= p.exit_rad || side != side_ || turning_s_ >= p.max_s) {
      turning_ = false;
      in_window_ = false;
    }
    return turning_;
  }
  const int asked_side = asked_omega_rad_s >= 0.0 ? 1 : -1;
  const bool asking = std::abs(asked_omega_rad_s) >= 0.5 * omega_max_rad_s && asked_side == side &&
                      std::abs(alpha_rad) > p.exit_rad;
  auto begin_window = [&] {
    in_window_ = true;
    window_position_m_ = position_m;
    window_heading_rad_ = heading_rad;
    window_s_ = 0.0;
  };
  if (!asking) {
    in_window_ = false;
    return false;
  }
  if (!in_window_) {
    begin_window();
    return false;
  }
  window_s_ += dt_s;
  if (window_s_ < p.stall_s - 1e-9) return false;
  const double turned_rad = wrap_angle_rad(heading_rad - window_heading_rad_) * asked_side;
  const double moved_m = (position_m - window_position_m_).norm();
  if (turned_rad < p.stall_rate_rad_s * window_s_ && moved_m < p.stall_speed_m_s * window_s_) {
    turning_ = true;
    side_ = side;
    turning_s_ = 0.0;
  }
  begin_window();  // stalled or not, the next window starts here
  return turning_;
}

}  // namespace afnav
