#include "afnav/sim/world/clearance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

namespace afnav::sim {
namespace {
// Walls are zero-thickness segments; FCL gets them as boxes this thin (an error of half of it).
constexpr double kWallThickness_m = 1e-7;
// Every shape is a prism centred on z = 0, taller than the robot's sphere, so the nearest points
// lie in the plane z = 0.
constexpr double kHeight_m = 4.0;

fcl::Transform3d planar_transform(const Eigen::Vector2d& center_m, double heading_rad) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = Eigen::AngleAxisd(heading_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  tf.translation() = Eigen::Vector3d(center_m.x(), center_m.y(), 0.0);
  return tf;
}

fcl::DistanceRequestd make_request() {
  fcl::DistanceRequestd request;  // FCL 0.7: set fields by name, never by constructor order
  request.enable_nearest_points = false;
  request.enable_signed_distance = false;
  request.rel_err = 0.0;
  request.abs_err = 0.0;
  return request;
}
}  // namespace

struct Clearance::Impl {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> static_objects;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> agents;
  fcl::DistanceRequestd request = make_request();
  // The robot's sphere, rebuilt only when the radius changes (no allocation per step).
  std::unique_ptr<fcl::CollisionObjectd> robot;
  double robot_radius_m = -1.0;

  fcl::CollisionObjectd& robot_at(const Eigen::Vector2d& center_m, double radius_m) {
    if (!robot || radius_m != robot_radius_m) {
      robot = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Sphered>(radius_m));
      robot_radius_m = radius_m;
    }
    robot->setTransform(planar_transform(center_m, 0.0));
    robot->computeAABB();
    return *robot;
  }
};

Clearance::Clearance(const WorldSpec& spec) : impl_(std::make_unique<Impl>()) {
  for (const StaticWall& w : spec.walls) {
    const Eigen::Vector2d d = w.segment.b_m - w.segment.a_m;
    auto box = std::make_shared<fcl::Boxd>(d.norm(), kWallThickness_m, kHeight_m);
    impl_->static_objects.push_back(std::make_unique<fcl::CollisionObjectd>(
        box, planar_transform(0.5 * (w.segment.a_m + w.segment.b_m), std::atan2(d.y(), d.x()))));
  }
  for (const StaticCircle& c : spec.circles) {
    auto cyl = std::make_shared<fcl::Cylinderd>(c.circle.radius_m, kHeight_m);
    impl_->static_objects.push_back(
        std::make_unique<fcl::CollisionObjectd>(cyl, planar_transform(c.circle.center_m, 0.0)));
  }
  for (auto& o : impl_->static_objects) {
    o->computeAABB();
    impl_->manager.registerObject(o.get());
  }
  impl_->manager.setup();
  for (const AgentSpec& a : spec.agents) {
    std::shared_ptr<fcl::CollisionGeometryd> geom;
    if (a.shape == AgentShape::kCircle)
      geom = std::make_shared<fcl::Cylinderd>(a.radius_m, kHeight_m);
    else
      geom = std::make_shared<fcl::Boxd>(a.length_m, a.width_m, kHeight_m);
    impl_->agents.push_back(std::make_unique<fcl::CollisionObjectd>(geom, planar_transform(a.waypoints_m[0], 0.0)));
  }
}

Clearance::~Clearance() = default;

double Clearance::static_distance_m(const Eigen::Vector2d& center_m, double radius_m) const {
  if (impl_->static_objects.empty()) return std::numeric_limits<double>::infinity();
  fcl::CollisionObjectd& robot = impl_->robot_at(center_m, radius_m);
  fcl::DefaultDistanceData<double> data;
  data.request = impl_->request;
  impl_->manager.distance(&robot, &data, fcl::DefaultDistanceFunction);
  return std::max(0.0, data.result.min_distance);
}

double Clearance::distance_m(const Eigen::Vector2d& center_m, double radius_m,
                             const std::vector<Pose2D>& agent_poses) const {
  double best = static_distance_m(center_m, radius_m);
  if (best <= 0.0 || impl_->agents.empty()) return best;
  const fcl::CollisionObjectd& robot = impl_->robot_at(center_m, radius_m);
  const fcl::CollisionGeometryd* sphere = robot.collisionGeometry().get();
  const fcl::Transform3d& robot_tf = robot.getTransform();
  const std::size_t n = std::min(agent_poses.size(), impl_->agents.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Pose2D& p = agent_poses[i];
    const fcl::CollisionGeometryd* geom = impl_->agents[i]->collisionGeometry().get();
    fcl::DistanceResultd result;
    const double d = fcl::distance(sphere, robot_tf, geom, planar_transform({p.x_m, p.y_m}, p.heading_rad),
                                   impl_->request, result);
    best = std::min(best, std::max(0.0, d));
    if (best <= 0.0) break;
  }
  return best;
}

}  // namespace afnav::sim
