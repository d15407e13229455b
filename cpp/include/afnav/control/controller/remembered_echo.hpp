#pragma once
// One point of the controller's echo memory (LayeredController::remembered_echoes()): an obstacle
// echo it saw, moved since with the robot's own motion (docs/controller.md "Echo memory").
#include <Eigen/Core>

namespace afnav {

struct RememberedEcho {
  Eigen::Vector2d position_m{0.0, 0.0};  // robot frame (x forward, y left) [m]
  float amplitude = 0.f;                 // above its row's clutter floor when seen [amplitude]
  float age_s = 0.f;                     // time since it was last seen [s]
  float seen_range_m = 0.f;              // its range from the sensor that saw it, then [m]; 0: unknown
  Eigen::Vector2d sensor_m{0.0, 0.0};    // that sensor's position, robot frame [m]
};

}  // namespace afnav
