#pragma once
// Waypoint guidance for a differential-drive (unicycle) robot: the polar-coordinate steering law of
// M. Aicardi, G. Casalino, A. Bicchi and A. Balestrino, "Closed loop steering of unicycle-like
// vehicles via Lyapunov techniques", IEEE Robotics & Automation Magazine 2(1):27-35, 1995, with no
// terminal orientation (h = 0), driven through a list of waypoints with an acceptance radius:
//
//   e     = distance to the current waypoint,  alpha = bearing of the waypoint - heading (wrapped)
//   V     = min(V_max, gamma * s * cos(alpha))   (0 when cos(alpha) < 0: turn on the spot)
//   omega = k * alpha + V * sin(alpha) / e
//
// where s = e plus the length of the rest of the waypoint polyline (so that the robot only slows
// down for the last waypoint). With this omega the bearing error obeys d(alpha)/dt = -k alpha
// whatever V is, until omega saturates; V is further capped so that V sin|alpha| / e stays within
// half the turn-rate limit (no orbiting round a waypoint). Both outputs are clipped to the limits,
// then rate-limited by the acceleration limits. See docs/world.md.
//
// afnav::control: Eigen and the standard library only; step() allocates nothing and never throws.
#include <vector>

#include <Eigen/Core>

#include "afnav/control/guidance/guidance_params.hpp"

namespace afnav {

struct GuidanceOutput {
  double v_m_s = 0.0;        // V_i [m/s]
  double omega_rad_s = 0.0;  // omega_i [rad/s], > 0 turns left
  int waypoint_index = 0;    // the waypoint now steered to (== count when finished)
  int reached_count = 0;     // waypoints reached so far
  bool finished = false;     // the last waypoint has been reached
};

class WaypointGuidance {
 public:
  // Throws afnav::InvalidArgument for invalid params, no waypoints or a non-finite one.
  WaypointGuidance(std::vector<Eigen::Vector2d> waypoints_m, const GuidanceParams& params = {});

  // One guidance tick of dt_s [s] from the robot's pose (world frame). Advances past every waypoint
  // within the acceptance radius, then applies the law. After the last one: V = omega = 0
  // (approached within the acceleration limits).
  GuidanceOutput step(double x_m, double y_m, double heading_rad, double dt_s);

  void reset();  // back to the first waypoint, outputs at rest
  const std::vector<Eigen::Vector2d>& waypoints_m() const { return waypoints_; }
  const GuidanceParams& params() const { return params_; }
  int current_index() const { return index_; }
  bool finished() const { return index_ >= static_cast<int>(waypoints_.size()); }

 private:
  std::vector<Eigen::Vector2d> waypoints_;
  std::vector<double> rest_length_m_;  // polyline length from waypoint i to the last one [m]
  GuidanceParams params_;
  int index_ = 0;
  double v_m_s_ = 0.0;
  double omega_rad_s_ = 0.0;
};

}  // namespace afnav
