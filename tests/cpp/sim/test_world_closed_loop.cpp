// The closed loop with the real eRTIS simulator (fast path) and the layered controller: a robot with
// a Table I layout drives down a corridor without touching it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "afnav/sim/loop/closed_loop.hpp"
#include "afnav/sim/loop/ertis_source.hpp"
#include "afnav/sim/loop/layered_policy.hpp"
#include "test_loop_common.hpp"

using namespace afnav::sim;

namespace {
LoopSetup corridor(std::vector<afnav::SensorMount> mounts) {
  LoopSetup s;
  auto wall = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { test::add_wall(s, a, b); };
  wall({0.0, 1.0}, {12.0, 1.0});    // left wall, facing -y (into the corridor)
  wall({12.0, -1.0}, {0.0, -1.0});  // right wall, facing +y
  wall({0.0, -1.0}, {0.0, 1.0});    // closed behind the start
  wall({12.0, 1.0}, {12.0, -1.0});
  s.start_zone = StartZone{0.6, 1.2, -0.4, 0.4, -0.35, 0.35, 0.05};
  s.waypoints_m = {{6.0, 0.0}};
  s.sensors = std::move(mounts);
  s.loop.timeout_s = 40.0;
  return s;
}

// The eRTIS defaults with the real v3D1 microphone layout.
ErtisParams v3d1_params() {
  ErtisParams p;
  p.array.mic_positions_m = load_microphone_csv(AFNAV_SHARED_DATA_DIR "/ertis_v3d1_microphones_m.csv");
  return p;
}

// Table I layout 4: forward, left and right sonars 0.12 m from the centre.
std::vector<afnav::SensorMount> table1_layout4() {
  return {afnav::SensorMount(0.0, 0.0, 0.12), afnav::SensorMount(M_PI / 2, 0.0, 0.12),
          afnav::SensorMount(-M_PI / 2, 0.0, 0.12)};
}
}  // namespace

TEST(WorldClosedLoop, ForwardAndSideSonarsDriveDownACorridorWithoutCollision) {
  ErtisSimulator sim(v3d1_params());
  const std::vector<afnav::SensorMount> layout4 = table1_layout4();
  afnav::LayeredController controller(layout4, sim.grid());
  ErtisSource source(sim, SonarMode::fast_path);
  LayeredPolicy policy(controller);
  for (std::uint64_t seed : {1u}) {
    const RunResult r = run_closed_loop(corridor(layout4), seed, &source, policy);
    EXPECT_EQ(r.outcome, Outcome::kReached) << "seed " << seed;
    EXPECT_TRUE(r.collisions.empty()) << "seed " << seed << ": " << r.collisions.size() << " collisions";
    EXPECT_GT(r.min_clearance_m, 0.1) << "seed " << seed;
    bool some_layer = false;
    for (int l : r.layer_id) some_layer |= l != 0;
    EXPECT_TRUE(some_layer);  // the layers act (the corridor is seen)
  }
}

// The recorded obstacle points (the echo memory the guidance slides on), placed in the world with
// the pose of the tick before, against the corridor's walls: recording them does not change the run;
// without the ghost test (no sidelobe envelope) almost half lie more than 0.1 m off every wall (the
// array's far azimuth sidelobes: a ring of phantom echoes at the nearest strong echo's range; 0.48
// on this run).
namespace {
// Share of the recorded points more than 0.1 m from every wall line of corridor().
double off_wall_share(const RunResult& r) {
  std::size_t n = 0, off = 0;
  for (std::size_t k = 1; k < r.t_s.size(); ++k) {
    const double x = r.x_m[k - 1], y = r.y_m[k - 1], c = std::cos(r.heading_rad[k - 1]),
                 s = std::sin(r.heading_rad[k - 1]);
    for (auto i = r.obstacle_point_offsets[k]; i < r.obstacle_point_offsets[k + 1]; ++i) {
      const double qx = r.obstacle_points_x_m[static_cast<std::size_t>(i)];
      const double qy = r.obstacle_points_y_m[static_cast<std::size_t>(i)];
      const double wx = x + c * qx - s * qy, wy = y + s * qx + c * qy;
      const double to_wall_m = std::min({std::abs(wy - 1.0), std::abs(wy + 1.0), std::abs(wx), std::abs(wx - 12.0)});
      ++n;
      off += to_wall_m > 0.1 ? 1 : 0;
    }
  }
  return n ? static_cast<double>(off) / static_cast<double>(n) : 0.0;
}
}  // namespace

TEST(WorldClosedLoop, RecordedObstaclePointsAndTheirSidelobeGhosts) {
  ErtisSimulator sim(v3d1_params());
  const std::vector<afnav::SensorMount> layout4 = table1_layout4();
  ErtisSource source(sim, SonarMode::fast_path);
  LoopSetup setup = corridor(layout4);
  setup.loop.timeout_s = 15.0;
  afnav::ControllerParams unfiltered_params;
  afnav::LayeredController plain_controller(layout4, sim.grid(), unfiltered_params);
  LayeredPolicy plain_policy(plain_controller);
  const RunResult plain = run_closed_loop(setup, 2, &source, plain_policy);
  EXPECT_TRUE(plain.obstacle_point_offsets.empty());

  setup.loop.record_obstacle_points = true;
  afnav::LayeredController controller(layout4, sim.grid(), unfiltered_params);
  LayeredPolicy policy(controller);
  const RunResult r = run_closed_loop(setup, 2, &source, policy);
  EXPECT_EQ(r.x_m, plain.x_m);
  EXPECT_EQ(r.heading_rad, plain.heading_rad);
  ASSERT_EQ(r.obstacle_point_offsets.size(), r.t_s.size() + 1);
  EXPECT_EQ(r.obstacle_point_offsets.front(), 0);
  EXPECT_EQ(r.obstacle_point_offsets[1], 0);  // tick 0: nothing remembered yet
  ASSERT_EQ(static_cast<std::size_t>(r.obstacle_point_offsets.back()), r.obstacle_points_x_m.size());
  ASSERT_GT(r.obstacle_points_x_m.size(), 100u);
  const double unfiltered = off_wall_share(r);
  EXPECT_GT(unfiltered, 0.3);
}
