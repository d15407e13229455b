// RouteFollower against geometry: a unicycle driven by its commands converges onto a straight
// route, keeps to an L within the look-ahead's corner cut, follows a route that turns back on
// itself in order, turns on the spot when facing away, reports off-route and the end; bad routes
// and params name the field.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "afnav/control/angle.hpp"
#include "afnav/control/guidance/route_follower.hpp"
#include "validation_error.hpp"

namespace afnav {
namespace {

struct Pose {
  double x, y, h;
};

// Distance from p to the polyline.
double distance_to(const std::vector<Eigen::Vector2d>& route, const Eigen::Vector2d& p) {
  double best = INFINITY;
  for (std::size_t i = 0; i + 1 < route.size(); ++i) {
    const Eigen::Vector2d a = route[i], e = route[i + 1] - a;
    const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * e - p).norm());
  }
  return best;
}

struct Drive {
  std::vector<Pose> poses;
  std::vector<RouteCommand> commands;
  bool reached = false;
};

// Exact unicycle integration (arcs) of the follower's commands at dt = 0.1 s for at most t_max_s.
Drive drive(RouteFollower& f, Pose p, double t_max_s) {
  Drive d;
  const double dt = 0.1;
  for (int k = 0; k * dt < t_max_s; ++k) {
    const RouteCommand c = f.step(p.x, p.y, p.h);
    d.poses.push_back(p);
    d.commands.push_back(c);
    if (c.at_end) {
      d.reached = true;
      break;
    }
    const double w = c.omega_rad_s, v = c.v_m_s;
    if (std::abs(w) < 1e-12) {
      p.x += v * dt * std::cos(p.h);
      p.y += v * dt * std::sin(p.h);
    } else {
      p.x += v / w * (std::sin(p.h + w * dt) - std::sin(p.h));
      p.y -= v / w * (std::cos(p.h + w * dt) - std::cos(p.h));
    }
    p.h = wrap_angle_rad(p.h + w * dt);
  }
  return d;
}

TEST(RouteFollower, ConvergesOntoAStraightRouteAndStopsAtItsEnd) {
  RouteFollowerParams p;
  RouteFollower f(p);
  f.set_route({{0.0, 0.0}, {10.0, 0.0}});
  const Drive d = drive(f, {0.0, 0.5, 0.0}, 120.0);
  ASSERT_TRUE(d.reached);
  EXPECT_LE(std::hypot(d.poses.back().x - 10.0, d.poses.back().y), p.end_radius_m + 1e-12);
  for (std::size_t k = 0; k < d.poses.size(); ++k) {
    EXPECT_LE(d.commands[k].v_m_s, p.v_max_m_s + 1e-12);
    EXPECT_GE(d.commands[k].v_m_s, 0.0);
    EXPECT_LE(std::abs(d.commands[k].omega_rad_s), p.omega_max_rad_s + 1e-12);
    if (d.poses[k].x > 4.0) EXPECT_LT(std::abs(d.poses[k].y), 0.05) << "x = " << d.poses[k].x;
  }
  // About the route's length at 0.3 m/s, plus the approach and the slow-down at the end.
  EXPECT_LT(d.poses.size() * 0.1, 10.0 / p.v_max_m_s + 10.0);
}

// How far a drive along the L (0,0) -> (5,0) -> (5,5) cut inside its corner (the quadrant x < 5,
// y > 0, where an obstacle the route bends round would stand) and swung out beyond it [m].
struct Corner {
  double inside = 0.0, outside = 0.0;
};
Corner corner_of(const Drive& d, const std::vector<Eigen::Vector2d>& route) {
  Corner c;
  for (const Pose& q : d.poses) {
    if (q.x < 5.0 && q.y > 0.0) c.inside = std::max(c.inside, std::min(5.0 - q.x, q.y));
    else c.outside = std::max(c.outside, distance_to(route, {q.x, q.y}));
  }
  return c;
}

TEST(RouteFollower, CutsTheInsideOfACornerByAtMostMaxCut) {
  RouteFollowerParams p;
  RouteFollower f(p);
  const std::vector<Eigen::Vector2d> route{{0.0, 0.0}, {5.0, 0.0}, {5.0, 5.0}};
  f.set_route(route);
  const Drive d = drive(f, {0.0, 0.0, 0.0}, 120.0);
  ASSERT_TRUE(d.reached);
  double last_progress = 0.0;
  for (std::size_t k = 0; k < d.poses.size(); ++k) {
    EXPECT_GE(d.commands[k].progress_m, last_progress);  // never backwards
    last_progress = d.commands[k].progress_m;
    EXPECT_NEAR(d.commands[k].distance_m, distance_to(route, {d.poses[k].x, d.poses[k].y}), 1e-9);
  }
  const Corner c = corner_of(d, route);
  EXPECT_LE(c.inside, p.max_cut_m);
  EXPECT_GT(c.inside, 0.01);  // it does cut in: the bound is not met trivially
  // Turning at most 0.5 rad/s it swings out beyond the corner, less than a turn radius at full speed.
  EXPECT_LT(c.outside, p.v_max_m_s / p.omega_max_rad_s);
  // Without pulling the carrot in, the 0.6 m look-ahead cuts in further.
  RouteFollowerParams wide = p;
  wide.max_cut_m = 10.0;
  RouteFollower g(wide);
  g.set_route(route);
  EXPECT_GT(corner_of(drive(g, {0.0, 0.0, 0.0}, 120.0), route).inside, c.inside + 0.05);
}

TEST(RouteFollower, FollowsARouteThatTurnsBackOnItselfInOrder) {
  // Out along y = 0 and back along y = 0.8: the way back passes 0.8 m from the way out, closer
  // than the robot's distance to the end; the follower must drive the whole U.
  RouteFollower f;
  const std::vector<Eigen::Vector2d> route{{0.0, 0.0}, {4.0, 0.0}, {4.0, 0.8}, {0.0, 0.8}};
  f.set_route(route);
  const Drive d = drive(f, {0.0, 0.0, 0.0}, 200.0);
  ASSERT_TRUE(d.reached);
  double max_x = 0.0;
  for (const Pose& q : d.poses) max_x = std::max(max_x, q.x);
  EXPECT_GT(max_x, 3.4);  // it went round the far end
  EXPECT_NEAR(d.poses.back().y, 0.8, 0.25);
  EXPECT_NEAR(d.poses.back().x, 0.0, 0.25);
}

TEST(RouteFollower, TurnsOnTheSpotWhenFacingAway) {
  RouteFollowerParams p;
  RouteFollower f(p);
  f.set_route({{0.0, 0.0}, {10.0, 0.0}});
  const RouteCommand c = f.step(0.0, 0.0, kPiRad - 0.1);  // facing almost backwards, carrot ahead on the right
  EXPECT_EQ(c.v_m_s, 0.0);
  EXPECT_DOUBLE_EQ(std::abs(c.omega_rad_s), p.omega_max_rad_s);
  EXPECT_LT(c.omega_rad_s, 0.0);  // the shorter way round: clockwise (alpha = -(pi - 0.1))
}

TEST(RouteFollower, ReportsOffRouteAndTheEnd) {
  RouteFollowerParams p;
  p.off_route_m = 1.0;
  p.search_window_m = 3.0;
  RouteFollower near(p);
  near.set_route({{0.0, 0.0}, {10.0, 0.0}});
  RouteCommand c = near.step(0.5, 0.9, 0.0);
  EXPECT_FALSE(c.off_route);
  EXPECT_NEAR(c.distance_m, 0.9, 1e-12);
  EXPECT_NEAR(c.progress_m, 0.5, 1e-12);
  // Pushed off sideways and ahead: the closest point is searched within 3 m ahead of the
  // progress only, so it is (3.5, 0), and the robot is off the route.
  c = near.step(5.0, 3.0, 0.0);
  EXPECT_TRUE(c.off_route);
  EXPECT_NEAR(c.progress_m, 3.5, 1e-12);
  EXPECT_NEAR(c.distance_m, std::hypot(1.5, 3.0), 1e-12);
  // Far ahead on the route itself: still off it, as seen from the window (the caller plans again).
  c = near.step(9.9, 0.0, 0.0);
  EXPECT_NEAR(c.progress_m, 6.5, 1e-12);
  EXPECT_TRUE(c.off_route);
  RouteFollower g;
  g.set_route({{0.0, 0.0}, {2.0, 0.0}});
  c = g.step(1.9, 0.05, 0.0);
  EXPECT_TRUE(c.at_end);
  EXPECT_EQ(c.v_m_s, 0.0);
  EXPECT_EQ(c.omega_rad_s, 0.0);
  RouteFollower none;
  c = none.step(0.0, 0.0, 0.0);
  EXPECT_TRUE(c.at_end);
  EXPECT_EQ(c.v_m_s, 0.0);
}

TEST(RouteFollower, PointAtWalksTheArcLength) {
  RouteFollower f;
  f.set_route({{0.0, 0.0}, {3.0, 0.0}, {3.0, 4.0}});
  EXPECT_DOUBLE_EQ(f.length_m(), 7.0);
  EXPECT_TRUE(f.point_at(1.5).isApprox(Eigen::Vector2d(1.5, 0.0)));
  EXPECT_TRUE(f.point_at(5.0).isApprox(Eigen::Vector2d(3.0, 2.0)));
  EXPECT_TRUE(f.point_at(-1.0).isApprox(Eigen::Vector2d(0.0, 0.0)));
  EXPECT_TRUE(f.point_at(99.0).isApprox(Eigen::Vector2d(3.0, 4.0)));
}

TEST(RouteFollower, BadRoutesAndParamsNameTheField) {
  RouteFollower f;
  EXPECT_THROW(f.set_route({{0.0, 0.0}}), InvalidArgument);
  EXPECT_THROW(f.set_route({{0.0, 0.0}, {0.0, 0.0}}), InvalidArgument);
  EXPECT_THROW(f.set_route({{0.0, 0.0}, {NAN, 1.0}}), InvalidArgument);
  try {
    f.set_route({{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.0}});
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("points_m[2]"), std::string::npos) << e.what();
  }
  RouteFollowerParams p;
  p.look_ahead_m = 0.0;
  EXPECT_NE(test::validation_error(p).find("look_ahead_m"), std::string::npos);
  p = {};
  p.turn_in_place_rad = 4.0;
  EXPECT_NE(test::validation_error(p).find("turn_in_place_rad"), std::string::npos);
  EXPECT_EQ(test::validation_error(RouteFollowerParams{}), "");
  EXPECT_THROW(RouteFollower{p}, InvalidArgument);
  // A non-finite pose: no motion, no throw.
  RouteFollower g;
  g.set_route({{0.0, 0.0}, {1.0, 0.0}});
  const RouteCommand c = g.step(NAN, 0.0, 0.0);
  EXPECT_EQ(c.v_m_s, 0.0);
  EXPECT_EQ(c.omega_rad_s, 0.0);
}

}  // namespace
}  // namespace afnav
