#include "afnav/control/guidance/free_heading.hpp"

#include <cmath>

#include "afnav/control/angle.hpp"
#include "afnav/control/error.hpp"

namespace afnav {

void FreeHeadingParams::validate() const {
  require_positive("FreeHeadingParams", "look_ahead_m", look_ahead_m);
  require_positive("FreeHeadingParams", "half_width_m", half_width_m);
  require_positive("FreeHeadingParams", "step_rad", step_rad);
  if (!(switch_margin_rad >= 0.0))
    fail_argument("FreeHeadingParams", "switch_margin_rad", switch_margin_rad, "must be >= 0");
  if (step_rad > kPiRad / 2) fail_argument("FreeHeadingParams", "step_rad", step_rad, "must be <= pi/2");
}

bool heading_free(const Eigen::Vector2d* points_m, std::size_t n, double heading_rad, const FreeHeadingParams& p) {
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  for (std::size_t i = 0; i < n; ++i) {
    const double along = c * points_m[i].x() + s * points_m[i].y();
    if (along < 0.0 || along > p.look_ahead_m) continue;
    const double lateral = -s * points_m[i].x() + c * points_m[i].y();
    if (std::abs(lateral) <= p.half_width_m) return false;
  }
  return true;
}

FreeHeading nearest_free_heading(const Eigen::Vector2d* points_m, std::size_t n, double desired_rad,
                                 int preferred_side, const FreeHeadingParams& p) {
  FreeHeading out;
  out.heading_rad = wrap_angle_rad(desired_rad);
  if (heading_free(points_m, n, out.heading_rad, p)) return out;
  const int steps = static_cast<int>(std::floor(kPiRad / p.step_rad + 1e-9));
  auto try_side = [&](int side, int k) {
    const double h = desired_rad + side * k * p.step_rad;
    if (!heading_free(points_m, n, h, p)) return false;
    out.heading_rad = wrap_angle_rad(h);
    out.side = side;
    return true;
  };
  if (preferred_side != 0) {
    const int first = preferred_side > 0 ? 1 : -1;
    int k_first = 0;
    for (int k = 1; k <= steps && k_first == 0; ++k)
      if (heading_free(points_m, n, desired_rad + first * k * p.step_rad, p)) k_first = k;
    // The other side, as far as it could win: nearer than the preferred side's by more than the margin.
    const double limit = k_first == 0 ? steps + 1.0 : k_first - p.switch_margin_rad / p.step_rad;
    for (int k = 1; k <= steps && k < limit; ++k)
      if (try_side(-first, k)) return out;
    if (k_first != 0) {  // known free: no second strip test
      out.heading_rad = wrap_angle_rad(desired_rad + first * k_first * p.step_rad);
      out.side = first;
      return out;
    }
  } else {
    for (int k = 1; k <= steps; ++k)
      if (try_side(1, k) || try_side(-1, k)) return out;
  }
  out.found = false;
  return out;
}

}  // namespace afnav
