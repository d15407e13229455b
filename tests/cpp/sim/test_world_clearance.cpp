// Clearance (FCL) against exact planar geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "afnav/sim/world/builders.hpp"
#include "afnav/sim/world/clearance.hpp"
#include "afnav/sim/world/world.hpp"

using namespace afnav::sim;

namespace {
// Independent truth: point-to-segment distance.
double point_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}
double exact(const WorldSpec& s, const Eigen::Vector2d& c, double r) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& w : s.walls) d = std::min(d, point_segment(c, w.segment.a_m, w.segment.b_m) - r);
  for (const auto& k : s.circles) d = std::min(d, (k.circle.center_m - c).norm() - k.circle.radius_m - r);
  return std::max(0.0, d);
}
StaticWall wall(Eigen::Vector2d a, Eigen::Vector2d b) {
  StaticWall w;
  w.segment.a_m = a;
  w.segment.b_m = b;
  return w;
}
}  // namespace

TEST(WorldClearance, HandPlacedSituations) {
  WorldSpec spec;
  spec.walls.push_back(wall({1.0, -1.0}, {1.0, 1.0}));
  Clearance c1(spec);
  EXPECT_NEAR(c1.static_distance_m({0.0, 0.0}, 0.2), 0.8, 1e-6);          // facing a wall
  EXPECT_NEAR(c1.static_distance_m({0.0, 3.0}, 0.2), std::sqrt(5.0) - 0.2, 1e-6);  // its end point
  EXPECT_NEAR(c1.static_distance_m({2.5, 0.5}, 0.2), 1.3, 1e-6);          // from behind
  EXPECT_EQ(c1.static_distance_m({0.9, 0.0}, 0.2), 0.0);                  // overlapping
  WorldSpec round;
  StaticCircle pillar;
  pillar.circle.center_m = {3.0, 4.0};
  pillar.circle.radius_m = 1.0;
  round.circles.push_back(pillar);
  Clearance c2(round);
  EXPECT_NEAR(c2.static_distance_m({0.0, 0.0}, 0.2), 3.8, 1e-6);
  WorldSpec empty;
  Clearance c3(empty);
  EXPECT_TRUE(std::isinf(c3.static_distance_m({0.0, 0.0}, 0.2)));
}

TEST(WorldClearance, AgentsAtTheirPoses) {
  WorldSpec spec;
  AgentSpec person;
  person.radius_m = 0.3;
  person.waypoints_m = {{10.0, 0.0}, {11.0, 0.0}};
  AgentSpec agv;
  agv.shape = AgentShape::kBox;
  agv.length_m = 1.0;
  agv.width_m = 0.6;
  agv.waypoints_m = {{-10.0, 0.0}, {-11.0, 0.0}};
  spec.agents = {person, agv};
  Clearance c(spec);
  // Person at (2, 0): 2 - 0.3 - 0.2. AGV at (0, -3) heading 90 deg: its long side along y, so its
  // near end is at y = -2.5.
  EXPECT_NEAR(c.distance_m({0, 0}, 0.2, {Pose2D{2.0, 0.0, 0.0}, Pose2D{0.0, -3.0, M_PI / 2}}), 1.5, 1e-6);
  EXPECT_NEAR(c.distance_m({0, 0}, 0.2, {Pose2D{9.0, 0.0, 0.0}, Pose2D{0.0, -3.0, M_PI / 2}}), 2.3, 1e-6);
  EXPECT_NEAR(c.distance_m({0, 0}, 0.2, {Pose2D{9.0, 0.0, 0.0}, Pose2D{0.0, -3.0, 0.0}}), 2.5, 1e-6);
}

TEST(WorldClearance, RandomScenesMatchExactGeometry) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int trial = 0; trial < 50; ++trial) {
    WorldSpec spec;
    for (int i = 0; i < 10; ++i) spec.walls.push_back(wall({u(rng), u(rng)}, {u(rng), u(rng)}));
    for (int i = 0; i < 3; ++i) {
      StaticCircle k;
      k.circle.center_m = {u(rng), u(rng)};
      k.circle.radius_m = 0.1 + 0.05 * (u(rng) + 5.0);
      spec.circles.push_back(k);
    }
    append_box(spec, {u(rng), u(rng)}, 1.0, 0.4, u(rng), "box");
    Clearance c(spec);
    for (int q = 0; q < 20; ++q) {
      const Eigen::Vector2d p(u(rng), u(rng));
      EXPECT_NEAR(c.static_distance_m(p, 0.2), exact(spec, p, 0.2), 1e-6);
    }
  }
}

TEST(WorldClearance, WorldReportsItEveryStep) {
  WorldSpec spec;
  spec.walls.push_back(wall({-5.0, 1.0}, {5.0, 1.0}));
  World world(spec, RobotParams{}, Pose2D{0.0, 0.0, 0.0});
  EXPECT_NEAR(world.clearance_m(), 0.8, 1e-6);
  for (int i = 0; i < 100; ++i) {
    world.step({0.3, 0.0});
    const Pose2D p = world.robot_pose();
    EXPECT_NEAR(world.clearance_m(), exact(spec, {p.x_m, p.y_m}, 0.2), 1e-6);
  }
}
