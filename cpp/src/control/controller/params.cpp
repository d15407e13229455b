#include "afnav/control/controller/params.hpp"

#include <string>

#include <cmath>

#include "afnav/control/error.hpp"
#include "control/controller/region_sums.hpp"

namespace afnav {

void RobotLimits::validate() const {
  const char* where = "RobotLimits";
  require_finite(where, "v_min_m_s", v_min_m_s);
  if (v_min_m_s > 0.0) fail_argument(where, "v_min_m_s", v_min_m_s, "must be <= 0 (the robot must be able to stop)");
  require_positive(where, "v_max_m_s", v_max_m_s);
  require_positive(where, "omega_max_rad_s", omega_max_rad_s);
}

void CollisionAvoidanceParams::validate() const {
  const char* where = "CollisionAvoidanceParams";
  require_positive(where, "threshold", threshold);
  require_positive(where, "omega_rad_s", omega_rad_s);
  if (reverse_after_ticks < 1) fail_argument(where, "reverse_after_ticks", reverse_after_ticks, "must be >= 1");
}

void ObstacleAvoidanceParams::validate() const {
  const char* where = "ObstacleAvoidanceParams";
  require_positive(where, "threshold", threshold);
  require_non_negative(where, "lambda_rad_m2_s", lambda_rad_m2_s);
  require_non_negative(where, "mu_per_amplitude", mu_per_amplitude);
}

void ReactiveCorridorParams::validate() const {
  const char* where = "ReactiveCorridorParams";
  require_positive(where, "threshold", threshold);
  require_non_negative(where, "lambda_rad_m2_s", lambda_rad_m2_s);
}

int FlowFollowingParams::lateral_distance_count() const {
  if (!(d_step_m > 0.0) || !(d_max_m >= d_min_m) || !std::isfinite(d_max_m - d_min_m)) return 0;
  const double per_side = std::floor((d_max_m - d_min_m) / d_step_m + 1e-9) + 1.0;
  return per_side > kMaxLateralDistances ? 2 * kMaxLateralDistances : 2 * static_cast<int>(per_side);
}

void FlowFollowingParams::validate() const {
  const char* where = "FlowFollowingParams";
  require_positive(where, "threshold_single", threshold_single);
  require_positive(where, "threshold_corridor", threshold_corridor);
  require_non_negative(where, "lambda_rad_per_m_s", lambda_rad_per_m_s);
  require_positive(where, "d_min_m", d_min_m);
  require_finite(where, "d_max_m", d_max_m);
  if (!(d_max_m >= d_min_m)) fail_argument(where, "d_max_m", d_max_m, "must be >= d_min_m = " + detail::to_text(d_min_m));
  require_positive(where, "d_step_m", d_step_m);
  const int n = lateral_distance_count();
  if (n < 6 || n > kMaxLateralDistances)
    fail_argument(where, "d_step_m", d_step_m,
                  "gives " + detail::to_text(n) + " lateral distances; need 3.." +
                      detail::to_text(kMaxLateralDistances / 2) + " per side");
  require_positive(where, "max_wall_jump_m", max_wall_jump_m);
}

void EchoMemoryParams::validate() const {
  const char* where = "EchoMemoryParams";
  require_non_negative(where, "horizon_s", horizon_s);
  require_positive(where, "tick_period_s", tick_period_s);
  require_positive(where, "record_radius_m", record_radius_m);
  require_positive(where, "max_distance_m", max_distance_m);
  if (!(record_radius_m <= max_distance_m))
    fail_argument(where, "record_radius_m", record_radius_m, "must be <= max_distance_m = " + detail::to_text(max_distance_m));
  if (!sidelobe_envelope.empty() && sidelobe_envelope.size() % 2 == 0)
    fail_argument(where, "sidelobe_envelope length", sidelobe_envelope.size(),
                  "length must be odd (du = 0 in the middle)");
  for (std::size_t j = 0; j < sidelobe_envelope.size(); ++j)
    if (!(sidelobe_envelope[j] >= 0.f && sidelobe_envelope[j] <= 2.f))
      fail_argument(where, "sidelobe_envelope[" + std::to_string(j) + "]",
                    static_cast<double>(sidelobe_envelope[j]), "must be in [0, 2]");
  if (!(approach_gain_exponent >= 0.0 && approach_gain_exponent <= 2.0))
    fail_argument(where, "approach_gain_exponent", approach_gain_exponent, "must be in [0, 2]");
  require_non_negative(where, "ghost_margin", ghost_margin);
}

void ArcGuardParams::validate() const {
  const char* where = "ArcGuardParams";
  require_non_negative(where, "horizon_s", horizon_s);
  require_non_negative(where, "margin_m", margin_m);
}

void ControllerParams::validate() const {
  limits.validate();
  ca.validate();
  oa.validate();
  rcf.validate();
  aff.validate();
  memory.validate();
  guard.validate();
  geometry.validate();
  if (custom_regions) custom_regions->validate();
  const char* where = "ControllerParams";
  require_non_negative(where, "clutter_floor", clutter_floor);
  require_non_negative(where, "steering_full_speed_m_s", steering_full_speed_m_s);
  if (!(clutter_floor < kEnergyCap))
    fail_argument(where, "clutter_floor", clutter_floor, "must be < " + detail::to_text(kEnergyCap) + " (the energy cap)");
  if (ca.omega_rad_s > limits.omega_max_rad_s)
    fail_argument(where, "ca.omega_rad_s", ca.omega_rad_s,
                  "must be <= limits.omega_max_rad_s = " + detail::to_text(limits.omega_max_rad_s));
}

}  // namespace afnav
