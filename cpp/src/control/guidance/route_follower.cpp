#include "afnav/control/guidance/route_follower.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "afnav/control/angle.hpp"
#include "afnav/control/error.hpp"

namespace afnav {

void RouteFollowerParams::validate() const {
  const char* w = "RouteFollowerParams";
  require_positive(w, "look_ahead_m", look_ahead_m);
  require_positive(w, "min_look_ahead_m", min_look_ahead_m);
  if (min_look_ahead_m > look_ahead_m)
    fail_argument(w, "min_look_ahead_m", min_look_ahead_m, "must be <= look_ahead_m");
  require_positive(w, "max_cut_m", max_cut_m);
  require_positive(w, "v_max_m_s", v_max_m_s);
  require_positive(w, "omega_max_rad_s", omega_max_rad_s);
  require_positive(w, "k_heading_1_s", k_heading_1_s);
  require_positive(w, "turn_in_place_rad", turn_in_place_rad);
  if (turn_in_place_rad > kPiRad) fail_argument(w, "turn_in_place_rad", turn_in_place_rad, "must be <= pi");
  require_positive(w, "slow_down_1_s", slow_down_1_s);
  require_positive(w, "off_route_m", off_route_m);
  require_positive(w, "end_radius_m", end_radius_m);
  require_positive(w, "search_window_m", search_window_m);
}

RouteFollower::RouteFollower(const RouteFollowerParams& params) : p_(params) { p_.validate(); }

void RouteFollower::set_route(std::vector<Eigen::Vector2d> points_m) {
  if (points_m.size() < 2) fail_argument("RouteFollower::set_route", "points_m.size()", points_m.size(), "must be >= 2");
  for (std::size_t i = 0; i < points_m.size(); ++i) {
    if (!points_m[i].allFinite())
      fail_argument("RouteFollower::set_route", "points_m[" + std::to_string(i) + "].x", points_m[i].x(),
                    "must be a finite point");
    if (i > 0 && points_m[i] == points_m[i - 1])
      fail_argument("RouteFollower::set_route", "points_m[" + std::to_string(i) + "].x", points_m[i].x(),
                    "repeats the point before it");
  }
  points_ = std::move(points_m);
  cum_.assign(points_.size(), 0.0);
  for (std::size_t i = 1; i < points_.size(); ++i) cum_[i] = cum_[i - 1] + (points_[i] - points_[i - 1]).norm();
  progress_m_ = 0.0;
}

void RouteFollower::clear() {
  points_.clear();
  cum_.clear();
  progress_m_ = 0.0;
}

Eigen::Vector2d RouteFollower::point_at(double s_m) const {
  if (points_.empty()) return Eigen::Vector2d::Zero();
  const double s = std::clamp(s_m, 0.0, cum_.back());
  const auto it = std::upper_bound(cum_.begin(), cum_.end(), s);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(it - cum_.begin()), points_.size() - 1);
  const std::size_t a = i == 0 ? 0 : i - 1;
  const double len = cum_[i] - cum_[a];
  const double t = len > 0.0 ? (s - cum_[a]) / len : 0.0;
  return points_[a] + t * (points_[i] - points_[a]);
}

double RouteFollower::cut_m(const Eigen::Vector2d& r, double s0_m, const Eigen::Vector2d& c, double s1_m) const {
  const Eigen::Vector2d e = c - r;
  const double len2 = e.squaredNorm();
  double worst = 0.0;
  auto it = std::upper_bound(cum_.begin(), cum_.end(), s0_m);
  for (; it != cum_.end() && *it < s1_m; ++it) {
    const Eigen::Vector2d& q = points_[static_cast<std::size_t>(it - cum_.begin())];
    const double t = len2 > 0.0 ? std::clamp((q - r).dot(e) / len2, 0.0, 1.0) : 0.0;
    worst = std::max(worst, (r + t * e - q).norm());
  }
  return worst;
}

Eigen::Vector2d RouteFollower::carrot(const Eigen::Vector2d& r, double s_m) const {
  double look = p_.look_ahead_m;
  Eigen::Vector2d c = point_at(s_m + look);
  while (look > p_.min_look_ahead_m && cut_m(r, s_m, c, s_m + look) > p_.max_cut_m) {
    look = std::max(p_.min_look_ahead_m, 0.7 * look);
    c = point_at(s_m + look);
  }
  return c;
}

RouteCommand RouteFollower::step(double x_m, double y_m, double heading_rad) {
  RouteCommand out;
  if (points_.empty() || !std::isfinite(x_m) || !std::isfinite(y_m) || !std::isfinite(heading_rad)) {
    out.at_end = points_.empty();
    return out;
  }
  const Eigen::Vector2d r(x_m, y_m);
  // The closest point on the segments that start within the search window ahead of the progress.
  double best_d = INFINITY, best_s = progress_m_;
  const double s_max = progress_m_ + p_.search_window_m;
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    if (cum_[i + 1] < progress_m_) continue;  // behind
    if (cum_[i] > s_max) break;
    const Eigen::Vector2d a = points_[i], e = points_[i + 1] - a;
    const double len2 = e.squaredNorm();
    double t = std::clamp((r - a).dot(e) / len2, 0.0, 1.0);
    double s = cum_[i] + t * (cum_[i + 1] - cum_[i]);
    if (s < progress_m_ || s > s_max) {  // never behind the progress, never beyond the window
      s = std::clamp(s, progress_m_, s_max);
      t = (s - cum_[i]) / (cum_[i + 1] - cum_[i]);
    }
    const double d = (a + t * e - r).norm();
    if (d < best_d) best_d = d, best_s = s;
  }
  progress_m_ = best_s;
  out.progress_m = best_s;
  out.distance_m = best_d;
  out.off_route = best_d > p_.off_route_m;
  const double left_m = (points_.back() - r).norm();
  out.at_end = left_m <= p_.end_radius_m;
  if (out.at_end) return out;
  const Eigen::Vector2d c = carrot(r, best_s);
  const Eigen::Vector2d to_c = (c - r).norm() > 1e-9 ? Eigen::Vector2d(c - r) : Eigen::Vector2d(points_.back() - r);
  const double alpha = wrap_angle_rad(std::atan2(to_c.y(), to_c.x()) - heading_rad);
  out.omega_rad_s = std::clamp(p_.k_heading_1_s * alpha, -p_.omega_max_rad_s, p_.omega_max_rad_s);  // on the spot
  if (std::abs(alpha) < p_.turn_in_place_rad) {
    const double to_end_m = (cum_.back() - best_s) + best_d;
    // The arc through the carrot has curvature 2 sin(alpha) / d: at most omega_max of turn rate.
    const double d = to_c.norm(), sin_a = std::abs(std::sin(alpha));
    const double v_arc = sin_a > 1e-9 ? p_.omega_max_rad_s * d / (2.0 * sin_a) : p_.v_max_m_s;
    out.v_m_s = std::min({p_.v_max_m_s * std::cos(alpha), p_.slow_down_1_s * to_end_m, v_arc, p_.v_max_m_s});
    out.v_m_s = std::max(out.v_m_s, 0.0);
    // Pure pursuit: the arc through the carrot.
    out.omega_rad_s = std::clamp(out.v_m_s * 2.0 * std::sin(alpha) / std::max(d, 1e-9), -p_.omega_max_rad_s,
                                 p_.omega_max_rad_s);
  }
  return out;
}

}  // namespace afnav
