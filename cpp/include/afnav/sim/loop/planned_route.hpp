#pragma once
// The closed loop's planned guidance (guidance.route = "planned"): the robot knows the static floor
// plan (never the agents). To each waypoint it plans a route on the map's cost grid
// (route_planner.hpp) and follows it with afnav::RouteFollower; the waypoint guidance still decides
// which waypoint is next and when one is reached, and steers the last metres to it (within the
// follower's end radius). A new route is planned when the guidance moves on to the next waypoint,
// and when the robot is more than off_route_m from its route (pushed off by the reactive layers),
// at most once every kReplanInterval ticks; with no route (the waypoint unreachable from where the
// robot stands) the waypoint guidance's own command stands.
#include <vector>

#include <Eigen/Core>

#include "afnav/control/guidance/guidance_params.hpp"
#include "afnav/control/guidance/route_follower.hpp"
#include "afnav/control/guidance/waypoint_guidance.hpp"
#include "afnav/sim/loop/route_planner.hpp"

namespace afnav::sim {

class PlannedRoute {
 public:
  static constexpr long kReplanInterval = 10;  // ticks between two plans of one waypoint's route (1 s at 10 Hz)

  // The follower's speed and turn limits are the guidance's.
  PlannedRoute(RouteGrid grid, const GuidanceParams& guidance);
  // At tick `tick`, from the robot's pose: g's (V, omega) replaced by the route's while one to
  // g.waypoint_index is followed. Returns whether they were.
  bool apply(double x_m, double y_m, double heading_rad, const std::vector<Eigen::Vector2d>& waypoints_m, long tick,
             GuidanceOutput& g);
  int plans() const { return plans_; }  // routes planned so far

 private:
  RoutePlanner planner_;
  RouteFollower follower_;
  int route_to_ = -1;     // the waypoint the current route leads to (-1: none)
  long planned_at_ = -1;  // the tick of the last plan
  int plans_ = 0;
};

}  // namespace afnav::sim
