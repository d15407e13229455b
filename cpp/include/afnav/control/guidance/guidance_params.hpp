#pragma once
// Parameters of the waypoint guidance (see waypoint_guidance.hpp and docs/world.md).

namespace afnav {

struct GuidanceParams {
  double v_max_m_s = 0.3;                 // speed limit of the guidance output [m/s], > 0
  double omega_max_rad_s = 1.0;           // turn-rate limit [rad/s], > 0
  double accel_max_m_s2 = 0.5;            // |dV/dt| limit [m/s^2], > 0
  double angular_accel_max_rad_s2 = 2.0;  // |domega/dt| limit [rad/s^2], > 0
  double acceptance_radius_m = 0.4;       // a waypoint counts as reached within this distance [m], > 0
  double gamma_1_s = 0.5;                 // Aicardi et al. gamma: V = gamma e cos(alpha) [1/s], > 0
  double k_1_s = 1.5;                     // Aicardi et al. k: the bearing error decays as exp(-k t) [1/s], > 0
  // Throws afnav::InvalidArgument naming the field and value.
  void validate() const;
};

}  // namespace afnav
