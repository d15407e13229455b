#pragma once
// The differential-drive robot: a disc with limits on V, omega and both accelerations.
// Frame: x forward (direction of V), y left; omega > 0 turns left.

namespace afnav::sim {

struct RobotParams {
  double radius_m = 0.2;                    // body radius [m], > 0
  double v_max_m_s = 0.3;                   // forward speed limit [m/s], > 0
  double v_min_m_s = -0.1;                  // reverse speed limit [m/s], <= 0
  double omega_max_rad_s = 1.0;             // turn-rate limit, both ways [rad/s], > 0
  double accel_max_m_s2 = 0.5;              // |dV/dt| limit [m/s^2], > 0
  double angular_accel_max_rad_s2 = 2.0;    // |domega/dt| limit [rad/s^2], > 0
  double mass_kg = 10.0;                    // body mass for contacts with agents [kg], > 0
  void validate() const;                    // throws afnav::InvalidArgument naming field and value
};

// Speeds of a differential-drive body.
struct DriveState {
  double v_m_s = 0.0;
  double omega_rad_s = 0.0;
};

// The speeds after one step of dt_s towards `command`: the command is clipped to the speed and
// turn-rate limits (a non-finite component counts as 0), then approached at no more than the
// acceleration limits. Never returns NaN or a value outside the limits.
DriveState limit_drive(const RobotParams& robot, const DriveState& current, const DriveState& command,
                       double dt_s);

}  // namespace afnav::sim
