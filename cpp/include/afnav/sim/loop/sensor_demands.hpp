#pragma once
// The closed loop's demand-driven rendering: for every sensor the cells its policy reads
// (CommandPolicy::cells_read), as a CellDemand built once per run, and the render call that uses it.
#include <cstdint>
#include <vector>

#include "afnav/control/polar_grid.hpp"
#include "afnav/sim/loop/command_policy.hpp"
#include "afnav/sim/loop/energyscape_source.hpp"
#include "afnav/sim/sonar/cell_demand.hpp"

namespace afnav::sim {

class SensorDemands {
 public:
  // enabled = false, or a policy that may read any cell: every render is a full one. Throws
  // InvalidArgument if the policy names a cell outside grid.
  SensorDemands(const CommandPolicy& policy, int n_sensors, const PolarGrid& grid, bool enabled);
  // Sensor j's demand, or null (render every cell).
  const CellDemand* demand(int sensor) const;
  // Renders sensor j's image: only its demanded cells unless `full` (e.g. a tick recorded for a video).
  void render(EnergyscapeSource& source, int sensor, bool full, const Scene& scene, const Pose2D& sensor_pose_world,
              std::uint64_t noise_seed, float* out) const;

 private:
  std::vector<CellDemand> demands_;
  std::vector<bool> has_;
};

}  // namespace afnav::sim
