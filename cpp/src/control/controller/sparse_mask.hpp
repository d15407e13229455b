#pragma once
// Masks precomputed once per sensor, in the two sparse forms a tick reads fast:
// - RunMask (regions of CA, OA, RCF): runs of consecutive azimuth cells of one range row with one
//   sign, each carrying its row's 1/r^2, so a tick sums contiguous memory.
// - LineMasks (AFF flow lines F_{d,j}): for every lateral distance d the list of its cells with
//   their sqrt(r) weight, and |F_{d,j}|.
#include <cstdint>
#include <vector>

#include "afnav/control/controller/params.hpp"
#include "afnav/control/polar_grid.hpp"
#include "afnav/control/sensor_mount.hpp"
#include "afnav/control/ternary_mask.hpp"

namespace afnav {

struct MaskRun {
  std::uint32_t start = 0;    // flat index [range * n_azimuths + azimuth] of the first cell
  std::uint32_t row = 0;      // its range row (start / n_azimuths)
  std::uint16_t length = 0;   // cells in the run (same range row, consecutive azimuths)
  std::int8_t sign = 0;       // +1 left of the robot's x axis, -1 right
  float inv_r2_per_m2 = 0.f;  // 1 / r^2 of the row [1/m^2]
};

struct RunMask {
  std::vector<MaskRun> runs;
  std::size_t cells = 0;      // sum of the runs' lengths
  int rows_spanned() const { return runs.empty() ? 0 : static_cast<int>(runs.back().row) + 1; }  // 1 + last row
};

// The non-zero cells of a ternary mask as runs.
RunMask run_mask(const TernaryMask& mask);

struct LineMasks {
  std::vector<std::uint32_t> cell;   // flat cell indices, line after line
  std::vector<float> sqrt_r;         // sqrt(r) of each cell [sqrt(m)]
  std::vector<std::uint32_t> begin;  // line n owns entries [begin[n], begin[n + 1]); size lines + 1
  int lines() const { return static_cast<int>(begin.size()) - 1; }
  std::uint32_t count(int line) const { return begin[line + 1] - begin[line]; }  // |F_{d,j}|
};

// For each lateral distance d_m[n] (robot frame, + left) the cells of the sensor's grid on the
// linear-motion flow line of y = d: at every azimuth the range cell nearest to the exact line. A
// line with fewer than 10 cells is left empty (the sensor barely sees it).
LineMasks flow_line_masks(const SensorMount& mount, const PolarGrid& grid, const double* d_m, int n);

// Everything one sensor's tick reads.
struct SensorMasks {
  RunMask ca, ca_rear, oa, rcf;
  RunMask record;       // where the echo memory takes its echoes from (empty when it is off)
  LineMasks aff;
};

SensorMasks build_sensor_masks(const SensorMount& mount, const PolarGrid& grid,
                               const ControllerRegions& regions, const double* d_m, int n,
                               const Region* record = nullptr);

}  // namespace afnav
