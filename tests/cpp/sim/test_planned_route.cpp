// Planned routes: RoutePlanner's routes against hand-built grids (the shortest way round a wall,
// blocked and unreachable goals), and the closed loop with planned guidance reaching a waypoint
// behind a wall that the straight line runs into, where the waypoint guidance alone does not.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "afnav/control/error.hpp"
#include "afnav/sim/loop/closed_loop.hpp"
#include "afnav/sim/loop/route_planner.hpp"

using namespace afnav::sim;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// A 10 x 10 m grid of 0.1 m cells, cost 1, with a wall x in [4.9, 5.1], y < 8 (blocked).
RouteGrid wall_grid() {
  RouteGrid g;
  g.cell_m = 0.1;
  g.nx = g.ny = 100;
  g.costs.assign(100 * 100, 1.0);
  for (int r = 0; r < 80; ++r)
    for (int c = 49; c <= 50; ++c) g.costs[r * 100 + c] = kInf;
  return g;
}

double length(const std::vector<Eigen::Vector2d>& route) {
  double s = 0.0;
  for (std::size_t i = 1; i < route.size(); ++i) s += (route[i] - route[i - 1]).norm();
  return s;
}
}  // namespace

TEST(RoutePlanner, GoesRoundAWallTheShortWay) {
  const RoutePlanner p(wall_grid());
  const Eigen::Vector2d a(2.0, 2.0), b(8.0, 2.0);
  const auto route = p.plan(a, b);
  ASSERT_GE(route.size(), 2u);
  EXPECT_EQ(route.front(), a);
  EXPECT_EQ(route.back(), b);
  // Round the wall's free end at (5, 8): at least the two straight legs to it, at most 8.3 %
  // longer (an 8-connected grid path's worst heading, 22.5 degrees) plus a few cells.
  const double taut = (Eigen::Vector2d(5.0, 8.0) - a).norm() + (b - Eigen::Vector2d(5.0, 8.0)).norm();
  EXPECT_GT(length(route), taut - 0.2);
  EXPECT_LT(length(route), 1.083 * taut + 0.5);
  for (const auto& q : route) EXPECT_FALSE(q.x() > 4.9 && q.x() < 5.1 && q.y() < 8.0) << q.transpose();
}

TEST(RoutePlanner, ABlockedOrUnreachableGoalHasNoRoute) {
  RouteGrid g = wall_grid();
  for (int r = 0; r < 100; ++r) g.costs[r * 100 + 49] = kInf;  // the wall now closes the grid
  const RoutePlanner p(g);
  EXPECT_TRUE(p.plan({2.0, 2.0}, {8.0, 2.0}).empty());   // unreachable
  EXPECT_TRUE(p.plan({2.0, 2.0}, {4.95, 2.0}).empty());  // in the wall
  EXPECT_TRUE(p.plan({2.0, 2.0}, {20.0, 2.0}).empty());  // off the grid
  EXPECT_FALSE(p.plan({4.95, 2.0}, {2.0, 2.0}).empty());  // a start in the wall may leave it
}

TEST(RoutePlanner, BadGridsNameTheField) {
  RouteGrid g = wall_grid();
  g.costs.pop_back();
  EXPECT_THROW(RoutePlanner{g}, afnav::InvalidArgument);
  g = wall_grid();
  g.costs[7] = 0.0;
  try {
    RoutePlanner{g};
    FAIL();
  } catch (const afnav::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("costs[7]"), std::string::npos) << e.what();
  }
  g = wall_grid();
  g.cell_m = 0.0;
  EXPECT_THROW(RoutePlanner{g}, afnav::InvalidArgument);
}

namespace {
// A wall x = 5, y in [-3, 3] between the start and the waypoint, open above and below.
LoopSetup wall_setup() {
  LoopSetup s;
  StaticWall w;
  w.segment.a_m = {5.0, -3.0};
  w.segment.b_m = {5.0, 3.0};
  s.world.walls = {w};
  s.start_zone = StartZone{0.0, 0.2, -0.1, 0.1, -0.1, 0.1, 0.05};
  s.waypoints_m = {{8.0, 0.0}};
  s.loop.timeout_s = 90.0;
  return s;
}

// The route costs of wall_setup for the robot's disc: cells within 0.3 m of the wall blocked.
RouteGrid wall_route_grid() {
  RouteGrid g;
  g.cell_m = 0.05;
  g.x0_m = -2.0;
  g.y0_m = -6.0;
  g.nx = 260;
  g.ny = 240;
  g.costs.assign(static_cast<std::size_t>(g.nx) * g.ny, 1.0);
  for (int r = 0; r < g.ny; ++r)
    for (int c = 0; c < g.nx; ++c) {
      const double x = g.x0_m + (c + 0.5) * g.cell_m, y = g.y0_m + (r + 0.5) * g.cell_m;
      const double dy = std::max(0.0, std::abs(y) - 3.0);
      if (std::hypot(x - 5.0, dy) < 0.3) g.costs[static_cast<std::size_t>(r) * g.nx + c] = kInf;
    }
  return g;
}
}  // namespace

TEST(PlannedRoute, ReachesAWaypointBehindAWallTheStraightLineRunsInto) {
  InputPolicy policy;
  LoopSetup sparse = wall_setup();
  sparse.guidance.detour_after_s = 1e9;  // the waypoint law alone, no detours
  const RunResult blocked = run_closed_loop(sparse, 1, nullptr, policy);
  EXPECT_EQ(blocked.outcome, Outcome::kTimeout);  // it drives into the wall and stays there
  EXPECT_FALSE(blocked.collisions.empty());

  LoopSetup planned = sparse;
  planned.route_grid = wall_route_grid();
  const RunResult r = run_closed_loop(planned, 1, nullptr, policy);
  EXPECT_EQ(r.outcome, Outcome::kReached);
  EXPECT_TRUE(r.collisions.empty());
  EXPECT_GE(r.route_plans, 1);
  EXPECT_GT(r.min_clearance_m, 0.05);
  // It went round an end of the wall (|y| > 3 at x = 5).
  bool round = false;
  for (std::size_t k = 0; k < r.x_m.size(); ++k) round |= std::abs(r.x_m[k] - 5.0) < 0.2 && std::abs(r.y_m[k]) > 3.0;
  EXPECT_TRUE(round);
  EXPECT_EQ(blocked.route_plans, 0);
}
