#pragma once
// Run masks for hand-built images in the control tests.
#include <cstdint>

#include "control/controller/sparse_mask.hpp"

namespace afnav::testing {

// A run mask of every cell of range rows 0 .. n_rows - 1.
inline RunMask whole_rows(int n_rows, int n_az) {
  RunMask mask;
  for (int r = 0; r < n_rows; ++r) {
    MaskRun run;
    run.start = static_cast<std::uint32_t>(r * n_az);
    run.row = static_cast<std::uint32_t>(r);
    run.length = static_cast<std::uint16_t>(n_az);
    mask.runs.push_back(run);
    mask.cells += static_cast<std::size_t>(n_az);
  }
  return mask;
}

}  // namespace afnav::testing
