// Agents follow their waypoint loops; the Scene shows them; runs repeat bit for bit.
#include <gtest/gtest.h>

#include "afnav/control/error.hpp"
#include "afnav/sim/world/builders.hpp"
#include "afnav/sim/world/world.hpp"

using namespace afnav::sim;

TEST(WorldAgents, PersonWalksItsLoop) {
  WorldSpec spec;
  AgentSpec person;
  person.speed_m_s = 1.0;
  person.waypoints_m = {{0.0, 5.0}, {2.0, 5.0}};
  spec.agents.push_back(person);
  World world(spec, RobotParams{}, Pose2D{});
  auto run_to = [&](double t) {
    while (world.time_s() < t - 1e-9) world.step({0.0, 0.0});
  };
  run_to(1.0);
  EXPECT_NEAR(world.agent_poses()[0].x_m, 1.0, 1e-4);
  run_to(2.0);
  EXPECT_NEAR(world.agent_poses()[0].x_m, 2.0, 1e-4);
  run_to(3.0);  // loop: back towards the first waypoint
  EXPECT_NEAR(world.agent_poses()[0].x_m, 1.0, 1e-4);
  EXPECT_NEAR(world.agent_poses()[0].y_m, 5.0, 1e-4);
}

TEST(WorldAgents, DelayedAgvTurnsOntoEachLeg) {
  WorldSpec spec;
  AgentSpec agv;
  agv.shape = AgentShape::kBox;
  agv.speed_m_s = 0.5;
  agv.start_delay_s = 1.0;
  agv.waypoints_m = {{0.0, 5.0}, {2.0, 5.0}, {2.0, 7.0}};
  agv.loop = false;
  spec.agents.push_back(agv);
  World world(spec, RobotParams{}, Pose2D{});
  for (int i = 0; i < 100; ++i) world.step({0.0, 0.0});
  EXPECT_NEAR(world.agent_poses()[0].x_m, 0.0, 1e-6);
  for (int i = 0; i < 600; ++i) world.step({0.0, 0.0});  // 4 s leg 1, then 2 s on leg 2
  EXPECT_NEAR(world.agent_poses()[0].x_m, 2.0, 1e-4);
  EXPECT_NEAR(world.agent_poses()[0].y_m, 6.0, 1e-3);
  EXPECT_NEAR(world.agent_poses()[0].heading_rad, M_PI / 2, 1e-3);
  for (int i = 0; i < 1000; ++i) world.step({0.0, 0.0});
  EXPECT_NEAR(world.agent_poses()[0].y_m, 7.0, 1e-4);  // open path: stops at the end
  Scene scene;
  world.fill_scene(scene);
  ASSERT_EQ(scene.segments.size(), 4u);  // the AGV's four sides, counter-clockwise
  double twice_area = 0.0;
  for (const auto& s : scene.segments) twice_area += s.a_m.x() * s.b_m.y() - s.b_m.x() * s.a_m.y();
  EXPECT_NEAR(twice_area / 2.0, agv.length_m * agv.width_m, 1e-6);
  scene.validate();
}

TEST(WorldAgents, SceneHoldsStaticAndMovingGeometry) {
  WorldSpec spec;
  append_box(spec, {3.0, 0.0}, 1.0, 1.0, 0.3, "crate");
  append_thick_wall(spec, {0.0, 2.0}, {4.0, 2.0}, 0.1, "single wall");
  StaticCircle bin;
  bin.circle.center_m = {-2.0, 0.0};
  spec.circles.push_back(bin);
  AgentSpec person;
  person.waypoints_m = {{0.0, -3.0}, {1.0, -3.0}};
  spec.agents.push_back(person);
  World world(spec, RobotParams{}, Pose2D{});
  Scene scene;
  world.fill_scene(scene);
  EXPECT_EQ(scene.segments.size(), 8u);
  EXPECT_EQ(scene.circles.size(), 2u);
  EXPECT_NEAR(scene.circles[1].center_m.y(), -3.0, 1e-6);
  scene.validate();
}

TEST(WorldAgents, SameCommandsGiveBitIdenticalStates) {
  WorldSpec spec;
  append_box(spec, {2.0, 0.3}, 0.5, 0.5, 0.2, "box");
  AgentSpec person;
  person.waypoints_m = {{4.0, 0.0}, {-1.0, 0.1}};
  spec.agents.push_back(person);
  auto run = [&] {
    World w(spec, RobotParams{}, Pose2D{0.0, 0.0, 0.1});
    for (int i = 0; i < 2000; ++i) w.step({0.3 * std::sin(0.01 * i), 0.8 * std::cos(0.003 * i)});
    return std::make_tuple(w.robot_pose().x_m, w.robot_pose().y_m, w.robot_pose().heading_rad, w.collisions().size(),
                           w.clearance_m());
  };
  EXPECT_EQ(run(), run());
}

TEST(WorldAgents, InvalidSpecsNameTheField) {
  WorldSpec spec;
  AgentSpec person;
  person.label = "p1";
  person.speed_m_s = -1.0;
  person.waypoints_m = {{0.0, 0.0}, {1.0, 0.0}};
  spec.agents.push_back(person);
  try {
    World w(spec, RobotParams{}, Pose2D{});
    FAIL();
  } catch (const afnav::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("agents[0]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("speed_m_s = -1"), std::string::npos) << e.what();
  }
  RobotParams r;
  r.v_max_m_s = 0.0;
  EXPECT_THROW(World(WorldSpec{}, r, Pose2D{}), afnav::InvalidArgument);
}

// A person walking at a robot standing in its path stops yield_distance_m short of it (the strip
// ahead: its radius + yield distance + the robot's radius from centre to centre) and walks on when
// the robot has left; one with yield_distance_m = 0 walks into it (a collision). Patience 0: it
// waits for ever (stepping round the robot: test_world_agents_sidestep.cpp).
TEST(WorldAgents, PersonYieldsToARobotInItsPathAndWalksOnWhenItLeaves) {
  for (const double yield_m : {0.5, 0.0}) {
    WorldSpec spec;
    AgentSpec person;
    person.speed_m_s = 1.0;
    person.radius_m = 0.25;
    person.yield_distance_m = yield_m;
    person.yield_patience_s = 0.0;
    person.waypoints_m = {{5.0, 0.0}, {-5.0, 0.0}};
    person.loop = false;
    spec.agents.push_back(person);
    RobotParams robot;  // radius 0.2
    World world(spec, robot, Pose2D{0.0, 0.0, 0.0});
    for (int i = 0; i < 600; ++i) world.step({0.0, 0.0});  // 6 s: it would have passed x = 0
    if (yield_m > 0.0) {
      // Stops when its centre is within 0.25 + 0.5 + 0.2 = 0.95 m: at 0.95 m (one 1 cm step short at most).
      EXPECT_NEAR(world.agent_poses()[0].x_m, 0.95, 0.011);
      EXPECT_TRUE(world.collisions().empty());
      EXPECT_GT(world.clearance_m(), 0.49);
      // The robot turns away (to +y, out of the strip): the person walks on.
      for (int i = 0; i < 400; ++i) world.step({0.0, 1.0});    // face +y (quarter turn at up to 1 rad/s)
      for (int i = 0; i < 400; ++i) world.step({0.3, 0.0});    // 1.2 m along +y
      for (int i = 0; i < 300; ++i) world.step({0.0, 0.0});
      EXPECT_LT(world.agent_poses()[0].x_m, -1.0);
      EXPECT_TRUE(world.collisions().empty());
    } else {
      EXPECT_FALSE(world.collisions().empty());
    }
  }
}

// An AGV (box) does not stop for a robot beside its path, but does for one within the side margin
// (patience 0: it waits there for ever).
TEST(WorldAgents, AgvIgnoresARobotBesideItsPath) {
  WorldSpec spec;
  AgentSpec agv;
  agv.shape = AgentShape::kBox;
  agv.speed_m_s = 0.5;
  agv.width_m = 0.5;
  agv.yield_patience_s = 0.0;
  agv.waypoints_m = {{-3.0, 1.0}, {3.0, 1.0}};
  agv.loop = false;
  spec.agents.push_back(agv);
  // Robot centre 1.0 m from the path: beyond half width 0.25 + radius 0.2 + side margin 0.15.
  World world(spec, RobotParams{}, Pose2D{0.0, 0.0, 0.0});
  for (int i = 0; i < 1400; ++i) world.step({0.0, 0.0});  // 14 s: 6 m at 0.5 m/s takes 12 s
  EXPECT_NEAR(world.agent_poses()[0].x_m, 3.0, 1e-3);
  EXPECT_TRUE(world.collisions().empty());
  // 0.55 m from the path: not touching (0.25 + 0.2 = 0.45) but within the margin (0.6): it stops
  // with its front (0.4 m) 0.5 m + the robot's radius short of the robot's centre.
  spec.agents[0].waypoints_m = {{-3.0, 0.55}, {3.0, 0.55}};
  World near(spec, RobotParams{}, Pose2D{0.0, 0.0, 0.0});
  for (int i = 0; i < 1400; ++i) near.step({0.0, 0.0});
  EXPECT_NEAR(near.agent_poses()[0].x_m, -(0.4 + 0.5 + 0.2), 0.006);
  EXPECT_TRUE(near.collisions().empty());
}
