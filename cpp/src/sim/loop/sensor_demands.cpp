#include "afnav/sim/loop/sensor_demands.hpp"

#include <string>

#include "afnav/control/error.hpp"

namespace afnav::sim {

SensorDemands::SensorDemands(const CommandPolicy& policy, int n_sensors, const PolarGrid& grid, bool enabled)
    : demands_(static_cast<std::size_t>(n_sensors > 0 ? n_sensors : 0)), has_(demands_.size(), false) {
  if (!enabled) return;
  std::vector<std::uint32_t> cells;
  for (int j = 0; j < n_sensors; ++j) {
    cells.clear();
    if (!policy.cells_read(j, cells)) continue;
    try {
      demands_[static_cast<std::size_t>(j)] = CellDemand(grid, cells);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("run_closed_loop: the policy's cells of sensor " + std::to_string(j) + ": " + e.what());
    }
    has_[static_cast<std::size_t>(j)] = true;
  }
}

const CellDemand* SensorDemands::demand(int sensor) const {
  if (sensor < 0 || static_cast<std::size_t>(sensor) >= demands_.size() || !has_[static_cast<std::size_t>(sensor)])
    return nullptr;
  return &demands_[static_cast<std::size_t>(sensor)];
}

void SensorDemands::render(EnergyscapeSource& source, int sensor, bool full, const Scene& scene,
                           const Pose2D& sensor_pose_world, std::uint64_t noise_seed, float* out) const {
  const CellDemand* d = full ? nullptr : demand(sensor);
  if (d != nullptr) source.render_cells(scene, sensor_pose_world, noise_seed, *d, out);
  else source.render(scene, sensor_pose_world, noise_seed, out);
}

}  // namespace afnav::sim
