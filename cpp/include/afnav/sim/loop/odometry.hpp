#pragma once
// The robot's measured motion over one tick, as a wheel odometer reports it: the constant (v, omega)
// of the unicycle arc that takes the pose at the tick's start to the pose at its end. The closed
// loop hands it to the policy (LayeredController::set_odometry), so the echo memory follows what
// the robot did, not what it was told (a robot pressed against a wall does not move).
#include "afnav/sim/scene.hpp"

namespace afnav::sim {

struct Odometry {
  double v_m_s = 0.0;        // signed arc speed [m/s] (> 0 forwards)
  double omega_rad_s = 0.0;  // [rad/s], > 0 left
};

// The arc from `from` to `to` over dt_s > 0 (dt_s <= 0 gives 0, 0). A sideways displacement, which
// no arc explains, is taken by its component along the chord.
Odometry arc_odometry(const Pose2D& from, const Pose2D& to, double dt_s);

}  // namespace afnav::sim
