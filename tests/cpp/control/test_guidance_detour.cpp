// The guidance's detour: a robot held still in front of its waypoint is steered off the bearing after
// detour_after_s, to the side it is turned to; the detour ends with progress; it switches sides after
// detour_max_s; a robot that keeps making progress never detours.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "afnav/control/error.hpp"
#include "afnav/control/guidance/waypoint_guidance.hpp"

using afnav::GuidanceOutput;
using afnav::GuidanceParams;
using afnav::WaypointGuidance;

namespace {
constexpr double kDt = 0.1;

// Ticks the guidance n times with the robot held at one pose; returns the last output.
GuidanceOutput hold(WaypointGuidance& g, double x, double y, double h, int n) {
  GuidanceOutput o;
  for (int k = 0; k < n; ++k) o = g.step(x, y, h, kDt);
  return o;
}
}  // namespace

TEST(GuidanceDetour, StalledRobotDetoursToTheSideItIsTurnedTo) {
  GuidanceParams p;
  p.detour_after_s = 15.0;  // the tick counts below are for 15 s (the default is shorter), 1.2 rad off
  // Waypoint straight ahead (+x), robot heading slightly left of it (0.1 rad).
  WaypointGuidance g({{5.0, 0.0}}, p);
  // The clock starts at the first tick: 148 more ticks are 14.8 s, not yet; 152 are (float sums aside) past 15 s.
  GuidanceOutput o = hold(g, 0.0, 0.0, 0.1, 149);
  EXPECT_EQ(o.detour_side, 0);
  o = hold(g, 0.0, 0.0, 0.1, 3);
  EXPECT_EQ(o.detour_side, 1);
  // Held long enough for the rate limits to settle: the law now steers to bearing + 1.2 rad, a
  // bearing error of 1.1 rad, so omega_i = k alpha saturates at the turn-rate limit, to the left.
  o = hold(g, 0.0, 0.0, 0.1, 20);
  EXPECT_NEAR(o.omega_rad_s, p.omega_max_rad_s, 1e-12);
  // Mirror: heading right of the bearing detours right.
  WaypointGuidance m({{5.0, 0.0}}, p);
  o = hold(m, 0.0, 0.0, -0.1, 170);
  EXPECT_EQ(o.detour_side, -1);
  EXPECT_NEAR(o.omega_rad_s, -p.omega_max_rad_s, 1e-12);
}

TEST(GuidanceDetour, ProgressEndsTheDetourAndAProgressingRobotNeverDetours) {
  GuidanceParams p;
  p.detour_after_s = 15.0;
  WaypointGuidance g({{5.0, 0.0}}, p);
  ASSERT_EQ(hold(g, 0.0, 0.0, 0.0, 160).detour_side, 1);  // heading error 0 counts as "left"
  // 0.4 m of progress is not enough (detour_progress_m = 0.5), 0.6 m is.
  EXPECT_EQ(hold(g, 0.4, 0.0, 0.0, 1).detour_side, 1);
  EXPECT_EQ(hold(g, 0.6, 0.0, 0.0, 1).detour_side, 0);
  // A robot approaching at 0.1 m/s (0.5 m per 5 s) never detours.
  WaypointGuidance slow({{20.0, 0.0}}, p);
  for (int k = 0; k < 1500; ++k) EXPECT_EQ(slow.step(0.01 * k, 0.0, 0.0, kDt).detour_side, 0) << "tick " << k;
}

TEST(GuidanceDetour, SwitchesSidesAfterMaxTimeAndResetsPerWaypoint) {
  GuidanceParams p;
  p.detour_after_s = 15.0;
  p.detour_max_s = 10.0;
  WaypointGuidance g({{5.0, 0.0}, {5.0, 5.0}}, p);
  ASSERT_EQ(hold(g, 0.0, 0.0, 0.0, 152).detour_side, 1);  // began at tick 151 or 152
  EXPECT_EQ(hold(g, 0.0, 0.0, 0.0, 97).detour_side, 1);   // tick 249: < 10 s of detour
  EXPECT_EQ(hold(g, 0.0, 0.0, 0.0, 4).detour_side, -1);   // tick 253: > 10 s
  // Reaching the waypoint (within 0.4 m) starts the next one with no detour.
  const GuidanceOutput o = hold(g, 4.8, 0.0, 0.0, 1);
  EXPECT_EQ(o.waypoint_index, 1);
  EXPECT_EQ(o.detour_side, 0);
  // Stalled again, a detour of the last waypoint; reaching it ends the detour with the list.
  ASSERT_NE(hold(g, 4.8, 0.0, 0.0, 160).detour_side, 0);
  const GuidanceOutput done = hold(g, 5.0, 4.8, 0.0, 1);
  EXPECT_TRUE(done.finished);
  EXPECT_EQ(done.detour_side, 0);
}

TEST(GuidanceDetour, DisabledByZeroAndValidated) {
  GuidanceParams p;
  p.detour_after_s = 0.0;
  WaypointGuidance g({{5.0, 0.0}}, p);
  EXPECT_EQ(hold(g, 0.0, 0.0, 0.0, 1000).detour_side, 0);
  GuidanceParams bad;
  bad.detour_angle_rad = 2.0;
  EXPECT_THROW(bad.validate(), afnav::InvalidArgument);
  bad = GuidanceParams{};
  bad.detour_progress_m = 0.0;
  EXPECT_THROW(bad.validate(), afnav::InvalidArgument);
  bad = GuidanceParams{};
  bad.detour_after_s = -1.0;
  EXPECT_THROW(bad.validate(), afnav::InvalidArgument);
}

TEST(GuidanceDetour, AFirstDetourTakesTheSideTheRobotIsTurnedToThen) {
  // 14 s turned left of the bearing (heading error -0.6 rad), then spun round by the reactive layers
  // to the right of it (+0.6 rad) for the last second before the detour begins: the moment's side.
  GuidanceParams p;
  p.detour_after_s = 15.0;
  WaypointGuidance g({{5.0, 0.0}}, p);
  hold(g, 0.0, 0.0, 0.6, 140);
  EXPECT_EQ(hold(g, 0.0, 0.0, -0.6, 20).detour_side, -1);  // turned right of the bearing
}

// A wall across the way to the waypoint (+x), from 0.2 m right of the line to 3 m left of it, 0.6 m
// ahead: its free end is on the right, so the slide steers right (-1). The robot is turned left of
// the bearing (heading 0.3 rad), so the turned-to rule would detour left, back along the wall.
// With detour_follows_slide the stalled robot's first detour continues the slide, to the right.
TEST(GuidanceDetour, AFirstDetourFollowsTheSlidesSide) {
  const double heading_rad = 0.3;
  std::vector<Eigen::Vector2d> wall_robot_m;  // the wall's points in the robot frame
  for (double y = -0.2; y <= 3.0 + 1e-9; y += 0.05) {
    const double c = std::cos(heading_rad), s = std::sin(heading_rad);
    wall_robot_m.emplace_back(c * 0.6 + s * y, -s * 0.6 + c * y);
  }
  auto run = [&](bool follows) {
    GuidanceParams p;
    p.detour_follows_slide = follows;
    WaypointGuidance g({{5.0, 0.0}}, p);
    GuidanceOutput first, o;
    const int ticks = static_cast<int>(std::lround(p.detour_after_s / kDt)) + 5;
    for (int k = 0; k < ticks; ++k) {
      o = g.step(0.0, 0.0, heading_rad, kDt, wall_robot_m.data(), wall_robot_m.size());
      if (k == 0) first = o;
    }
    EXPECT_EQ(first.slide_side, -1) << "the waypoint's heading is blocked; the free end is on the right";
    EXPECT_EQ(first.detour_side, 0);
    return o.detour_side;
  };
  EXPECT_EQ(run(false), 1) << "turned left of the bearing: the turned-to side";
  EXPECT_EQ(run(true), -1) << "the slide's side";
  // With no obstacle the slide never steers, and the turned-to rule decides.
  GuidanceParams p;
  p.detour_follows_slide = true;
  WaypointGuidance g({{5.0, 0.0}}, p);
  EXPECT_EQ(hold(g, 0.0, 0.0, heading_rad, 105).detour_side, 1);
}

// A robot held still by an obstacle across its way (a passing agent: 0.6 m ahead, 0.5 m to each
// side of the line) detours after detour_after_s; once the obstacle has gone the detour goes on
// (it ends on progress or switches side after detour_max_s, not when the way looks free).
TEST(GuidanceDetour, ADetourGoesOnWhenTheObstacleHasGone) {
  std::vector<Eigen::Vector2d> agent_m;
  for (double y = -0.5; y <= 0.5 + 1e-9; y += 0.05) agent_m.emplace_back(0.6, y);
  const std::vector<Eigen::Vector2d> nothing = {{-3.0, 0.0}};  // one point far behind: the way is free
  GuidanceParams p;
  WaypointGuidance g({{5.0, 0.0}}, p);
  GuidanceOutput o;
  const int ticks = static_cast<int>(std::lround(p.detour_after_s / kDt)) + 5;
  for (int k = 0; k < ticks; ++k) o = g.step(0.0, 0.0, 0.0, kDt, agent_m.data(), agent_m.size());
  EXPECT_NE(o.detour_side, 0) << "held still for detour_after_s: a detour";
  EXPECT_NE(g.step(0.0, 0.0, 0.0, kDt, nothing.data(), nothing.size()).detour_side, 0);
}

TEST(GuidanceTurnInPlace, ScalesTheSpeedDownToZeroAboveTheThreshold) {
  // Waypoint far ahead on +x (long path: the Aicardi law alone would drive at full speed); the robot
  // held at headings alpha off the bearing, long enough for the rate limits to settle.
  auto speed = [](double a0, double alpha) {
    GuidanceParams p;
    p.detour_after_s = 0.0;
    p.turn_stall_s = 0.0;  // the robot is held still: this is the ramp alone (test_guidance_stalled_turn.cpp)
    p.turn_in_place_rad = a0;
    WaypointGuidance g({{100.0, 0.0}}, p);
    return hold(g, 0.0, 0.0, -alpha, 30).v_m_s;
  };
  EXPECT_NEAR(speed(0.0, 1.2), 0.3, 1e-12);    // off: 0.5 x 100 x cos(1.2) > 0.3
  EXPECT_NEAR(speed(1.2, 1.2), 0.0, 1e-12);    // at a0: turn on the spot
  EXPECT_NEAR(speed(1.2, 1.3), 0.0, 1e-12);
  EXPECT_NEAR(speed(1.2, 0.9), 0.3 * 0.5, 1e-9);  // (1.2 - 0.9) / 0.6
  EXPECT_NEAR(speed(1.2, 0.5), 0.3, 1e-12);    // below a0 / 2: full speed
  GuidanceParams bad;
  bad.turn_in_place_rad = 4.0;
  EXPECT_THROW(bad.validate(), afnav::InvalidArgument);
}
