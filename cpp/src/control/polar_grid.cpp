#include "afnav/control/polar_grid.hpp"

#include <cmath>

#include "afnav/control/error.hpp"

namespace afnav {

void PolarGrid::validate() const {
  const char* where = "PolarGrid";
  require_non_negative(where, "r_min_m", r_min_m);
  require_finite(where, "r_max_m", r_max_m);
  if (!(r_max_m > r_min_m)) fail_argument(where, "r_max_m", r_max_m, "must be > r_min_m = " + detail::to_text(r_min_m));
  if (n_ranges < 2) fail_argument(where, "n_ranges", n_ranges, "must be >= 2");
  require_finite(where, "az_min_rad", az_min_rad);
  require_finite(where, "az_max_rad", az_max_rad);
  if (az_min_rad < -M_PI - 1e-12) fail_argument(where, "az_min_rad", az_min_rad, "must be >= -pi");
  if (az_max_rad > M_PI + 1e-12) fail_argument(where, "az_max_rad", az_max_rad, "must be <= pi");
  if (!(az_max_rad > az_min_rad)) fail_argument(where, "az_max_rad", az_max_rad, "must be > az_min_rad = " + detail::to_text(az_min_rad));
  if (n_azimuths < 2) fail_argument(where, "n_azimuths", n_azimuths, "must be >= 2");
}

int PolarGrid::nearest_range_index(double r_m) const {
  if (!std::isfinite(r_m)) return -1;
  const double i = std::round((r_m - r_min_m) / range_step_m());
  return (i < 0.0 || i > n_ranges - 1) ? -1 : static_cast<int>(i);
}

int PolarGrid::nearest_azimuth_index(double theta_rad) const {
  if (!std::isfinite(theta_rad)) return -1;
  const double k = std::round((theta_rad - az_min_rad) / azimuth_step_rad());
  return (k < 0.0 || k > n_azimuths - 1) ? -1 : static_cast<int>(k);
}

std::string PolarGrid::text() const {
  return "r_min_m=" + detail::to_text(r_min_m) + ", r_max_m=" + detail::to_text(r_max_m) +
         ", n_ranges=" + std::to_string(n_ranges) + ", az_min_rad=" + detail::to_text(az_min_rad) +
         ", az_max_rad=" + detail::to_text(az_max_rad) + ", n_azimuths=" + std::to_string(n_azimuths);
}

}  // namespace afnav
