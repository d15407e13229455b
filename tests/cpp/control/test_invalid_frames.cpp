// Invalid frames: a frame with a NaN or infinite value in a cell the tick reads is not used. The
// sensor counts as missing for the tick (the same command as with nullptr for it, checked against a
// twin controller), the output names it and why, a controller left with no valid sensor stops, and
// what the echo memory holds is kept (a broken sensor must not read as free space).
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "afnav/control/controller/layered_controller.hpp"
#include "control/controller/frame_check.hpp"
#include "test_controller_scene.hpp"

namespace afnav {
namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

void expect_same_command(const ControllerOutput& a, const ControllerOutput& b) {
  EXPECT_EQ(a.v_m_s, b.v_m_s);
  EXPECT_EQ(a.omega_rad_s, b.omega_rad_s);
  EXPECT_EQ(a.layer, b.layer);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.sensors_used, b.sensors_used);
  EXPECT_EQ(a.n_sensors_missing, b.n_sensors_missing);
  EXPECT_EQ(a.remembered_echoes, b.remembered_echoes);
}

TEST(FrameCheck, CountsNonFiniteAndNegativeCellsOfTheRunsOnly) {
  std::vector<float> e(40, 1.f);
  e[3] = kNaN;    // in a run
  e[9] = -kInf;   // in a run: non-finite, not negative
  e[10] = -2.f;   // in a run
  e[11] = -0.f;   // not negative
  e[20] = kInf;   // outside every run
  e[21] = -5.f;   // outside every run
  e[30] = -std::numeric_limits<float>::denorm_min();  // in a run: negative
  const std::vector<std::uint32_t> cells = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 30, 31};
  const CellRuns runs = CellRuns::from_sorted(cells);
  ASSERT_EQ(runs.start.size(), 2u);
  EXPECT_EQ(runs.start[0], 0u);
  EXPECT_EQ(runs.length[0], 13u);
  EXPECT_EQ(runs.start[1], 30u);
  EXPECT_EQ(runs.length[1], 2u);
  EXPECT_EQ(runs.cells, 15u);
  const FrameCheck c = check_frame(runs, e.data());
  EXPECT_EQ(c.non_finite, 2u);
  EXPECT_EQ(c.negative, 2u);
  EXPECT_FALSE(c.valid());
  e[3] = 0.f, e[9] = 0.f;
  EXPECT_TRUE(check_frame(runs, e.data()).valid());
}

// The first measurement: every sensor all-NaN drove on at the input's 0.3 m/s.
TEST(InvalidFrames, EverySensorAllNaNIsBlindAndStops) {
  LayeredController c(test::table1_layout(2));
  const std::vector<float> nan(c.grid().size(), kNaN);
  const float* p[3] = {nan.data(), nan.data(), nan.data()};
  const ControllerOutput o = c.step(p, 0.3, 0.2);
  EXPECT_EQ(o.status, StepStatus::blind);
  EXPECT_EQ(o.layer, ActiveLayer::blind);
  EXPECT_EQ(o.v_m_s, 0.0);
  EXPECT_EQ(o.omega_rad_s, 0.0);
  EXPECT_EQ(o.n_sensors_used, 0);
  EXPECT_EQ(o.n_sensors_missing, 3);
  EXPECT_EQ(o.n_sensors_invalid, 3);
  EXPECT_EQ(o.sensors_invalid, 0b111u);
  std::uint32_t read = 0;
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(o.sensor_state[static_cast<std::size_t>(j)], SensorState::invalid);
    read += static_cast<std::uint32_t>(c.cells_read(j).size());
  }
  EXPECT_EQ(o.non_finite_cells, read);
  EXPECT_EQ(o.sanitised_cells, 0u) << "an invalid frame is not read";
  // stop_when_blind = false passes the input through, still reported blind.
  ControllerParams params;
  params.stop_when_blind = false;
  LayeredController pass(test::table1_layout(2), PolarGrid{}, params);
  const ControllerOutput q = pass.step(p, 0.3, 0.2);
  EXPECT_EQ(q.status, StepStatus::blind);
  EXPECT_DOUBLE_EQ(q.v_m_s, 0.3);
  EXPECT_DOUBLE_EQ(q.omega_rad_s, 0.2);
}

TEST(InvalidFrames, OneNonFiniteCellReadMakesThatSensorMissingAndOnlyThatOne) {
  const LayeredController proto(test::table1_layout(4));  // front, left, right
  // An obstacle ahead-left that only the front sensor sees: OA.
  const test::Scene s = test::render_scene(proto.layout(), proto.grid(), {{1.2, 0.1, 1.0}}, 1e-3);
  for (float bad : {kNaN, kInf, -kInf}) {
    for (int j = 0; j < 3; ++j) {
      LayeredController c = proto, twin = proto;
      std::vector<float> broken = s.scapes[static_cast<std::size_t>(j)];
      const std::vector<std::uint32_t> read = c.cells_read(j);
      broken[read[read.size() / 2]] = bad;  // one cell of the thousands read
      std::vector<const float*> p = s.pointers, missing = s.pointers;
      p[static_cast<std::size_t>(j)] = broken.data();
      missing[static_cast<std::size_t>(j)] = nullptr;
      const ControllerOutput o = c.step(p.data(), 0.2, 0.0);
      const ControllerOutput m = twin.step(missing.data(), 0.2, 0.0);
      expect_same_command(o, m);
      EXPECT_EQ(o.status, StepStatus::degraded);
      EXPECT_EQ(o.sensors_invalid, 1u << j);
      EXPECT_EQ(o.n_sensors_invalid, 1);
      EXPECT_EQ(o.non_finite_cells, 1u);
      EXPECT_EQ(m.n_sensors_invalid, 0);
      for (int q = 0; q < 3; ++q)
        EXPECT_EQ(o.sensor_state[static_cast<std::size_t>(q)], q == j ? SensorState::invalid : SensorState::used);
      EXPECT_EQ(m.sensor_state[static_cast<std::size_t>(j)], SensorState::missing);
      // The front sensor's loss loses the obstacle; a side sensor's does not.
      EXPECT_EQ(o.layer, j == 0 ? ActiveLayer::input : ActiveLayer::obstacle_avoidance);
    }
  }
}

TEST(InvalidFrames, NonFiniteCellsTheTickDoesNotReadLeaveTheFrameValid) {
  LayeredController c(test::table1_layout(1)), twin(test::table1_layout(1));
  const test::Scene s = test::render_scene(c.layout(), c.grid(), {{1.2, 0.1, 1.0}}, 1e-3);
  std::vector<float> e = s.scapes[0];
  const std::vector<std::uint32_t> read = c.cells_read(0);
  std::vector<bool> is_read(e.size(), false);
  for (std::uint32_t q : read) is_read[q] = true;
  int poisoned = 0;
  for (std::size_t q = 0; q < e.size(); ++q)
    if (!is_read[q]) e[q] = (q % 2) ? kNaN : kInf, ++poisoned;
  ASSERT_GT(poisoned, 1000);
  const float* p[1] = {e.data()};
  const ControllerOutput o = c.step(p, 0.2, 0.0);
  const ControllerOutput clean = twin.step(s.data(), 0.2, 0.0);
  expect_same_command(o, clean);
  EXPECT_EQ(o.status, StepStatus::ok);
  EXPECT_EQ(o.sensor_state[0], SensorState::used);
  EXPECT_EQ(o.layer, ActiveLayer::obstacle_avoidance);
}

// The second measurement: an obstacle seen on one tick, then a NaN frame from that sensor
// drove on at 0.3 m/s. One sensor: blind, stopped. Three sensors, the others seeing nothing: what
// the echo memory holds of the obstacle is not forgotten.
TEST(InvalidFrames, AnInvalidFrameForgetsNothingTheMemoryHolds) {
  const std::vector<float> nan(PolarGrid{}.size(), kNaN);
  {
    LayeredController c(test::table1_layout(1));
    const test::Scene s = test::render_scene(c.layout(), c.grid(), {{0.65, 0.05, 1.0}}, 1e-3);
    ASSERT_EQ(c.step(s.data(), 0.3, 0.0).layer, ActiveLayer::collision_avoidance);
    const float* p[1] = {nan.data()};
    const ControllerOutput o = c.step(p, 0.3, 0.0);
    EXPECT_EQ(o.layer, ActiveLayer::blind);
    EXPECT_EQ(o.v_m_s, 0.0);
  }
  const LayeredController proto(test::table1_layout(4));  // front, left, right
  ASSERT_GT(proto.params().memory.horizon_s, 0.0);
  const test::Scene empty = test::render_scene(proto.layout(), proto.grid(), {}, 1e-3);
  // In the CA disc, ahead (only the front sensor sees it): CA holds the robot on the NaN tick.
  {
    LayeredController c = proto;
    const test::Scene s = test::render_scene(proto.layout(), proto.grid(), {{0.65, 0.05, 1.0}}, 1e-3);
    const ControllerOutput first = c.step(s.data(), 0.3, 0.0);
    ASSERT_EQ(first.layer, ActiveLayer::collision_avoidance);
    ASSERT_EQ(first.v_m_s, 0.0);
    std::vector<const float*> p = empty.pointers;
    p[0] = nan.data();
    const ControllerOutput o = c.step(p.data(), 0.3, 0.0);
    EXPECT_EQ(o.status, StepStatus::degraded);
    EXPECT_EQ(o.sensor_state[0], SensorState::invalid);
    EXPECT_EQ(o.layer, ActiveLayer::collision_avoidance);
    EXPECT_GT(o.ca.sums.remembered, 0u);
    EXPECT_LE(o.v_m_s, 0.0);
  }
  // 0.85 m ahead (OA's region, beyond the blind range's edge band for the front sensor, within the
  // memory's 0.9 m): after the NaN frame OA still acts on the remembered echo; after an empty valid
  // frame the front sensor speaks for that place, the echo goes and the robot drives on at the input.
  LayeredController c = proto, free_space = proto;
  const test::Scene s = test::render_scene(proto.layout(), proto.grid(), {{0.85, 0.0, 1.0}}, 1e-3);
  ASSERT_EQ(c.step(s.data(), 0.3, 0.0).layer, ActiveLayer::obstacle_avoidance);
  ASSERT_EQ(free_space.step(s.data(), 0.3, 0.0).layer, ActiveLayer::obstacle_avoidance);
  std::vector<const float*> p = empty.pointers;
  p[0] = nan.data();
  const ControllerOutput o = c.step(p.data(), 0.3, 0.0);
  EXPECT_EQ(o.sensor_state[0], SensorState::invalid);
  EXPECT_EQ(o.layer, ActiveLayer::obstacle_avoidance);
  EXPECT_GT(o.oa.sums.remembered, 0u);
  EXPECT_LT(o.v_m_s, 0.3);
  const ControllerOutput f = free_space.step(empty.data(), 0.3, 0.0);
  EXPECT_EQ(f.layer, ActiveLayer::input);
  EXPECT_EQ(f.oa.sums.remembered, 0u);
  EXPECT_DOUBLE_EQ(f.v_m_s, 0.3);
}

}  // namespace
}  // namespace afnav
