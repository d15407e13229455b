// Agents that have yielded for yield_patience_s step round the robot: sideways away from it, past
// it, back onto their path; to the free side when a wall is in the way; not at all when neither
// side is free or the patience is 0. Truth: the poses against plain geometry, Box2D's contacts.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "afnav/control/error.hpp"
#include "afnav/sim/world/world.hpp"

using namespace afnav::sim;

namespace {

// A person walking from (5, 0) to (-5, 0) at 1 m/s (radius 0.25) at a robot (radius 0.2)
// standing at (0, robot_y); optional walls along y = wall_y (x from -10 to 10).
WorldSpec person_towards_robot(double patience_s, std::vector<double> wall_y = {}) {
  WorldSpec spec;
  for (const double y : wall_y) {
    StaticWall w;
    w.segment.a_m = {-10.0, y};
    w.segment.b_m = {10.0, y};
    spec.walls.push_back(w);
  }
  AgentSpec person;
  person.label = "person";
  person.speed_m_s = 1.0;
  person.radius_m = 0.25;
  person.yield_patience_s = patience_s;
  person.waypoints_m = {{5.0, 0.0}, {-5.0, 0.0}};
  person.loop = false;
  spec.agents.push_back(person);
  return spec;
}

struct Trace {
  std::vector<double> t, x, y, heading;
};

Trace run(World& world, int steps) {
  Trace tr;
  for (int i = 0; i < steps; ++i) {
    world.step({0.0, 0.0});
    tr.t.push_back(world.time_s());
    tr.x.push_back(world.agent_poses()[0].x_m);
    tr.y.push_back(world.agent_poses()[0].y_m);
    tr.heading.push_back(world.agent_poses()[0].heading_rad);
  }
  return tr;
}

// Index of the first step after which the agent stood still (to 1e-9 m) for at least 1 s.
int first_stop(const Trace& tr) {
  for (std::size_t i = 1; i + 100 < tr.x.size(); ++i) {
    bool still = true;
    for (std::size_t k = i; k <= i + 100 && still; ++k)
      still = std::hypot(tr.x[k] - tr.x[i], tr.y[k] - tr.y[i]) < 1e-9;
    if (still) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

TEST(WorldAgentsSidestep, StepsRoundAStandingRobotAfterItsPatienceAndBackOntoItsPath) {
  const double robot_y = 0.1;
  World world(person_towards_robot(3.0), RobotParams{}, Pose2D{0.0, robot_y, 0.0});
  const Trace tr = run(world, 1800);  // 18 s
  const int stop = first_stop(tr);
  ASSERT_GE(stop, 0);
  // It stops where it yields (0.25 + 0.5 + 0.2 from the robot along its path).
  EXPECT_NEAR(tr.x[stop], 0.95, 0.011);
  EXPECT_NEAR(tr.y[stop], 0.0, 1e-9);
  // Not before its patience: still there 2.95 s later; moving sideways 3.2 s later.
  const int patience_steps = 300;
  for (int k = stop; k <= stop + patience_steps - 5; ++k) {
    ASSERT_NEAR(tr.x[k], tr.x[stop], 1e-9) << "t = " << tr.t[k];
    ASSERT_NEAR(tr.y[k], tr.y[stop], 1e-9) << "t = " << tr.t[k];
  }
  EXPECT_LT(tr.y[stop + patience_steps + 20], -0.05);            // away from the robot (it is at +y)
  EXPECT_NEAR(tr.x[stop + patience_steps + 20], tr.x[stop], 1e-9);  // sideways, not forwards
  // Passes the robot without touching it: closest centre distance > 0.25 + 0.2 + 0.15 (the lane is
  // touching distance + yield_side_margin_m + 5 cm from the robot's centre: 0.65 m).
  double closest = 1e9, most_aside = 0.0;
  for (std::size_t k = 0; k < tr.x.size(); ++k) {
    closest = std::min(closest, std::hypot(tr.x[k], tr.y[k] - robot_y));
    most_aside = std::min(most_aside, tr.y[k]);
  }
  EXPECT_GT(closest, 0.6);
  EXPECT_NEAR(most_aside, robot_y - 0.65, 1e-3);  // just as far aside as it needs
  EXPECT_TRUE(world.collisions().empty());
  EXPECT_FALSE(world.robot_in_contact());
  // Back on its path once past the robot (its back 0.15 + 0.05 m beyond the robot's front), then on.
  bool rejoined_past = false;
  for (std::size_t k = 0; k < tr.x.size(); ++k)
    if (std::abs(tr.y[k]) < 2e-4 && tr.x[k] < -(0.25 + 0.2 + 0.15) + 1e-3) rejoined_past = true;
  EXPECT_TRUE(rejoined_past);
  EXPECT_NEAR(tr.x.back(), -5.0, 1e-4);
  EXPECT_NEAR(tr.y.back(), 0.0, 1e-4);
  // The robot was never moved.
  EXPECT_NEAR(world.robot_pose().x_m, 0.0, 1e-6);
  EXPECT_NEAR(world.robot_pose().y_m, robot_y, 1e-6);
}

TEST(WorldAgentsSidestep, AWallOnTheFarSideMakesItStepToTheRobotsSide) {
  // A wall 0.7 m on the side away from the robot: the lane there (y = -0.55, body to -0.8) does not
  // fit; the other side (y = 0.1 + 0.65 = 0.75) does.
  const double robot_y = 0.1, wall_y = -0.7;
  World world(person_towards_robot(3.0, {wall_y}), RobotParams{}, Pose2D{0.0, robot_y, 0.0});
  const Trace tr = run(world, 1800);
  double closest_robot = 1e9, closest_wall = 1e9, most_aside = 0.0;
  for (std::size_t k = 0; k < tr.x.size(); ++k) {
    closest_robot = std::min(closest_robot, std::hypot(tr.x[k], tr.y[k] - robot_y));
    closest_wall = std::min(closest_wall, tr.y[k] - wall_y - 0.25);  // body to the wall line
    most_aside = std::max(most_aside, tr.y[k]);
  }
  EXPECT_NEAR(most_aside, robot_y + 0.65, 1e-3);
  EXPECT_GT(closest_robot, 0.6);
  EXPECT_GT(closest_wall, 0.4);  // it stood 0.45 m from the wall and moved away from it
  EXPECT_TRUE(world.collisions().empty());
  EXPECT_NEAR(tr.x.back(), -5.0, 1e-4);
  EXPECT_NEAR(tr.y.back(), 0.0, 1e-4);
}

TEST(WorldAgentsSidestep, WallsOnBothSidesTooCloseKeepItWaiting) {
  // A 1.5 m corridor (walls at -0.7 and +0.8): neither lane fits (-0.55 needs down to -0.8, +0.75
  // up to +1.0); the robot (at y = 0.1) still fits in the corridor.
  const double robot_y = 0.1;
  World world(person_towards_robot(3.0, {-0.7, 0.8}), RobotParams{}, Pose2D{0.0, robot_y, 0.0});
  const Trace tr = run(world, 2000);  // 20 s
  for (std::size_t k = 0; k < tr.x.size(); ++k) {
    ASSERT_LT(std::abs(tr.y[k]), 1e-9) << "t = " << tr.t[k];  // never leaves its path
    ASSERT_LT(tr.y[k] + 0.25, 0.8);
    ASSERT_GT(tr.y[k] - 0.25, -0.7);
  }
  EXPECT_NEAR(tr.x.back(), 0.95, 0.011);  // still waiting where it stopped
  EXPECT_TRUE(world.collisions().empty());
}

TEST(WorldAgentsSidestep, PatienceZeroWaitsForEver) {
  World world(person_towards_robot(0.0), RobotParams{}, Pose2D{0.0, 0.1, 0.0});
  const Trace tr = run(world, 3000);  // 30 s
  EXPECT_NEAR(tr.x.back(), 0.95, 0.011);
  for (const double y : tr.y) ASSERT_EQ(y, 0.0);
  EXPECT_TRUE(world.collisions().empty());
}

TEST(WorldAgentsSidestep, BlindAgentsNeverStepAside) {
  WorldSpec spec = person_towards_robot(3.0);
  spec.agents[0].yield_distance_m = 0.0;  // blind: walks into the robot, no patience involved
  World world(spec, RobotParams{}, Pose2D{0.0, 0.0, 0.0});
  run(world, 800);
  EXPECT_FALSE(world.collisions().empty());
}

TEST(WorldAgentsSidestep, AgvCrabsRoundTheRobotKeepingItsHeading) {
  WorldSpec spec;
  AgentSpec agv;
  agv.shape = AgentShape::kBox;
  agv.length_m = 0.8;
  agv.width_m = 0.5;
  agv.speed_m_s = 0.5;
  agv.yield_patience_s = 2.0;
  agv.waypoints_m = {{-4.0, 0.0}, {4.0, 0.0}};
  agv.loop = false;
  spec.agents.push_back(agv);
  const double robot_y = -0.05;  // a little to the AGV's right: it steps left (+y)
  World world(spec, RobotParams{}, Pose2D{0.0, robot_y, M_PI});
  const Trace tr = run(world, 4000);  // 40 s
  double most_aside = 0.0, max_turn = 0.0;
  for (std::size_t k = 0; k < tr.x.size(); ++k) {
    most_aside = std::max(most_aside, tr.y[k]);
    max_turn = std::max(max_turn, std::abs(tr.heading[k]));
  }
  // Lane: half width 0.25 + 0.2 + 0.15 + 0.05 from the robot's centre.
  EXPECT_NEAR(most_aside, robot_y + 0.65, 1e-3);
  EXPECT_LT(max_turn, 1e-6);
  EXPECT_TRUE(world.collisions().empty());
  EXPECT_NEAR(tr.x.back(), 4.0, 1e-4);
  EXPECT_NEAR(tr.y.back(), 0.0, 1e-4);
}

TEST(WorldAgentsSidestep, ARobotThatLeavesSendsItBackOntoItsPath) {
  // The robot drives off sideways (to +y) while the person steps out to -y: the person goes back
  // to its path at once and walks on, without having gone past the robot first.
  World world(person_towards_robot(1.0), RobotParams{}, Pose2D{0.0, 0.1, M_PI / 2});
  Trace tr = run(world, 560);  // stops at ~4.05 s, steps out from ~5.05 s
  EXPECT_LT(tr.y.back(), -0.1);
  const double x_out = tr.x.back();
  for (int i = 0; i < 400; ++i) world.step({0.3, 0.0});  // 1.2 m along +y: out of the way
  for (int i = 0; i < 600; ++i) world.step({0.0, 0.0});
  EXPECT_NEAR(world.agent_poses()[0].y_m, 0.0, 2e-4);
  EXPECT_LT(world.agent_poses()[0].x_m, -2.0);
  EXPECT_NEAR(x_out, 0.95, 0.011);
  EXPECT_TRUE(world.collisions().empty());
}

TEST(WorldAgentsSidestep, ARobotInTheWayBackMakesItWalkOnAlongItsLane) {
  // The robot (facing -x, like the person) starts after the person once it is on its lane (y =
  // -0.55): when the person has passed the robot's old place, the robot is beside it, in the way
  // back. The person walks on along its lane instead of standing there, and steps back onto its
  // path ahead of the robot.
  World world(person_towards_robot(3.0), RobotParams{}, Pose2D{0.0, 0.1, M_PI});
  while (world.agent_poses()[0].y_m > -0.55 + 1e-3) {
    world.step({0.0, 0.0});
    ASSERT_LT(world.time_s(), 20.0);
  }
  double still_s = 0.0, longest_still_s = 0.0, x_back = 0.0, robot_x_back = 0.0;
  double prev_x = world.agent_poses()[0].x_m, prev_y = world.agent_poses()[0].y_m;
  bool back = false;
  for (int i = 0; i < 1500 && !back; ++i) {
    world.step({0.3, 0.0});
    const Pose2D a = world.agent_poses()[0];
    still_s = std::hypot(a.x_m - prev_x, a.y_m - prev_y) < 1e-9 ? still_s + 0.01 : 0.0;
    longest_still_s = std::max(longest_still_s, still_s);
    prev_x = a.x_m, prev_y = a.y_m;
    if (std::abs(a.y_m) < 2e-4) back = true, x_back = a.x_m, robot_x_back = world.robot_pose().x_m;
  }
  ASSERT_TRUE(back);
  EXPECT_LT(longest_still_s, 0.05);
  EXPECT_LT(x_back, robot_x_back - 0.6);  // ahead of the robot (walking -x) by more than touching + margin
  EXPECT_TRUE(world.collisions().empty());
}

TEST(WorldAgentsSidestep, ARobotAtItsTurningPointMakesItTurnFromItsLane) {
  // The person turns at (0, 0); the robot stands just beyond it. The lane ends level with the
  // turning point, where the robot blocks the way back: after another patience the person walks
  // from its lane straight to its next waypoint instead of waiting there for ever.
  WorldSpec spec = person_towards_robot(3.0);
  spec.agents[0].waypoints_m = {{5.0, 0.0}, {0.0, 0.0}, {5.0, 0.0}};
  World world(spec, RobotParams{}, Pose2D{-0.2, 0.1, 0.0});
  const Trace tr = run(world, 2500);  // 25 s
  double closest = 1e9, x_min = 1e9, back_at_t = -1.0;
  for (std::size_t k = 0; k < tr.x.size(); ++k) {
    closest = std::min(closest, std::hypot(tr.x[k] + 0.2, tr.y[k] - 0.1));
    x_min = std::min(x_min, tr.x[k]);
    if (back_at_t < 0.0 && x_min < 0.5 && tr.x[k] > 4.9) back_at_t = tr.t[k];
  }
  EXPECT_NEAR(x_min, 0.0, 1e-3);     // it got level with its turning point (on its lane) ...
  EXPECT_GT(back_at_t, 0.0);         // ... and walked back east
  EXPECT_GT(closest, 0.6);
  EXPECT_TRUE(world.collisions().empty());
}

TEST(WorldAgentsSidestep, NoRoomToStepRoundARobotAtItsTurningPointMakesItTurnRoundWhereItStands) {
  // As above, but in the 1.5 m corridor where no lane fits: the person stops 0.95 m from the robot,
  // waits its patience (3 s), then turns round where it stands and walks back east, never nearer
  // to its turning point; with the robot short of the turning point instead, it keeps waiting.
  WorldSpec spec = person_towards_robot(3.0, {-0.7, 0.8});
  spec.agents[0].waypoints_m = {{5.0, 0.0}, {0.0, 0.0}, {5.0, 0.0}};
  World world(spec, RobotParams{}, Pose2D{-0.2, 0.1, 0.0});
  const Trace tr = run(world, 2500);  // 25 s
  const int stop = first_stop(tr);
  ASSERT_GE(stop, 0);
  double x_min = 1e9;
  for (const double x : tr.x) x_min = std::min(x_min, x);
  EXPECT_NEAR(x_min, -0.2 + 0.95, 0.011);  // it never came nearer than where it yielded
  for (int k = stop; k <= stop + 295; ++k) ASSERT_NEAR(tr.x[k], tr.x[stop], 1e-9) << "t = " << tr.t[k];
  EXPECT_GT(tr.x[stop + 300 + 100], tr.x[stop] + 0.5);  // a second after its patience: walking east
  for (const double y : tr.y) ASSERT_LT(std::abs(y), 1e-9);
  EXPECT_TRUE(world.collisions().empty());

  WorldSpec short_of = spec;
  short_of.agents[0].waypoints_m = {{5.0, 0.0}, {-1.0, 0.0}, {5.0, 0.0}};  // turning point beyond the robot
  World waiting(short_of, RobotParams{}, Pose2D{-0.2, 0.1, 0.0});
  const Trace tw = run(waiting, 2000);
  EXPECT_NEAR(tw.x.back(), -0.2 + 0.95, 0.011);  // still waiting where it stopped
}

TEST(WorldAgentsSidestep, SameRunTwiceIsBitIdentical) {
  auto once = [] {
    WorldSpec spec = person_towards_robot(2.0, {-0.9});
    AgentSpec agv;
    agv.shape = AgentShape::kBox;
    agv.speed_m_s = 0.5;
    agv.waypoints_m = {{-3.0, 0.3}, {3.0, 0.3}};
    spec.agents.push_back(agv);
    World w(spec, RobotParams{}, Pose2D{0.0, 0.1, 0.3});
    std::vector<double> out;
    for (int i = 0; i < 3000; ++i) {
      w.step({0.1 * std::sin(0.002 * i), 0.3 * std::cos(0.001 * i)});
      for (const Pose2D& p : w.agent_poses()) out.insert(out.end(), {p.x_m, p.y_m, p.heading_rad});
      out.insert(out.end(), {w.robot_pose().x_m, w.robot_pose().y_m, static_cast<double>(w.collisions().size())});
    }
    return out;
  };
  EXPECT_EQ(once(), once());
}

TEST(WorldAgentsSidestep, InvalidPatienceAndSidestepNameTheField) {
  WorldSpec spec = person_towards_robot(-1.0);
  try {
    World w(spec, RobotParams{}, Pose2D{});
    FAIL();
  } catch (const afnav::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("yield_patience_s = -1"), std::string::npos) << e.what();
  }
  spec = person_towards_robot(3.0);
  spec.agents[0].sidestep_max_m = 0.0;
  try {
    World w(spec, RobotParams{}, Pose2D{});
    FAIL();
  } catch (const afnav::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("sidestep_max_m = 0"), std::string::npos) << e.what();
  }
}
