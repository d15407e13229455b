// The guidance's stalled turn: a robot whose asked turn is held still (heading and position frozen,
// as the reactive layers' correction cancelling the turn does) turns on the spot after turn_stall_s;
// the turn on the spot ends within turn_stall_exit_rad of the bearing, on overshoot, or after
// turn_stall_max_s; a robot that turns as asked, or drives, never stalls.
#include <gtest/gtest.h>

#include <cmath>

#include "afnav/control/error.hpp"
#include "afnav/control/guidance/waypoint_guidance.hpp"

using afnav::GuidanceOutput;
using afnav::GuidanceParams;
using afnav::WaypointGuidance;

namespace {
constexpr double kDt = 0.1;

GuidanceParams params() {
  GuidanceParams p;
  p.detour_after_s = 0.0;  // no detours: the stalled turn alone
  return p;
}

// The ramp's speed at bearing error alpha: 0.3 x clamp((1.2 - |alpha|) / 0.6, 0, 1) (far waypoint).
double ramp_speed(double alpha) { return 0.3 * std::clamp((1.2 - std::abs(alpha)) / 0.6, 0.0, 1.0); }
}  // namespace

TEST(GuidanceStalledTurn, AHeldTurnBecomesATurnOnTheSpotUntilWithinTheExitAngle) {
  const GuidanceParams p = params();
  WaypointGuidance g({{100.0, 0.0}}, p);
  const double alpha = 1.0;  // inside the ramp: V_i = 0.1 m/s, omega_i = min(1.5 x 1.0, 0.5) = 0.5
  GuidanceOutput o;
  // Held still for 1.4 s (the first tick has no previous pose; from the second the asked turn is
  // saturated): not yet stalled, V at the ramp's speed.
  for (int k = 0; k < 15; ++k) o = g.step(0.0, 0.0, -alpha, kDt);
  EXPECT_FALSE(o.stalled_turn);
  EXPECT_NEAR(o.v_m_s, ramp_speed(alpha), 1e-9);
  // From 1.5 s held: turning on the spot; V falls to 0 within the acceleration limit (0.1 / 0.5 s).
  for (int k = 0; k < 3; ++k) o = g.step(0.0, 0.0, -alpha, kDt);
  EXPECT_TRUE(o.stalled_turn);
  for (int k = 0; k < 3; ++k) o = g.step(0.0, 0.0, -alpha, kDt);
  EXPECT_NEAR(o.v_m_s, 0.0, 1e-12);
  EXPECT_NEAR(o.omega_rad_s, 0.5, 1e-12);
  // The robot turns towards the bearing: on the spot while |alpha| > 0.6, driving again within it.
  double heading = -alpha;
  bool left_the_turn = false;
  for (int k = 0; k < 40 && !left_the_turn; ++k) {
    heading += o.omega_rad_s * kDt;
    o = g.step(0.0, 0.0, heading, kDt);
    const double a = -heading;
    if (std::abs(a) > 0.6 + 1e-9) {
      EXPECT_TRUE(o.stalled_turn) << "alpha " << a;
      EXPECT_NEAR(o.v_m_s, 0.0, 1e-12) << "alpha " << a;
    } else {
      EXPECT_FALSE(o.stalled_turn) << "alpha " << a;
      left_the_turn = true;
    }
  }
  EXPECT_TRUE(left_the_turn);
  for (int k = 0; k < 10; ++k) o = g.step(0.0, 0.0, heading, kDt);  // held at <= 0.6: full speed
  EXPECT_NEAR(o.v_m_s, 0.3, 1e-12);
}

TEST(GuidanceStalledTurn, ARobotThatTurnsOrDrivesNeverStalls) {
  const GuidanceParams p = params();
  // A unicycle that does what the guidance asks, from 1.1 rad off: never a stalled turn, and V is
  // the ramp's at every tick (within the acceleration limit of 0.05 m/s per tick).
  WaypointGuidance g({{100.0, 0.0}}, p);
  double x = 0.0, y = 0.0, h = -1.1;
  GuidanceOutput o;
  for (int k = 0; k < 100; ++k) {
    o = g.step(x, y, h, kDt);
    EXPECT_FALSE(o.stalled_turn) << "tick " << k;
    x += o.v_m_s * std::cos(h) * kDt;
    y += o.v_m_s * std::sin(h) * kDt;
    h += o.omega_rad_s * kDt;
  }
  EXPECT_NEAR(o.v_m_s, 0.3, 1e-9);
  // A robot that drives at 0.1 m/s while its heading is held 1.0 rad off (a wall follower whose
  // turn the reactive layers cancel while it makes way): it is not stalled.
  WaypointGuidance d({{100.0, 0.0}}, p);
  for (int k = 0; k < 100; ++k) {
    o = d.step(0.01 * k * std::cos(-1.0), 0.01 * k * std::sin(-1.0), -1.0, kDt);
    EXPECT_FALSE(o.stalled_turn) << "tick " << k;
  }
  // A small asked turn (bearing error 0.15 rad: omega_i 0.225 < half the limit) held still is not a stall.
  WaypointGuidance small({{100.0, 0.0}}, p);
  for (int k = 0; k < 100; ++k) EXPECT_FALSE(small.step(0.0, 0.0, -0.15, kDt).stalled_turn);
}

TEST(GuidanceStalledTurn, EndsAfterTheLongestTimeOrOnOvershootAndIsOffAtZero) {
  GuidanceParams p = params();
  WaypointGuidance g({{100.0, 0.0}}, p);
  // Held still for ever: 1.5 s of stall, then 8 s on the spot, then driving (the ramp) for at least
  // another 1.5 s before the next turn on the spot.
  int first_on = -1, first_off = -1, second_on = -1;
  for (int k = 0; k < 250; ++k) {
    const bool on = g.step(0.0, 0.0, -1.0, kDt).stalled_turn;
    if (on && first_on < 0) first_on = k;
    if (!on && first_on >= 0 && first_off < 0) first_off = k;
    if (on && first_off >= 0 && second_on < 0) second_on = k;
  }
  ASSERT_GE(first_on, 0);
  EXPECT_NEAR((first_off - first_on) * kDt, p.turn_stall_max_s, 1.5 * kDt);
  EXPECT_NEAR((second_on - first_off) * kDt, p.turn_stall_s, 1.5 * kDt);
  // Overshoot: the heading jumps past the bearing while turning on the spot (the error changes sign).
  WaypointGuidance o({{100.0, 0.0}}, p);
  for (int k = 0; k < 20; ++k) o.step(0.0, 0.0, -1.0, kDt);
  ASSERT_TRUE(o.step(0.0, 0.0, -1.0, kDt).stalled_turn);
  EXPECT_FALSE(o.step(0.0, 0.0, 0.8, kDt).stalled_turn);
  // Off.
  p.turn_stall_s = 0.0;
  WaypointGuidance off({{100.0, 0.0}}, p);
  for (int k = 0; k < 100; ++k) EXPECT_FALSE(off.step(0.0, 0.0, -1.0, kDt).stalled_turn);
  // Validated.
  GuidanceParams bad;
  bad.turn_stall_s = -1.0;
  EXPECT_THROW(bad.validate(), afnav::InvalidArgument);
  bad = GuidanceParams();
  bad.turn_stall_exit_rad = 4.0;
  EXPECT_THROW(bad.validate(), afnav::InvalidArgument);
  bad = GuidanceParams();
  bad.turn_stall_rate_rad_s = 0.0;
  EXPECT_THROW(bad.validate(), afnav::InvalidArgument);
}
