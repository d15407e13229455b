#pragma once
// Private to world.cpp (defined in agent_motion.cpp): how an agent walks its waypoint loop, yields to the robot and, after
// yield_patience_s, steps round it; one physics step at a time.
#include <functional>

#include <Eigen/Core>

#include "afnav/sim/world/world_spec.hpp"

namespace afnav::sim::detail {

// What a side step adds beyond touching distance + yield_side_margin_m to the lane's distance from
// the robot [m]: so that the robot is outside the strip ahead of the agent on its passing lane.
constexpr double kSidestepLaneMargin = 0.05;
// How far the agent's body, swept over a planned side step, must stay from static walls and
// circles [m] (Box2D's 1 cm edge skin comes on top).
constexpr double kSidestepWallClearance = 0.05;
// The speed of the sideways moves (out to the lane and back onto the path), as a share of speed_m_s.
constexpr double kSidestepSpeedShare = 0.5;
// How much farther than needed to pass the robot the lane is checked (and may be used) [m]: an agent
// whose way back onto its path is blocked by the robot walks on along its lane, up to this far.
constexpr double kSidestepLaneExtra = 1.0;
// Positions are Box2D floats: a side step's end points count as reached within this [m].
constexpr double kSidestepTolerance = 1e-4;

enum class AgentPhase {
  kWalk,  // on its path (yielding when the robot is in the strip ahead)
  kOut,   // stepping sideways off its path to its passing lane
  kPass,  // walking along the lane, parallel to its path, past the robot
  kBack,  // stepping sideways back onto its path
};

struct AgentMotion {
  int target = 1;        // index of the waypoint it walks to
  bool stopped = false;  // reached the last waypoint of a non-looping path
  AgentPhase phase = AgentPhase::kWalk;
  double held_s = 0.0;   // how long it has held still without interruption (yielding) [s]
  // A side step (phases kOut, kPass, kBack): the path is the line origin + a u; the lane is at
  // side * offset_m along n = (-u.y, u.x) (side +1 left, -1 right), from a = 0 to a = pass_m.
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  Eigen::Vector2d u = Eigen::Vector2d::UnitX();
  int side = 0;
  double offset_m = 0.0;
  double pass_m = 0.0;   // where it means to go back onto its path
  double lane_m = 0.0;   // how far the lane is free of static geometry (>= pass_m)
};

// A planned side step, as the static world has to clear it: the rectangle from the path (a = 0 to
// pass_m along u) to the lane (side * offset_m along n), swept by the agent's body.
struct SidestepPlan {
  Eigen::Vector2d origin, u;
  int side;
  double offset_m, pass_m, lane_m;  // lane_m: the lane's length the static world has to clear
};

// Whether the static world lets a planned side step happen (World checks it with Box2D's distance).
using SidestepFree = std::function<bool(const SidestepPlan&)>;

// The agent's velocity for one physics step of dt_s at time t_s from p_m (robot at robot_m):
// walks its path, yields, and after yield_patience_s of yielding steps round the robot where
// free(SidestepPlan) says the static world lets it. Updates m. Deterministic.
Eigen::Vector2d agent_step(const AgentSpec& spec, AgentMotion& m, const Eigen::Vector2d& p_m, double t_s, double dt_s,
                           const Eigen::Vector2d& robot_m, double robot_radius_m, const SidestepFree& free);

}  // namespace afnav::sim::detail
