#include "afnav/control/flow.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "afnav/control/error.hpp"

namespace afnav::flow {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void check_motion(const char* where, double r_m, double theta_rad, double v_m_s, double omega_rad_s) {
  require_positive(where, "r_m", r_m);
  require_finite(where, "theta_rad", theta_rad);
  require_finite(where, "v_m_s", v_m_s);
  require_finite(where, "omega_rad_s", omega_rad_s);
}

PolarRate rate(const SensorMount& m, double r, double theta, double v, double omega) {
  const double a = theta + m.delta_rad();
  const double b = theta + m.beta_rad;
  return {-v * std::cos(a) - m.l_m * omega * std::sin(b),
          (v * std::sin(a) - m.l_m * omega * std::cos(b)) / r - omega};
}
}  // namespace

PolarRate velocity(const SensorMount& mount, double r_m, double theta_rad, double v_m_s,
                   double omega_rad_s) {
  mount.validate();
  check_motion("flow::velocity", r_m, theta_rad, v_m_s, omega_rad_s);
  return rate(mount, r_m, theta_rad, v_m_s, omega_rad_s);
}

double linear_invariant(const SensorMount& mount, double r_m, double theta_rad) {
  mount.validate();
  require_non_negative("flow::linear_invariant", "r_m", r_m);
  require_finite("flow::linear_invariant", "theta_rad", theta_rad);
  return r_m * std::sin(theta_rad + mount.delta_rad());
}

double lateral_distance(const SensorMount& mount, double c_m) {
  mount.validate();
  require_finite("flow::lateral_distance", "c_m", c_m);
  return c_m + mount.l_m * std::sin(mount.alpha_rad);
}

double invariant_of_lateral_distance(const SensorMount& mount, double d_m) {
  mount.validate();
  require_finite("flow::invariant_of_lateral_distance", "d_m", d_m);
  return d_m - mount.l_m * std::sin(mount.alpha_rad);
}

double linear_flowline_range(const SensorMount& mount, double c_m, double theta_rad) {
  mount.validate();
  require_finite("flow::linear_flowline_range", "c_m", c_m);
  require_finite("flow::linear_flowline_range", "theta_rad", theta_rad);
  const double s = std::sin(theta_rad + mount.delta_rad());
  if (std::abs(s) < 1e-12) return kNaN;
  const double r = c_m / s;
  return r > 0.0 ? r : kNaN;
}

void IntegrationOptions::validate() const {
  const char* where = "flow::IntegrationOptions";
  require_positive(where, "dt_s", dt_s);
  require_non_negative(where, "duration_s", duration_s);
  require_non_negative(where, "r_stop_min_m", r_stop_min_m);
  if (!(r_stop_max_m > r_stop_min_m)) fail_argument(where, "r_stop_max_m", r_stop_max_m, "must be > r_stop_min_m");
  require_positive(where, "theta_stop_rad", theta_stop_rad);
}

std::vector<FlowlinePoint> integrate_flowline(const SensorMount& mount, double r0_m,
                                              double theta0_rad, double v_m_s, double omega_rad_s,
                                              const IntegrationOptions& options) {
  mount.validate();
  check_motion("flow::integrate_flowline", r0_m, theta0_rad, v_m_s, omega_rad_s);
  options.validate();
  // Classical RK4 on the polar velocity field.
  const double h = options.dt_s;
  const auto steps = static_cast<long>(std::ceil(options.duration_s / h - 1e-9));
  std::vector<FlowlinePoint> line;
  line.reserve(static_cast<std::size_t>(std::min<long>(steps, 100000)) + 1);
  double r = r0_m, th = theta0_rad;
  line.push_back({0.0, r, th});
  auto f = [&](double rr, double tt) { return rate(mount, rr, tt, v_m_s, omega_rad_s); };
  for (long n = 1; n <= steps; ++n) {
    const PolarRate k1 = f(r, th);
    const PolarRate k2 = f(r + 0.5 * h * k1.dr_m_s, th + 0.5 * h * k1.dtheta_rad_s);
    const PolarRate k3 = f(r + 0.5 * h * k2.dr_m_s, th + 0.5 * h * k2.dtheta_rad_s);
    const PolarRate k4 = f(r + h * k3.dr_m_s, th + h * k3.dtheta_rad_s);
    r += h / 6.0 * (k1.dr_m_s + 2 * k2.dr_m_s + 2 * k3.dr_m_s + k4.dr_m_s);
    th += h / 6.0 * (k1.dtheta_rad_s + 2 * k2.dtheta_rad_s + 2 * k3.dtheta_rad_s + k4.dtheta_rad_s);
    if (!(r > options.r_stop_min_m) || r > options.r_stop_max_m || std::abs(th) > options.theta_stop_rad)
      break;
    line.push_back({n * h, r, th});
  }
  return line;
}

std::vector<double> lateral_flowline(const SensorMount& mount, double d_m, const PolarGrid& grid) {
  mount.validate();
  grid.validate();
  require_finite("flow::lateral_flowline", "d_m", d_m);
  const double c = invariant_of_lateral_distance(mount, d_m);
  std::vector<double> ranges(static_cast<std::size_t>(grid.n_azimuths), kNaN);
  for (int k = 0; k < grid.n_azimuths; ++k) {
    const double r = linear_flowline_range(mount, c, grid.azimuth_rad(k));
    if (r >= grid.r_min_m && r <= grid.r_max_m) ranges[static_cast<std::size_t>(k)] = r;
  }
  return ranges;
}

}  // namespace afnav::flow
