#pragma once
// What the echo memory takes from one sensor's energyscape each tick (docs/controller.md "Echo
// memory"): the nearest cell of every azimuth column of the sensor's record region (the disc of
// EchoMemoryParams::record_radius_m) whose amplitude is above the clutter floor by more than T_OA,
// as a robot-frame point with that above-floor amplitude. With the sonar's sidelobe envelope and
// EchoMemoryParams::ghost_margin > 0, a cell the array's sidelobes can explain is no echo
// (sidelobe_filter.hpp), and so is a cell of a main lobe's azimuth spread: one with a higher cell of
// its range row within the array's main lobe round it (|du| below the envelope's first sidelobe).
// The column's first cell that passes both is recorded instead.
#include <vector>

#include "afnav/control/controller/params.hpp"
#include "afnav/control/polar_grid.hpp"
#include "afnav/control/sensor_mount.hpp"
#include "control/controller/echo_memory.hpp"
#include "control/controller/sidelobe_filter.hpp"
#include "control/controller/sparse_mask.hpp"

namespace afnav {

class EchoRecorder {
 public:
  EchoRecorder() = default;
  // For energyscapes over `grid`, with the clutter floor, T_OA and the ghost test of `params`.
  EchoRecorder(const PolarGrid& grid, const ControllerParams& params);

  // Adds the echoes of `energyscape` (row-major over the grid) inside `record` (a mask of the
  // sensor at `mount`) to `memory`. Never allocates.
  void record(const RunMask& record, const SensorMount& mount, const float* energyscape, EchoMemory& memory);
  // After record(): per azimuth column the row of the echo recorded, -1 for none
  // (EchoMemory::forget_observable_by).
  const int* first_rows() const { return first_row_.data(); }

 private:
  // Is cell c of a run (az its column) the highest of the run's cells within the main lobe round it?
  bool row_peak(const float* run, int c, int length, int az) const;

  PolarGrid grid_;
  float floor_ = 0.f;                   // the clutter floor [amplitude]
  float threshold_ = 0.f;               // T_OA [amplitude]
  std::vector<int> first_row_;          // per azimuth: the row recorded, -1: none
  std::vector<float> first_amplitude_;  // per azimuth: its amplitude above the floor
  SidelobeFilter ghosts_;               // off without an envelope or with ghost_margin 0
  // Per azimuth column, how many columns to its left / right lie within the main lobe (|du| below
  // the envelope's first sidelobe); empty when the ghost test is off.
  std::vector<int> lobe_left_, lobe_right_;
};

}  // namespace afnav
