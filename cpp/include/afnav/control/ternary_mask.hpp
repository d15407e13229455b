#pragma once
// A control region turned into a ternary mask in one sensor's energyscape grid:
// +1 where the cell's point lies in the region left of the robot's x axis, -1 right, 0 outside.
#include <cstdint>
#include <vector>

#include "afnav/control/polar_grid.hpp"
#include "afnav/control/regions.hpp"
#include "afnav/control/sensor_mount.hpp"

namespace afnav {

struct TernaryMask {
  PolarGrid grid;
  std::vector<std::int8_t> values;  // row-major [range, azimuth]
  std::int8_t at(int range_index, int azimuth_index) const {
    return values[grid.index(range_index, azimuth_index)];
  }
  std::size_t count_nonzero() const;
};

// Validates the arguments, then evaluates the region at every cell's robot-frame point.
// LateralLine primitives also take, at every azimuth, the range cell nearest to their exact flow
// line, so a line of zero width is still an unbroken set of cells.
TernaryMask ternary_mask(const Region& region, const SensorMount& mount, const PolarGrid& grid);

}  // namespace afnav
