#pragma once
// Parameters of the waypoint guidance (see waypoint_guidance.hpp and docs/world.md).

namespace afnav {

struct GuidanceParams {
  double v_max_m_s = 0.3;                 // speed limit of the guidance output [m/s], > 0
  // Turn-rate limit [rad/s], > 0: half the robot's 1 rad/s by default, so that the reactive layers,
  // which add their corrections to this input within the robot's limit, keep authority over the
  // waypoint's pull (docs/world.md, "Half the turn rate").
  double omega_max_rad_s = 0.5;
  double accel_max_m_s2 = 0.5;            // |dV/dt| limit [m/s^2], > 0
  double angular_accel_max_rad_s2 = 2.0;  // |domega/dt| limit [rad/s^2], > 0
  double acceptance_radius_m = 0.4;       // a waypoint counts as reached within this distance [m], > 0
  double gamma_1_s = 0.5;                 // Aicardi et al. gamma: V = gamma e cos(alpha) [1/s], > 0
  double k_1_s = 1.5;                     // Aicardi et al. k: the bearing error decays as exp(-k t) [1/s], > 0
  // Turn before driving (an afnav addition; 0: the Aicardi law, V ~ cos(alpha), full speed up to
  // nearly 90 deg off when the path ahead is long): V is scaled by clamp((a0 - |alpha|) / (a0 / 2), 0, 1)
  // with a0 = turn_in_place_rad, so the robot turns on the spot while the bearing error is above
  // a0 and reaches full speed below a0 / 2. A robot driving while it turns sweeps its front across
  // what lies beside it, where OA answers by turning it back.
  double turn_in_place_rad = 1.2;  // a0 [rad], in [0, pi]; 0: off (69 deg: full speed within 34 deg)
  // Detour (a Bug-style escape from the local minima of sparse waypoints, docs/world.md "Detours"):
  // when the distance to the current waypoint has not fallen by detour_progress_m for detour_after_s, the
  // guidance steers detour_angle_rad off the waypoint's bearing (first to the side the robot is
  // turned to) until the distance is detour_progress_m below where the detour began; after
  // detour_max_s without that, it detours to the other side. 10 s / 15 s: a robot held in a local
  // minimum tries both sides within 25 s (150 fast-path office runs: 17 failing against 34 with
  // 15 s / 40 s, commit 35267f6; 8 s / 10 s failed more, docs/experiment_log.md "faster detours still").
  double detour_after_s = 10.0;    // no-progress time before a detour [s], > 0; 0 disables detours
  double detour_progress_m = 0.5;  // progress that counts, and that ends a detour [m], > 0
  double detour_angle_rad = 1.2;   // steering offset from the bearing during a detour [rad], in (0, pi/2]
  double detour_max_s = 15.0;      // a detour's longest time before switching sides [s], > 0
  // A first detour goes to the side the slide (below) last steered to for this waypoint, if it did:
  // the slide's side is where the obstacle's free end is nearer in angle, and a robot sliding along
  // a wall makes little progress, so the detour must continue the slide rather than turn it back
  // (office floor: a robot sliding west along the single wall towards its end was detoured east).
  // Falls back to the side the robot is turned to when the slide never steered. false: that rule alone.
  bool detour_follows_slide = true;
  // Sliding round obstacles (free_heading.hpp; docs/world.md "Sliding round obstacles"): given the
  // obstacle points round the robot, steer to the free heading nearest to the waypoint's when that
  // one is blocked.
  double slide_look_ahead_m = 0.9;  // strip length [m], >= 0; 0: off (the waypoint's heading always)
  double slide_half_width_m = 0.35;  // strip half width [m], > 0: the controller's swept lane (RegionGeometry::half_width_m(), tested equal)
  double slide_step_rad = 0.0872664625997164868;  // search step (5 deg) [rad], in (0, pi/2]
  // The kept side gives way to the other when the other's free heading is nearer to the waypoint's
  // by more than this [rad], >= 0; 0: never (the side is kept while the heading stays blocked).
  // 45 deg: 16, 9 and 21 failing runs in three samples of 150 fast-path office runs, against 17
  // and 22 without (commits 830f168, 17ff8c1).
  double slide_switch_margin_rad = 0.785398163397448310;
  // Stalled turns (stalled_turn.hpp; docs/world.md "Stalled turns"): when the guidance has asked for at least half
  // its turn rate for turn_stall_s while, net over that window, the heading turned slower than
  // turn_stall_rate_rad_s that way and the robot moved slower than turn_stall_speed_m_s, it turns
  // on the spot (V = 0, so the reactive layers' speed-scaled corrections vanish) until the bearing
  // error is within turn_stall_exit_rad, the error changes sign, or turn_stall_max_s has passed.
  double turn_stall_s = 1.5;             // [s], >= 0; 0: off
  double turn_stall_rate_rad_s = 0.1;    // [rad/s], > 0
  double turn_stall_speed_m_s = 0.05;    // [m/s], > 0
  double turn_stall_exit_rad = 0.6;      // [rad], in [0, pi] (turn_in_place_rad / 2: where V is at full speed again)
  double turn_stall_max_s = 8.0;         // [s], > 0
  // Throws afnav::InvalidArgument naming the field and value.
  void validate() const;
};

}  // namespace afnav
