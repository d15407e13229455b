// The arc guard (arc_guard.hpp): the free arc length against a brute-force walk along the arc, the
// guarded speed in hand-built situations, and in the controller a remembered person beside the
// robot that none of the straight regions covers, with the input turning into it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/control/error.hpp"
#include "control/controller/arc_guard.hpp"
#include "control/controller/echo_memory.hpp"
#include "test_controller_scene.hpp"

namespace afnav {
namespace {
using test::render_scene;
using test::table1_layout;

// The first arc length at which the disc's centre, walked along the arc in steps of ds, comes within
// radius of p; max_m if it never does. The centre at s: (sin(k s) / k, (1 - cos(k s)) / k).
double walked_free_length(const Eigen::Vector2d& p, double k, double radius, double max_m, double ds) {
  for (double s = 0.0; s <= max_m; s += ds) {
    const Eigen::Vector2d c = std::abs(k) < 1e-12 ? Eigen::Vector2d(s, 0.0)
                                                 : Eigen::Vector2d(std::sin(k * s) / k, (1.0 - std::cos(k * s)) / k);
    if ((c - p).norm() <= radius) return s;
  }
  return max_m;
}

RememberedEcho echo_at(double x_m, double y_m) {
  RememberedEcho e;
  e.position_m = {x_m, y_m};
  e.amplitude = 1.f;
  return e;
}

TEST(ArcGuard, FreeArcLengthMatchesAWalkAlongTheArc) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-1.2, 1.2), curvature(-4.0, 4.0);
  const double radius = 0.23, max_m = 1.5, ds = 1e-4;
  int blocked = 0, tested = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector2d p(coord(rng), coord(rng));
    if (p.norm() <= radius + 1e-3) continue;  // overlapping points: their own test below
    const double k = i % 10 == 0 ? 0.0 : curvature(rng);
    const double exact = free_arc_length_m(p, k, radius, max_m);
    EXPECT_NEAR(exact, walked_free_length(p, k, radius, max_m, ds), 2.0 * ds) << "p = " << p.transpose() << ", k = " << k;
    blocked += exact < max_m ? 1 : 0;
    ++tested;
  }
  EXPECT_GT(blocked, tested / 10) << "the sample includes points the arc runs into";
  EXPECT_LT(blocked, tested) << "and points it misses";
}

TEST(ArcGuard, AnOverlappingPointBlocksOnlyWhenTheCentreMovesTowardsIt) {
  EXPECT_EQ(free_arc_length_m({0.1, 0.05}, 0.0, 0.23, 1.0), 0.0);
  EXPECT_EQ(free_arc_length_m({0.1, 0.05}, 2.0, 0.23, 1.0), 0.0);
  EXPECT_EQ(free_arc_length_m({-0.1, 0.05}, 0.0, 0.23, 1.0), 1.0) << "behind the centre: the disc leaves it";
  EXPECT_EQ(free_arc_length_m({-0.5, 0.0}, 0.0, 0.23, 1.0), 1.0) << "behind, straight";
}

TEST(ArcGuard, GuardedSpeedKeepsTheHorizonsTravelFree) {
  ArcGuardParams p;  // horizon 1 s, margin 0.03 m, 10 steps; robot radius 0.2 m: disc 0.23 m
  const double r = 0.2;
  // A point 0.6 m ahead: 0.37 m free >= 0.3 m/s x 1 s.
  GuardedSpeed g = guard_speed({echo_at(0.6, 0.0)}, 0.3, 0.0, r, p);
  EXPECT_DOUBLE_EQ(g.v_m_s, 0.3);
  EXPECT_FALSE(g.limited);
  // 0.45 m ahead: 0.22 m free; of 0.3, 0.27, 0.24, 0.21 ... the first with V x 1 s <= 0.22 is 0.21.
  g = guard_speed({echo_at(0.45, 0.0)}, 0.3, 0.0, r, p);
  EXPECT_NEAR(g.v_m_s, 0.21, 1e-12);
  EXPECT_TRUE(g.limited);
  // Beside the robot, 0.45 m to the right: clear when driving straight. Turning right at radius
  // 0.3 m about (0, -0.3) the disc first touches it after 1.31 rad, 0.39 m of arc: clear within
  // 1 s at 0.3 m/s, not within 2 s, where V drops to the largest step whose own arc is clear.
  g = guard_speed({echo_at(0.25, -0.45)}, 0.3, 0.0, r, p);
  EXPECT_DOUBLE_EQ(g.v_m_s, 0.3);
  EXPECT_NEAR(free_arc_length_m({0.25, -0.45}, -1.0 / 0.3, r + p.margin_m, 1.0), 0.393, 1e-3);
  EXPECT_DOUBLE_EQ(guard_speed({echo_at(0.25, -0.45)}, 0.3, -1.0, r, p).v_m_s, 0.3);
  ArcGuardParams longer = p;
  longer.horizon_s = 2.0;
  g = guard_speed({echo_at(0.25, -0.45)}, 0.3, -1.0, r, longer);
  EXPECT_LT(g.v_m_s, 0.3);
  EXPECT_TRUE(g.limited);
  if (g.v_m_s > 0.0) {
    EXPECT_GE(free_arc_length_m({0.25, -0.45}, -1.0 / g.v_m_s, r + p.margin_m, 1.0), g.v_m_s * 2.0 - 1e-12);
    const double up = g.v_m_s + 0.03;  // the next step up is blocked
    EXPECT_LT(free_arc_length_m({0.25, -0.45}, -1.0 / up, r + p.margin_m, 1.0), up * 2.0);
  }
  // Turning left, away from it: clear.
  EXPECT_DOUBLE_EQ(guard_speed({echo_at(0.25, -0.45)}, 0.3, 1.0, r, longer).v_m_s, 0.3);
  // Reversing, stopping, and the guard off: unchanged.
  EXPECT_DOUBLE_EQ(guard_speed({echo_at(0.25, 0.0)}, -0.1, 0.0, r, p).v_m_s, -0.1);
  EXPECT_DOUBLE_EQ(guard_speed({echo_at(0.25, 0.0)}, 0.0, 0.5, r, p).v_m_s, 0.0);
  ArcGuardParams off = p;
  off.horizon_s = 0.0;
  EXPECT_DOUBLE_EQ(guard_speed({echo_at(0.45, 0.0)}, 0.3, 0.0, r, off).v_m_s, 0.3);
}

// An echo turns with the robot: a quarter turn left on the spot turns it by -90 degrees in the
// robot frame.
TEST(ArcGuard, AnEchoTurnsWithTheRobot) {
  EchoMemoryParams mp;
  mp.horizon_s = 10.0;
  EchoMemory memory(mp);
  memory.add({1.0, 0.3}, 1.f, 0.9f, Eigen::Vector2d(0.1, 0.3));  // seen 0.9 m straight ahead of a sensor at (0.1, 0.3)
  ASSERT_EQ(memory.echoes().size(), 1u);
  memory.predict(0.0, M_PI / 2.0, 1.0);  // a quarter turn left on the spot
  const RememberedEcho& e = memory.echoes()[0];
  EXPECT_NEAR(e.position_m.x(), 0.3, 1e-9);  // (1.0, 0.3) turned by -90 degrees
  EXPECT_NEAR(e.position_m.y(), -1.0, 1e-9);
}

TEST(ArcGuard, ParamsValidateNameTheField) {
  ArcGuardParams p;
  p.margin_m = -0.01;
  try {
    p.validate();
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("margin_m"), std::string::npos) << e.what();
  }
  p = ArcGuardParams{};
  p.horizon_s = std::nan("");
  EXPECT_THROW(p.validate(), InvalidArgument);
  ControllerParams c;
  c.guard.horizon_s = -1.0;
  EXPECT_THROW(c.validate(), InvalidArgument);
}

// One forward sonar (layout 1, 0.18 m ahead) sees a post at (0.7, -0.45) m; odometry then moves the
// robot 0.45 m on, so the post is at (0.25, -0.45): 0.455 m from the sonar, blind, and 0.45 m to the
// right, outside the 0.35 m half-width of CA's and OA's straight regions. The input turns right at
// radius 0.3 m, into it (0.39 m of arc to contact). With the guard at 2 s V drops; without it the
// robot drives on at the input's speed.
TEST(ArcGuard, TheControllerSlowsATurnIntoARememberedPostBesideIt) {
  auto run = [](double horizon_s) {
    ControllerParams params;
    params.guard.horizon_s = horizon_s;
    LayeredController c(table1_layout(1), PolarGrid{}, params);
    const auto seen = render_scene(c.layout(), c.grid(), {{0.7, -0.45, 0.3}}, 1e-3);
    c.step(seen.data(), 0.0, 0.0);
    EXPECT_GT(c.remembered_echoes().size(), 0u) << "the post was recorded";
    c.set_odometry(4.5, 0.0);  // 0.45 m in the 0.1 s tick
    const auto blind = render_scene(c.layout(), c.grid(), {{0.25, -0.45, 0.3}}, 1e-3);
    return c.step(blind.data(), 0.3, -1.0);
  };
  const ControllerOutput guarded = run(2.0);
  EXPECT_EQ(guarded.layer, ActiveLayer::input) << "no region covers the post";
  EXPECT_TRUE(guarded.arc_guarded);
  EXPECT_LT(guarded.v_m_s, 0.3);
  EXPECT_NEAR(guarded.v_unguarded_m_s, 0.3, 1e-12);
  EXPECT_NEAR(guarded.omega_rad_s, -1.0, 1e-12) << "the turn is kept";
  const ControllerOutput free = run(0.0);
  EXPECT_EQ(free.layer, ActiveLayer::input);
  EXPECT_FALSE(free.arc_guarded);
  EXPECT_NEAR(free.v_m_s, 0.3, 1e-12);
}

}  // namespace
}  // namespace afnav
