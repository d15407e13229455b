#include "control/controller/layer_laws.hpp"

#include <algorithm>
#include <cmath>

namespace afnav {

int collision_turn_sign(const RegionSums& ca, int previous) {
  if (ca.signed_inv_r2 > 0.0) return -1;  // closest energy on the left: turn right
  if (ca.signed_inv_r2 < 0.0) return 1;
  return previous >= 0 ? 1 : -1;
}

Command collision_avoidance(int consecutive_ticks, int turn_sign, bool rear_occupied,
                            const CollisionAvoidanceParams& p, double reverse_v_m_s) {
  Command c;
  const bool reverse = consecutive_ticks >= p.reverse_after_ticks && !(p.rear_guard && rear_occupied);
  c.v_m_s = reverse ? reverse_v_m_s : 0.0;
  c.omega_rad_s = (turn_sign >= 0 ? 1.0 : -1.0) * p.omega_rad_s;
  return c;
}

Command obstacle_avoidance(const RegionSums& oa, const ObstacleAvoidanceParams& p, Command input,
                           double steer_scale) {
  Command c;
  // The paper prints omega_i + lambda ratio; with mask +1 = left and omega > 0 = left that turns
  // towards the obstacle, so afnav subtracts (docs/controller.md, "OA steering sign").
  c.omega_rad_s = input.omega_rad_s - steer_scale * p.lambda_rad_m2_s * oa.steering_ratio_per_m2();
  c.v_m_s = input.v_m_s * std::clamp(1.0 - p.mu_per_amplitude * oa.sum, 0.0, 1.0);
  return c;
}

Command reactive_corridor(const RegionSums& rcf, const ReactiveCorridorParams& p, Command input,
                          double steer_scale) {
  Command c;
  c.omega_rad_s = input.omega_rad_s - steer_scale * p.lambda_rad_m2_s * rcf.steering_ratio_per_m2();
  c.v_m_s = input.v_m_s;
  return c;
}

Command flow_single_wall(double d_s_m, bool has_d_p, double d_p_m, const FlowFollowingParams& p,
                         Command input, double steer_scale) {
  Command c = input;
  if (has_d_p) c.omega_rad_s = input.omega_rad_s + steer_scale * p.lambda_rad_per_m_s * (d_s_m - d_p_m);
  return c;
}

Command flow_corridor(double d_l_m, double d_r_m, const FlowFollowingParams& p, Command input,
                      double steer_scale) {
  Command c = input;
  c.omega_rad_s = input.omega_rad_s + steer_scale * p.lambda_rad_per_m_s * (std::abs(d_l_m) - std::abs(d_r_m));
  return c;
}

LimitedCommand limit_command(Command c, const RobotLimits& limits) {
  LimitedCommand out;
  double v = std::isfinite(c.v_m_s) ? c.v_m_s : 0.0;
  double w = std::isfinite(c.omega_rad_s) ? c.omega_rad_s : 0.0;
  out.v_limited = !std::isfinite(c.v_m_s) || v < limits.v_min_m_s || v > limits.v_max_m_s;
  out.omega_limited = !std::isfinite(c.omega_rad_s) || std::abs(w) > limits.omega_max_rad_s;
  v = std::clamp(v, limits.v_min_m_s, limits.v_max_m_s);
  w = std::clamp(w, -limits.omega_max_rad_s, limits.omega_max_rad_s);
  out.command = {v, w};
  return out;
}

}  // namespace afnav
