#pragma once
// Acoustic flow model: how a static reflector moves in a sensor's (r, theta) image when the robot
// moves with (V, omega). Derived from rigid-body kinematics in the convention of ARCHITECTURE.md;
// see docs/flow-model.md for the derivation and where it differs from the paper's printed Eq. 8.
//
//   dr/dt     = -V cos(theta + delta) - l omega sin(theta + beta)
//   dtheta/dt = (V sin(theta + delta) - l omega cos(theta + beta)) / r - omega
#include <vector>

#include "afnav/control/polar_grid.hpp"
#include "afnav/control/sensor_mount.hpp"

namespace afnav::flow {

struct PolarRate {
  double dr_m_s = 0.0;          // dr/dt [m/s]
  double dtheta_rad_s = 0.0;    // dtheta/dt [rad/s]
};

// The 2D velocity field at (r, theta) for robot motion (V, omega). r must be > 0.
PolarRate velocity(const SensorMount& mount, double r_m, double theta_rad, double v_m_s,
                   double omega_rad_s);

// Linear-motion invariant C = r sin(theta + delta) [m]: the reflector's lateral offset from the
// line through the sensor along the robot's x axis. Constant along every linear flow line.
double linear_invariant(const SensorMount& mount, double r_m, double theta_rad);

// The lateral distance d (robot frame, y of the reflector, + left) [m] belonging to C:
// d = C + l sin(alpha).
double lateral_distance(const SensorMount& mount, double c_m);
double invariant_of_lateral_distance(const SensorMount& mount, double d_m);

// Closed-form linear flow line: r(theta) = C / sin(theta + delta), or NaN where no point of the
// line is seen at theta (sin(theta + delta) has the wrong sign or vanishes).
double linear_flowline_range(const SensorMount& mount, double c_m, double theta_rad);

struct FlowlinePoint {
  double t_s = 0.0;
  double r_m = 0.0;
  double theta_rad = 0.0;
};

struct IntegrationOptions {
  double dt_s = 0.01;         // RK4 step [s]
  double duration_s = 10.0;   // longest time integrated [s]
  // Stop once the reflector leaves [r_stop_min_m, r_stop_max_m] or |theta| > theta_stop_rad.
  double r_stop_min_m = 1e-3;
  double r_stop_max_m = 1e9;
  double theta_stop_rad = 3.141592653589793;
  void validate() const;
};

// The flow line from (r0, theta0) for constant (V, omega), by classical RK4 on the velocity field
// (for pure rotation and combined motion; linear motion also has the closed form above).
std::vector<FlowlinePoint> integrate_flowline(const SensorMount& mount, double r0_m,
                                              double theta0_rad, double v_m_s, double omega_rad_s,
                                              const IntegrationOptions& options = {});

// For every azimuth of the grid, the range at which the lateral line y = d (robot frame) is seen
// by the sensor for linear motion; NaN where the line is not seen or falls outside the grid's ranges.
std::vector<double> lateral_flowline(const SensorMount& mount, double d_m, const PolarGrid& grid);

}  // namespace afnav::flow
