#include "afnav/control/ternary_mask.hpp"

#include <algorithm>
#include <cmath>

#include "afnav/control/flow.hpp"

namespace afnav {

std::size_t TernaryMask::count_nonzero() const {
  return static_cast<std::size_t>(
      std::count_if(values.begin(), values.end(), [](std::int8_t v) { return v != 0; }));
}

TernaryMask ternary_mask(const Region& region, const SensorMount& mount, const PolarGrid& grid) {
  region.validate();
  mount.validate();
  grid.validate();
  TernaryMask mask{grid, std::vector<std::int8_t>(grid.size(), 0)};
  auto excluded = [&](const Eigen::Vector2d& p) {
    for (const auto& e : region.exclude)
      if (primitive_contains(e, p)) return true;
    return false;
  };
  for (int k = 0; k < grid.n_azimuths; ++k) {
    const double theta = grid.azimuth_rad(k);
    for (int i = 0; i < grid.n_ranges; ++i) {
      const Eigen::Vector2d p = mount.to_robot(grid.range_m(i), theta);
      if (region.contains(p)) mask.values[grid.index(i, k)] = static_cast<std::int8_t>(side_of(p));
    }
  }
  // A lateral line also owns the range cell nearest to its exact flow line at every azimuth.
  for (const auto& primitive : region.include) {
    const auto* line = std::get_if<LateralLine>(&primitive);
    if (line == nullptr) continue;
    const std::vector<double> ranges = flow::lateral_flowline(mount, line->d_m, grid);
    for (int k = 0; k < grid.n_azimuths; ++k) {
      const double r = ranges[static_cast<std::size_t>(k)];
      if (std::isnan(r)) continue;
      const int i = grid.nearest_range_index(r);
      const Eigen::Vector2d exact = mount.to_robot(r, grid.azimuth_rad(k));
      if (i < 0 || exact.x() < line->x_min_m || exact.x() > line->x_max_m || excluded(exact)) continue;
      mask.values[grid.index(i, k)] = static_cast<std::int8_t>(side_of(exact));
    }
  }
  return mask;
}

}  // namespace afnav
