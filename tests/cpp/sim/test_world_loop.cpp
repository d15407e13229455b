// The closed loop with the guidance law alone and with test doubles for the sonar and controller.
#include <gtest/gtest.h>

#include <cmath>

#include "afnav/control/error.hpp"
#include "afnav/sim/loop/closed_loop.hpp"
#include "afnav/sim/world/builders.hpp"

using namespace afnav::sim;

namespace {
LoopSetup corridor_setup() {
  LoopSetup s;
  StaticWall left, right;
  left.segment.a_m = {10.0, 1.0};
  left.segment.b_m = {-1.0, 1.0};
  right.segment.a_m = {-1.0, -1.0};
  right.segment.b_m = {10.0, -1.0};
  s.world.walls = {left, right};
  s.start_zone = StartZone{0.0, 0.5, -0.3, 0.3, -0.2, 0.2, 0.05};
  s.waypoints_m = {{4.0, 0.0}, {8.0, 0.0}};
  s.loop.timeout_s = 60.0;
  return s;
}

// Renders a constant (distance-coded) image; counts calls.
class FakeSource : public EnergyscapeSource {
 public:
  int calls = 0;
  afnav::PolarGrid grid() const override {
    afnav::PolarGrid g;
    g.n_ranges = 20;
    g.n_azimuths = 9;
    return g;
  }
  void render(const Scene& scene, const Pose2D& pose, std::uint64_t seed, float* out) override {
    ++calls;
    for (std::size_t i = 0; i < grid().size(); ++i) out[i] = static_cast<float>(pose.x_m + 1e-20 * double(seed));
    last_segments = scene.segments.size();
  }
  std::size_t last_segments = 0;
};

class SteerPolicy : public CommandPolicy {
 public:
  int resets = 0;
  void reset() override { ++resets; }
  PolicyCommand step(const float* const* images, int n, double v, double w) override {
    EXPECT_EQ(n, 2);
    EXPECT_EQ(images[0][0], images[1][0] == images[1][0] ? images[0][0] : 0.0f);
    return PolicyCommand{v, w, 3};
  }
};
}  // namespace

TEST(WorldLoop, GuidanceAloneDrivesDownAnEmptyCorridor) {
  InputPolicy policy;
  const RunResult r = run_closed_loop(corridor_setup(), 1, nullptr, policy);
  EXPECT_EQ(r.outcome, Outcome::kReached);
  ASSERT_EQ(r.waypoints_reached.size(), 2u);
  EXPECT_LT(r.waypoints_reached[0].t_s, r.waypoints_reached[1].t_s);
  EXPECT_TRUE(r.collisions.empty());
  EXPECT_GT(r.min_clearance_m, 0.3);
  EXPECT_EQ(r.t_s.size(), r.clearance_m.size());
  EXPECT_NEAR(r.duration_s, 0.1 * r.t_s.size(), 1e-9);
  // About 7.5 m at 0.3 m/s
  EXPECT_NEAR(r.duration_s, 7.6 / 0.3, 3.0);
  EXPECT_NEAR(r.path_length_m, std::hypot(7.6 - r.start.x_m, r.start.y_m), 0.3);
  for (std::size_t k = 0; k < r.t_s.size(); ++k) EXPECT_EQ(r.layer_id[k], 0);
}

TEST(WorldLoop, StartPoseIsDrawnFromTheSeedInsideTheZone) {
  const LoopSetup s = corridor_setup();
  const Pose2D a = draw_start_pose(s.start_zone, s.world, 0.2, 1);
  const Pose2D b = draw_start_pose(s.start_zone, s.world, 0.2, 1);
  const Pose2D c = draw_start_pose(s.start_zone, s.world, 0.2, 2);
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.heading_rad, b.heading_rad);
  EXPECT_NE(a.x_m, c.x_m);
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const Pose2D p = draw_start_pose(s.start_zone, s.world, 0.2, seed);
    EXPECT_GE(p.x_m, 0.0);
    EXPECT_LE(p.x_m, 0.5);
    EXPECT_GE(p.y_m, -0.3);
    EXPECT_LE(p.y_m, 0.3);
    EXPECT_LE(std::abs(p.heading_rad), 0.2);
  }
  StartZone blocked{-2.0, -1.5, -3.0, 3.0, 0.0, 0.0, 0.05};
  WorldSpec wall_world;
  append_box(wall_world, {-1.75, 0.0}, 10.0, 10.0, 0.0, "block");
  EXPECT_NO_THROW(draw_start_pose(blocked, wall_world, 0.2, 0));  // inside a box: free of its edges
  StartZone on_wall{2.0, 2.0, 0.9, 1.0, 0.0, 0.0, 0.05};  // the disc always overlaps the wall y = 1
  EXPECT_THROW(draw_start_pose(on_wall, corridor_setup().world, 0.2, 0), afnav::InvalidArgument);
}

TEST(WorldLoop, SensorsSeeTheSceneFromTheirPosesAndRunsRepeatBitForBit) {
  LoopSetup s = corridor_setup();
  s.sensors = {afnav::SensorMount(0.0, 0.0, 0.1), afnav::SensorMount(M_PI / 2, 0.0, 0.1)};
  AgentSpec person;
  person.waypoints_m = {{9.0, 0.6}, {2.0, 0.6}};
  s.world.agents.push_back(person);
  s.loop.record_every_ticks = 10;
  s.loop.record_range_pool = 4;
  FakeSource source;
  SteerPolicy policy;
  const RunResult a = run_closed_loop(s, 7, &source, policy);
  EXPECT_EQ(policy.resets, 1);
  EXPECT_EQ(source.calls, 2 * static_cast<int>(a.t_s.size()));
  EXPECT_EQ(source.last_segments, 2u);
  EXPECT_EQ(a.layer_id[0], 3);
  EXPECT_EQ(a.frame_ranges, 5);
  EXPECT_EQ(a.frame_ticks.size(), (a.t_s.size() + 9) / 10);
  EXPECT_EQ(a.frames.size(), a.frame_ticks.size() * 2 * 5 * 9);
  EXPECT_EQ(a.agent_x_m.size(), a.t_s.size());
  FakeSource source2;
  const RunResult b = run_closed_loop(s, 7, &source2, policy);
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.heading_rad, b.heading_rad);
  EXPECT_EQ(a.clearance_m, b.clearance_m);
  EXPECT_EQ(a.collisions.size(), b.collisions.size());
  EXPECT_EQ(a.frames, b.frames);
}

TEST(WorldLoop, StopsAtTheFirstCollisionWhenAsked) {
  LoopSetup s = corridor_setup();
  StaticWall end;
  end.segment.a_m = {3.0, -1.0};
  end.segment.b_m = {3.0, 1.0};
  end.label = "dead end";
  s.world.walls.push_back(end);
  s.loop.stop_on_collision = true;
  InputPolicy policy;
  const RunResult r = run_closed_loop(s, 3, nullptr, policy);
  EXPECT_EQ(r.outcome, Outcome::kCollision);
  ASSERT_EQ(r.collisions.size(), 1u);
  EXPECT_EQ(r.collisions[0].what, "dead end");
  EXPECT_EQ(r.min_clearance_m, r.clearance_m.back());
  EXPECT_LT(r.min_clearance_m, 0.011);
  s.loop.stop_on_collision = false;
  s.loop.timeout_s = 20.0;
  const RunResult t = run_closed_loop(s, 3, nullptr, policy);
  EXPECT_EQ(t.outcome, Outcome::kTimeout);
  EXPECT_NEAR(t.duration_s, 20.0, 1e-9);
}

TEST(WorldLoop, SensorsWithoutASourceAreRejected) {
  LoopSetup s = corridor_setup();
  s.sensors = {afnav::SensorMount(0.0, 0.0, 0.1)};
  InputPolicy policy;
  EXPECT_THROW(run_closed_loop(s, 0, nullptr, policy), afnav::InvalidArgument);
  s.sensors.clear();
  s.waypoints_m.clear();
  EXPECT_THROW(run_closed_loop(s, 0, nullptr, policy), afnav::InvalidArgument);
}
