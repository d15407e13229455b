#include "afnav/sim/world/builders.hpp"

#include <algorithm>
#include <cmath>

#include "afnav/control/error.hpp"

namespace afnav::sim {

void append_polygon(WorldSpec& spec, std::vector<Eigen::Vector2d> vertices_m, const std::string& label,
                    const SurfaceProps& surface) {
  const std::size_t n = vertices_m.size();
  if (n < 3) fail_argument("append_polygon(" + label + ")", "vertices_m.size()", n, "must be >= 3");
  double twice_area = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = vertices_m[i];
    const Eigen::Vector2d& q = vertices_m[(i + 1) % n];
    twice_area += p.x() * q.y() - q.x() * p.y();
  }
  if (!std::isfinite(twice_area) || twice_area == 0.0)
    fail_argument("append_polygon(" + label + ")", "area_m2", twice_area / 2.0, "must be finite and non-zero");
  if (twice_area < 0.0) std::reverse(vertices_m.begin(), vertices_m.end());
  for (std::size_t i = 0; i < n; ++i) {
    StaticWall w;
    w.segment.a_m = vertices_m[i];
    w.segment.b_m = vertices_m[(i + 1) % n];
    w.segment.reflectivity = surface.reflectivity;
    w.segment.roughness = surface.roughness;
    w.label = label;
    spec.walls.push_back(w);
  }
}

std::vector<Eigen::Vector2d> box_corners(const Eigen::Vector2d& center_m, double length_m, double width_m,
                                         double heading_rad) {
  const Eigen::Vector2d u(std::cos(heading_rad), std::sin(heading_rad));
  const Eigen::Vector2d n(-u.y(), u.x());
  const Eigen::Vector2d hl = 0.5 * length_m * u, hw = 0.5 * width_m * n;
  return {center_m - hl - hw, center_m + hl - hw, center_m + hl + hw, center_m - hl + hw};
}

void append_box(WorldSpec& spec, const Eigen::Vector2d& center_m, double length_m, double width_m,
                double heading_rad, const std::string& label, const SurfaceProps& surface) {
  require_positive("append_box(" + label + ")", "length_m", length_m);
  require_positive("append_box(" + label + ")", "width_m", width_m);
  append_polygon(spec, box_corners(center_m, length_m, width_m, heading_rad), label, surface);
}

void append_thick_wall(WorldSpec& spec, const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m,
                       double thickness_m, const std::string& label, const SurfaceProps& surface) {
  const Eigen::Vector2d d = b_m - a_m;
  if (!(d.norm() > 0.0)) fail_argument("append_thick_wall(" + label + ")", "length_m", d.norm(), "must be > 0");
  append_box(spec, 0.5 * (a_m + b_m), d.norm(), thickness_m, std::atan2(d.y(), d.x()), label, surface);
}

}  // namespace afnav::sim
