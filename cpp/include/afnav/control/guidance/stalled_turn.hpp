#pragma once
// A turn the reactive layers hold still, and the turn on the spot that breaks the hold (an afnav
// addition to the waypoint guidance; docs/world.md, "Stalled turns").
//
// The guidance scales V down to 0 as the bearing error rises to turn_in_place_rad, and the layered
// controller scales OA's, RCF's and the AFF corridor law's corrections by V_i (its
// steering_full_speed_m_s). Together they have an equilibrium just inside turn_in_place_rad: the
// guidance asks for its full turn rate with a V_i of a few cm/s, the correction of an obstacle on the
// side the robot turns to is just as large and opposite, and the robot stands still, 60-70 deg off
// its bearing, until a detour sends it elsewhere (on the office floor: the mouth of corridor B with
// the AGV beside the robot; facing a corridor's wall on a detour). Turning further would cost
// nothing: the robot is round.
//
// StalledTurn watches the pose: when the guidance has asked for at least half its turn-rate limit,
// towards the bearing error, for stall_s, and over that window the heading turned less than
// stall_rate_rad_s x stall_s that way and the robot moved less than stall_speed_m_s x stall_s (net
// changes over the window: the reactive layers' corrections flip from tick to tick), it commits to
// turning on the spot (V_i = 0, so the corrections vanish) until the bearing error is within
// exit_rad, or the error changes sign, or max_s has passed.
//
// afnav::control: the standard library and Eigen only; no allocation; never throws.
#include <Eigen/Core>

namespace afnav {

struct StalledTurnParams {
  double stall_s = 1.5;            // how long a turn must be held still [s], >= 0; 0: off
  double stall_rate_rad_s = 0.1;   // "still": heading rate towards the asked turn below this [rad/s]
  double stall_speed_m_s = 0.05;   // and speed below this [m/s]
  double exit_rad = 0.6;           // the turn on the spot ends within this bearing error [rad]
  double max_s = 8.0;              // and lasts at most this long [s] (a half turn at 0.5 rad/s is 6.3 s)
};

class StalledTurn {
 public:
  // One tick: the pose now, the bearing error (steered-to heading - heading) now, and the turn rate
  // the guidance asked for on the previous tick. Returns true while the robot must turn on the spot.
  bool update(const Eigen::Vector2d& position_m, double heading_rad, double dt_s, double alpha_rad,
              double asked_omega_rad_s, double omega_max_rad_s, const StalledTurnParams& p);
  void reset();
  bool turning() const { return turning_; }

 private:
  bool in_window_ = false;   // the guidance has been asking for a full turn since the window began
  Eigen::Vector2d window_position_m_ = Eigen::Vector2d::Zero();  // pose when the window began
  double window_heading_rad_ = 0.0;
  double window_s_ = 0.0;   // the window's length so far [s]
  bool turning_ = false;
  int side_ = 0;            // sign of the bearing error when the turn began
  double turning_s_ = 0.0;  // time since the turn began [s]
};

}  // namespace afnav
