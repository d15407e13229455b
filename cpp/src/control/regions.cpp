#include "afnav/control/regions.hpp"

#include <cmath>

#include "afnav/control/error.hpp"

namespace afnav {

void Disc::validate() const {
  require_positive("Disc", "radius_m", radius_m);
  require_finite("Disc", "center_x_m", center_x_m);
  require_finite("Disc", "center_y_m", center_y_m);
}
bool Disc::contains(const Eigen::Vector2d& p) const {
  const double dx = p.x() - center_x_m, dy = p.y() - center_y_m;
  return dx * dx + dy * dy <= radius_m * radius_m;
}

void Rectangle::validate() const {
  for (auto [name, v] : {std::pair{"x_min_m", x_min_m}, {"x_max_m", x_max_m}, {"y_min_m", y_min_m},
                         {"y_max_m", y_max_m}})
    require_finite("Rectangle", name, v);
  if (!(x_max_m > x_min_m)) fail_argument("Rectangle", "x_max_m", x_max_m, "must be > x_min_m = " + detail::to_text(x_min_m));
  if (!(y_max_m > y_min_m)) fail_argument("Rectangle", "y_max_m", y_max_m, "must be > y_min_m = " + detail::to_text(y_min_m));
}
bool Rectangle::contains(const Eigen::Vector2d& p) const {
  return p.x() >= x_min_m && p.x() <= x_max_m && p.y() >= y_min_m && p.y() <= y_max_m;
}

void Trapezoid::validate() const {
  require_finite("Trapezoid", "x_near_m", x_near_m);
  require_finite("Trapezoid", "x_far_m", x_far_m);
  if (!(x_far_m > x_near_m)) fail_argument("Trapezoid", "x_far_m", x_far_m, "must be > x_near_m = " + detail::to_text(x_near_m));
  require_non_negative("Trapezoid", "half_width_near_m", half_width_near_m);
  require_non_negative("Trapezoid", "half_width_far_m", half_width_far_m);
  if (half_width_near_m + half_width_far_m <= 0.0)
    fail_argument("Trapezoid", "half_width_far_m", half_width_far_m, "and half_width_near_m must not both be 0");
  require_finite("Trapezoid", "center_y_m", center_y_m);
}
bool Trapezoid::contains(const Eigen::Vector2d& p) const {
  if (p.x() < x_near_m || p.x() > x_far_m) return false;
  const double s = (p.x() - x_near_m) / (x_far_m - x_near_m);
  const double half_width = half_width_near_m + s * (half_width_far_m - half_width_near_m);
  return std::abs(p.y() - center_y_m) <= half_width;
}

void Sector::validate() const {
  require_finite("Sector", "angle_min_rad", angle_min_rad);
  require_finite("Sector", "angle_max_rad", angle_max_rad);
  if (angle_min_rad < -M_PI - 1e-12) fail_argument("Sector", "angle_min_rad", angle_min_rad, "must be >= -pi");
  if (angle_max_rad > M_PI + 1e-12) fail_argument("Sector", "angle_max_rad", angle_max_rad, "must be <= pi");
  if (!(angle_max_rad > angle_min_rad)) fail_argument("Sector", "angle_max_rad", angle_max_rad, "must be > angle_min_rad = " + detail::to_text(angle_min_rad));
  require_non_negative("Sector", "r_min_m", r_min_m);
  require_finite("Sector", "r_max_m", r_max_m);
  if (!(r_max_m > r_min_m)) fail_argument("Sector", "r_max_m", r_max_m, "must be > r_min_m = " + detail::to_text(r_min_m));
}
bool Sector::contains(const Eigen::Vector2d& p) const {
  const double rho = p.norm();
  if (rho < r_min_m || rho > r_max_m) return false;
  const double bearing = std::atan2(p.y(), p.x());
  return bearing >= angle_min_rad && bearing <= angle_max_rad;
}

void LateralLine::validate() const {
  require_finite("LateralLine", "d_m", d_m);
  require_non_negative("LateralLine", "width_m", width_m);
  if (std::isnan(x_min_m)) fail_argument("LateralLine", "x_min_m", x_min_m, "must not be NaN");
  if (std::isnan(x_max_m)) fail_argument("LateralLine", "x_max_m", x_max_m, "must not be NaN");
  if (!(x_max_m > x_min_m)) fail_argument("LateralLine", "x_max_m", x_max_m, "must be > x_min_m = " + detail::to_text(x_min_m));
}
bool LateralLine::contains(const Eigen::Vector2d& p) const {
  return p.x() >= x_min_m && p.x() <= x_max_m && std::abs(p.y() - d_m) <= 0.5 * width_m;
}

void validate_primitive(const Primitive& primitive) {
  std::visit([](const auto& shape) { shape.validate(); }, primitive);
}
bool primitive_contains(const Primitive& primitive, const Eigen::Vector2d& p_m) {
  return std::visit([&](const auto& shape) { return shape.contains(p_m); }, primitive);
}

void Region::validate() const {
  if (include.empty()) throw InvalidArgument("Region: include is empty; a region needs at least one primitive");
  for (const auto& p : include) validate_primitive(p);
  for (const auto& p : exclude) validate_primitive(p);
}
bool Region::contains(const Eigen::Vector2d& p_m) const {
  bool inside = false;
  for (const auto& p : include) inside = inside || primitive_contains(p, p_m);
  if (!inside) return false;
  for (const auto& p : exclude)
    if (primitive_contains(p, p_m)) return false;
  return true;
}

}  // namespace afnav
