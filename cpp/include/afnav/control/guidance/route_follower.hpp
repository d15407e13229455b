#pragma once
// Following a route (a polyline in the world frame, e.g. planned on the floor plan) with a carrot
// on the path: pure pursuit (R. C. Coulter, "Implementation of the Pure Pursuit Path
// Tracking Algorithm", CMU-RI-TR-92-01, 1992), for a differential-
// drive robot. Each tick:
//
//   s     = arc length of the route's point closest to the robot, searched forward from the last
//           one within search_window_m (progress never runs backwards, a route that passes the
//           same place twice is followed in order)
//   c     = the route's point at arc length s + L (its end when beyond), L = look_ahead_m, shortened
//           (x 0.7 at a time, down to min_look_ahead_m) until no route vertex between s and s + L
//           lies more than max_cut_m from the straight line robot -> c: the robot cuts a corner of
//           its route by at most about max_cut_m
//   alpha = bearing of c - heading (wrapped to [-pi, pi))
//   omega = V 2 sin(alpha) / d, the arc through the carrot d away (pure pursuit), within
//           +-omega_max_rad_s; turning on the spot, k_heading_1_s alpha
//   V     = v_max_m_s cos(alpha), 0 when |alpha| >= turn_in_place_rad (turn on the spot first),
//           at most omega_max_rad_s d / (2 |sin alpha|) (the arc through the carrot, d away, within
//           the turn-rate limit: slow round a corner) and slow_down_1_s x the distance left to the end
//
// It reports how far the robot is from the route (off_route when beyond off_route_m, so the
// caller can plan again) and when it is within end_radius_m of the end.
//
// afnav::control: Eigen and the standard library only; set_route() may allocate, step() does not
// and never throws.
#include <vector>

#include <Eigen/Core>

namespace afnav {

struct RouteFollowerParams {
  double look_ahead_m = 0.6;        // carrot distance along the route ahead of the closest point [m]
  double min_look_ahead_m = 0.15;   // the shortest carrot distance at a sharp corner [m], <= look_ahead_m
  double max_cut_m = 0.1;           // how far the line to the carrot may cut a corner of the route [m]
  double v_max_m_s = 0.3;           // cruise speed [m/s]
  double omega_max_rad_s = 0.5;     // turn-rate limit [rad/s]
  double k_heading_1_s = 1.5;       // turn rate per rad of heading error, turning on the spot [1/s]
  double turn_in_place_rad = 1.2;   // heading error from which V = 0 (turn on the spot) [rad], in (0, pi]
  double slow_down_1_s = 0.5;       // V at most this x the distance left to the end [1/s]
  double off_route_m = 1.0;         // a robot farther than this from the route is off it [m]
  double end_radius_m = 0.25;       // within this of the route's end the route is done [m]
  double search_window_m = 3.0;     // how far ahead of the last closest point the next is searched [m]
  void validate() const;            // throws afnav::InvalidArgument naming the field and value
};

struct RouteCommand {
  double v_m_s = 0.0;             // V [m/s]
  double omega_rad_s = 0.0;       // omega [rad/s], > 0 turns left
  double progress_m = 0.0;        // arc length of the route's point closest to the robot [m]
  double distance_m = 0.0;        // the robot's distance from the route [m]
  bool off_route = false;         // distance_m > off_route_m
  bool at_end = false;            // within end_radius_m of the route's end
};

class RouteFollower {
 public:
  explicit RouteFollower(const RouteFollowerParams& params = {});  // throws for invalid params

  // A new route, from its first point: at least 2 finite points, consecutive ones distinct (throws
  // afnav::InvalidArgument naming the point otherwise). Progress starts at 0.
  void set_route(std::vector<Eigen::Vector2d> points_m);
  void clear();  // no route: step() gives V = omega = 0
  bool has_route() const { return !points_.empty(); }
  double length_m() const { return cum_.empty() ? 0.0 : cum_.back(); }
  const std::vector<Eigen::Vector2d>& route() const { return points_; }

  // One tick from the robot's pose (world frame). Without a route: V = omega = 0, at_end.
  RouteCommand step(double x_m, double y_m, double heading_rad);

  // The route's point at arc length s_m (clamped to the route) [m].
  Eigen::Vector2d point_at(double s_m) const;

 private:
  // How far the route's vertices between arc lengths s0 and s1 lie from the segment r -> c, at most [m].
  double cut_m(const Eigen::Vector2d& r, double s0_m, const Eigen::Vector2d& c, double s1_m) const;
  Eigen::Vector2d carrot(const Eigen::Vector2d& r, double s_m) const;  // the aim point from r at progress s

  RouteFollowerParams p_;
  std::vector<Eigen::Vector2d> points_;
  std::vector<double> cum_;  // arc length at each point [m]
  double progress_m_ = 0.0;
};

}  // namespace afnav
