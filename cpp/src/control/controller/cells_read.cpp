// LayeredController::cells_read: the union of the cells a tick reads from one sensor's image.
// step_impl() reads a sensor's image only through its SensorMasks: scan_region() over the CA,
// CA-rear, OA and RCF runs, EchoRecorder::record() over the echo memory's record runs,
// scan_flow_lines() over the AFF line cells. A new read of the image
// must be added here too (CellsRead.ATickOnlyNeedsThoseCells and the closed loop's LoopDemand
// tests, which render only these cells, would catch a miss).
#include <algorithm>
#include <string>

#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/control/error.hpp"
#include "afnav/control/marked_cells.hpp"
#include "control/controller/controller_state.hpp"

namespace afnav {
namespace {
void append_runs(const RunMask& mask, std::vector<std::uint32_t>& cells) {
  for (const MaskRun& run : mask.runs)
    for (std::uint32_t c = 0; c < run.length; ++c) cells.push_back(run.start + c);
}
}  // namespace

std::vector<std::uint32_t> LayeredController::cells_read(int sensor) const {
  if (sensor < 0 || sensor >= sensor_count())
    fail_argument("LayeredController.cells_read", "sensor", sensor,
                  "must be in [0, " + std::to_string(sensor_count()) + ")");
  const SensorMasks& m = state_->masks[static_cast<std::size_t>(sensor)];
  std::vector<std::uint32_t> cells;
  cells.reserve(m.ca.cells + m.ca_rear.cells + m.oa.cells + m.rcf.cells + m.aff.cell.size());
  append_runs(m.ca, cells);
  append_runs(m.ca_rear, cells);
  append_runs(m.oa, cells);
  append_runs(m.rcf, cells);
  append_runs(m.record, cells);
  cells.insert(cells.end(), m.aff.cell.begin(), m.aff.cell.end());
  // Sorted and without repeats, through a mark per grid cell (linear; a sort took most of the time).
  std::vector<unsigned char> marked(grid_.size() + 8, 0);  // 8 bytes of padding: for_each_marked
  for (std::uint32_t c : cells) marked[c] = 1;
  cells.clear();
  for_each_marked(marked.data(), grid_.size(), [&](std::size_t c) { cells.push_back(static_cast<std::uint32_t>(c)); });
  return cells;
}

}  // namespace afnav
