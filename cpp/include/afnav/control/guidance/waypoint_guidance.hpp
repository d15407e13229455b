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
// Detours: sparse waypoints put walls between the robot and its waypoint, where the reactive layers
// hold the robot still (a local minimum of guidance + avoidance). When the distance to the waypoint
// has not fallen by detour_progress_m for detour_after_s, the law steers to a bearing rotated by
// detour_angle_rad (a spiral towards the waypoint that runs along the obstacle while the reactive
// layers keep the robot off it) until the distance is detour_progress_m below where the detour
// began; a detour that lasts detour_max_s switches to the other side.
//
// afnav additions before the law (docs/world.md): given the controller's obstacle points, alpha is
// replaced by the nearest free heading when the waypoint's (or the detour's) heading is blocked
// (sliding, free_heading.hpp); and V is scaled down to 0 as |alpha| rises from turn_in_place_rad / 2
// to turn_in_place_rad (turn on the spot before driving); and V is 0 while a turn the reactive
// layers held still is carried through on the spot (stalled_turn.hpp).
//
// afnav::control: Eigen and the standard library only; step() allocates nothing and never throws.
#include <vector>

#include <Eigen/Core>

#include "afnav/control/guidance/free_heading.hpp"
#include "afnav/control/guidance/guidance_params.hpp"
#include "afnav/control/guidance/stalled_turn.hpp"

namespace afnav {

struct GuidanceOutput {
  double v_m_s = 0.0;        // V_i [m/s]
  double omega_rad_s = 0.0;  // omega_i [rad/s], > 0 turns left
  int waypoint_index = 0;    // the waypoint now steered to (== count when finished)
  int reached_count = 0;     // waypoints reached so far
  bool finished = false;     // the last waypoint has been reached
  int detour_side = 0;       // 0: steering at the waypoint; +1 / -1: detouring left / right of it
  int slide_side = 0;        // 0: the (detour's) heading was free or not checked; +1 / -1: sliding left / right of it
  bool stalled_turn = false;  // turning on the spot through a turn the reactive layers held still
};

class WaypointGuidance {
 public:
  // Throws afnav::InvalidArgument for invalid params, no waypoints or a non-finite one.
  WaypointGuidance(std::vector<Eigen::Vector2d> waypoints_m, const GuidanceParams& params = {});

  // One guidance tick of dt_s [s] from the robot's pose (world frame). Advances past every waypoint
  // within the acceptance radius, then applies the law. After the last one: V = omega = 0
  // (approached within the acceleration limits).
  GuidanceOutput step(double x_m, double y_m, double heading_rad, double dt_s);
  // The same, sliding round the obstacles at points_m (n of them, robot frame [m]) when
  // params.slide_look_ahead_m > 0 (free_heading.hpp): steers to the free heading nearest to the
  // waypoint's (or the detour's) heading.
  GuidanceOutput step(double x_m, double y_m, double heading_rad, double dt_s, const Eigen::Vector2d* points_m,
                      std::size_t n_points);

  void reset();  // back to the first waypoint, outputs at rest
  const std::vector<Eigen::Vector2d>& waypoints_m() const { return waypoints_; }
  const GuidanceParams& params() const { return params_; }
  int current_index() const { return index_; }
  int detour_side() const { return detour_side_; }
  bool finished() const { return index_ >= static_cast<int>(waypoints_.size()); }

 private:
  std::vector<Eigen::Vector2d> waypoints_;
  std::vector<double> rest_length_m_;  // polyline length from waypoint i to the last one [m]
  GuidanceParams params_;
  int index_ = 0;
  double v_m_s_ = 0.0;
  double omega_rad_s_ = 0.0;
  // Detour state: the guidance's clock, the last progress, the active detour.
  double t_s_ = 0.0;
  double ref_distance_m_ = 0.0;   // distance at the last progress
  double ref_t_s_ = 0.0;          // time of the last progress
  int detour_side_ = 0;           // 0: none
  int next_side_ = 0;             // side of the next detour of this waypoint (0: the turned-to side)
  double detour_start_m_ = 0.0;   // distance when the detour began
  double detour_t0_s_ = 0.0;
  int progress_index_ = -1;       // the waypoint the progress state belongs to
  int slide_side_ = 0;            // side of the free heading steered to (0: none)
  int last_slide_side_ = 0;       // the side the slide last steered to for this waypoint (0: never)
  StalledTurn stalled_turn_;
  int stalled_turn_index_ = -1;   // the waypoint stalled_turn_'s state belongs to
  void update_detour(double e_m, double heading_error_rad);
};

}  // namespace afnav
