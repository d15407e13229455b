#pragma once
// The control laws of the layers (paper Eqs. 12-17), as pure functions of the fused sums.
// Signs: mask +1 = left of the robot, omega > 0 = turn left.
#include "afnav/control/controller/params.hpp"
#include "control/controller/region_sums.hpp"

namespace afnav {

struct Command {
  double v_m_s = 0.0;        // linear velocity [m/s]
  double omega_rad_s = 0.0;  // angular velocity [rad/s], + left
};

// CA turn direction (+1 left, -1 right): away from the side with the larger sum(E M / r^2) (the
// inverse-square weight makes the closest reflector decide); `previous` when that sum is 0.
int collision_turn_sign(const RegionSums& ca, int previous);

// CA: V = 0 for the first reverse_after_ticks - 1 consecutive ticks, then reverse_v_m_s (the
// robot's v_min; 0 while the rear guard is occupied); omega = turn_sign * omega_rad_s.
Command collision_avoidance(int consecutive_ticks, int turn_sign, bool rear_occupied,
                            const CollisionAvoidanceParams& p, double reverse_v_m_s);

// steer_scale multiplies every layer's steering correction (the lambda term): 1 is the paper's law;
// the controller passes clamp(V_i / ControllerParams::steering_full_speed_m_s, 0, 1) (see there).

// OA: omega = omega_i - steer_scale lambda ratio (steer away from the side with more energy),
// V = V_i clamp(1 - mu sum, 0, 1) (OA only slows down, it never reverses the input).
Command obstacle_avoidance(const RegionSums& oa, const ObstacleAvoidanceParams& p, Command input,
                           double steer_scale = 1.0);

// RCF: omega = omega_i - steer_scale lambda ratio, V = V_i.
Command reactive_corridor(const RegionSums& rcf, const ReactiveCorridorParams& p, Command input,
                          double steer_scale = 1.0);

// AFF single wall: omega = omega_i + steer_scale lambda (d_s - d_p) when d_p is usable, else
// omega_i; V = V_i. (The controller passes steer_scale 1: the drift per tick vanishes at rest.)
Command flow_single_wall(double d_s_m, bool has_d_p, double d_p_m, const FlowFollowingParams& p,
                         Command input, double steer_scale = 1.0);

// AFF corridor: omega = omega_i + steer_scale lambda (d_l - d_r), d_l and d_r distances (>= 0); V = V_i.
Command flow_corridor(double d_l_m, double d_r_m, const FlowFollowingParams& p, Command input,
                      double steer_scale = 1.0);

struct LimitedCommand {
  Command command;
  bool v_limited = false;
  bool omega_limited = false;
};

// Into [v_min, v_max] and |omega| <= omega_max; a non-finite value becomes 0 first.
LimitedCommand limit_command(Command c, const RobotLimits& limits);

}  // namespace afnav
