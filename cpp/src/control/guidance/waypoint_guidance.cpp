#include "afnav/control/guidance/waypoint_guidance.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "afnav/control/angle.hpp"
#include "afnav/control/error.hpp"

namespace afnav {
namespace {
double approach(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}
}  // namespace

WaypointGuidance::WaypointGuidance(std::vector<Eigen::Vector2d> waypoints_m, const GuidanceParams& params)
    : waypoints_(std::move(waypoints_m)), params_(params) {
  params_.validate();
  if (waypoints_.empty()) fail_argument("WaypointGuidance", "waypoints_m.size()", 0, "must be >= 1");
  for (std::size_t i = 0; i < waypoints_.size(); ++i)
    for (int k = 0; k < 2; ++k)
      require_finite("WaypointGuidance", "waypoints_m[" + std::to_string(i) + "][" + std::to_string(k) + "]",
                     waypoints_[i][k]);
  rest_length_m_.assign(waypoints_.size(), 0.0);
  for (int i = static_cast<int>(waypoints_.size()) - 2; i >= 0; --i)
    rest_length_m_[i] = rest_length_m_[i + 1] + (waypoints_[i + 1] - waypoints_[i]).norm();
}

void WaypointGuidance::reset() {
  index_ = 0;
  v_m_s_ = 0.0;
  omega_rad_s_ = 0.0;
  t_s_ = 0.0;
  detour_side_ = 0;
  next_side_ = 0;
  progress_index_ = -1;
  slide_side_ = 0;
  last_slide_side_ = 0;
  stalled_turn_.reset();
  stalled_turn_index_ = -1;
}

// heading_error_rad = bearing of the waypoint - heading (wrapped).
void WaypointGuidance::update_detour(double e_m, double heading_error_rad) {
  const GuidanceParams& p = params_;
  if (progress_index_ != index_) {  // a new waypoint: fresh progress state, no detour, no slide side
    progress_index_ = index_;
    last_slide_side_ = 0;
    ref_distance_m_ = e_m;
    ref_t_s_ = t_s_;
    detour_side_ = 0;
    next_side_ = 0;
    return;
  }
  if (!(p.detour_after_s > 0.0)) return;
  if (e_m <= ref_distance_m_ - p.detour_progress_m) {
    ref_distance_m_ = e_m;
    ref_t_s_ = t_s_;
  }
  if (detour_side_ != 0) {
    if (e_m <= detour_start_m_ - p.detour_progress_m) {  // the detour got round: back to the waypoint
      next_side_ = detour_side_;
      detour_side_ = 0;
      ref_distance_m_ = e_m;
      ref_t_s_ = t_s_;
    } else if (t_s_ - detour_t0_s_ >= p.detour_max_s) {  // no way round on this side: the other one
      detour_side_ = -detour_side_;
      detour_t0_s_ = t_s_;
      detour_start_m_ = e_m;
    }
  } else if (t_s_ - ref_t_s_ >= p.detour_after_s) {
    const int turned_side = heading_error_rad <= 0.0 ? 1 : -1;
    const int first_side = p.detour_follows_slide && last_slide_side_ != 0 ? last_slide_side_ : turned_side;
    detour_side_ = next_side_ != 0 ? next_side_ : first_side;
    detour_t0_s_ = t_s_;
    detour_start_m_ = e_m;
  }
}

GuidanceOutput WaypointGuidance::step(double x_m, double y_m, double heading_rad, double dt_s) {
  return step(x_m, y_m, heading_rad, dt_s, nullptr, 0);
}

GuidanceOutput WaypointGuidance::step(double x_m, double y_m, double heading_rad, double dt_s,
                                      const Eigen::Vector2d* points_m, std::size_t n_points) {
  const GuidanceParams& p = params_;
  const int n = static_cast<int>(waypoints_.size());
  const bool pose_ok = std::isfinite(x_m) && std::isfinite(y_m) && std::isfinite(heading_rad);
  const double dt = (std::isfinite(dt_s) && dt_s > 0.0) ? dt_s : 0.0;
  const Eigen::Vector2d pos(x_m, y_m);
  while (pose_ok && index_ < n && (waypoints_[index_] - pos).norm() <= p.acceptance_radius_m) ++index_;

  double v_target = 0.0, omega_target = 0.0;
  t_s_ += dt;
  if (pose_ok && index_ < n) {
    const Eigen::Vector2d to_wp = waypoints_[index_] - pos;
    const double e = to_wp.norm();  // > acceptance radius > 0
    const double bearing = std::atan2(to_wp.y(), to_wp.x());
    // A first detour keeps the turn the robot has: heading left of the bearing -> detour left (+1).
    update_detour(e, wrap_angle_rad(bearing - heading_rad));
    const bool sliding = p.slide_look_ahead_m > 0.0 && points_m != nullptr;
    FreeHeadingParams fp;
    fp.look_ahead_m = p.slide_look_ahead_m;
    fp.half_width_m = p.slide_half_width_m;
    fp.step_rad = p.slide_step_rad;
    if (p.slide_switch_margin_rad > 0.0) fp.switch_margin_rad = p.slide_switch_margin_rad;
    double alpha = wrap_angle_rad(bearing + detour_side_ * p.detour_angle_rad - heading_rad);
    if (sliding) {
      const FreeHeading free = nearest_free_heading(points_m, n_points, alpha, slide_side_, fp);
      slide_side_ = free.found ? free.side : 0;
      if (slide_side_ != 0 && detour_side_ == 0) last_slide_side_ = slide_side_;  // round the waypoint's heading, not a detour's
      alpha = free.heading_rad;
    } else {
      slide_side_ = 0;
    }
    if (stalled_turn_index_ != index_) {  // a new waypoint: a turn held for the last one is not this one's
      stalled_turn_.reset();
      stalled_turn_index_ = index_;
    }
    StalledTurnParams st;
    st.stall_s = p.turn_stall_s;
    st.stall_rate_rad_s = p.turn_stall_rate_rad_s;
    st.stall_speed_m_s = p.turn_stall_speed_m_s;
    st.exit_rad = p.turn_stall_exit_rad;
    st.max_s = p.turn_stall_max_s;
    const bool on_the_spot = stalled_turn_.update(pos, heading_rad, dt, alpha, omega_rad_s_, p.omega_max_rad_s, st);
    const double s = e + rest_length_m_[index_];
    v_target = on_the_spot ? 0.0 : std::clamp(p.gamma_1_s * s * std::cos(alpha), 0.0, p.v_max_m_s);
    if (p.turn_in_place_rad > 0.0)
      v_target *= std::clamp((p.turn_in_place_rad - std::abs(alpha)) / (0.5 * p.turn_in_place_rad), 0.0, 1.0);
    const double sin_abs = std::abs(std::sin(alpha));
    if (sin_abs > 0.0) v_target = std::min(v_target, 0.5 * p.omega_max_rad_s * e / sin_abs);
    omega_target = std::clamp(p.k_1_s * alpha + v_target * std::sin(alpha) / e, -p.omega_max_rad_s,
                              p.omega_max_rad_s);
  }
  v_m_s_ = std::clamp(approach(v_m_s_, v_target, p.accel_max_m_s2 * dt), 0.0, p.v_max_m_s);
  omega_rad_s_ = std::clamp(approach(omega_rad_s_, omega_target, p.angular_accel_max_rad_s2 * dt),
                            -p.omega_max_rad_s, p.omega_max_rad_s);
  GuidanceOutput out;
  out.v_m_s = v_m_s_;
  out.omega_rad_s = omega_rad_s_;
  out.waypoint_index = index_;
  out.reached_count = index_;
  out.finished = index_ >= n;
  if (out.finished) detour_side_ = slide_side_ = 0;  // no waypoint left to detour or slide round
  out.detour_side = detour_side_;
  out.slide_side = slide_side_;
  out.stalled_turn = !out.finished && stalled_turn_.turning();
  return out;
}

}  // namespace afnav
