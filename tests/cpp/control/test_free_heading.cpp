// Free headings (free_heading.hpp) against exact geometry: a straight wall of points y = -d beside
// the robot blocks the strip along heading theta < 0 exactly when the strip's far corner reaches it,
// L sin|theta| + w cos(theta) >= d; and the guidance's sliding steers to the free heading nearest to
// the waypoint's, keeping the side it chose.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "afnav/control/controller/layer_regions.hpp"
#include "afnav/control/error.hpp"
#include "afnav/control/guidance/free_heading.hpp"
#include "afnav/control/guidance/waypoint_guidance.hpp"

namespace afnav {
namespace {
constexpr double kPi = 3.14159265358979323846;
double deg(double d) { return d * kPi / 180.0; }

std::vector<Eigen::Vector2d> wall_y(double y_m, double x0_m, double x1_m, double spacing_m = 0.005) {
  std::vector<Eigen::Vector2d> w;
  for (double x = x0_m; x <= x1_m + 1e-12; x += spacing_m) w.emplace_back(x, y_m);
  return w;
}
}  // namespace

// The slide's strip is the controller's swept lane: a heading the guidance calls free is one the
// lane (CA, OA) does not refuse. One fact, two defaults: they must agree.
TEST(FreeHeading, TheStripIsTheControllersSweptLane) {
  EXPECT_DOUBLE_EQ(GuidanceParams{}.slide_half_width_m, RegionGeometry{}.half_width_m());
}

TEST(FreeHeading, AWallBesideTheRobotBlocksExactlyTheHeadingsWhoseStripReachesIt) {
  const FreeHeadingParams p;  // L = 0.9 m, w = 0.35 m
  const double d = 0.55;
  const auto wall = wall_y(-d, -3.0, 3.0);
  int checked = 0;
  for (double a = -89.0; a <= 0.0; a += 0.5) {
    const double th = deg(a);
    const double reach = p.look_ahead_m * std::sin(-th) + p.half_width_m * std::cos(th);
    if (std::abs(reach - d) < 0.005) continue;  // within the points' spacing of the boundary
    EXPECT_EQ(heading_free(wall.data(), wall.size(), th, p), reach < d) << a << " deg";
    ++checked;
  }
  EXPECT_GT(checked, 170);
  // Headings away from the wall and straight back are free (the strip starts at the centre).
  EXPECT_TRUE(heading_free(wall.data(), wall.size(), deg(60.0), p));
  EXPECT_TRUE(heading_free(wall.data(), wall.size(), deg(180.0), p));
  EXPECT_TRUE(heading_free(nullptr, 0, 0.0, p));
}

TEST(FreeHeading, NearestFreeHeadingOnEitherSideAndOnThePreferredOne) {
  const FreeHeadingParams p;  // 5 deg steps
  const auto wall = wall_y(-0.55, -3.0, 3.0);
  // Straight into the wall: free from -10 deg (left of it by 80 deg) and from -170 deg (right, by
  // 80 deg; L sin 10 + w cos 10 = 0.50 < 0.55 on both); a tie goes left.
  FreeHeading f = nearest_free_heading(wall.data(), wall.size(), deg(-90.0), 0, p);
  ASSERT_TRUE(f.found);
  EXPECT_NEAR(f.heading_rad, deg(-10.0), 1e-12);
  EXPECT_EQ(f.side, 1);
  f = nearest_free_heading(wall.data(), wall.size(), deg(-90.0), -1, p);
  EXPECT_NEAR(f.heading_rad, deg(-170.0), 1e-12);
  EXPECT_EQ(f.side, -1);
  // A free desired heading is kept whatever the preference.
  f = nearest_free_heading(wall.data(), wall.size(), deg(-5.0), -1, p);
  EXPECT_NEAR(f.heading_rad, deg(-5.0), 1e-12);
  EXPECT_EQ(f.side, 0);
  // The wall's end near the robot: the right side is now nearer; each answer is free and the
  // heading one step nearer the desired one is not.
  const auto end = wall_y(-0.55, 0.3, 3.0);
  const FreeHeading near = nearest_free_heading(end.data(), end.size(), deg(-90.0), 0, p);
  ASSERT_TRUE(near.found);
  EXPECT_EQ(near.side, -1);
  EXPECT_TRUE(heading_free(end.data(), end.size(), near.heading_rad, p));
  EXPECT_FALSE(heading_free(end.data(), end.size(), near.heading_rad + p.step_rad, p));
  EXPECT_EQ(nearest_free_heading(end.data(), end.size(), deg(-90.0), 1, p).side, 1);
}

TEST(FreeHeading, APreferredSideGivesWayWhenTheOtherIsNearerByMoreThanTheMargin) {
  FreeHeadingParams p;  // 5 deg steps
  const auto wall = wall_y(-0.55, -3.0, 3.0);
  // Desired -60 deg, diagonally into the wall: free from -10 deg on the left (50 deg away; -15 deg
  // reaches 0.9 sin 15 + 0.35 cos 15 = 0.57 > 0.55) and from -170 deg on the right (110 deg away).
  EXPECT_NEAR(nearest_free_heading(wall.data(), wall.size(), deg(-60.0), -1, p).heading_rad, deg(-170.0), 1e-12);
  p.switch_margin_rad = deg(45.0);  // the left is nearer by 60 deg: it wins
  FreeHeading f = nearest_free_heading(wall.data(), wall.size(), deg(-60.0), -1, p);
  EXPECT_NEAR(f.heading_rad, deg(-10.0), 1e-12);
  EXPECT_EQ(f.side, 1);
  p.switch_margin_rad = deg(90.0);  // not by more than 90 deg: the preferred side stays
  f = nearest_free_heading(wall.data(), wall.size(), deg(-60.0), -1, p);
  EXPECT_NEAR(f.heading_rad, deg(-170.0), 1e-12);
  EXPECT_EQ(f.side, -1);
  p.switch_margin_rad = -1.0;
  EXPECT_THROW(p.validate(), InvalidArgument);
}

TEST(FreeHeading, SurroundedKeepsTheDesiredHeadingAndSaysSo) {
  std::vector<Eigen::Vector2d> ring;
  for (int k = 0; k < 360; ++k) ring.emplace_back(0.5 * std::cos(deg(k)), 0.5 * std::sin(deg(k)));
  const FreeHeading f = nearest_free_heading(ring.data(), ring.size(), 0.3, 0, FreeHeadingParams{});
  EXPECT_FALSE(f.found);
  EXPECT_DOUBLE_EQ(f.heading_rad, 0.3);
  FreeHeadingParams bad;
  bad.step_rad = 2.0;
  EXPECT_THROW(bad.validate(), InvalidArgument);
  bad = FreeHeadingParams{};
  bad.half_width_m = 0.0;
  EXPECT_THROW(bad.validate(), InvalidArgument);
}

TEST(GuidanceSliding, SteersAlongAWallBetweenTheRobotAndItsWaypointAndKeepsItsSide) {
  // Robot at the origin heading +x; waypoint 5 m to the right (-y), behind a wall at y = -0.55.
  const auto wall = wall_y(-0.55, -3.0, 3.0);
  GuidanceParams p;
  p.detour_after_s = 0.0;
  p.slide_switch_margin_rad = 0.0;  // the side is kept while the heading stays blocked
  p.slide_look_ahead_m = 0.0;  // off
  WaypointGuidance plain({{0.0, -5.0}}, p);
  p.slide_look_ahead_m = 0.9;
  WaypointGuidance slide({{0.0, -5.0}}, p);
  GuidanceOutput a, b;
  for (int k = 0; k < 30; ++k) {
    a = plain.step(0.0, 0.0, 0.0, 0.1, wall.data(), wall.size());  // sliding off: the points are ignored
    b = slide.step(0.0, 0.0, 0.0, 0.1, wall.data(), wall.size());
  }
  EXPECT_EQ(a.slide_side, 0);
  EXPECT_NEAR(a.v_m_s, 0.0, 1e-12) << "bearing -90 deg: the law turns on the spot";
  EXPECT_EQ(b.slide_side, 1);
  // alpha = -10 deg: V = min(0.3, gamma s cos alpha) = 0.3, omega = k alpha + V sin(alpha) / e.
  EXPECT_NEAR(b.v_m_s, 0.3, 1e-12);
  EXPECT_NEAR(b.omega_rad_s, p.k_1_s * deg(-10.0) + 0.3 * std::sin(deg(-10.0)) / 5.0, 1e-9);
  // The wall now ends near the robot, so the right side is nearer; the guidance keeps sliding left.
  const auto end = wall_y(-0.55, 0.3, 3.0);
  EXPECT_EQ(slide.step(0.0, 0.0, 0.0, 0.1, end.data(), end.size()).slide_side, 1);
  // Once the waypoint's heading is free, no sliding; a new start picks afresh.
  EXPECT_EQ(slide.step(0.0, 0.0, 0.0, 0.1, nullptr, 0).slide_side, 0);
  EXPECT_EQ(slide.step(0.0, 0.0, 0.0, 0.1, end.data(), end.size()).slide_side, -1);
  GuidanceParams bad;
  bad.slide_look_ahead_m = -1.0;
  EXPECT_THROW(bad.validate(), InvalidArgument);
}

}  // namespace afnav
