#pragma once
// The (range x azimuth) grid of an energyscape. Arrays over it are row-major [range, azimuth],
// ranges ascending, azimuths ascending (azimuth = theta, from boresight, positive to the left).
#include <cstddef>
#include <string>

namespace afnav {

struct PolarGrid {
  double r_min_m = 0.5;              // first range bin [m]
  double r_max_m = 5.0;              // last range bin [m]
  int n_ranges = 1181;               // range bins (0.5..5 m at 450 kHz, decimation 10: ~3.8 mm)
  double az_min_rad = -1.5707963267948966;  // first azimuth [rad] (-90 deg)
  double az_max_rad = 1.5707963267948966;   // last azimuth [rad] (+90 deg)
  int n_azimuths = 181;              // azimuth bins (1 degree steps)

  // Throws InvalidArgument naming the field and value: non-finite values, r_min_m < 0,
  // r_min_m >= r_max_m, az_min_rad >= az_max_rad, fewer than 2 ranges or azimuths,
  // azimuths outside [-pi, pi].
  void validate() const;

  double range_step_m() const { return (r_max_m - r_min_m) / (n_ranges - 1); }
  double azimuth_step_rad() const { return (az_max_rad - az_min_rad) / (n_azimuths - 1); }
  double range_m(int i) const { return r_min_m + i * range_step_m(); }
  double azimuth_rad(int k) const { return az_min_rad + k * azimuth_step_rad(); }
  std::size_t size() const { return static_cast<std::size_t>(n_ranges) * n_azimuths; }
  std::size_t index(int range_index, int azimuth_index) const {
    return static_cast<std::size_t>(range_index) * n_azimuths + azimuth_index;
  }
  // Nearest bin, or -1 outside the grid (half a bin of slack at each end).
  int nearest_range_index(double r_m) const;
  int nearest_azimuth_index(double theta_rad) const;

  // Every field equal (exactly: a grid and its copy, not two grids that merely look alike).
  bool operator==(const PolarGrid& o) const {
    return r_min_m == o.r_min_m && r_max_m == o.r_max_m && n_ranges == o.n_ranges && az_min_rad == o.az_min_rad &&
           az_max_rad == o.az_max_rad && n_azimuths == o.n_azimuths;
  }
  bool operator!=(const PolarGrid& o) const { return !(*this == o); }
  // "r_min_m=0.5, r_max_m=5, n_ranges=1181, az_min_rad=..., az_max_rad=..., n_azimuths=181" (for messages).
  std::string text() const;
};

}  // namespace afnav
