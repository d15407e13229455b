#include "afnav/sim/loop/agent_perception.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace afnav::sim {

double agent_outline_distance_m(const AgentSpec& spec, const Pose2D& pose, const Eigen::Vector2d& point_m) {
  const Eigen::Vector2d d = point_m - Eigen::Vector2d(pose.x_m, pose.y_m);
  if (spec.shape == AgentShape::kCircle) return std::max(d.norm() - spec.radius_m, 0.0);
  const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
  const double along = c * d.x() + s * d.y(), across = -s * d.x() + c * d.y();  // in the box's frame
  const double dx = std::max(std::abs(along) - 0.5 * spec.length_m, 0.0);
  const double dy = std::max(std::abs(across) - 0.5 * spec.width_m, 0.0);
  return std::hypot(dx, dy);
}

void agent_gaps(const std::vector<AgentSpec>& agents, const std::vector<Pose2D>& agent_poses, const Pose2D& robot,
                double robot_radius_m, const std::vector<Eigen::Vector2d>& points_robot_m,
                const std::vector<float>& ages_s, AgentGaps* out) {
  const double inf = std::numeric_limits<double>::infinity();
  const double c = std::cos(robot.heading_rad), s = std::sin(robot.heading_rad);
  const bool aged = ages_s.size() == points_robot_m.size();
  for (std::size_t i = 0; i < agents.size(); ++i) {
    AgentGaps g{inf, inf, inf};
    for (std::size_t k = 0; k < points_robot_m.size(); ++k) {
      const Eigen::Vector2d& q = points_robot_m[k];
      const Eigen::Vector2d w(robot.x_m + c * q.x() - s * q.y(), robot.y_m + s * q.x() + c * q.y());
      const double d = agent_outline_distance_m(agents[i], agent_poses[i], w);
      g.memory_gap_m = std::min(g.memory_gap_m, d);
      if (aged && ages_s[k] <= 0.f) g.seen_gap_m = std::min(g.seen_gap_m, d);
      if (d <= kOnAgentM) g.memory_clearance_m = std::min(g.memory_clearance_m, std::max(q.norm() - robot_radius_m, 0.0));
    }
    out[i] = g;
  }
}

}  // namespace afnav::sim
