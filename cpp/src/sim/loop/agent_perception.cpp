#include "afnav/sim/loop/agent_perception.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace afnav::sim {

namespace {
// An agent's outline in its own frame: the distance of a world point to it without a sincos per point.
struct Outline {
  Eigen::Vector2d center;
  double c, s;            // its heading's cosine and sine
  bool circle;
  double radius_m;        // circle
  double half_length_m;   // box, along the heading
  double half_width_m;    // box, across it
  Outline(const AgentSpec& spec, const Pose2D& pose)
      : center(pose.x_m, pose.y_m), c(std::cos(pose.heading_rad)), s(std::sin(pose.heading_rad)),
        circle(spec.shape == AgentShape::kCircle), radius_m(spec.radius_m), half_length_m(0.5 * spec.length_m),
        half_width_m(0.5 * spec.width_m) {}
  double distance_m(const Eigen::Vector2d& point_m) const {
    const Eigen::Vector2d d = point_m - center;
    if (circle) return std::max(d.norm() - radius_m, 0.0);
    const double along = c * d.x() + s * d.y(), across = -s * d.x() + c * d.y();
    return std::hypot(std::max(std::abs(along) - half_length_m, 0.0), std::max(std::abs(across) - half_width_m, 0.0));
  }
};
}  // namespace

double agent_outline_distance_m(const AgentSpec& spec, const Pose2D& pose, const Eigen::Vector2d& point_m) {
  return Outline(spec, pose).distance_m(point_m);
}

void agent_gaps(const std::vector<AgentSpec>& agents, const std::vector<Pose2D>& agent_poses, const Pose2D& robot,
                double robot_radius_m, const std::vector<Eigen::Vector2d>& points_robot_m,
                const std::vector<float>& ages_s, AgentGaps* out) {
  const double inf = std::numeric_limits<double>::infinity();
  const double c = std::cos(robot.heading_rad), s = std::sin(robot.heading_rad);
  const bool aged = ages_s.size() == points_robot_m.size();
  for (std::size_t i = 0; i < agents.size(); ++i) {
    AgentGaps g{inf, inf, inf};
    const Outline outline(agents[i], agent_poses[i]);
    for (std::size_t k = 0; k < points_robot_m.size(); ++k) {
      const Eigen::Vector2d& q = points_robot_m[k];
      const Eigen::Vector2d w(robot.x_m + c * q.x() - s * q.y(), robot.y_m + s * q.x() + c * q.y());
      const double d = outline.distance_m(w);
      g.memory_gap_m = std::min(g.memory_gap_m, d);
      if (aged && ages_s[k] <= 0.f) g.seen_gap_m = std::min(g.seen_gap_m, d);
      if (d <= kOnAgentM)  // a point on the agent: how far from the robot's body
        g.memory_clearance_m = std::min(g.memory_clearance_m, std::max(q.norm() - robot_radius_m, 0.0));
    }
    out[i] = g;
  }
}

}  // namespace afnav::sim
