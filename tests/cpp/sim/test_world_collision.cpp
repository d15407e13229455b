// A robot driven into things registers collisions (and really stops there: a kinematic robot body
// would drive through the wall and fail these tests).
#include <gtest/gtest.h>

#include "afnav/sim/world/world.hpp"

using namespace afnav::sim;

namespace {
WorldSpec wall_at_x(double x) {
  WorldSpec spec;
  StaticWall w;
  w.segment.a_m = {x, -2.0};
  w.segment.b_m = {x, 2.0};
  w.label = "test wall";
  spec.walls.push_back(w);
  return spec;
}
}  // namespace

TEST(WorldCollision, RobotDrivenIntoWallRegistersOneCollisionAndStops) {
  World world(wall_at_x(1.0), RobotParams{}, Pose2D{0.0, 0.0, 0.0});
  double max_x = 0.0;
  for (int i = 0; i < 1000; ++i) {  // 10 s at full speed: 3 m of travel if nothing stopped it
    world.step(DriveState{0.3, 0.0});
    max_x = std::max(max_x, world.robot_pose().x_m);
  }
  ASSERT_EQ(world.collisions().size(), 1u);
  const CollisionEvent& e = world.collisions()[0];
  EXPECT_EQ(e.kind, ObjectKind::kWall);
  EXPECT_EQ(e.what, "test wall");
  EXPECT_NEAR(e.x_m, 1.0, 0.02);
  EXPECT_NEAR(e.y_m, 0.0, 0.02);
  // Contact begins within Box2D's 1 cm edge skin, at x = 0.79: 0.6 s of acceleration (0.09 m),
  // then (0.79 - 0.09) / 0.3 s.
  EXPECT_NEAR(e.t_s, 0.6 + (0.79 - 0.09) / 0.3, 0.02);
  EXPECT_LT(max_x, 1.0 - 0.2 + 0.01);  // the disc never passes the wall
  EXPECT_GT(max_x, 1.0 - 0.2 - 0.02);
  EXPECT_TRUE(world.robot_in_contact());
  EXPECT_LT(world.clearance_m(), 0.011);
}

TEST(WorldCollision, BackingAwayAndHittingAgainIsASecondEvent) {
  World world(wall_at_x(1.0), RobotParams{}, Pose2D{0.0, 0.0, 0.0});
  for (int i = 0; i < 500; ++i) world.step({0.3, 0.0});
  for (int i = 0; i < 300; ++i) world.step({-0.1, 0.0});
  EXPECT_FALSE(world.robot_in_contact());
  for (int i = 0; i < 300; ++i) world.step({0.3, 0.0});
  EXPECT_EQ(world.collisions().size(), 2u);
}

TEST(WorldCollision, CircleObstacleAndAgentCollide) {
  WorldSpec spec;
  StaticCircle pillar;
  pillar.circle.center_m = {2.0, 0.0};
  pillar.circle.radius_m = 0.3;
  pillar.label = "pillar";
  spec.circles.push_back(pillar);
  AgentSpec person;
  person.label = "person";
  person.radius_m = 0.25;
  person.speed_m_s = 1.0;
  person.waypoints_m = {{0.0, 3.0}, {0.0, -3.0}};  // walks across the robot's start
  person.loop = false;
  person.yield_distance_m = 0.0;  // blind: it does not stop for the robot
  spec.agents.push_back(person);
  World world(spec, RobotParams{}, Pose2D{0.0, 0.0, 0.0});
  for (int i = 0; i < 1000; ++i) world.step({0.0, 0.0});  // standing still: the person walks into it
  ASSERT_GE(world.collisions().size(), 1u);
  EXPECT_EQ(world.collisions()[0].kind, ObjectKind::kAgent);
  EXPECT_EQ(world.collisions()[0].what, "person");
  EXPECT_NEAR(world.collisions()[0].t_s, 3.0 - 0.45, 0.05);
  World world2(spec, RobotParams{}, Pose2D{0.0, -1.0, 0.0});
  for (int i = 0; i < 1000; ++i) world2.step({0.3, 0.0});
  bool hit_pillar = false;
  for (const auto& e : world2.collisions()) hit_pillar |= e.kind == ObjectKind::kCircle && e.what == "pillar";
  EXPECT_FALSE(hit_pillar);  // y = -1 passes below the pillar (0.3 + 0.2 < 1)
  WorldSpec only_pillar;
  only_pillar.circles = spec.circles;
  World world4(only_pillar, RobotParams{}, Pose2D{0.0, 0.0, 0.0});
  for (int i = 0; i < 1000; ++i) world4.step({0.3, 0.0});
  ASSERT_EQ(world4.collisions().size(), 1u);
  EXPECT_EQ(world4.collisions()[0].kind, ObjectKind::kCircle);
  EXPECT_NEAR(world4.collisions()[0].x_m, 1.7, 0.01);
}

TEST(WorldCollision, DriveLimitsHold) {
  RobotParams r;
  World world(WorldSpec{}, r, Pose2D{});
  double prev_v = 0.0, prev_w = 0.0;
  for (int i = 0; i < 300; ++i) {
    world.step({i < 150 ? 5.0 : -5.0, i < 100 ? 9.0 : -9.0});
    const DriveState d = world.robot_drive();
    EXPECT_LE(d.v_m_s, r.v_max_m_s);
    EXPECT_GE(d.v_m_s, r.v_min_m_s);
    EXPECT_LE(std::abs(d.omega_rad_s), r.omega_max_rad_s);
    EXPECT_LE(std::abs(d.v_m_s - prev_v), r.accel_max_m_s2 * 0.01 + 1e-12);
    EXPECT_LE(std::abs(d.omega_rad_s - prev_w), r.angular_accel_max_rad_s2 * 0.01 + 1e-12);
    prev_v = d.v_m_s;
    prev_w = d.omega_rad_s;
  }
  const DriveState nan_cmd = limit_drive(r, {0.1, 0.1}, {std::nan(""), INFINITY}, 0.01);
  EXPECT_TRUE(std::isfinite(nan_cmd.v_m_s) && std::isfinite(nan_cmd.omega_rad_s));
}

TEST(WorldCollision, ArcMotionMatchesUnicycleKinematics) {
  // In free space the body follows the unicycle exactly (Box2D integrates the velocity we set).
  World world(WorldSpec{}, RobotParams{}, Pose2D{});
  for (int i = 0; i < 200; ++i) world.step({0.3, 0.5});
  // After the ramps (0.6 s for V, 0.25 s for omega) it moves on a circle of radius 0.6 m.
  double x = 0, y = 0, h = 0, v = 0, w = 0;
  for (int i = 0; i < 200; ++i) {
    v = std::min(0.3, v + 0.005);
    w = std::min(0.5, w + 0.02);
    // Box2D's semi-implicit Euler: velocity set, then position += dt v, angle += dt w
    x += 0.01 * v * std::cos(h);
    y += 0.01 * v * std::sin(h);
    h += 0.01 * w;
  }
  EXPECT_NEAR(world.robot_pose().x_m, x, 1e-3);
  EXPECT_NEAR(world.robot_pose().y_m, y, 1e-3);
  EXPECT_NEAR(world.robot_pose().heading_rad, h, 1e-4);
}
