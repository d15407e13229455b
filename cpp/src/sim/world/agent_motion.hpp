#pragma once
// Private to world.cpp: how an agent walks its waypoint loop, one physics step at a time.
#include <cmath>

#include <Eigen/Core>

#include "afnav/sim/world/world_spec.hpp"

namespace afnav::sim::detail {

struct AgentMotion {
  int target = 1;        // index of the waypoint it walks to
  bool stopped = false;  // reached the last waypoint of a non-looping path
};

// The velocity [m/s] that carries the agent speed_m_s * dt_s along its path in one step of dt_s
// from position p_m at time t_s, turning at waypoints within the step (their corners are cut by
// the straight step). Advances m.target past the waypoints the step reaches.
inline Eigen::Vector2d agent_velocity(const AgentSpec& spec, AgentMotion& m, const Eigen::Vector2d& p_m, double t_s,
                                      double dt_s) {
  if (m.stopped || t_s < spec.start_delay_s) return Eigen::Vector2d::Zero();
  const int n = static_cast<int>(spec.waypoints_m.size());
  double left_m = spec.speed_m_s * dt_s;
  Eigen::Vector2d q = p_m;
  for (int guard = 0; guard < n + 1; ++guard) {
    const Eigen::Vector2d to_target = spec.waypoints_m[m.target] - q;
    const double dist = to_target.norm();
    if (dist > left_m) {
      q += (left_m / dist) * to_target;
      break;
    }
    q = spec.waypoints_m[m.target];
    left_m -= dist;
    if (m.target + 1 < n) {
      ++m.target;
    } else if (spec.loop) {
      m.target = 0;
    } else {
      m.stopped = true;
      break;
    }
  }
  return (q - p_m) / dt_s;
}

// True when the robot's body (a circle at robot_m of robot_radius_m) is in the strip ahead of an
// agent at p_m moving along unit direction u: from the agent's centre to yield_distance_m beyond
// its front (its radius, or half its box length), and the agent's half width + the robot's radius
// + yield_side_margin_m to each side. The agent then yields (holds still this step).
inline bool robot_in_path(const AgentSpec& spec, const Eigen::Vector2d& p_m, const Eigen::Vector2d& u,
                          const Eigen::Vector2d& robot_m, double robot_radius_m) {
  if (!(spec.yield_distance_m > 0.0)) return false;
  const bool circle = spec.shape == AgentShape::kCircle;
  const double front_m = circle ? spec.radius_m : 0.5 * spec.length_m;
  const double half_width_m = circle ? spec.radius_m : 0.5 * spec.width_m;
  const Eigen::Vector2d d = robot_m - p_m;
  const double ahead_m = d.dot(u);
  const double across_m = std::abs(u.x() * d.y() - u.y() * d.x());
  return ahead_m > 0.0 && ahead_m <= front_m + spec.yield_distance_m + robot_radius_m &&
         across_m <= half_width_m + robot_radius_m + spec.yield_side_margin_m;
}

}  // namespace afnav::sim::detail
