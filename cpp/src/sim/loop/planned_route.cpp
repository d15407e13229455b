#include "afnav/sim/loop/planned_route.hpp"

#include <utility>

namespace afnav::sim {
namespace {
RouteFollowerParams follower_params(const GuidanceParams& g) {
  RouteFollowerParams p;
  p.v_max_m_s = g.v_max_m_s;
  p.omega_max_rad_s = g.omega_max_rad_s;
  if (g.turn_in_place_rad > 0.0) p.turn_in_place_rad = g.turn_in_place_rad;
  return p;
}
}  // namespace

PlannedRoute::PlannedRoute(RouteGrid grid, const GuidanceParams& guidance)
    : planner_(std::move(grid)), follower_(follower_params(guidance)) {}

bool PlannedRoute::apply(double x_m, double y_m, double heading_rad, const std::vector<Eigen::Vector2d>& waypoints_m,
                         long tick, GuidanceOutput& g) {
  if (g.finished || g.waypoint_index < 0 || g.waypoint_index >= static_cast<int>(waypoints_m.size())) return false;
  const bool new_waypoint = route_to_ != g.waypoint_index;
  RouteCommand c;
  bool have = !new_waypoint && follower_.has_route();
  if (have) c = follower_.step(x_m, y_m, heading_rad);
  const bool may_plan = planned_at_ < 0 || tick - planned_at_ >= kReplanInterval;
  if (new_waypoint || ((!have || c.off_route) && may_plan)) {
    std::vector<Eigen::Vector2d> route = planner_.plan({x_m, y_m}, waypoints_m[g.waypoint_index]);
    route_to_ = g.waypoint_index;
    planned_at_ = tick;
    have = route.size() >= 2;
    if (have) {
      follower_.set_route(std::move(route));
      ++plans_;
      c = follower_.step(x_m, y_m, heading_rad);
    } else {
      follower_.clear();
    }
  }
  if (!have || c.at_end) return false;
  g.v_m_s = c.v_m_s;
  g.omega_rad_s = c.omega_rad_s;
  return true;
}

}  // namespace afnav::sim
