#pragma once
// The arc guard (an afnav addition; docs/controller.md "The arc guard"): the last check on the
// layers' command. The paper's CA, OA and RCF regions are straight boxes ahead of the robot, so a
// command that turns while it drives sweeps the robot's side through places none of them reads (on
// the office floor, layout 9 seed 11, the guidance turned at 0.3 m/s into a person standing beside
// the robot, remembered by the echo memory but outside the regions). The guard
// follows the commanded arc (v, omega) and keeps V only as large as leaves horizon_s of travel free
// of every obstacle point (the echo memory's points, this tick's echoes included); omega is kept, so
// a turn on the spot, safe for a round robot, stays possible.
#include <vector>

#include <Eigen/Core>

#include "afnav/control/controller/params.hpp"
#include "afnav/control/controller/remembered_echo.hpp"

namespace afnav {

// How far [m] a disc of radius_m whose centre starts at the origin heading +x can travel along the arc
// of curvature curvature_per_m (+ left, 1 / turning radius; 0: straight) before it touches `point_m`,
// at most max_m. A point the disc already overlaps blocks it at once if the centre moves towards it
// (point x > 0), else not at all (the disc leaves it).
double free_arc_length_m(const Eigen::Vector2d& point_m, double curvature_per_m, double radius_m, double max_m);

struct GuardedSpeed {
  double v_m_s = 0.0;    // the guarded V [m/s]
  bool limited = false;  // smaller than the layers' V
};

// The largest V among v_m_s x k / 10 (k = 10 .. 1, or 0) whose arc with omega_rad_s
// leaves V x horizon_s free of every echo, for a robot of robot_radius_m. V <= 0 is returned unchanged.
GuardedSpeed guard_speed(const std::vector<RememberedEcho>& echoes, double v_m_s, double omega_rad_s,
                         double robot_radius_m, const ArcGuardParams& params);

}  // namespace afnav
