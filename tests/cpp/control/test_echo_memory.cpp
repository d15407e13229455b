// Echo memory (echo_memory.hpp): remembered echoes move exactly as a stationary point moves in the
// frame of a robot driving (v, omega) (checked against the world-frame pose integrated in small
// steps), are forgotten where a used sensor can observe them, and keep the robot off an obstacle it
// saw and can no longer see. The closed-loop case also runs without the memory, which must collide.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "afnav/control/controller/arc_guard.hpp"
#include "afnav/control/controller/echo_memory.hpp"
#include "afnav/control/controller/layer_regions.hpp"
#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/control/error.hpp"
#include "test_controller_scene.hpp"
#include "test_run_masks.hpp"
#include "validation_error.hpp"

namespace afnav {
namespace {
using test::Reflector;
using test::render_scene;
using test::table1_layout;
using test::deg;

struct Pose {
  double x = 0.0, y = 0.0, heading = 0.0;
};

// The robot's pose after driving (v, omega) for dt from `p`, by 10000 Euler steps in the world frame.
Pose integrate(Pose p, double v, double omega, double dt) {
  const int n = 10000;
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    const double mid = p.heading + 0.5 * omega * h;
    p.x += v * h * std::cos(mid);
    p.y += v * h * std::sin(mid);
    p.heading += omega * h;
  }
  return p;
}

Eigen::Vector2d world_to_robot(const Pose& p, const Eigen::Vector2d& w) {
  const double c = std::cos(p.heading), s = std::sin(p.heading);
  const Eigen::Vector2d d = w - Eigen::Vector2d(p.x, p.y);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

using testing::whole_rows;

EchoMemoryParams on(double horizon_s = 5.0) {
  EchoMemoryParams m;
  m.horizon_s = horizon_s;
  return m;
}

// A post 0.85 m ahead of Table I layout 1's forward sonar, recorded in one tick; then the robot is
// 0.3 m on (the post inside the 0.5 m blind range) for 1 + hold_ticks ticks at input (0.3, 0).
// Returns the last tick's output and what the memory holds then.
std::pair<ControllerOutput, std::size_t> post_into_the_blind_range(const ControllerParams& params, int hold_ticks) {
  LayeredController c(table1_layout(1), PolarGrid{}, params);
  double post_x_m = 0.85;
  auto tick = [&] {
    const auto scene = render_scene(c.layout(), c.grid(), {{post_x_m, 0.0, 0.3}}, 1e-3);
    return c.step(scene.data(), 0.3, 0.0);
  };
  tick();
  EXPECT_GT(c.memory().size(), 0u) << "the post was recorded";
  c.set_odometry(3.0, 0.0);
  post_x_m -= 0.3;
  ControllerOutput out = tick();
  for (int k = 0; k < hold_ticks; ++k) {
    c.set_odometry(0.0, 0.0);
    out = tick();
  }
  return {out, c.memory().size()};
}
}  // namespace

TEST(EchoMemory, PredictMovesAStationaryPointAsTheRobotMoves) {
  const Pose start{0.3, -0.2, 0.4};
  const Eigen::Vector2d world(1.1, 0.7);
  for (const auto& [v, omega] : std::vector<std::pair<double, double>>{{0.3, 0.0}, {0.3, 0.5}, {0.0, -1.0}, {-0.1, 0.5}}) {
    EchoMemory mem(on());
    mem.add(world_to_robot(start, world), 1.f);
    Pose truth = start;
    for (int tick = 0; tick < 12; ++tick) {
      mem.predict(v, omega, 0.1);
      truth = integrate(truth, v, omega, 0.1);
    }
    ASSERT_EQ(mem.size(), 1u);
    const Eigen::Vector2d expect = world_to_robot(truth, world);
    EXPECT_NEAR(mem.echoes()[0].position_m.x(), expect.x(), 1e-7) << v << " " << omega;
    EXPECT_NEAR(mem.echoes()[0].position_m.y(), expect.y(), 1e-7) << v << " " << omega;
    EXPECT_NEAR(mem.echoes()[0].age_s, 1.2f, 1e-5);
  }
}

TEST(EchoMemory, ForgetsPastTheHorizonBeyondMaxDistanceAndTheOldestWhenFull) {
  EchoMemoryParams p = on(0.25);
  p.near_horizon_s = 0.0;  // these echoes are within near_radius_m: one horizon for all
  p.capacity = 2;
  EchoMemory mem(p);
  mem.add({0.3, 0.0}, 1.f);
  mem.predict(0.0, 0.0, 0.1);
  mem.add({0.4, 0.0}, 2.f);
  mem.add({0.5, 0.0}, 3.f);  // full: replaces the oldest (the first)
  ASSERT_EQ(mem.size(), 2u);
  EXPECT_FLOAT_EQ(mem.echoes()[0].amplitude, 3.f);
  EXPECT_FLOAT_EQ(mem.echoes()[1].amplitude, 2.f);
  mem.predict(0.0, 0.0, 0.1);
  mem.predict(0.0, 0.0, 0.1);
  EXPECT_EQ(mem.size(), 2u);  // ages 0.2 and 0.2 <= 0.25
  mem.predict(0.0, 0.0, 0.1);
  EXPECT_EQ(mem.size(), 0u);
  EchoMemory far(on());
  far.add({1.5, 0.0}, 1.f);
  far.predict(-0.2, 0.0, 1.0);  // backs away 0.2 m: the echo is now 1.7 m > 1.6 m away
  EXPECT_EQ(far.size(), 0u);
}

// An echo inside every sensor's blind range (within near_radius_m of the centre) is kept up to
// near_horizon_s, one farther out only up to horizon_s; one that the robot backs away from, out of
// the near radius, goes at horizon_s again. Ages count 0.1 s ticks (float sums: checked mid-tick).
TEST(EchoMemory, KeepsAnEchoWithinTheNearRadiusUpToTheNearHorizon) {
  EchoMemoryParams p = on(3.0);
  p.near_radius_m = 0.7;
  p.near_horizon_s = 10.0;
  EchoMemory mem(p);
  mem.add({0.6, 0.1}, 1.f);   // 0.61 m from the centre: near
  mem.add({0.0, -0.69}, 2.f);  // 0.69 m: near
  mem.add({0.8, 0.0}, 3.f);   // 0.8 m: not near
  for (int tick = 0; tick < 35; ++tick) mem.predict(0.0, 0.0, 0.1);  // 3.5 s
  ASSERT_EQ(mem.size(), 2u);
  for (const RememberedEcho& e : mem.echoes()) EXPECT_LT(e.amplitude, 2.5f);
  for (int tick = 0; tick < 60; ++tick) mem.predict(0.0, 0.0, 0.1);  // 9.5 s
  EXPECT_EQ(mem.size(), 2u);
  for (int tick = 0; tick < 10; ++tick) mem.predict(0.0, 0.0, 0.1);  // 10.5 s
  EXPECT_EQ(mem.size(), 0u);

  EchoMemory backing(p);
  backing.add({0.6, 0.0}, 1.f);
  backing.predict(-0.2, 0.0, 1.0);  // backs off 0.2 m: 0.8 m away, age 1 s
  ASSERT_EQ(backing.size(), 1u);
  EXPECT_NEAR(backing.echoes()[0].position_m.x(), 0.8, 1e-12);
  backing.predict(0.0, 0.0, 2.5);  // age 3.5 s > horizon_s
  EXPECT_EQ(backing.size(), 0u);

  p.near_horizon_s = 1.0;  // shorter than horizon_s: horizon_s holds for every echo
  EchoMemory shorter(p);
  shorter.add({0.3, 0.0}, 1.f);
  shorter.predict(0.0, 0.0, 2.5);
  EXPECT_EQ(shorter.size(), 1u);
  shorter.predict(0.0, 0.0, 1.0);
  EXPECT_EQ(shorter.size(), 0u);
}

TEST(EchoMemory, ForgetsOnlyWhatAUsedSensorCanObserve) {
  const std::vector<SensorMount> layout = table1_layout(1);  // one sensor, 0.18 m ahead, looking forward
  const PolarGrid grid;
  const bool used[1] = {true}, unused[1] = {false};
  EchoMemory mem(on());
  mem.add({1.18, 0.0}, 1.f);    // 1 m ahead of the sensor: observable
  mem.add({0.5, 0.1}, 1.f);     // 0.33 m from the sensor: inside its 0.5 m blind range
  mem.add({0.1, 0.6}, 1.f);     // 97 deg off boresight: outside the field of view
  mem.add({-1.0, 0.0}, 1.f);    // behind
  mem.predict(0.0, 0.0, 0.1);   // older than this tick (echoes of age 0 are this tick's, never forgotten)
  mem.forget_observable(layout, unused, grid);
  EXPECT_EQ(mem.size(), 4u) << "a sensor that is not used observes nothing";
  mem.forget_observable(layout, used, grid);
  ASSERT_EQ(mem.size(), 3u);
  for (const RememberedEcho& e : mem.echoes()) EXPECT_NE(e.position_m.x(), 1.18);
}

// The blind range's edge band (EchoMemoryParams::edge_band_m, 0.12 m; edge_tolerance_m, 0.05 m): one
// forward sonar 0.18 m ahead, first range 0.5 m + visible_margin_m 0.02, so the band is sensor ranges
// [0.52, 0.64) m. There an observable echo goes only when its column (+-1 bin) shows a live echo no
// farther than its range + 0.05 m; beyond the band it goes whatever the image shows.
// edge_approach_measured: a person walks straight at a still robot's forward sonar (layout 1) at
// 0.5 m/s, heard at 0.80, 0.75, 0.70, 0.65 and 0.60 m, then gone into the blind range (its column
// empty). Its echoes measure 0.05 m closer per 0.1 s tick: 0.5 m/s after two ticks, and the last one
// walks on into the blind range at that speed, 0.05 m per tick, until it is edge_approach_stop_m
// from the robot's centre. A wall the robot drives up to at 0.3 m/s measures 0 (its echoes, moved
// with the robot, are where the new ones are) and, kept in the band, stays where it was heard.
TEST(EchoMemory, AMeasuredClosingSpeedCarriesAnApproachingEchoIntoTheBlindRange) {
  const std::vector<SensorMount> layout = table1_layout(1);
  const SensorMount& sonar = layout[0];
  const PolarGrid grid;
  const int ahead = grid.nearest_azimuth_index(0.0);
  std::vector<int> first_row(static_cast<std::size_t>(grid.n_azimuths), -1);
  EchoMemoryParams p = on();
  p.edge_approach_measured = true;
  auto tick = [&](EchoMemory& m, double v_m_s, double range_m) {  // range_m < 0: nothing heard
    m.predict(v_m_s, 0.0, p.tick_period_s);
    first_row[static_cast<std::size_t>(ahead)] = range_m > 0.0 ? grid.nearest_range_index(range_m) : -1;
    if (range_m > 0.0) {
      const double r = grid.range_m(first_row[static_cast<std::size_t>(ahead)]);
      m.add(sonar.to_robot(r, 0.0), 1.f, static_cast<float>(r), sonar.position_m());
    }
    m.forget_observable_by(sonar, grid, first_row.data());
  };
  EchoMemory walker(p);
  for (const double r : {0.80, 0.75, 0.70}) tick(walker, 0.0, r);
  ASSERT_EQ(walker.size(), 1u) << "each tick's echo replaces the last: the image speaks for it";
  EXPECT_EQ(walker.echoes()[0].closing_ticks, 2);
  EXPECT_NEAR(walker.echoes()[0].closing_m_s, 0.5, 0.05);  // range bins of 3.8 mm over 0.1 s
  for (const double r : {0.65, 0.60}) tick(walker, 0.0, r);
  const double heard_m = (walker.echoes()[0].position_m - sonar.position_m()).norm();
  tick(walker, 0.0, -1.0);  // gone: in the band, its column empty, it walks on
  ASSERT_EQ(walker.size(), 1u);
  EXPECT_TRUE(walker.echoes()[0].band_kept);
  EXPECT_NEAR((walker.echoes()[0].position_m - sonar.position_m()).norm(), heard_m - 0.05, 0.006);
  for (int k = 0; k < 15; ++k) tick(walker, 0.0, -1.0);  // on inside the blind range, then held
  ASSERT_EQ(walker.size(), 1u);
  const double centre_m = walker.echoes()[0].position_m.norm();
  EXPECT_GE(centre_m, p.edge_approach_stop_m);
  EXPECT_LT(centre_m, p.edge_approach_stop_m + 0.06) << "it walked on to the robot's body";
  EXPECT_NEAR(walker.echoes()[0].position_m.y(), 0.0, 1e-9) << "along its line of sight";
  EXPECT_TRUE(walker.echoes()[0].walked);
  EXPECT_FALSE(walker.guard_only(walker.echoes()[0])) << "by default every layer reads it";
  EchoMemoryParams guard = p;
  guard.edge_approach_guard_only = true;
  EXPECT_TRUE(EchoMemory(guard).guard_only(walker.echoes()[0])) << "edge_approach_guard_only: the arc guard alone";

  EchoMemory wall(p);
  double r = 0.80;
  for (int k = 0; k < 7; ++k, r -= 0.03) tick(wall, 0.3, r);  // 0.80 .. 0.62 m: in the band
  ASSERT_EQ(wall.size(), 1u);
  EXPECT_EQ(wall.echoes()[0].closing_ticks, 0) << "a fixed reflector measures no closing";
  const Eigen::Vector2d kept = wall.echoes()[0].position_m;
  tick(wall, 0.0, -1.0);  // its column empty (an echo gone at the edge): kept, not moved
  ASSERT_EQ(wall.size(), 1u);
  EXPECT_NEAR((wall.echoes()[0].position_m - kept).norm(), 0.0, 1e-9);
  EXPECT_FALSE(wall.echoes()[0].walked);

  EchoMemoryParams off = on();  // the default: no measured approach, nothing moves
  EchoMemory still(off);
  for (const double rr : {0.80, 0.75, 0.70, 0.65, 0.60}) {
    still.predict(0.0, 0.0, off.tick_period_s);
    first_row[static_cast<std::size_t>(ahead)] = grid.nearest_range_index(rr);
    const double rq = grid.range_m(first_row[static_cast<std::size_t>(ahead)]);
    still.add(sonar.to_robot(rq, 0.0), 1.f, static_cast<float>(rq), sonar.position_m());
    still.forget_observable_by(sonar, grid, first_row.data());
  }
  const Eigen::Vector2d last = still.echoes()[0].position_m;
  EXPECT_EQ(still.echoes()[0].closing_ticks, 0) << "not measured when off";
  still.predict(0.0, 0.0, off.tick_period_s);
  first_row[static_cast<std::size_t>(ahead)] = -1;
  still.forget_observable_by(sonar, grid, first_row.data());
  EXPECT_NEAR((still.echoes()[0].position_m - last).norm(), 0.0, 1e-12);

  EchoMemoryParams bad = on();
  bad.edge_approach_stop_m = -0.1;
  try {
    bad.validate();
    FAIL() << "a negative stop distance passed";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("edge_approach_stop_m"), std::string::npos) << e.what();
  }
}

TEST(EchoMemory, TheBlindRangesEdgeBandForgetsAnEchoOnlyWhereItsColumnShowsOne) {
  const std::vector<SensorMount> layout = table1_layout(1);
  const SensorMount& sonar = layout[0];
  const PolarGrid grid;
  auto at = [&](double range_m, double azimuth_deg) { return sonar.to_robot(range_m, deg(azimuth_deg)); };
  auto row_of = [&](double range_m) { return grid.nearest_range_index(range_m); };
  auto column_of = [&](double azimuth_deg) { return grid.nearest_azimuth_index(deg(azimuth_deg)); };
  auto count_near = [](const EchoMemory& m, const Eigen::Vector2d& p) {
    return std::count_if(m.echoes().begin(), m.echoes().end(),
                         [&](const RememberedEcho& e) { return (e.position_m - p).norm() < 1e-9; });
  };
  const Eigen::Vector2d ahead = at(0.58, 0.0), aside = at(0.58, 30.0), far = at(0.80, 0.0);
  auto fresh = [&](const EchoMemoryParams& params) {
    EchoMemory m(params);
    for (const Eigen::Vector2d* p : {&ahead, &aside, &far}) m.add(*p, 1.f);
    m.predict(0.0, 0.0, 0.1);  // older than this tick
    return m;
  };
  std::vector<int> first_row(static_cast<std::size_t>(grid.n_azimuths), -1);

  EchoMemory mem = fresh(on());
  mem.forget_observable_by(sonar, grid, first_row.data());  // an empty image
  EXPECT_EQ(count_near(mem, far), 0) << "beyond the band: observable, forgotten";
  EXPECT_EQ(count_near(mem, ahead), 1) << "in the band, nothing in its column: kept";
  EXPECT_EQ(count_near(mem, aside), 1);
  for (const RememberedEcho& e : mem.echoes()) EXPECT_TRUE(e.band_kept) << "the band kept it: flagged";

  first_row[static_cast<std::size_t>(column_of(0.0))] = row_of(0.60);  // within 0.58 + 0.05
  first_row[static_cast<std::size_t>(column_of(30.0))] = row_of(0.90);  // farther than 0.63
  mem.forget_observable_by(sonar, grid, first_row.data());
  EXPECT_EQ(count_near(mem, ahead), 0) << "its column shows an echo at 0.60 m: the image speaks";
  EXPECT_EQ(count_near(mem, aside), 1) << "its column's echo is 0.32 m beyond it: no evidence";
  first_row[static_cast<std::size_t>(column_of(31.0))] = row_of(0.55);  // the next bin
  mem.forget_observable_by(sonar, grid, first_row.data());
  EXPECT_EQ(count_near(mem, aside), 0) << "an echo one bin over counts";

  EchoMemory none = fresh(on());
  none.forget_observable_by(sonar, grid, nullptr);  // no image at all: the band is kept
  EXPECT_EQ(none.size(), 2u);
  for (const RememberedEcho& e : none.echoes()) EXPECT_FALSE(e.band_kept) << "no image: no empty column either";
  EchoMemory unseen = fresh(on());
  for (const RememberedEcho& e : unseen.echoes()) EXPECT_FALSE(e.band_kept) << "not yet tested by a sensor";

  EchoMemoryParams off = on();
  off.edge_band_m = 0.0;
  EchoMemory plain = fresh(off);
  std::fill(first_row.begin(), first_row.end(), -1);
  plain.forget_observable_by(sonar, grid, first_row.data());
  EXPECT_EQ(plain.size(), 0u) << "band off: every observable echo goes";

  EchoMemory now(on());
  now.add(far, 1.f);  // seen this tick (age 0): never forgotten by the tick that saw it
  now.forget_observable_by(sonar, grid, first_row.data());
  EXPECT_EQ(now.size(), 1u);
}

// edge_approach_m_s: an echo the band keeps (its column empty) also moves towards its sensor by
// speed x tick_period_s, along its own azimuth, once per tick however often it is tested.
TEST(EchoMemory, TheEdgeApproachMovesAKeptEchoTowardsItsSensorOncePerTick) {
  const std::vector<SensorMount> layout = table1_layout(1);
  const SensorMount& sonar = layout[0];
  const PolarGrid grid;
  EchoMemoryParams p = on();
  p.edge_approach_m_s = 1.2;  // x 0.1 s: 0.12 m per tick
  EchoMemory mem(p);
  mem.add(sonar.to_robot(0.60, deg(20.0)), 1.f);
  mem.predict(0.0, 0.0, 0.1);
  const std::vector<int> empty(static_cast<std::size_t>(grid.n_azimuths), -1);
  mem.forget_observable_by(sonar, grid, empty.data());
  mem.forget_observable_by(sonar, grid, empty.data());  // a second sensor's pass in the same tick
  ASSERT_EQ(mem.size(), 1u);
  const Eigen::Vector2d q = sonar.to_sensor(mem.echoes()[0].position_m);
  EXPECT_NEAR(q.norm(), 0.48, 1e-9) << "moved once, 0.12 m";
  EXPECT_NEAR(std::atan2(q.y(), q.x()), deg(20.0), 1e-9) << "along its azimuth";
  mem.predict(0.0, 0.0, 0.1);
  mem.forget_observable_by(sonar, grid, empty.data());
  EXPECT_NEAR(sonar.to_sensor(mem.echoes()[0].position_m).norm(), 0.48, 1e-9)
      << "inside the blind range it is no longer observable: left where it is";
  EchoMemoryParams off = on();
  EchoMemory still(off);
  still.add(sonar.to_robot(0.60, deg(20.0)), 1.f);
  still.predict(0.0, 0.0, 0.1);
  still.forget_observable_by(sonar, grid, empty.data());
  EXPECT_NEAR(sonar.to_sensor(still.echoes()[0].position_m).norm(), 0.60, 1e-9) << "off: kept where it was";
}

// In the controller: a person 0.56 m ahead of layout 1's sonar is seen once, then walks 0.12 m
// towards the robot, which stands still (odometry 0), into the sonar's 0.5 m blind range. Its
// remembered echoes, 0.56 m from the sonar, are in the edge band and their columns are empty: kept,
// and they hold the robot in OA or CA. Without the band they are "observable", forgotten, and the
// robot drives on at the input's 0.3 m/s into the person.
TEST(EchoMemory, TheEdgeBandKeepsAPersonWhoWalkedIntoTheBlindRange) {
  auto run = [](double edge_band_m) {
    ControllerParams params;
    params.memory.edge_band_m = edge_band_m;
    LayeredController c(table1_layout(1), PolarGrid{}, params);
    double person_x_m = 0.18 + 0.56;
    auto tick = [&] {
      const auto scene = render_scene(c.layout(), c.grid(), {{person_x_m, 0.0, 0.3}}, 1e-3);
      return c.step(scene.data(), 0.3, 0.0);
    };
    const ControllerOutput seen = tick();
    EXPECT_NE(seen.layer, ActiveLayer::input) << "the person is seen";
    c.set_odometry(0.0, 0.0);
    person_x_m -= 0.12;  // 0.44 m from the sonar
    const ControllerOutput out = tick();
    return std::make_pair(out, c.memory().size());
  };
  const auto [kept, kept_size] = run(0.12);
  EXPECT_GT(kept_size, 0u);
  EXPECT_GT(kept.ca.sums.remembered + kept.oa.sums.remembered, 0);
  EXPECT_TRUE(kept.layer == ActiveLayer::collision_avoidance || kept.layer == ActiveLayer::obstacle_avoidance);
  EXPECT_LT(kept.v_m_s, 0.3);
  const auto [gone, gone_size] = run(0.0);
  EXPECT_EQ(gone_size, 0u);
  EXPECT_EQ(gone.layer, ActiveLayer::input);
  EXPECT_NEAR(gone.v_m_s, 0.3, 1e-9);
}

TEST(EchoMemory, AddsOnlyEchoesOlderThanThisTickToARegion) {
  const ControllerRegions regions = default_regions(RegionGeometry{});
  EchoMemory mem(on());
  mem.add({0.5, -0.1}, 0.4f);  // in CA, on the right
  RegionSums fresh;
  mem.add_to(regions.ca, fresh);
  EXPECT_EQ(fresh.remembered, 0u) << "an echo added this tick is in this tick's image";
  mem.predict(0.0, 0.0, 0.1);
  RegionSums ca, rcf;
  mem.add_to(regions.ca, ca);
  mem.add_to(regions.rcf, rcf);
  EXPECT_EQ(ca.remembered, 1u);
  EXPECT_FLOAT_EQ(static_cast<float>(ca.peak), 0.4f);
  EXPECT_LT(ca.signed_inv_r2, 0.0);  // right side
  EXPECT_NEAR(ca.signed_inv_r2, -0.4 / (0.25 + 0.01), 1e-6);
  EXPECT_EQ(rcf.remembered, 0u);
}

// guard_near_horizon_s: a near echo outlives both horizons for the arc guard alone; CA and OA (and,
// through guard_only(), the guidance's slide) stop reading it at the horizon.
TEST(EchoMemory, TheGuardsNearHorizonKeepsANearEchoForTheGuardAlone) {
  const ControllerRegions regions = default_regions(RegionGeometry{});
  EchoMemoryParams p = on(3.0);
  p.near_radius_m = 0.7;
  p.guard_near_horizon_s = 6.0;
  EchoMemory mem(p);
  mem.add({0.5, -0.1}, 0.4f);  // 0.51 m from the centre, in CA: near
  mem.add({0.8, 0.0}, 0.4f);   // 0.8 m: not near
  for (int tick = 0; tick < 29; ++tick) mem.predict(0.0, 0.0, 0.1);  // 2.9 s
  ASSERT_EQ(mem.size(), 2u);
  for (const RememberedEcho& e : mem.echoes()) EXPECT_FALSE(mem.guard_only(e));
  RegionSums ca;
  mem.add_to(regions.ca, ca);
  EXPECT_EQ(ca.remembered, 1u);
  for (int tick = 0; tick < 2; ++tick) mem.predict(0.0, 0.0, 0.1);  // 3.1 s
  ASSERT_EQ(mem.size(), 1u) << "the far echo went at the 3 s horizon";
  EXPECT_TRUE(mem.guard_only(mem.echoes()[0]));
  RegionSums late;
  mem.add_to(regions.ca, late);
  EXPECT_EQ(late.remembered, 0u) << "past the horizon CA no longer reads it";
  // The guard still does: V drops for a straight drive into it (0.5 m ahead: 0.27 m free of the
  // 0.23 m disc, so of 0.3, 0.27, ... 0.27 m/s).
  EXPECT_NEAR(guard_speed(mem.echoes(), 0.3, 0.0, 0.2, ArcGuardParams{}).v_m_s, 0.27, 1e-12);
  for (int tick = 0; tick < 28; ++tick) mem.predict(0.0, 0.0, 0.1);  // 5.9 s
  EXPECT_EQ(mem.size(), 1u);
  for (int tick = 0; tick < 2; ++tick) mem.predict(0.0, 0.0, 0.1);  // 6.1 s
  EXPECT_EQ(mem.size(), 0u);
  // With the (shared) near horizon longer, the echo is no one's alone until that horizon.
  p.near_horizon_s = 8.0;
  EchoMemory both(p);
  both.add({0.5, -0.1}, 0.4f);
  both.predict(0.0, 0.0, 7.0);
  ASSERT_EQ(both.size(), 1u);
  EXPECT_FALSE(both.guard_only(both.echoes()[0]));
}

// confirmed_horizon_s: a fixed reflector heard from poses 0.1 m apart is confirmed and kept near
// the robot past the 3 s horizon; a "ghost" that moves with the robot (as a sidelobe at one range
// beside a strong echo does) and a fixed reflector heard only while the robot stood are not. Truth:
// world-frame geometry of a robot driving straight along x.
TEST(EchoMemory, AParallaxConfirmedEchoOutlivesTheHorizonNearTheRobot) {
  EchoMemoryParams p = on(3.0);
  p.near_radius_m = 0.7;
  p.confirmed_horizon_s = 10.0;
  p.confirm_radius_m = 0.05;
  p.confirm_motion_m = 0.1;
  EchoMemory mem(p);
  const Eigen::Vector2d post_world(0.8, -0.1), still_world(-0.3, 0.5);
  double x = 0.0;  // the robot's position on the world's x axis, heading 0
  // 8 ticks at 0.2 m/s: 0.14 m driven between the first and the last echo heard.
  for (int tick = 0; tick < 8; ++tick) {
    if (tick > 0) {
      mem.predict(0.2, 0.0, 0.1);
      x += 0.02;
    }
    mem.add(post_world - Eigen::Vector2d(x, 0.0), 0.4f);  // fixed in the world
    mem.add({0.55, 0.3}, 0.4f);                           // fixed in the robot frame: a ghost
  }
  // Standing now: the reflector beside the robot is heard on 8 ticks without parallax.
  for (int tick = 0; tick < 8; ++tick) {
    mem.predict(0.0, 0.0, 0.1);
    mem.add(still_world - Eigen::Vector2d(x, 0.0), 0.4f);
  }
  auto count = [&](auto pred) {
    return std::count_if(mem.echoes().begin(), mem.echoes().end(), pred);
  };
  auto at = [&](const Eigen::Vector2d& world) {
    return [&, world](const RememberedEcho& e) { return (e.position_m + Eigen::Vector2d(x, 0.0) - world).norm() < 1e-9; };
  };
  // The post's echoes after 0.1 m of motion since the first are confirmed (ticks 5-7: 0.1, 0.12,
  // 0.14 m), the earlier ones not; no ghost and no echo of the standing robot is.
  EXPECT_EQ(count([](const RememberedEcho& e) { return e.confirmed; }), 3);
  for (const RememberedEcho& e : mem.echoes()) {
    if (!e.confirmed) continue;
    EXPECT_NEAR((e.anchor_m + Eigen::Vector2d(x, 0.0) - post_world).norm(), 0.0, 1e-9)
        << "a confirmed echo's anchor is where the post was first heard";
  }
  // 4 s later (the 3 s horizon passed for all): only the confirmed post echoes within 0.7 m stay.
  for (int tick = 0; tick < 40; ++tick) mem.predict(0.0, 0.0, 0.1);
  EXPECT_EQ(mem.size(), 3u);
  EXPECT_EQ(count(at(post_world)), 3);
  for (const RememberedEcho& e : mem.echoes()) EXPECT_FALSE(mem.guard_only(e)) << "every layer reads them";
  // ... until the confirmed horizon.
  for (int tick = 0; tick < 65; ++tick) mem.predict(0.0, 0.0, 0.1);  // 10.5 s after the last was heard
  EXPECT_EQ(mem.size(), 0u);

  // Off (confirmed_horizon_s = 0, the default): nothing is confirmed, and all go at 3 s.
  EchoMemory off(on(3.0));
  off.add(post_world, 0.4f);
  off.predict(0.3, 0.0, 0.5);
  off.add(post_world - Eigen::Vector2d(0.15, 0.0), 0.4f);
  EXPECT_FALSE(off.echoes().back().confirmed);
}

TEST(EchoMemory, ParamsValidateNameTheField) {
  EchoMemoryParams p;
  p.horizon_s = -1.0;
  EXPECT_THROW(p.validate(), InvalidArgument);
  p = EchoMemoryParams{};
  p.tick_period_s = 0.0;
  try {
    p.validate();
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("tick_period_s"), std::string::npos) << e.what();
  }
  p = EchoMemoryParams{};
  p.near_horizon_s = -0.5;
  EXPECT_THROW(p.validate(), InvalidArgument);
  p = EchoMemoryParams{};
  p.guard_near_horizon_s = std::nan("");
  EXPECT_THROW(p.validate(), InvalidArgument);
  p = EchoMemoryParams{};
  p.near_radius_m = std::nan("");
  EXPECT_THROW(p.validate(), InvalidArgument);
  p = EchoMemoryParams{};
  p.capacity = 0;
  EXPECT_THROW(p.validate(), InvalidArgument);
  for (double EchoMemoryParams::*field : {&EchoMemoryParams::confirm_radius_m, &EchoMemoryParams::confirm_motion_m,
                                           &EchoMemoryParams::confirmed_horizon_s}) {
    p = EchoMemoryParams{};
    p.*field = -0.1;
    EXPECT_THROW(p.validate(), InvalidArgument);
  }
  p = EchoMemoryParams{};
  p.confirm_radius_m = 0.0;
  const std::string message = test::validation_error(p);
  EXPECT_NE(message.find("confirm_radius_m = 0"), std::string::npos) << message;
}

// A weak echo (a face at grazing incidence): 0.08 at its peak, 0.03 above the 0.05 clutter floor,
// below T_OA. By default it is not remembered; with guard_record_threshold = 0.02 it is, flagged
// weak (guard only): it turns on neither CA nor OA, not even once the approach gain would lift it
// past T_OA inside the forward sonar's 0.5 m blind range, and there the arc guard slows the robot
// short of it. Without it the robot drives on.
TEST(EchoMemory, AGuardRecordThresholdRemembersAWeakEchoForTheGuardAlone) {
  auto run = [](double guard_record_threshold) {
    ControllerParams params;
    params.memory.guard_record_threshold = guard_record_threshold;
    LayeredController c(table1_layout(1), PolarGrid{}, params);
    const double sensor_x_m = c.layout()[0].position_m().x();
    double post_x_m = 0.78;
    const double r_m = post_x_m - sensor_x_m;
    const double strength = 0.08 * r_m * r_m;  // peak amplitude 0.08 (the blob's peak is strength / r^2)
    auto tick = [&] {
      const auto scene = render_scene(c.layout(), c.grid(), {{post_x_m, 0.0, strength}}, 1e-3);
      return c.step(scene.data(), 0.3, 0.0);
    };
    const ControllerOutput first = tick();
    const std::size_t held = c.memory().size();
    double nearest_m = 1e9;
    for (std::size_t k = 0; k < held; ++k) {
      const RememberedEcho& e = c.memory().echoes()[k];
      EXPECT_TRUE(e.weak && c.memory().guard_only(e));
      nearest_m = std::min(nearest_m, (e.position_m - Eigen::Vector2d(post_x_m, 0.0)).norm());
    }
    c.set_odometry(3.0, 0.0);  // 0.3 m on: the post 0.48 m from the centre, 0.3 m from the sonar (blind)
    post_x_m -= 0.3;
    const ControllerOutput blind = tick();
    return std::make_tuple(first, held, nearest_m, blind);
  };
  const auto [first0, held0, near0, blind0] = run(0.0);
  EXPECT_FALSE(first0.ca.active || first0.oa.active);
  EXPECT_EQ(held0, 0u) << "below T_OA above the floor: not remembered by default";
  EXPECT_NEAR(blind0.v_m_s, 0.3, 1e-9) << "nothing known: the robot drives on";
  const auto [first1, held1, near1, blind1] = run(0.02);
  EXPECT_FALSE(first1.ca.active || first1.oa.active) << "a weak echo does not turn on CA or OA";
  EXPECT_NEAR(first1.v_m_s, 0.3, 1e-9) << "0.78 m ahead is more than 1 s of travel away";
  EXPECT_GT(held1, 0u);
  EXPECT_LT(near1, 0.03) << "remembered where it is";
  EXPECT_FALSE(blind1.ca.active || blind1.oa.active) << "a weak echo never counts in CA or OA";
  EXPECT_EQ(blind1.ca.sums.remembered + blind1.oa.sums.remembered, 0);
  // Free travel to the post's point: 0.48 - (0.2 + 0.03) = 0.25 m; the guard allows 0.25 m/s over its
  // 1 s horizon, so the largest V of 0.3 x k/10 within it is 0.24 m/s.
  EXPECT_TRUE(blind1.arc_guarded);
  EXPECT_LE(blind1.v_m_s, 0.25 + 1e-9);
  EXPECT_GT(blind1.v_m_s, 0.0);
}

TEST(EchoMemory, TheGuardRecordThresholdValidates) {
  ControllerParams c;
  c.memory.guard_record_threshold = 0.02;
  EXPECT_NO_THROW(c.validate());
  c.memory.guard_record_threshold = c.oa.threshold;  // T_OA records it anyway: meaningless, named
  try {
    c.validate();
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("memory.guard_record_threshold"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("oa.threshold"), std::string::npos) << e.what();
  }
  EchoMemoryParams p;
  for (double bad : {-0.01, std::nan(""), std::numeric_limits<double>::infinity()}) {
    p.guard_record_threshold = bad;
    try {
      p.validate();
      FAIL() << bad;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("guard_record_threshold"), std::string::npos) << e.what();
    }
  }
}

// A post ahead-left, beyond the RCF bands, that a single forward sonar sees until the robot passes it
// and it leaves the field of view; then the guidance turns left, round and into it. Without the memory
// the robot drives into the post; with it, CA stops it. The images are rendered each tick from the
// true pose, integrated from the controller's own commands.
TEST(EchoMemory, KeepsTheRobotOffAnObstacleItCanNoLongerSee) {
  const Eigen::Vector2d post(1.5, 0.72);
  auto run = [&](double horizon_s) {
    ControllerParams params;
    params.memory = on(horizon_s);
    LayeredController c(table1_layout(1), PolarGrid{}, params);
    Pose pose;
    double closest = 1e9;
    int remembered_ticks = 0;
    bool abeam = false;
    for (int tick = 0; tick < 100; ++tick) {
      const Eigen::Vector2d p = world_to_robot(pose, post);
      const auto scene = render_scene(c.layout(), c.grid(), {{p.x(), p.y(), 0.3}}, 1e-3);
      abeam = abeam || p.x() <= 0.0;
      const double omega_in = abeam ? 0.75 : 0.0;  // once the post is abeam, a left arc through it
      const ControllerOutput out = c.step(scene.data(), 0.3, omega_in);
      remembered_ticks += out.ca.sums.remembered + out.oa.sums.remembered > 0 ? 1 : 0;
      pose = integrate(pose, out.v_m_s, out.omega_rad_s, 0.1);
      closest = std::min(closest, world_to_robot(pose, post).norm());
    }
    return std::make_pair(closest, remembered_ticks);
  };
  const auto [without, none] = run(0.0);
  const auto [with, used] = run(3.0);
  EXPECT_EQ(none, 0);
  EXPECT_LT(without, 0.2) << "without the memory the robot (radius 0.2 m) hits the post";
  EXPECT_GT(used, 0) << "the memory acted";
  EXPECT_GT(with, 0.3) << "with the memory it keeps off it";
}

TEST(EchoMemory, OdometryMovesTheMemoryInsteadOfTheLastCommand) {
  // Tick 1 sees a post (its echoes remembered at age 0); on tick 2 the sensor is stale, so nothing
  // is observable and the memory only moves: by the measured (v, omega) when odometry was given (a
  // robot held in place, turning 0.04 rad), else by tick 1's command (which drove on).
  auto run = [](bool odometry, std::vector<RememberedEcho>& seen, Command& command) {
    ControllerParams params;
    params.memory = on();
    LayeredController c(table1_layout(1), PolarGrid{}, params);
    const auto s = render_scene(c.layout(), c.grid(), {{0.8, 0.3, 1.0}}, 1e-3);
    const ControllerOutput first = c.step(s.data(), 0.25, 0.0);
    command = {first.v_m_s, first.omega_rad_s};
    seen = c.memory().echoes();
    if (odometry) c.set_odometry(0.0, 0.4);
    c.set_stale(0, true);
    c.step(s.data(), 0.25, 0.0);
    return c.memory().echoes();
  };
  std::vector<RememberedEcho> seen;
  Command command;
  const std::vector<RememberedEcho> by_odometry = run(true, seen, command);
  ASSERT_FALSE(seen.empty());
  ASSERT_EQ(by_odometry.size(), seen.size());
  // A fixed point p seen from a robot that moved along the arc (v, omega) for dt: R(-theta) (p - t),
  // t = the arc's displacement (integrate() above, 10^4 midpoint steps).
  auto moved = [](const Eigen::Vector2d& p, double v, double omega, double dt) {
    const Pose end = integrate(Pose{0.0, 0.0, 0.0}, v, omega, dt);
    return world_to_robot(end, p);
  };
  for (std::size_t i = 0; i < seen.size(); ++i)
    EXPECT_NEAR((by_odometry[i].position_m - moved(seen[i].position_m, 0.0, 0.4, 0.1)).norm(), 0.0, 1e-6);
  ASSERT_GT(command.v_m_s, 0.1) << "tick 1's command drove on";
  const std::vector<RememberedEcho> by_command = run(false, seen, command);
  ASSERT_EQ(by_command.size(), seen.size());
  for (std::size_t i = 0; i < seen.size(); ++i)
    EXPECT_NEAR((by_command[i].position_m - moved(seen[i].position_m, command.v_m_s, command.omega_rad_s, 0.1)).norm(),
                0.0, 1e-6);
  // Non-finite odometry is ignored (the command is used).
  ControllerParams params;
  params.memory = on();
  LayeredController c(table1_layout(1), PolarGrid{}, params);
  c.set_odometry(std::nan(""), 0.0);
  EXPECT_NO_THROW(c.step(nullptr, 0.1, 0.0));
}

}  // namespace afnav

namespace afnav {
namespace {
// remember_region_echoes with the row filter (EchoMemoryParams::record_row_fraction), on a hand-built
// image: a strong echo (1.0) in one column, a sidelobe of it (0.1) in another column of the same
// range row, and a weak echo (0.12) alone in a farther row. Off: all three columns are recorded. At
// 0.5: the sidelobe is not (0.1 < 0.5 x 1.0), the strong echo and the lone weak echo are.
TEST(EchoMemory, RowFilterDropsASidelobeButNotALoneWeakEcho) {
  const PolarGrid grid;  // 1181 x 181
  const int n_az = grid.n_azimuths;
  std::vector<float> image(static_cast<std::size_t>(grid.n_ranges) * n_az, 0.f);
  const int row = 40, far_row = 200, strong = 90, side = 150, weak = 30;
  image[static_cast<std::size_t>(row) * n_az + strong] = 1.0f;
  image[static_cast<std::size_t>(row) * n_az + side] = 0.1f;
  image[static_cast<std::size_t>(far_row) * n_az + weak] = 0.12f;
  const RunMask mask = whole_rows(far_row + 11, n_az);
  const std::vector<float> floor(static_cast<std::size_t>(grid.n_ranges), 0.0f);
  const SensorMount mount(0.0, 0.0, 0.0);
  std::vector<int> first_row(static_cast<std::size_t>(n_az));
  std::vector<float> first_amplitude(static_cast<std::size_t>(n_az)), row_peak(static_cast<std::size_t>(grid.n_ranges));
  auto recorded_columns = [&](float fraction) {
    EchoMemoryParams p;
    EchoMemory memory(p);
    remember_region_echoes(mask, image.data(), 1000.f, floor.data(), 0.05f, mount, grid, first_row.data(),
                           first_amplitude.data(), memory, fraction, row_peak.data());
    std::vector<int> columns;
    for (const RememberedEcho& e : memory.echoes()) {
      const double az = std::atan2(e.position_m.y(), e.position_m.x());
      columns.push_back(static_cast<int>(std::lround((az - grid.az_min_rad) / grid.azimuth_step_rad())));
    }
    std::sort(columns.begin(), columns.end());
    return columns;
  };
  EXPECT_EQ(recorded_columns(0.f), (std::vector<int>{weak, strong, side}));
  EXPECT_EQ(recorded_columns(0.5f), (std::vector<int>{weak, strong}));
  // The filter looks two rows either way: a sidelobe two rows off the strong echo's row is dropped too.
  image[static_cast<std::size_t>(row) * n_az + side] = 0.f;
  image[static_cast<std::size_t>(row + 2) * n_az + side] = 0.1f;
  EXPECT_EQ(recorded_columns(0.5f), (std::vector<int>{weak, strong}));
  EchoMemoryParams bad;
  bad.record_row_fraction = 1.0;
  EXPECT_THROW(bad.validate(), InvalidArgument);
}

// With peak_rows > 0 an echo is kept at its column's peak: a hand-built rising edge 0.12, 0.3, 0.6
// then 0.4 in rows 60..63 (floor 0.05, threshold 0.05: the first cell is row 60, 0.07 above the
// floor). Kept: 0.07 with peak_rows 0, 0.25 with 1, 0.55 with 2 or more; always at row 60's range.
// A second column whose echo begins 5 rows later is followed from its own first row.
// remember_region_echoes with a weak threshold (EchoMemoryParams::guard_record_threshold), on a
// hand-built image (floor 0, T_OA 0.05, weak threshold 0.02, separation 3 cm = 7.9 range rows):
// column 20 holds a weak echo alone (0.03), column 60 a strong echo (0.3) whose rising edge (0.03)
// is one row nearer, column 100 a weak echo 20 rows (7.6 cm) before a strong one. Recorded: the
// strong echoes of 60 and 100 as before, and weak points in 20 (alone) and 100 (far enough ahead),
// not in 60 (its weak cell is the strong echo's own edge). Off: only the two strong ones.
TEST(EchoMemory, TheWeakThresholdAddsGuardOnlyEchoesWhereNoStrongEchoIsNear) {
  const PolarGrid grid;
  const int n_az = grid.n_azimuths;
  std::vector<float> image(static_cast<std::size_t>(grid.n_ranges) * n_az, 0.f);
  auto at = [&](int row, int az) -> float& { return image[static_cast<std::size_t>(row) * n_az + az]; };
  at(50, 20) = 0.03f;
  at(79, 60) = 0.03f;
  at(80, 60) = 0.3f;
  at(60, 100) = 0.03f;
  at(80, 100) = 0.3f;
  const RunMask mask = whole_rows(120, n_az);
  const std::vector<float> floor(static_cast<std::size_t>(grid.n_ranges), 0.0f);
  const SensorMount mount(0.0, 0.0, 0.0);
  std::vector<int> first_row(static_cast<std::size_t>(n_az)), weak_row(static_cast<std::size_t>(n_az));
  std::vector<float> first_amplitude(static_cast<std::size_t>(n_az));
  auto recorded = [&](float weak_threshold) {
    EchoMemory memory{EchoMemoryParams{}};
    remember_region_echoes(mask, image.data(), 1000.f, floor.data(), 0.05f, mount, grid, first_row.data(),
                           first_amplitude.data(), memory, 0.f, nullptr, 0, nullptr, weak_threshold,
                           weak_row.data(), 0.03);
    std::vector<std::tuple<int, int, bool>> out;  // (column, range row, weak)
    for (const RememberedEcho& e : memory.echoes()) {
      const double az = std::atan2(e.position_m.y(), e.position_m.x());
      const int k = static_cast<int>(std::lround((az - grid.az_min_rad) / grid.azimuth_step_rad()));
      const int i = static_cast<int>(std::lround((e.position_m.norm() - grid.r_min_m) / grid.range_step_m()));
      out.emplace_back(k, i, e.weak);
      EXPECT_EQ(e.weak, memory.guard_only(e));
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  using T = std::tuple<int, int, bool>;
  EXPECT_EQ(recorded(0.f), (std::vector<T>{{60, 80, false}, {100, 80, false}}));
  EXPECT_EQ(recorded(0.02f), (std::vector<T>{{20, 50, true}, {60, 80, false}, {100, 60, true}, {100, 80, false}}));
  // A weak threshold at or above T_OA changes nothing.
  EXPECT_EQ(recorded(0.05f), (std::vector<T>{{60, 80, false}, {100, 80, false}}));
}

TEST(EchoMemory, PeakRowsKeepAnEchoAtItsColumnsPeak) {
  const PolarGrid grid;
  const int n_az = grid.n_azimuths;
  std::vector<float> image(static_cast<std::size_t>(grid.n_ranges) * n_az, 0.f);
  const int col = 70, later = 120;
  const float edge[4] = {0.12f, 0.3f, 0.6f, 0.4f};
  for (int k = 0; k < 4; ++k) {
    image[static_cast<std::size_t>(60 + k) * n_az + col] = edge[k];
    image[static_cast<std::size_t>(65 + k) * n_az + later] = edge[3 - k] * 0.5f;  // 0.2, 0.3, 0.15, 0.06
  }
  const RunMask mask = whole_rows(100, n_az);
  const std::vector<float> floor(static_cast<std::size_t>(grid.n_ranges), 0.05f);
  const SensorMount mount(0.0, 0.0, 0.0);
  std::vector<int> first_row(static_cast<std::size_t>(n_az));
  std::vector<float> first_amplitude(static_cast<std::size_t>(n_az));
  auto kept = [&](int peak_rows) {
    EchoMemory memory{EchoMemoryParams{}};
    remember_region_echoes(mask, image.data(), 1000.f, floor.data(), 0.05f, mount, grid, first_row.data(),
                           first_amplitude.data(), memory, 0.f, nullptr, peak_rows);
    EXPECT_EQ(memory.size(), 2u);
    std::vector<std::pair<double, float>> out;  // (range, amplitude) by column
    for (const RememberedEcho& e : memory.echoes()) out.emplace_back(e.position_m.norm(), e.amplitude);
    std::sort(out.begin(), out.end());
    return out;
  };
  for (const int rows : {0, 1, 2, 10}) {
    const auto k = kept(rows);
    ASSERT_EQ(k.size(), 2u);
    EXPECT_NEAR(k[0].first, grid.range_m(60), 1e-9);
    EXPECT_NEAR(k[1].first, grid.range_m(65), 1e-9);
    EXPECT_NEAR(k[0].second, rows == 0 ? 0.07f : rows == 1 ? 0.25f : 0.55f, 1e-6) << rows;
    EXPECT_NEAR(k[1].second, rows == 0 ? 0.15f : 0.25f, 1e-6) << rows;  // 0.2 - 0.05, then 0.3 - 0.05
  }
  EchoMemoryParams bad;
  bad.record_peak_m = -0.01;
  EXPECT_THROW(bad.validate(), InvalidArgument);
  bad.record_peak_m = 0.6;
  EXPECT_THROW(bad.validate(), InvalidArgument);
}

// The near horizon in the controller: one forward sonar (layout 1, 0.18 m ahead) sees a post 0.85 m
// ahead once; odometry then puts the robot 0.3 m nearer in one tick (the post 0.37 m from the sonar:
// blind) and holds it still. Images from the true pose. 3.6 s later (past horizon_s = 3 s) the
// remembered post still guards the robot: OA, or CA (V <= 0) when echoes are kept at their peak
// (record_peak_m); with near_horizon_s = 0 it is forgotten and the robot drives on at the input.
TEST(EchoMemory, TheNearHorizonKeepsAPostInTheBlindRangeGuardedPastTheHorizon) {
  auto run = [](double near_horizon_s, double record_peak_m, int ticks) {
    ControllerParams params;
    params.memory.near_horizon_s = near_horizon_s;
    params.memory.record_peak_m = record_peak_m;
    params.memory.approach_gain_exponent = 0.0;  // the amplitudes as recorded (the gain has its own test)
    return post_into_the_blind_range(params, ticks);
  };
  const auto [peak, peak_held] = run(10.0, 0.02, 35);
  EXPECT_GT(peak_held, 0u);
  EXPECT_EQ(peak.layer, ActiveLayer::collision_avoidance);
  EXPECT_LE(peak.v_m_s, 0.0);
  const auto [edge, edge_held] = run(10.0, 0.0, 35);
  EXPECT_GT(edge_held, 0u);
  EXPECT_EQ(edge.layer, ActiveLayer::obstacle_avoidance) << "kept at its rising edge's amplitude: below T_CA";
  const auto [gone, gone_held] = run(0.0, 0.02, 35);
  EXPECT_EQ(gone_held, 0u);
  EXPECT_EQ(gone.layer, ActiveLayer::input);
  EXPECT_NEAR(gone.v_m_s, 0.3, 1e-9);
  const auto [early, early_held] = run(0.0, 0.02, 20);  // 2.1 s: within horizon_s, CA either way
  EXPECT_GT(early_held, 0u);
  EXPECT_EQ(early.layer, ActiveLayer::collision_avoidance);
}

// The approach gain: a remembered echo counts as (seen range / range now)^n x its amplitude, both
// ranges from the sensor that saw it (plain geometry here), at most approach_gain_max; 1 when off or
// when the sensor is unknown.
TEST(EchoMemory, TheApproachGainScalesAnEchoByItsRangeRatioFromItsSensor) {
  const ControllerRegions regions = default_regions(RegionGeometry{});
  const Eigen::Vector2d sensor(0.18, 0.0), seen(0.6, 0.1);
  const double seen_range_m = (seen - sensor).norm();
  const double now_range_m = (Eigen::Vector2d(0.3, 0.1) - sensor).norm();  // after 0.3 m straight on
  auto peak_after = [&](double exponent, double max_gain, bool known_sensor) {
    EchoMemoryParams p = on();
    p.approach_gain_exponent = exponent;
    p.approach_gain_max = max_gain;
    EchoMemory mem(p);
    if (known_sensor)
      mem.add(seen, 0.06f, static_cast<float>(seen_range_m), sensor);
    else
      mem.add(seen, 0.06f);
    mem.predict(3.0, 0.0, 0.1);
    EXPECT_NEAR(mem.echoes().front().position_m.x(), 0.3, 1e-12);
    RegionSums ca;
    mem.add_to(regions.ca, ca);
    EXPECT_EQ(ca.remembered, 1u);
    return ca.peak;
  };
  const double ratio = seen_range_m / now_range_m;  // 0.432 / 0.156 = 2.77
  EXPECT_NEAR(peak_after(0.0, 8.0, true), 0.06, 1e-7) << "off: the amplitude as seen";
  EXPECT_NEAR(peak_after(1.0, 8.0, true), 0.06 * ratio, 1e-6);
  EXPECT_NEAR(peak_after(2.0, 8.0, true), 0.06 * ratio * ratio, 1e-6);
  EXPECT_NEAR(peak_after(2.0, 4.0, true), 0.06 * 4.0, 1e-6) << "at most approach_gain_max";
  EXPECT_NEAR(peak_after(2.0, 8.0, false), 0.06, 1e-7) << "no sensor recorded: no gain";
  EXPECT_GT(0.06 * ratio, ControllerParams{}.ca.threshold) << "the case: OA's level as seen, CA's now";
}

// A post recorded at its rising edge (just above T_OA), then inside the blind range of the one
// forward sonar: without the approach gain it holds OA only (the robot creeps on); with it, CA.
TEST(EchoMemory, TheApproachGainLiftsABlindPostToCollisionAvoidance) {
  auto run = [](double exponent) {
    ControllerParams params;
    params.memory.approach_gain_exponent = exponent;
    return post_into_the_blind_range(params, 0).first;
  };
  const ControllerOutput edge = run(0.0);
  EXPECT_EQ(edge.layer, ActiveLayer::obstacle_avoidance);
  EXPECT_GT(edge.v_m_s, 0.0);
  const ControllerOutput gained = run(1.0);
  EXPECT_GT(gained.ca.sums.remembered, 0u);
  EXPECT_EQ(gained.layer, ActiveLayer::collision_avoidance);
  EXPECT_LE(gained.v_m_s, 0.0);
}

TEST(EchoMemory, TheApproachGainParamsValidateNameTheField) {
  for (const auto& [exponent, max_gain, field] : std::vector<std::tuple<double, double, std::string>>{
           {-0.5, 8.0, "approach_gain_exponent"}, {2.5, 8.0, "approach_gain_exponent"},
           {std::nan(""), 8.0, "approach_gain_exponent"}, {1.0, 0.5, "approach_gain_max"},
           {1.0, std::nan(""), "approach_gain_max"}}) {
    EchoMemoryParams p;
    p.approach_gain_exponent = exponent;
    p.approach_gain_max = max_gain;
    try {
      p.validate();
      ADD_FAILURE() << field << " accepted";
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
}
}  // namespace
}  // namespace afnav
