// No input makes the controller emit NaN, infinity or a command outside the limits (randomised
// energyscapes with NaN, +-inf, negative and huge cells, random and non-finite input velocities),
// and missing or stale sensors are carried on without, and reported.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "afnav/control/controller/layered_controller.hpp"
#include "test_controller_scene.hpp"

namespace afnav {
namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

void expect_within_limits(const ControllerOutput& o, const RobotLimits& l, const std::string& what) {
  ASSERT_TRUE(std::isfinite(o.v_m_s)) << what;
  ASSERT_TRUE(std::isfinite(o.omega_rad_s)) << what;
  ASSERT_GE(o.v_m_s, l.v_min_m_s) << what;
  ASSERT_LE(o.v_m_s, l.v_max_m_s) << what;
  ASSERT_LE(std::abs(o.omega_rad_s), l.omega_max_rad_s) << what;
  for (int n = 0; n < o.n_lateral; ++n) ASSERT_TRUE(std::isfinite(o.gamma[static_cast<std::size_t>(n)])) << what;
  for (const LayerReport* r : {&o.ca, &o.ca_rear, &o.oa, &o.rcf}) {
    ASSERT_TRUE(std::isfinite(r->sums.sum) && std::isfinite(r->sums.signed_inv_r2) && std::isfinite(r->sums.peak))
        << what;
  }
}

TEST(ControllerRobustness, RandomGarbageNeverLeavesTheLimits) {
  std::mt19937 rng(20240611);
  const PolarGrid grid;
  const double inputs[] = {0.0, 0.2, -5.0, 1e9, -1e300, std::nan(""), INFINITY, -INFINITY};
  for (int layout : {2, 8, 10}) {
    ControllerParams p;
    LayeredController c(test::table1_layout(layout), grid, p);
    std::vector<std::vector<float>> scapes(static_cast<std::size_t>(c.sensor_count()), std::vector<float>(grid.size()));
    std::vector<const float*> ptr(scapes.size());
    for (int trial = 0; trial < 12; ++trial) {
      // A mix: a dense background of some kind plus sprinkles of special values.
      const int kind = trial % 6;
      std::uniform_real_distribution<float> u(0.f, 1.f);
      for (auto& s : scapes) {
        for (float& v : s) {
          switch (kind) {
            case 0: v = u(rng) * 1e-3f; break;                 // noise floor
            case 1: v = (u(rng) - 0.5f) * 10.f; break;          // negative and positive
            case 2: v = u(rng) * 3e38f; break;                  // huge
            case 3: v = u(rng) < 0.5f ? kNaN : u(rng); break;   // half NaN
            case 4: v = u(rng) < 0.3f ? kInf : -kInf; break;    // infinities
            default: v = std::ldexp(u(rng), static_cast<int>(u(rng) * 200) - 100); break;  // any scale
          }
        }
        for (int q = 0; q < 2000; ++q) {  // sprinkles
          const float special[] = {kNaN, kInf, -kInf, -1e30f, 3.4e38f, 1e-40f, -0.f};
          s[static_cast<std::size_t>(rng() % s.size())] = special[rng() % 7];
        }
      }
      for (std::size_t j = 0; j < scapes.size(); ++j) ptr[j] = (rng() % 5 == 0) ? nullptr : scapes[j].data();
      for (int tick = 0; tick < 6; ++tick) {
        const double v = inputs[rng() % 8], w = inputs[rng() % 8];
        const ControllerOutput o = c.step(ptr.data(), v, w);
        expect_within_limits(o, p.limits, "layout " + std::to_string(layout) + " trial " + std::to_string(trial) +
                                              " tick " + std::to_string(tick) + " layer " + to_string(o.layer));
        if (!std::isfinite(v) || !std::isfinite(w)) {
          EXPECT_TRUE(o.input_sanitised);
        }
      }
    }
  }
}

TEST(ControllerRobustness, ClampedCellsAreCountedAndTreatedAsDocumented) {
  const LayeredController proto(test::table1_layout(1));
  LayeredController c = proto;
  const PolarGrid& g = c.grid();
  const std::vector<float> zero(g.size(), 0.f);
  // Negative cells count as 0: the same decision as an empty scape; the frame is valid.
  const std::vector<float> negative(g.size(), -3.f);
  const float* n[1] = {negative.data()};
  ControllerOutput o = c.step(n, 0.2, 0.1);
  EXPECT_EQ(o.status, StepStatus::ok);
  EXPECT_EQ(o.layer, ActiveLayer::input);
  EXPECT_DOUBLE_EQ(o.v_m_s, 0.2);
  EXPECT_DOUBLE_EQ(o.omega_rad_s, 0.1);
  EXPECT_GT(o.sanitised_cells, 1000u);
  EXPECT_EQ(o.negative_cells, c.cells_read(0).size()) << "every cell read was negative, each counted once";
  // A huge finite cell counts as the cap (less the clutter floor, as every cell): one in the CA
  // region is a collision.
  std::vector<float> one_huge = zero;
  const int i = g.nearest_range_index(0.55), k = g.nearest_azimuth_index(0.1);
  one_huge[g.index(i, k)] = 3.0e38f;
  const float* p[1] = {one_huge.data()};
  o = c.step(p, 0.2, 0.0);
  EXPECT_EQ(o.status, StepStatus::ok);
  EXPECT_EQ(o.layer, ActiveLayer::collision_avoidance);
  EXPECT_NEAR(o.ca.sums.peak, 1000.0 - c.params().clutter_floor, 1e-3) << "the energy cap, 1000, above the floor";
  EXPECT_GE(o.sanitised_cells, 1u);
  EXPECT_EQ(o.negative_cells, 0u);
}

TEST(ControllerRobustness, MissingAndStaleSensorsAreSkippedAndReported) {
  LayeredController c(test::table1_layout(4));  // front, left, right
  // An obstacle only the front sensor sees, ahead-left.
  const test::Scene s = test::render_scene(c.layout(), c.grid(), {{1.2, 0.1, 1.0}}, 1e-3);
  const ControllerOutput all = c.step(s.data(), 0.2, 0.0);
  EXPECT_EQ(all.status, StepStatus::ok);
  EXPECT_EQ(all.n_sensors_used, 3);
  EXPECT_EQ(all.sensors_used, 0b111u);
  EXPECT_EQ(all.layer, ActiveLayer::obstacle_avoidance);

  const float* no_left[3] = {s.pointers[0], nullptr, s.pointers[2]};
  const ControllerOutput o = c.step(no_left, 0.2, 0.0);
  EXPECT_EQ(o.status, StepStatus::degraded);
  EXPECT_EQ(o.n_sensors_missing, 1);
  EXPECT_EQ(o.sensors_used, 0b101u);
  EXPECT_EQ(o.layer, ActiveLayer::obstacle_avoidance);

  EXPECT_TRUE(c.set_stale(0, true));
  EXPECT_FALSE(c.set_stale(3, true));
  EXPECT_FALSE(c.set_stale(-1, true));
  EXPECT_TRUE(c.stale(0));
  const ControllerOutput blind_front = c.step(s.data(), 0.2, 0.0);
  EXPECT_EQ(blind_front.status, StepStatus::degraded);
  EXPECT_EQ(blind_front.sensors_used, 0b110u);
  EXPECT_EQ(blind_front.layer, ActiveLayer::input) << "the side sensors do not see it";

  // No sensor at all: stop (default) or pass the input through.
  const float* none[3] = {nullptr, nullptr, nullptr};
  ControllerOutput b = c.step(none, 0.2, 0.3);
  EXPECT_EQ(b.status, StepStatus::blind);
  EXPECT_EQ(b.layer, ActiveLayer::blind);
  EXPECT_DOUBLE_EQ(b.v_m_s, 0.0);
  EXPECT_DOUBLE_EQ(b.omega_rad_s, 0.0);
  b = c.step(nullptr, 0.2, 0.3);
  EXPECT_EQ(b.status, StepStatus::blind);
  ControllerParams p;
  p.stop_when_blind = false;
  LayeredController pass(test::table1_layout(1), PolarGrid{}, p);
  const float* one_none[1] = {nullptr};
  b = pass.step(one_none, 0.2, 0.3);
  EXPECT_DOUBLE_EQ(b.v_m_s, 0.2);
  EXPECT_DOUBLE_EQ(b.omega_rad_s, 0.3);
}

// Found by afnav bench fuzz: the arc guard's top speed step is v x 10 / 10, which for some v (here
// the limit itself) rounds one ulp above v: V must stay within the limits all the same.
TEST(ControllerRobustness, TheArcGuardNeverRoundsAboveTheSpeedLimit) {
  const double v_max = 0.10527757921791231;
  ASSERT_GT(v_max * 10 / 10, v_max) << "the rounding this test is about";
  ControllerParams p;
  p.limits.v_max_m_s = v_max;
  LayeredController c(test::table1_layout(4), PolarGrid{}, p);
  // A post beside the robot, out of the way: the memory holds it, the guard looks and keeps the speed.
  const test::Scene s = test::render_scene(c.layout(), c.grid(), {{0.0, 0.8, 1.0}}, 1e-3);
  ControllerOutput o;
  for (int tick = 0; tick < 3; ++tick) o = c.step(s.data(), 1.0, 0.0);
  ASSERT_GT(o.remembered_echoes, 0);
  EXPECT_FALSE(o.arc_guarded);
  EXPECT_EQ(o.v_m_s, v_max);
}

TEST(ControllerRobustness, InputsOutsideTheLimitsAreLimitedAndFlagged) {
  LayeredController c(test::table1_layout(1));
  const std::vector<float> zero(c.grid().size(), 0.f);
  const float* p[1] = {zero.data()};
  ControllerOutput o = c.step(p, 2.0, -7.0);
  EXPECT_DOUBLE_EQ(o.v_m_s, 0.3);
  EXPECT_DOUBLE_EQ(o.omega_rad_s, -1.0);
  EXPECT_TRUE(o.v_limited && o.omega_limited);
  o = c.step(p, std::nan(""), INFINITY);
  EXPECT_TRUE(o.input_sanitised);
  EXPECT_DOUBLE_EQ(o.v_m_s, 0.0);
  EXPECT_DOUBLE_EQ(o.omega_rad_s, 0.0);
}

}  // namespace
}  // namespace afnav

namespace afnav {
namespace {

// The clutter floor: CA, OA and RCF count only the amplitude above it, so a uniform background at the
// floor (the sonar's point-spread sidelobes and noise) is silent, and an echo keeps its excess.
TEST(ControllerClutterFloor, BackgroundAtTheFloorIsSilentAndEchoesKeepTheirExcess) {
  LayeredController c(test::table1_layout(1));
  const PolarGrid& g = c.grid();
  const float floor = static_cast<float>(c.params().clutter_floor);
  ASSERT_GT(floor, 0.f);
  std::vector<float> background(g.size(), floor);
  const float* p[1] = {background.data()};
  ControllerOutput o = c.step(p, 0.2, 0.1);
  EXPECT_FALSE(o.ca.active);
  EXPECT_FALSE(o.oa.active);
  EXPECT_FALSE(o.rcf.active);
  EXPECT_EQ(o.ca.sums.sum, 0.0);
  EXPECT_EQ(o.oa.sums.sum, 0.0);
  EXPECT_EQ(o.rcf.sums.sum, 0.0);
  // One cell 0.3 above the floor straight ahead at 1.2 m: OA acts and its peak is that excess.
  const float excess = 0.3f;
  background[g.index(g.nearest_range_index(1.2), g.nearest_azimuth_index(0.0))] = floor + excess;
  o = c.step(p, 0.2, 0.0);
  EXPECT_EQ(o.layer, ActiveLayer::obstacle_avoidance);
  EXPECT_NEAR(o.oa.sums.peak, excess, 1e-6);
  EXPECT_NEAR(o.oa.sums.sum, excess, 1e-6);
}

}  // namespace
}  // namespace afnav
