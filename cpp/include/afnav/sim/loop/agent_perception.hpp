#pragma once
// What the policy knew of each agent, tick by tick: how near its obstacle points (for the layered
// controller, its echo memory) came to the agent's outline, over all of them and over those seen
// this tick. A diagnosis of contacts (docs/experiment.md, "Why runs fail"): an agent the robot drove
// into with no point near it had never been perceived, or had been forgotten; points near it but
// off its outline lagged a moving agent.
#include <vector>

#include <Eigen/Core>

#include "afnav/sim/scene.hpp"
#include "afnav/sim/world/world_spec.hpp"

namespace afnav::sim {

// Distance [m] from point_m (world frame) to the outline of an agent of `spec` at `pose` (a circle,
// or a box whose length lies along the pose's heading); 0 on or inside it.
double agent_outline_distance_m(const AgentSpec& spec, const Pose2D& pose, const Eigen::Vector2d& point_m);

// A point this near an agent's outline is a point on the agent [m] (a tick's travel at 0.3 m/s is
// 3 cm, an azimuth bin 1.7 cm at 1 m).
inline constexpr double kOnAgentM = 0.1;

struct AgentGaps {
  double memory_gap_m;        // outline to the nearest of the points [m]; +infinity: no point
  double seen_gap_m;          // outline to the nearest point seen this tick [m]; +infinity: none
  double memory_clearance_m;  // the robot's body to the nearest point on the agent (within kOnAgentM
                              // of its outline) [m]: how far off the policy put it; +infinity: none
};

// AgentGaps of every agent i (agents[i] at agent_poses[i]) into out[i], from points_robot_m (robot
// frame at `robot`, a disc of robot_radius_m) and their ages ages_s [s] (0: seen this tick). ages_s
// is empty or one per point; empty: ages unknown, so seen_gap_m is +infinity.
void agent_gaps(const std::vector<AgentSpec>& agents, const std::vector<Pose2D>& agent_poses, const Pose2D& robot,
                double robot_radius_m, const std::vector<Eigen::Vector2d>& points_robot_m,
                const std::vector<float>& ages_s, AgentGaps* out);

}  // namespace afnav::sim
