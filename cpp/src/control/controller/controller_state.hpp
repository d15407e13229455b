#pragma once
// What a LayeredController holds besides its layout, grid and parameters: the masks precomputed
// once, the scratch of a tick, and the state carried between ticks. Private to afnav::control (and
// its tests, through LayeredController::state()).
#include <array>
#include <vector>

#include "afnav/control/controller/layered_controller.hpp"
#include "control/controller/echo_memory.hpp"
#include "control/controller/echo_recorder.hpp"
#include "control/controller/frame_check.hpp"
#include "control/controller/layer_laws.hpp"
#include "control/controller/sparse_mask.hpp"

namespace afnav {

struct LayeredController::State {
  State(const PolarGrid& grid, const ControllerParams& params) : recorder(grid, params), memory(params.memory) {}

  std::vector<SensorMasks> masks;        // per sensor
  std::vector<CellRuns> read_runs;       // per sensor: cells_read() as runs (the frame check)
  std::vector<CellRuns> unscanned_runs;  // per sensor: those of them no region or flow-line scan reads
  ControllerRegions regions;             // the regions in effect (the echo memory's echoes are tested against them)
  std::vector<float> row_floor;          // the clutter floor per range row [amplitude]
  EchoRecorder recorder;                 // this tick's echoes into the memory
  EchoMemory memory;
  Command last_command;                  // the previous tick's output (what the robot did since)
  bool has_odometry = false;             // set_odometry() since the last step
  Command odometry;                      // its measured (v, omega)
  std::array<bool, kMaxSensors> stale{};
  // The paper's state: consecutive CA activations, CA's turn, the previous wall distance d_p.
  int ca_consecutive = 0;
  int ca_turn_sign = 1;
  bool ca_acted_last_seen_tick = false;  // CA acted on the last tick that had a usable sensor
  bool has_d_p = false;
  double d_p_m = 0.0;
};

}  // namespace afnav
