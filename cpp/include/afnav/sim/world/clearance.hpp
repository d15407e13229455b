#pragma once
// Clearance: the distance from the robot's body (a disc) to the nearest obstacle, computed with FCL
// (the disc as a sphere, walls as thin boxes, circles as cylinders, all centred on z = 0, so the 3D
// distance is the planar one). 0 when touching or overlapping.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "afnav/sim/scene.hpp"
#include "afnav/sim/world/world_spec.hpp"

namespace afnav::sim {

class Clearance {
 public:
  // The static walls and circles of `spec` go into an FCL dynamic AABB tree; each agent gets its
  // own object, moved by distance_m's `agent_poses`.
  explicit Clearance(const WorldSpec& spec);
  ~Clearance();
  Clearance(const Clearance&) = delete;
  Clearance& operator=(const Clearance&) = delete;

  // Distance [m] from a disc of radius_m at center_m to the nearest static obstacle.
  double static_distance_m(const Eigen::Vector2d& center_m, double radius_m) const;
  // Distance [m] to the nearest static obstacle or agent; agent_poses[i] is agent i's pose (its
  // box's heading = direction of its length). +infinity in an empty world.
  double distance_m(const Eigen::Vector2d& center_m, double radius_m, const std::vector<Pose2D>& agent_poses) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace afnav::sim
