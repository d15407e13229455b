// The arc guard (arc_guard.hpp): the free arc length against a brute-force walk along the arc, the
// guarded speed in hand-built situations, and in the controller a remembered person beside the
// robot that none of the straight regions covers, with the input turning into it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "afnav/control/controller/arc_guard.hpp"
#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/control/error.hpp"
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

TEST(ArcGuard, AnOldEchoKeepsTheRobotFartherOffByItsAge) {
  // A point 0.8 m ahead: with the 0.23 m disc 0.57 m free, so 0.3 m/s passes. Seen 0.4 s ago with
  // age_speed 0.5 m/s it counts 0.2 m nearer: 0.37 m free, still >= 0.3. Seen 1 s ago the margin
  // is capped at 0.3 m: 0.27 m free, and of 0.3, 0.27, ... the first with V x 1 s <= 0.27 is 0.27.
  ArcGuardParams p;
  p.age_speed_m_s = 0.5;
  p.age_margin_max_m = 0.3;
  p.age_band_kept_only = false;
  const double r = 0.2;
  RememberedEcho e = echo_at(0.8, 0.0);
  e.age_s = 0.4f;
  EXPECT_DOUBLE_EQ(guard_speed({e}, 0.3, 0.0, r, p).v_m_s, 0.3);
  e.age_s = 1.0f;
  GuardedSpeed g = guard_speed({e}, 0.3, 0.0, r, p);
  EXPECT_NEAR(g.v_m_s, 0.27, 1e-12);
  EXPECT_TRUE(g.limited);
  // 0.6 m ahead, 2 s old: 0.6 - 0.23 - 0.3 = 0.07 m free: 0.06 m/s. Fresh (age 0): 0.37 m free.
  e = echo_at(0.6, 0.0);
  e.age_s = 2.0f;
  EXPECT_NEAR(guard_speed({e}, 0.3, 0.0, r, p).v_m_s, 0.06, 1e-12);
  // By default only an echo the edge band kept counts its age.
  ArcGuardParams band = p;
  band.age_band_kept_only = true;
  EXPECT_DOUBLE_EQ(guard_speed({e}, 0.3, 0.0, r, band).v_m_s, 0.3);
  e.band_kept = true;
  EXPECT_NEAR(guard_speed({e}, 0.3, 0.0, r, band).v_m_s, 0.06, 1e-12);
  e.age_s = 0.0f;
  EXPECT_DOUBLE_EQ(guard_speed({e}, 0.3, 0.0, r, p).v_m_s, 0.3);
  e.band_kept = false;
  // The margin widens the swept band too: 0.4 m to the side, 2 s old, blocks a straight drive
  // (0.4 < 0.23 + 0.3) that a fresh echo there leaves clear; with age_speed 0 the age is ignored.
  e = echo_at(0.5, 0.4);
  e.age_s = 2.0f;
  EXPECT_LT(guard_speed({e}, 0.3, 0.0, r, p).v_m_s, 0.3);
  p.age_speed_m_s = 0.0;
  EXPECT_DOUBLE_EQ(guard_speed({e}, 0.3, 0.0, r, p).v_m_s, 0.3);
}

// A person (a disc of radius 0.25 m) stands at C = (0.6, 0.15) m. The sonar heard it earlier from
// its left, so the one echo the memory holds is the point of it nearest the sensor then,
// p = C + 0.25 (0, 1) = (0.6, 0.4), seen along look = (0, -1). Alone, p is 0.4 m beside the straight
// path and leaves it clear for the 0.23 m disc; the person's near side blocks it. With
// object_radius_m = 0.25 the guard keeps the robot off the disc beyond p, which is the person:
// the free length is that of a walk of the robot's disc against the person's outline.
TEST(ArcGuard, TheObjectRadiusKeepsTheRobotOffTheReflectorBeyondAnEcho) {
  const double r = 0.2, person_m = 0.25;
  const Eigen::Vector2d centre(0.6, 0.15), look(0.0, -1.0);
  RememberedEcho e = echo_at(centre.x() - person_m * look.x(), centre.y() - person_m * look.y());
  e.look = look;
  ArcGuardParams p;  // the point alone
  EXPECT_DOUBLE_EQ(guard_speed({e}, 0.3, 0.0, r, p).v_m_s, 0.3);
  ArcGuardParams object = p;
  object.object_radius_m = person_m;
  // The robot's 0.23 m disc touches the person's outline when its centre comes within 0.48 m of C.
  const double walked = walked_free_length(centre, 0.0, r + p.margin_m + person_m, 1.0, 1e-5);
  EXPECT_NEAR(walked, 0.6 - std::sqrt(0.48 * 0.48 - 0.15 * 0.15), 1e-4);
  GuardedSpeed g = guard_speed({e}, 0.3, 0.0, r, object);
  EXPECT_TRUE(g.limited);
  EXPECT_LE(g.v_m_s * object.horizon_s, walked);       // what it keeps free is free
  EXPECT_GT((g.v_m_s + 0.03) * object.horizon_s, walked);  // and the next step up is not
  // Turning right, away from the person, at omega = -1 rad/s: the guarded V's own arc is clear by
  // the walk, and it is faster than straight on, since the arc bends off the person.
  const GuardedSpeed right = guard_speed({e}, 0.3, -1.0, r, object);
  EXPECT_GE(walked_free_length(centre, -1.0 / right.v_m_s, 0.48, 1.0, 1e-5), right.v_m_s * object.horizon_s - 1e-5);
  EXPECT_GT(right.v_m_s, g.v_m_s);
  // A sharp turn right at omega = -3 rad/s (0.1 m radius at 0.3 m/s) never comes near it.
  EXPECT_DOUBLE_EQ(guard_speed({e}, 0.3, -3.0, r, object).v_m_s, 0.3);
  // A wall seen face-on: the echo 0.5 m ahead, seen straight ahead. The disc lies behind it, so the
  // free length is the point's own, 0.5 - 0.23 = 0.27 m: V = 0.27 m/s either way.
  RememberedEcho wall = echo_at(0.5, 0.0);
  wall.look = {1.0, 0.0};
  EXPECT_NEAR(guard_speed({wall}, 0.3, 0.0, r, p).v_m_s, 0.27, 1e-12);
  EXPECT_NEAR(guard_speed({wall}, 0.3, 0.0, r, object).v_m_s, 0.27, 1e-12);
  // An echo whose sensor is unknown (look zero) counts as the point alone.
  e.look = Eigen::Vector2d::Zero();
  EXPECT_DOUBLE_EQ(guard_speed({e}, 0.3, 0.0, r, object).v_m_s, 0.3);
}

// The look direction is fixed in the world: the robot turning by 90 degrees turns it in the robot
// frame with the echo itself, and an echo whose range from the sensor is unknown has none.
TEST(ArcGuard, AnEchosLookDirectionTurnsWithTheWorld) {
  EchoMemoryParams mp;
  mp.horizon_s = 10.0;
  EchoMemory memory(mp);
  memory.add({1.0, 0.3}, 1.f, 0.9f, Eigen::Vector2d(0.1, 0.3));  // seen 0.9 m straight ahead of a sensor at (0.1, 0.3)
  memory.add({0.8, 0.0}, 1.f);                                    // range unknown
  ASSERT_EQ(memory.echoes().size(), 2u);
  EXPECT_NEAR(memory.echoes()[0].look.x(), 1.0, 1e-12);
  EXPECT_NEAR(memory.echoes()[0].look.y(), 0.0, 1e-12);
  EXPECT_EQ(memory.echoes()[1].look.squaredNorm(), 0.0);
  memory.predict(0.0, M_PI / 2.0, 1.0);  // a quarter turn left on the spot
  const RememberedEcho& e = memory.echoes()[0];
  EXPECT_NEAR(e.position_m.x(), 0.3, 1e-9);  // (1.0, 0.3) turned by -90 degrees
  EXPECT_NEAR(e.position_m.y(), -1.0, 1e-9);
  EXPECT_NEAR(e.look.x(), 0.0, 1e-9);
  EXPECT_NEAR(e.look.y(), -1.0, 1e-9);
}

TEST(ArcGuard, ParamsValidateNameTheField) {
  ArcGuardParams p;
  p.speed_steps = 0;
  try {
    p.validate();
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("speed_steps"), std::string::npos) << e.what();
  }
  p = ArcGuardParams{};
  p.margin_m = -0.01;
  EXPECT_THROW(p.validate(), InvalidArgument);
  p = ArcGuardParams{};
  p.horizon_s = std::nan("");
  EXPECT_THROW(p.validate(), InvalidArgument);
  p = ArcGuardParams{};
  p.age_speed_m_s = -0.5;
  EXPECT_THROW(p.validate(), InvalidArgument);
  p = ArcGuardParams{};
  p.age_margin_max_m = std::nan("");
  EXPECT_THROW(p.validate(), InvalidArgument);
  for (const double bad : {-0.1, 1.5, std::nan("")}) {
    p = ArcGuardParams{};
    p.object_radius_m = bad;
    try {
      p.validate();
      FAIL() << bad;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("object_radius_m"), std::string::npos) << e.what();
    }
  }
  ControllerParams c;
  c.guard.speed_steps = -3;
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
    EXPECT_GT(c.memory().size(), 0u) << "the post was recorded";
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
