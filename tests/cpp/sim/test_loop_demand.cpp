// The closed loop renders only the cells the layered controller reads, and the run is the same:
// the same seed with LoopParams::render_only_read_cells on and off gives identical trajectories,
// commands and layers (fast path and full chain), and recorded ticks are rendered in full.
#include <gtest/gtest.h>

#include "afnav/sim/loop/closed_loop.hpp"
#include "afnav/sim/loop/ertis_source.hpp"
#include "afnav/sim/loop/layered_policy.hpp"
#include "afnav/sim/loop/sensor_demands.hpp"
#include "test_loop_common.hpp"

using namespace afnav::sim;

namespace {
afnav::SensorMount mount_deg(double alpha_deg, double beta_deg, double l_m) {
  return afnav::SensorMount(alpha_deg * M_PI / 180.0, beta_deg * M_PI / 180.0, l_m);
}

// A corridor with a door-like gap and a pillar, Table I layout 2.
LoopSetup corridor_setup(double timeout_s) {
  LoopSetup s;
  auto wall = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { test::add_wall(s, a, b); };
  wall({0.0, 1.0}, {3.0, 1.0});
  wall({3.8, 1.0}, {10.0, 1.0});
  wall({10.0, -1.0}, {0.0, -1.0});
  wall({0.0, -1.0}, {0.0, 1.0});
  wall({10.0, 1.0}, {10.0, -1.0});
  s.start_zone = StartZone{0.6, 1.2, -0.4, 0.4, -0.35, 0.35, 0.05};
  s.waypoints_m = {{8.0, 0.5}};
  s.sensors = {mount_deg(0, -20, 0.14), mount_deg(90, -10, 0.10), mount_deg(-90, -5, 0.08)};
  s.loop.timeout_s = timeout_s;
  return s;
}

ErtisSimulator& simulator() {
  static std::unique_ptr<ErtisSimulator> sim = [] {
    ErtisParams p;
    p.array.mic_positions_m = load_microphone_csv(AFNAV_SHARED_DATA_DIR "/ertis_v3d1_microphones_m.csv");
    return std::make_unique<ErtisSimulator>(p);
  }();
  return *sim;
}

void expect_same_run(const RunResult& a, const RunResult& b, const char* what) {
  ASSERT_EQ(a.t_s.size(), b.t_s.size()) << what;
  EXPECT_EQ(a.x_m, b.x_m) << what;
  EXPECT_EQ(a.y_m, b.y_m) << what;
  EXPECT_EQ(a.heading_rad, b.heading_rad) << what;
  EXPECT_EQ(a.v_cmd_m_s, b.v_cmd_m_s) << what;
  EXPECT_EQ(a.omega_cmd_rad_s, b.omega_cmd_rad_s) << what;
  EXPECT_EQ(a.layer_id, b.layer_id) << what;
  EXPECT_EQ(a.clearance_m, b.clearance_m) << what;
  EXPECT_EQ(a.outcome, b.outcome) << what;
}
}  // namespace

TEST(LoopDemand, RenderingOnlyTheReadCellsLeavesTheRunUnchanged) {
  ErtisSimulator& sim = simulator();
  for (SonarMode mode : {SonarMode::fast_path, SonarMode::full_chain}) {
    const LoopSetup on = corridor_setup(mode == SonarMode::fast_path ? 12.0 : 4.0);
    LoopSetup off = on;
    off.loop.render_only_read_cells = false;
    afnav::LayeredController controller(on.sensors, sim.grid());
    ErtisSource source(sim, mode);
    LayeredPolicy policy(controller);
    const RunResult a = run_closed_loop(on, 3, &source, policy);
    const RunResult b = run_closed_loop(off, 3, &source, policy);
    const char* what = mode == SonarMode::fast_path ? "fast path" : "full chain";
    expect_same_run(a, b, what);
    bool some_layer = false;
    for (int l : a.layer_id) some_layer |= l != 0;
    EXPECT_TRUE(some_layer) << what << ": the layers act";
  }
}

TEST(LoopDemand, RecordedTicksAreRenderedInFull) {
  ErtisSimulator& sim = simulator();
  LoopSetup on = corridor_setup(1.0);
  on.loop.record_every_ticks = 4;
  on.loop.record_range_pool = 1;
  LoopSetup off = on;
  off.loop.render_only_read_cells = false;
  afnav::LayeredController controller(on.sensors, sim.grid());
  ErtisSource source(sim, SonarMode::fast_path);
  LayeredPolicy policy(controller);
  const RunResult a = run_closed_loop(on, 5, &source, policy);
  const RunResult b = run_closed_loop(off, 5, &source, policy);
  ASSERT_FALSE(a.frames.empty());
  EXPECT_EQ(a.frame_ticks, b.frame_ticks);
  EXPECT_EQ(a.frames, b.frames);
  expect_same_run(a, b, "recording");
}

TEST(LoopDemand, SensorDemandsComeFromThePolicy) {
  ErtisSimulator& sim = simulator();
  const LoopSetup s = corridor_setup(1.0);
  afnav::LayeredController controller(s.sensors, sim.grid());
  LayeredPolicy layered(controller);
  InputPolicy input;
  const SensorDemands d(layered, 3, sim.grid(), true), none(input, 3, sim.grid(), true),
      off(layered, 3, sim.grid(), false);
  for (int j = 0; j < 3; ++j) {
    ASSERT_NE(d.demand(j), nullptr);
    EXPECT_EQ(d.demand(j)->cells(), controller.cells_read(j));
    EXPECT_EQ(none.demand(j), nullptr);
    EXPECT_EQ(off.demand(j), nullptr);
  }
  EXPECT_EQ(d.demand(3), nullptr);
}
