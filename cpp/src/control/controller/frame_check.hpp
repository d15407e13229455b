#pragma once
// Is a sensor's frame usable this tick? A frame with a NaN or infinite value in any cell the tick
// reads (LayeredController::cells_read) is invalid: the sensor counts as missing for the tick
// (docs/controller.md, "Invalid frames"). The check reads those cells once, as runs of consecutive
// flat indices, and also counts the negative ones (which the tick clamps to 0).
#include <cstdint>
#include <vector>

namespace afnav {

// Runs of consecutive flat cell indices [start, start + length).
struct CellRuns {
  std::vector<std::uint32_t> start, length;
  std::size_t cells = 0;  // sum of the lengths
  // From sorted, unique flat indices.
  static CellRuns from_sorted(const std::vector<std::uint32_t>& cells);
};

struct FrameCheck {
  std::uint32_t non_finite = 0;  // NaN, +inf or -inf cells
  std::uint32_t negative = 0;    // finite cells < 0
  bool valid() const { return non_finite == 0; }
};

// The cells of `runs` in energyscape (no allocation).
FrameCheck check_frame(const CellRuns& runs, const float* energyscape);

}  // namespace afnav
