// The closed loop with the real eRTIS simulator (fast path) and the layered controller: a robot with
// a Table I layout drives down a corridor without touching it.
#include <gtest/gtest.h>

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
}  // namespace

TEST(WorldClosedLoop, ForwardAndSideSonarsDriveDownACorridorWithoutCollision) {
  ErtisParams p;
  p.array.mic_positions_m = load_microphone_csv(AFNAV_SHARED_DATA_DIR "/ertis_v3d1_microphones_m.csv");
  ErtisSimulator sim(p);
  const std::vector<afnav::SensorMount> layout4 = {afnav::SensorMount(0.0, 0.0, 0.12),
                                                   afnav::SensorMount(M_PI / 2, 0.0, 0.12),
                                                   afnav::SensorMount(-M_PI / 2, 0.0, 0.12)};
  afnav::LayeredController controller(layout4, sim.grid());
  ErtisSource source(sim, SonarMode::fast_path);
  LayeredPolicy policy(controller);
  for (std::uint64_t seed : {1u}) {
    const RunResult r = run_closed_loop(corridor(layout4), seed, &source, policy);
    EXPECT_EQ(r.outcome, Outcome::kReached) << "seed " << seed;
    EXPECT_TRUE(r.collisions.empty()) << "seed " << seed << ": " << r.collisions.size() << " collisions";
    EXPECT_GT(r.min_clearance_m, 0.1) << "seed " << seed;
    bool some_layer = false;
    for (int l : r.layer) some_layer |= l != 0;
    EXPECT_TRUE(some_layer);  // the layers act (the corridor is seen)
  }
}
