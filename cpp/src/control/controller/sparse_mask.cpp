#include "control/controller/sparse_mask.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <limits>
#include <variant>

#include "afnav/control/error.hpp"
#include "afnav/control/flow.hpp"

namespace afnav {
namespace {
// A sensor that sees fewer cells of a flow line than this ignores the line [cells]: a line that only
// grazes the field of view (at d beyond a side sensor's range) averages over a few cells of one
// wall point and would read as a wall along the whole line.
constexpr std::size_t kMinLineCells = 10;
}  // namespace

RunMask run_mask(const TernaryMask& mask) {
  const PolarGrid& g = mask.grid;
  RunMask out;
  for (int i = 0; i < g.n_ranges; ++i) {
    const double r = g.range_m(i);
    const float inv_r2 = r > 0.0 ? static_cast<float>(1.0 / (r * r)) : 0.f;
    int k = 0;
    while (k < g.n_azimuths) {
      const std::int8_t s = mask.at(i, k);
      if (s == 0) {
        ++k;
        continue;
      }
      int end = k + 1;
      while (end < g.n_azimuths && mask.at(i, end) == s) ++end;
      MaskRun run;
      run.start = static_cast<std::uint32_t>(g.index(i, k));
      run.row = static_cast<std::uint32_t>(i);
      run.length = static_cast<std::uint16_t>(end - k);
      run.sign = s;
      run.inv_r2_per_m2 = inv_r2;
      out.runs.push_back(run);
      out.cells += static_cast<std::size_t>(end - k);
      k = end;
    }
  }
  return out;
}

LineMasks flow_line_masks(const SensorMount& mount, const PolarGrid& grid, const double* d_m, int n) {
  LineMasks out;
  out.begin.reserve(static_cast<std::size_t>(n) + 1);
  out.begin.push_back(0);
  for (int line = 0; line < n; ++line) {
    const std::size_t first = out.cell.size();
    const std::vector<double> ranges = flow::lateral_flowline(mount, d_m[line], grid);
    for (int k = 0; k < grid.n_azimuths; ++k) {
      const double r = ranges[static_cast<std::size_t>(k)];
      if (std::isnan(r)) continue;
      const int i = grid.nearest_range_index(r);
      if (i < 0 || i >= grid.n_ranges) continue;
      out.cell.push_back(static_cast<std::uint32_t>(grid.index(i, k)));
      out.sqrt_r.push_back(static_cast<float>(std::sqrt(grid.range_m(i))));
    }
    if (out.cell.size() - first < kMinLineCells) {
      out.cell.resize(first);
      out.sqrt_r.resize(first);
    }
    // Memory order within the line: the tick's reads then walk the energyscape forwards.
    std::vector<std::pair<std::uint32_t, float>> order;
    for (std::size_t q = first; q < out.cell.size(); ++q) order.emplace_back(out.cell[q], out.sqrt_r[q]);
    std::sort(order.begin(), order.end());
    for (std::size_t q = first; q < out.cell.size(); ++q) {
      out.cell[q] = order[q - first].first;
      out.sqrt_r[q] = order[q - first].second;
    }
    out.begin.push_back(static_cast<std::uint32_t>(out.cell.size()));
  }
  return out;
}

namespace {
bool has_lateral_line(const Region& region) {
  for (const auto& p : region.include)
    if (std::holds_alternative<LateralLine>(p)) return true;
  return false;
}

// The same cells and signs as ternary_mask() for regions without LateralLine primitives, several
// regions in one pass, with each cell's robot-frame point computed once (and by multiplication:
// the heading's cos/sin per azimuth are precomputed).
std::vector<TernaryMask> region_masks(const std::vector<const Region*>& regions, const SensorMount& mount,
                                      const PolarGrid& grid) {
  std::vector<TernaryMask> masks;
  for (const Region* r : regions) {
    r->validate();
    masks.push_back(TernaryMask{grid, std::vector<std::int8_t>(grid.size(), 0)});
  }
  std::vector<double> c(static_cast<std::size_t>(grid.n_azimuths)), s(c.size());
  for (int k = 0; k < grid.n_azimuths; ++k) {
    const double heading = mount.delta_rad() + grid.azimuth_rad(k);
    c[static_cast<std::size_t>(k)] = std::cos(heading);
    s[static_cast<std::size_t>(k)] = std::sin(heading);
  }
  const Eigen::Vector2d origin = mount.position_m();
  for (int i = 0; i < grid.n_ranges; ++i) {
    const double r = grid.range_m(i);
    for (int k = 0; k < grid.n_azimuths; ++k) {
      const Eigen::Vector2d p(origin.x() + r * c[static_cast<std::size_t>(k)],
                              origin.y() + r * s[static_cast<std::size_t>(k)]);
      for (std::size_t q = 0; q < regions.size(); ++q)
        if (regions[q]->contains(p)) masks[q].values[grid.index(i, k)] = static_cast<std::int8_t>(side_of(p));
    }
  }
  return masks;
}
}  // namespace

SensorMasks build_sensor_masks(const SensorMount& mount, const PolarGrid& grid,
                               const ControllerRegions& regions, const double* d_m, int n,
                               const Region* record) {
  mount.validate();
  grid.validate();
  const Region empty{};
  const int n_regions = record != nullptr ? 5 : 4;
  const Region* all[5] = {&regions.ca, &regions.ca_rear, &regions.oa, &regions.rcf, record != nullptr ? record : &empty};
  std::vector<const Region*> fast;
  for (int i = 0; i < n_regions; ++i)
    if (!has_lateral_line(*all[i])) fast.push_back(all[i]);
  const std::vector<TernaryMask> fast_masks = region_masks(fast, mount, grid);
  RunMask runs[5];
  std::size_t q = 0;
  for (int i = 0; i < n_regions; ++i) {
    // Regions with LateralLine primitives take ternary_mask()'s nearest-cell rule.
    runs[i] = has_lateral_line(*all[i]) ? run_mask(ternary_mask(*all[i], mount, grid))
                                        : run_mask(fast_masks[q++]);
  }
  SensorMasks m;
  m.ca = std::move(runs[0]);
  m.ca_rear = std::move(runs[1]);
  m.oa = std::move(runs[2]);
  m.rcf = std::move(runs[3]);
  m.record = std::move(runs[4]);
  m.aff = flow_line_masks(mount, grid, d_m, n);
  return m;
}

}  // namespace afnav
