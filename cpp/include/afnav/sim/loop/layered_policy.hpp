#pragma once
// The paper's layered controller as the closed loop's command policy.
#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/sim/loop/command_policy.hpp"

namespace afnav::sim {

class LayeredPolicy final : public CommandPolicy {
 public:
  // Keeps a reference: the controller must outlive the policy.
  explicit LayeredPolicy(LayeredController& controller) : ctrl_(controller) {}
  void reset() override { ctrl_.reset(); }
  PolicyCommand step(const float* const* energyscapes, int /*n_sensors*/, double v_in_m_s,
                     double omega_in_rad_s) override {
    const ControllerOutput o = ctrl_.step(energyscapes, v_in_m_s, omega_in_rad_s);
    return PolicyCommand{o.v_m_s, o.omega_rad_s, static_cast<int>(o.layer), o.arc_guarded, o.sensors_used};
  }
  // The controller's region masks and flow-line cells (LayeredController::cells_read).
  bool cells_read(int sensor, std::vector<std::uint32_t>& cells) const override {
    cells = ctrl_.cells_read(sensor);
    return true;
  }
  void set_odometry(double v_m_s, double omega_rad_s) override { ctrl_.set_odometry(v_m_s, omega_rad_s); }
  // The echo memory's points: the nearest echoes round the robot seen this tick, and the remembered ones.
  void obstacle_points(std::vector<Eigen::Vector2d>& points) const override {
    points.clear();
    for (const RememberedEcho& e : ctrl_.remembered_echoes())
      points.push_back(e.position_m);
  }
  void obstacle_point_ages(std::vector<float>& ages_s) const override {
    ages_s.clear();
    for (const RememberedEcho& e : ctrl_.remembered_echoes())
      ages_s.push_back(e.age_s);
  }

 private:
  LayeredController& ctrl_;
};

}  // namespace afnav::sim
