#pragma once
// The eRTIS simulator (full chain or fast path) as the closed loop's energyscape source.
#include "afnav/sim/loop/energyscape_source.hpp"
#include "afnav/sim/sonar/ertis_simulator.hpp"

namespace afnav::sim {

class ErtisSource final : public EnergyscapeSource {
 public:
  // Keeps a reference: the simulator must outlive the source.
  ErtisSource(ErtisSimulator& simulator, SonarMode mode) : sim_(simulator), mode_(mode) {}
  PolarGrid grid() const override { return sim_.grid(); }
  void render(const Scene& scene, const Pose2D& sensor_pose_world, std::uint64_t noise_seed, float* out) override {
    sim_.energyscape(scene, sensor_pose_world, noise_seed, out, mode_);
  }
  // Only the demanded cells are computed (exactly their full-render values); the others keep what
  // out held (not cleared: the loop's policy reads only the demanded cells).
  void render_cells(const Scene& scene, const Pose2D& sensor_pose_world, std::uint64_t noise_seed,
                    const CellDemand& demand, float* out) override {
    sim_.energyscape(scene, sensor_pose_world, noise_seed, out, mode_, &demand, /*clear_outside=*/false);
  }
  bool set_noise_scale(double factor) override {
    sim_.set_noise_scale(factor);
    return true;
  }

 private:
  ErtisSimulator& sim_;
  SonarMode mode_;
};

}  // namespace afnav::sim
