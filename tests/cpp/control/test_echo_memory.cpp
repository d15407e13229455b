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

#include "afnav/control/controller/layer_regions.hpp"
#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/control/error.hpp"
#include "control/controller/arc_guard.hpp"
#include "control/controller/echo_memory.hpp"
#include "control/controller/layer_laws.hpp"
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
  EXPECT_GT(c.remembered_echoes().size(), 0u) << "the post was recorded";
  c.set_odometry(3.0, 0.0);
  post_x_m -= 0.3;
  ControllerOutput out = tick();
  for (int k = 0; k < hold_ticks; ++k) {
    c.set_odometry(0.0, 0.0);
    out = tick();
  }
  return {out, c.remembered_echoes().size()};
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

// The memory holds at most 4096 echoes (kEchoMemoryCapacity); when full, a new one replaces the oldest.
TEST(EchoMemory, ForgetsPastTheHorizonBeyondMaxDistanceAndTheOldestWhenFull) {
  EchoMemory mem(on(0.25));
  mem.add({0.3, 0.0}, 1.f);
  mem.predict(0.0, 0.0, 0.1);
  for (int i = 1; i < 4096; ++i) mem.add({0.4, 0.0}, 2.f);
  ASSERT_EQ(mem.size(), 4096u);
  mem.add({0.5, 0.0}, 3.f);  // full: replaces the oldest (the first)
  ASSERT_EQ(mem.size(), 4096u);
  EXPECT_FLOAT_EQ(mem.echoes()[0].amplitude, 3.f);
  EXPECT_FLOAT_EQ(mem.echoes()[1].amplitude, 2.f);
  mem.predict(0.0, 0.0, 0.1);
  mem.predict(0.0, 0.0, 0.1);
  EXPECT_EQ(mem.size(), 4096u);  // ages 0.2 and 0.2 <= 0.25
  mem.predict(0.0, 0.0, 0.1);
  EXPECT_EQ(mem.size(), 0u);
  EchoMemory far(on());
  far.add({1.5, 0.0}, 1.f);
  far.predict(-0.2, 0.0, 1.0);  // backs away 0.2 m: the echo is now 1.7 m > 1.6 m away
  EXPECT_EQ(far.size(), 0u);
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

// Forgetting on evidence: one forward sonar 0.18 m ahead, first range 0.5 m + a margin of 0.02 m.
// An echo it can observe (sensor range >= 0.52 m, inside its field of view) goes, whatever the
// image shows there: an echo still there is recorded anew by the tick. One inside the blind range
// stays; one seen this tick stays.
TEST(EchoMemory, ForgetsEveryObservableEchoAtTheBlindRangesEdge) {
  const std::vector<SensorMount> layout = table1_layout(1);
  const SensorMount& sonar = layout[0];
  const PolarGrid grid;
  auto at = [&](double range_m, double azimuth_deg) { return sonar.to_robot(range_m, deg(azimuth_deg)); };
  EchoMemory mem(on());
  mem.add(at(0.53, 0.0), 1.f);   // just beyond the first range + margin: observable
  mem.add(at(0.58, 30.0), 1.f);  // observable
  mem.add(at(0.51, 0.0), 1.f);   // within the margin: not observable
  mem.add(at(0.30, -20.0), 1.f);  // in the blind range
  mem.predict(0.0, 0.0, 0.1);    // older than this tick
  mem.forget_observable_by(sonar, grid);
  ASSERT_EQ(mem.size(), 2u);
  for (const RememberedEcho& e : mem.echoes()) EXPECT_LT((e.position_m - sonar.position_m()).norm(), 0.52);
  EchoMemory now(on());
  now.add(at(0.8, 0.0), 1.f);  // seen this tick (age 0): never forgotten by the tick that saw it
  now.forget_observable_by(sonar, grid);
  EXPECT_EQ(now.size(), 1u);
}

// In the controller: a point 0.56 m ahead of layout 1's sonar is seen once; the robot then drives
// 0.12 m towards it (odometry), so its place is 0.44 m from the sonar, inside the blind range, and
// the live image shows nothing. The remembered echo, moved by the robot's motion, is unobservable,
// so it is kept and holds the robot (CA or OA, V below the input's 0.3 m/s), until the horizon.
TEST(EchoMemory, KeepsAnObstacleTheRobotDroveIntoTheBlindRangeUntilTheHorizon) {
  ControllerParams params;
  LayeredController c(table1_layout(1), PolarGrid{}, params);
  const auto scene = render_scene(c.layout(), c.grid(), {{0.18 + 0.56, 0.0, 0.3}}, 1e-3);
  const ControllerOutput seen = c.step(scene.data(), 0.3, 0.0);
  EXPECT_NE(seen.layer, ActiveLayer::input) << "the point is seen";
  const auto empty = render_scene(c.layout(), c.grid(), {}, 1e-3);
  c.set_odometry(1.2, 0.0);  // 0.12 m in the 0.1 s tick
  const ControllerOutput held = c.step(empty.data(), 0.3, 0.0);
  EXPECT_GT(held.ca.sums.remembered + held.oa.sums.remembered, 0);
  EXPECT_TRUE(held.layer == ActiveLayer::collision_avoidance || held.layer == ActiveLayer::obstacle_avoidance);
  EXPECT_LT(held.v_m_s, 0.3);
  // Standing still with nothing in view, the echo is kept for the horizon (6 s) and then dropped.
  const int ticks = static_cast<int>(std::lround(params.memory.horizon_s / params.memory.tick_period_s));
  std::size_t before_horizon = 0;
  for (int k = 0; k < ticks + 2; ++k) {
    c.set_odometry(0.0, 0.0);
    c.step(empty.data(), 0.0, 0.0);
    if (k == ticks - 3) before_horizon = c.remembered_echoes().size();
  }
  EXPECT_GT(before_horizon, 0u);
  EXPECT_EQ(c.remembered_echoes().size(), 0u);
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
    seen = c.remembered_echoes();
    if (odometry) c.set_odometry(0.0, 0.4);
    c.set_stale(0, true);
    c.step(s.data(), 0.25, 0.0);
    return c.remembered_echoes();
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
// The horizon in the controller: one forward sonar (layout 1, 0.18 m ahead) sees a post 0.85 m
// ahead once; odometry then puts the robot 0.3 m nearer in one tick (the post 0.37 m from the sonar:
// blind) and holds it still. Images from the true pose. 2.1 s later (within horizon_s = 3 s) the
// remembered post holds the robot in OA (kept at its rising edge's amplitude, below T_CA); 3.6 s
// later it is forgotten and the robot drives on at the input.
TEST(EchoMemory, TheHorizonForgetsAPostInTheBlindRange) {
  auto run = [](int ticks) {
    ControllerParams params;
    params.memory.approach_gain_exponent = 0.0;  // the amplitudes as recorded (the gain has its own test)
    params.memory.horizon_s = 3.0;               // 30 ticks
    return post_into_the_blind_range(params, ticks);
  };
  const auto [early, early_held] = run(20);
  EXPECT_GT(early_held, 0u);
  EXPECT_EQ(early.layer, ActiveLayer::obstacle_avoidance);
  const auto [gone, gone_held] = run(35);
  EXPECT_EQ(gone_held, 0u);
  EXPECT_EQ(gone.layer, ActiveLayer::input);
  EXPECT_NEAR(gone.v_m_s, 0.3, 1e-9);
}

// The approach gain: a remembered echo counts as (seen range / range now)^n x its amplitude, both
// ranges from the sensor that saw it (plain geometry here), at most 8; 1 when off or when the sensor
// is unknown.
TEST(EchoMemory, TheApproachGainScalesAnEchoByItsRangeRatioFromItsSensor) {
  const ControllerRegions regions = default_regions(RegionGeometry{});
  const Eigen::Vector2d sensor(0.18, 0.0), seen(0.6, 0.1);
  const double seen_range_m = (seen - sensor).norm();
  const double now_range_m = (Eigen::Vector2d(0.3, 0.1) - sensor).norm();  // after 0.3 m straight on
  auto peak_after = [&](double exponent, bool known_sensor, double travel_m = 0.3) {
    EchoMemoryParams p = on();
    p.approach_gain_exponent = exponent;
    EchoMemory mem(p);
    if (known_sensor)
      mem.add(seen, 0.06f, static_cast<float>(seen_range_m), sensor);
    else
      mem.add(seen, 0.06f);
    mem.predict(travel_m / 0.1, 0.0, 0.1);
    EXPECT_NEAR(mem.echoes().front().position_m.x(), 0.6 - travel_m, 1e-12);
    RegionSums ca;
    mem.add_to(regions.ca, ca);
    EXPECT_EQ(ca.remembered, 1u);
    return ca.peak;
  };
  const double ratio = seen_range_m / now_range_m;  // 0.432 / 0.156 = 2.77
  EXPECT_NEAR(peak_after(0.0, true), 0.06, 1e-7) << "off: the amplitude as seen";
  EXPECT_NEAR(peak_after(1.0, true), 0.06 * ratio, 1e-6);
  EXPECT_NEAR(peak_after(2.0, true), 0.06 * ratio * ratio, 1e-6);
  // 0.02 m further on the range is 0.141 m: a factor (0.432 / 0.141)^2 = 9.3, capped at 8.
  ASSERT_GT(std::pow(seen_range_m / (Eigen::Vector2d(0.28, 0.1) - sensor).norm(), 2.0), 8.5);
  EXPECT_NEAR(peak_after(2.0, true, 0.32), 0.06 * 8.0, 1e-6) << "at most 8";
  EXPECT_NEAR(peak_after(2.0, false), 0.06, 1e-7) << "no sensor recorded: no gain";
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
  for (const double exponent : {-0.5, 2.5, std::nan("")}) {
    EchoMemoryParams p;
    p.approach_gain_exponent = exponent;
    try {
      p.validate();
      ADD_FAILURE() << exponent << " accepted";
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("approach_gain_exponent"), std::string::npos) << e.what();
    }
  }
}
}  // namespace
}  // namespace afnav
