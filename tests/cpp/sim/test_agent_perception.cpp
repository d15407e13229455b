// What the policy knew of each agent (agent_perception.hpp): outline distances against plain
// geometry, the per-agent gaps of hand-placed points, and in the closed loop a person standing in
// front of a forward sonar, seen where it stands.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "afnav/sim/loop/agent_perception.hpp"
#include "afnav/sim/loop/closed_loop.hpp"
#include "afnav/sim/loop/ertis_source.hpp"
#include "afnav/sim/loop/layered_policy.hpp"
#include "test_loop_common.hpp"

using namespace afnav::sim;

namespace {
AgentSpec person_at(double x_m, double y_m) {
  AgentSpec a;
  a.shape = AgentShape::kCircle;
  a.radius_m = 0.25;
  a.waypoints_m = {{x_m, y_m}, {x_m + 1.0, y_m}};
  a.start_delay_s = 1000.0;  // stands at its first waypoint
  return a;
}

AgentSpec agv() {
  AgentSpec a;
  a.shape = AgentShape::kBox;
  a.length_m = 0.8;
  a.width_m = 0.5;
  a.waypoints_m = {{0.0, 0.0}, {0.0, 1.0}};
  return a;
}
}  // namespace

TEST(AgentPerception, OutlineDistanceOfACircleAndARotatedBox) {
  const AgentSpec p = person_at(1.0, 2.0);
  const Pose2D at{1.0, 2.0, 0.3};
  EXPECT_NEAR(agent_outline_distance_m(p, at, {1.5, 2.0}), 0.25, 1e-12);
  EXPECT_NEAR(agent_outline_distance_m(p, at, {1.0, 1.0}), 0.75, 1e-12);
  EXPECT_EQ(agent_outline_distance_m(p, at, {1.1, 2.0}), 0.0) << "inside";
  // A box 0.8 m long along its heading (here +y) and 0.5 m wide (along x).
  const AgentSpec b = agv();
  const Pose2D up{0.0, 0.0, M_PI / 2};
  EXPECT_NEAR(agent_outline_distance_m(b, up, {0.0, 0.6}), 0.2, 1e-12) << "beyond its front face";
  EXPECT_NEAR(agent_outline_distance_m(b, up, {-0.45, 0.0}), 0.2, 1e-12) << "beside its side";
  EXPECT_NEAR(agent_outline_distance_m(b, up, {0.55, -0.7}), std::hypot(0.3, 0.3), 1e-12) << "off a corner";
  EXPECT_EQ(agent_outline_distance_m(b, up, {0.2, 0.35}), 0.0) << "inside";
}

TEST(AgentPerception, GapsOfHandPlacedPoints) {
  // The robot at (1, 2) facing +y; its robot-frame point (x, y) lies at world (1 - y, 2 + x).
  const Pose2D robot{1.0, 2.0, M_PI / 2};
  const std::vector<AgentSpec> agents = {person_at(1.0, 3.0), person_at(4.0, 2.0)};
  const std::vector<Pose2D> poses = {{1.0, 3.0, 0.0}, {4.0, 2.0, 0.0}};
  // 0.5 m ahead: world (1, 2.5), 0.25 m short of person 0's outline (0.75 m ahead); 0.74 m ahead:
  // 0.01 m short, on it; 1 m to the right: world (2, 2), 1.75 m from person 1's outline.
  const std::vector<Eigen::Vector2d> points = {{0.5, 0.0}, {0.74, 0.0}, {0.0, -1.0}};
  AgentGaps g[2];
  agent_gaps(agents, poses, robot, 0.2, points, {0.3f, 0.0f, 0.0f}, g);
  EXPECT_NEAR(g[0].memory_gap_m, 0.01, 1e-9);
  EXPECT_NEAR(g[0].seen_gap_m, 0.01, 1e-9);
  EXPECT_NEAR(g[0].memory_clearance_m, 0.74 - 0.2, 1e-9) << "only the point on it counts";
  EXPECT_NEAR(g[1].memory_gap_m, 1.75, 1e-9);
  EXPECT_EQ(g[1].memory_clearance_m, std::numeric_limits<double>::infinity()) << "no point on it";
  // The point on person 0 older than this tick: still held, no longer seen.
  agent_gaps(agents, poses, robot, 0.2, points, {0.0f, 0.4f, 0.0f}, g);
  EXPECT_NEAR(g[0].memory_gap_m, 0.01, 1e-9);
  EXPECT_NEAR(g[0].seen_gap_m, 0.25, 1e-9);
  agent_gaps(agents, poses, robot, 0.2, {}, {}, g);
  EXPECT_EQ(g[0].memory_gap_m, std::numeric_limits<double>::infinity()) << "no points at all";
  agent_gaps(agents, poses, robot, 0.2, points, {}, g);
  EXPECT_EQ(g[0].seen_gap_m, std::numeric_limits<double>::infinity()) << "ages unknown: nothing counts as seen";
}

TEST(AgentPerception, TheClosedLoopRecordsAPersonSeenWhereItStands) {
  // A person standing 1 m ahead of the robot's centre (outline 0.75 m ahead, 0.57 m from the
  // forward sonar of Table I layout 1, beyond its 0.5 m blind range) and one 4 m away, beyond the
  // memory's 0.9 m record radius; a wall far behind them for the sonar to see.
  ErtisParams ep;
  ep.array.mic_positions_m = load_microphone_csv(AFNAV_SHARED_DATA_DIR "/ertis_v3d1_microphones_m.csv");
  ErtisSimulator sim(ep);
  ErtisSource source(sim, SonarMode::fast_path);
  const std::vector<afnav::SensorMount> layout1 = {afnav::SensorMount(0.0, 0.0, 0.18)};
  LoopSetup s;
  test::add_wall(s, {5.0, -3.0}, {5.0, 3.0});
  s.world.agents = {person_at(2.0, 0.0), person_at(1.0, 4.0)};
  s.start_zone = StartZone{1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.05};
  s.waypoints_m = {{4.0, 0.0}};
  s.sensors = layout1;
  s.loop.timeout_s = 0.3;
  afnav::LayeredController controller(layout1, sim.grid(), afnav::ControllerParams{});
  LayeredPolicy policy(controller);
  const RunResult r = run_closed_loop(s, 1, &source, policy);
  ASSERT_EQ(r.n_agents, 2);
  ASSERT_EQ(r.agent_memory_gap_m.size(), r.t_s.size() * 2);
  ASSERT_EQ(r.agent_seen_gap_m.size(), r.t_s.size() * 2);
  ASSERT_EQ(r.agent_memory_clearance_m.size(), r.t_s.size() * 2);
  // Tick 0: the robot has not moved; the echo of the person's near side lies on its outline (a
  // range bin is 4 mm, the echo's rising edge a few bins before its peak), 0.55 m from the robot's body.
  EXPECT_LT(r.agent_seen_gap_m[0], 0.05);
  EXPECT_LT(r.agent_memory_gap_m[0], 0.05);
  EXPECT_NEAR(r.agent_memory_clearance_m[0], 0.55, 0.05);
  EXPECT_EQ(r.agent_memory_clearance_m[1], std::numeric_limits<double>::infinity()) << "out of reach";
  EXPECT_GT(r.agent_memory_gap_m[1], 2.0);
}
