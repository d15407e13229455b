#pragma once
// Where the closed loop gets each sonar's energyscape: anything that renders a Scene seen from a
// sensor's world pose into a float32 [range, azimuth] image (the eRTIS simulator's full chain or
// fast path, a recorded data set, a test double).
#include <cstdint>

#include "afnav/control/polar_grid.hpp"
#include "afnav/sim/scene.hpp"
#include "afnav/sim/sonar/cell_demand.hpp"

namespace afnav::sim {

class EnergyscapeSource {
 public:
  virtual ~EnergyscapeSource() = default;
  // The grid every image is made on.
  virtual PolarGrid grid() const = 0;
  // Writes grid().size() floats, row-major [range, azimuth], for a sensor at sensor_pose_world
  // (heading = its boresight). noise_seed makes the noise reproducible.
  virtual void render(const Scene& scene, const Pose2D& sensor_pose_world, std::uint64_t noise_seed, float* out) = 0;
  // The same image at the cells of `demand` (a demand on grid()); the other cells are unspecified
  // (a source may leave them as they were). The default renders every cell.
  virtual void render_cells(const Scene& scene, const Pose2D& sensor_pose_world, std::uint64_t noise_seed,
                            const CellDemand& /*demand*/, float* out) {
    render(scene, sensor_pose_world, noise_seed, out);
  }
  // Scales the noise of the renders that follow (1 = the source's own; a "noise" sensor fault).
  // Returns false if the source cannot (the default).
  virtual bool set_noise_scale(double /*factor*/) { return false; }
};

}  // namespace afnav::sim
