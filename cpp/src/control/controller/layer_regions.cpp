#include "afnav/control/controller/layer_regions.hpp"

#include <limits>

#include "afnav/control/error.hpp"

namespace afnav {

void RegionGeometry::validate() const {
  const char* where = "RegionGeometry";
  require_positive(where, "robot_radius_m", robot_radius_m);
  require_non_negative(where, "clearance_m", clearance_m);
  require_positive(where, "ca_radius_m", ca_radius_m);
  require_positive(where, "oa_length_m", oa_length_m);
  require_finite(where, "rcf_length_m", rcf_length_m);
  if (!(rcf_length_m > rcf_x_min_m()))
    fail_argument(where, "rcf_length_m", rcf_length_m, "must be > 2 x robot_radius_m = " + detail::to_text(rcf_x_min_m()));
  require_finite(where, "rcf_outer_m", rcf_outer_m);
  if (!(rcf_outer_m > half_width_m()))
    fail_argument(where, "rcf_outer_m", rcf_outer_m,
                  "must be > robot_radius_m + clearance_m = " + detail::to_text(half_width_m()));
}

void ControllerRegions::validate() const {
  auto check = [](const Region& r, const char* name) {
    try {
      r.validate();
    } catch (const InvalidArgument& e) {
      throw InvalidArgument(std::string("ControllerRegions.") + name + ": " + e.what());
    }
  };
  check(ca, "ca");
  check(ca_rear, "ca_rear");
  check(oa, "oa");
  check(rcf, "rcf");
}

ControllerRegions default_regions(const RegionGeometry& g) {
  g.validate();
  constexpr double kFar = 1e3;  // "unbounded" for the excluding half planes [m]
  const double w = g.half_width_m();
  const Rectangle beyond_left{-kFar, kFar, w, kFar};
  const Rectangle beyond_right{-kFar, kFar, -kFar, -w};
  // Front: x > -1e-12 (x = 0 belongs to the front); rear: x < -1e-12.
  const Rectangle behind{-kFar, -1e-12, -kFar, kFar};
  const Rectangle ahead{-1e-12, kFar, -kFar, kFar};
  const Disc disc{g.ca_radius_m, 0.0, 0.0};
  ControllerRegions r;
  r.ca.include = {disc};
  r.ca.exclude = {behind, beyond_left, beyond_right};
  r.ca_rear.include = {disc};
  r.ca_rear.exclude = {ahead, beyond_left, beyond_right};
  r.oa.include = {Rectangle{0.0, g.oa_length_m, -w, w}};
  r.rcf.include = {Rectangle{g.rcf_x_min_m(), g.rcf_length_m, w, g.rcf_outer_m},
                   Rectangle{g.rcf_x_min_m(), g.rcf_length_m, -g.rcf_outer_m, -w}};
  return r;
}

}  // namespace afnav
