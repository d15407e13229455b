#include "control/controller/echo_recorder.hpp"

#include <algorithm>
#include <cmath>

#include "control/controller/region_sums.hpp"

namespace afnav {
namespace {
// The range a strong echo's sidelobes spread over, each side [m]: the array's near-field delays
// spread them over about +-3 cm of range, wider than the echo's own +-1 cm (sidelobe_filter.hpp).
constexpr double kGhostWindow_m = 0.03;
}  // namespace

EchoRecorder::EchoRecorder(const PolarGrid& grid, const ControllerParams& params)
    : grid_(grid),
      floor_(static_cast<float>(params.clutter_floor)),
      threshold_(static_cast<float>(params.oa.threshold)),
      first_row_(static_cast<std::size_t>(grid.n_azimuths), -1),
      first_amplitude_(static_cast<std::size_t>(grid.n_azimuths), 0.f) {
  const EchoMemoryParams& m = params.memory;
  if (m.ghost_margin > 0.0 && !m.sidelobe_envelope.empty())
    ghosts_ = SidelobeFilter(m.sidelobe_envelope, kSidelobeEnvelopeStep, grid_, kGhostWindow_m, m.ghost_margin);
  if (!ghosts_.enabled()) return;
  const double du_lobe = ghosts_.main_lobe_du();  // the main lobe: |du| below its first sidelobe
  lobe_left_.assign(static_cast<std::size_t>(grid.n_azimuths), 0);
  lobe_right_.assign(static_cast<std::size_t>(grid.n_azimuths), 0);
  for (int az = 0; az < grid.n_azimuths; ++az) {
    const double u = std::sin(grid.azimuth_rad(az));
    int& left = lobe_left_[static_cast<std::size_t>(az)];
    int& right = lobe_right_[static_cast<std::size_t>(az)];
    while (az - left - 1 >= 0 && u - std::sin(grid.azimuth_rad(az - left - 1)) < du_lobe) ++left;
    while (az + right + 1 < grid.n_azimuths && std::sin(grid.azimuth_rad(az + right + 1)) - u < du_lobe) ++right;
  }
}

void EchoRecorder::record(const RunMask& mask, const SensorMount& mount, const float* energyscape,
                          EchoMemory& memory) {
  const int n_az = grid_.n_azimuths;
  const bool ghosts = ghosts_.enabled();
  // The lowest level a recorded cell can have: no strong cell below it can matter.
  if (ghosts && !mask.runs.empty()) ghosts_.begin(mask, energyscape, kEnergyCap, floor_ + threshold_);
  int* first_row = first_row_.data();
  float* first_amplitude = first_amplitude_.data();
  std::fill(first_row, first_row + n_az, -1);
  const float level = floor_ + threshold_;
  for (const MaskRun& run : mask.runs) {  // ascending rows: the first hit of a column is its nearest
    // A cell counts when its raw value exceeds floor + threshold (NaN and negatives never do; the
    // cap applies to the amplitude kept). Most cells do not: skip four at a time.
    const float* e = energyscape + run.start;
    const int az0 = static_cast<int>(run.start - run.row * static_cast<std::uint32_t>(n_az));
    const int row = static_cast<int>(run.row);
    int c = 0;
    for (; c + 4 <= run.length; c += 4)
      if (e[c] > level || e[c + 1] > level || e[c + 2] > level || e[c + 3] > level) break;
    for (; c < run.length; ++c) {
      const int az = az0 + c;
      if (!(e[c] > level) || first_row[az] >= 0) continue;
      if (ghosts && !(e[c] > ghosts_.bound(row, az))) continue;  // a sidelobe: look further
      if (ghosts && !row_peak(e, c, run.length, az)) continue;    // a main lobe's spread: look further
      first_row[az] = row;
      first_amplitude[az] = above_floor(sanitise_amplitude(e[c], kEnergyCap), floor_);
    }
  }
  for (int az = 0; az < n_az; ++az)
    if (first_row[az] >= 0)
      memory.add(mount.to_robot(grid_.range_m(first_row[az]), grid_.azimuth_rad(az)), first_amplitude[az],
                 static_cast<float>(grid_.range_m(first_row[az])), mount.position_m());
}

bool EchoRecorder::row_peak(const float* run, int c, int length, int az) const {
  const int lo = c - std::min(lobe_left_[static_cast<std::size_t>(az)], c);
  const int hi = c + std::min(lobe_right_[static_cast<std::size_t>(az)], length - 1 - c);
  for (int k = lo; k <= hi; ++k)
    if (run[k] > run[c]) return false;
  return true;
}

}  // namespace afnav
