#pragma once
// What turns the sonars' energyscapes and the guidance input (V_i, omega_i) into the robot's command
// each tick: the layered controller (see layered_policy.hpp) or, as a baseline, the input alone.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace afnav::sim {

struct PolicyCommand {
  double v_m_s = 0.0;
  double omega_rad_s = 0.0;
  int layer = 0;  // which layer acted (afnav::ActiveLayer as an integer; 0 = the input)
  bool arc_guarded = false;  // the controller's arc guard lowered V
  std::uint32_t sensors_used = 0;  // bit j: sensor j's frame was used (0 for a policy without sensors)
};

class CommandPolicy {
 public:
  virtual ~CommandPolicy() = default;
  virtual void reset() {}  // called at the start of every run
  // energyscapes[j], j < n_sensors: sensor j's image this tick.
  virtual PolicyCommand step(const float* const* energyscapes, int n_sensors, double v_in_m_s,
                             double omega_in_rad_s) = 0;
  // The cells of sensor j's image that step() can read (flat indices range * n_azimuths + azimuth,
  // sorted, unique) in `cells`, and true; false (the default) if it may read any cell. The loop
  // renders only these cells (LoopParams::render_only_read_cells).
  virtual bool cells_read(int /*sensor*/, std::vector<std::uint32_t>& /*cells*/) const { return false; }
  // The obstacle points the policy knows after its last step (robot frame [m]) into `points`, for
  // the guidance to slide round (GuidanceParams::slide_look_ahead_m); the default knows none.
  virtual void obstacle_points(std::vector<Eigen::Vector2d>& points) const { points.clear(); }
  // The same points' ages [s] (0: seen in the last step), one per point, into `ages_s`; empty (the
  // default): ages unknown.
  virtual void obstacle_point_ages(std::vector<float>& ages_s) const { ages_s.clear(); }
  // The robot's measured motion over the last tick (odometry), before step(); ignored by default.
  virtual void set_odometry(double /*v_m_s*/, double /*omega_rad_s*/) {}
};

// The guidance law alone: the input passes through (layer 0), the sonars are ignored.
class InputPolicy final : public CommandPolicy {
 public:
  PolicyCommand step(const float* const*, int, double v_in_m_s, double omega_in_rad_s) override {
    return PolicyCommand{v_in_m_s, omega_in_rad_s, 0, false, 0};
  }
};

}  // namespace afnav::sim
