// The flow model against exact rigid-body geometry (finite differences), the linear invariant along
// integrated flow lines, and rotation flow lines at constant distance from the robot's centre.
#include <gtest/gtest.h>

#include <cmath>

#include "afnav/control/error.hpp"
#include "afnav/control/flow.hpp"
#include "table1.hpp"

namespace afnav {
namespace {

struct Polar {
  double r, theta;
};

// Exact (r, theta) in the sensor frame at time t of a static world point that was seen at
// (r0, theta0) at t = 0, when the robot starts at the origin with heading 0 and moves with constant
// (V, omega): its centre follows the circular arc x = V/w sin(wt), y = V/w (1 - cos wt).
Polar exact_polar(const SensorMount& m, double r0, double theta0, double v, double w, double t) {
  const double x0 = m.l_m * std::cos(m.alpha_rad) + r0 * std::cos(m.alpha_rad + m.beta_rad + theta0);
  const double y0 = m.l_m * std::sin(m.alpha_rad) + r0 * std::sin(m.alpha_rad + m.beta_rad + theta0);
  const double psi = w * t;
  const double cx = std::abs(w) > 1e-12 ? v / w * std::sin(psi) : v * t;
  const double cy = std::abs(w) > 1e-12 ? v / w * (1.0 - std::cos(psi)) : 0.0;
  // World point into the moved robot frame, then into the sensor frame.
  const double dx = x0 - cx, dy = y0 - cy;
  const double qx = std::cos(psi) * dx + std::sin(psi) * dy;
  const double qy = -std::sin(psi) * dx + std::cos(psi) * dy;
  const double px = qx - m.l_m * std::cos(m.alpha_rad), py = qy - m.l_m * std::sin(m.alpha_rad);
  const double delta = m.alpha_rad + m.beta_rad;
  const double sx = std::cos(delta) * px + std::sin(delta) * py;
  const double sy = -std::sin(delta) * px + std::cos(delta) * py;
  return {std::hypot(sx, sy), std::atan2(sy, sx)};
}

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

TEST(Flow, VelocityEqualsFiniteDifferenceOfExactGeometryForEveryTable1Sensor) {
  const double h = 1e-5;
  const double motions[][2] = {{0.3, 0.0}, {0.0, 0.5}, {0.2, -0.4}, {-0.1, 1.0}, {0.25, 0.3}};
  int checked = 0;
  for (const SensorMount& m : test::table1_sensors()) {
    for (double r0 : {0.3, 1.0, 2.5, 4.5}) {
      for (double theta_deg = -80; theta_deg <= 80; theta_deg += 20) {
        const double th0 = theta_deg * M_PI / 180.0;
        for (const auto& vw : motions) {
          const flow::PolarRate rate = flow::velocity(m, r0, th0, vw[0], vw[1]);
          const Polar plus = exact_polar(m, r0, th0, vw[0], vw[1], h);
          const Polar minus = exact_polar(m, r0, th0, vw[0], vw[1], -h);
          const double fd_r = (plus.r - minus.r) / (2 * h);
          const double fd_t = wrap(plus.theta - minus.theta) / (2 * h);
          EXPECT_NEAR(rate.dr_m_s, fd_r, 1e-6 * std::max(std::abs(fd_r), 1e-3))
              << "alpha " << m.alpha_rad << " beta " << m.beta_rad << " l " << m.l_m << " r " << r0
              << " theta " << th0 << " V " << vw[0] << " w " << vw[1];
          EXPECT_NEAR(rate.dtheta_rad_s, fd_t, 1e-6 * std::max(std::abs(fd_t), 1e-3))
              << "alpha " << m.alpha_rad << " beta " << m.beta_rad << " l " << m.l_m << " r " << r0
              << " theta " << th0 << " V " << vw[0] << " w " << vw[1];
          ++checked;
        }
      }
    }
  }
  EXPECT_EQ(checked, 23 * 4 * 9 * 5);
}

TEST(Flow, LinearInvariantIsConstantAlongIntegratedLinearFlowLines) {
  for (const SensorMount& m : test::table1_sensors()) {
    for (double th_deg : {-70.0, -30.0, 10.0, 45.0, 80.0}) {
      const double th0 = th_deg * M_PI / 180.0;
      const double c0 = flow::linear_invariant(m, 3.0, th0);
      flow::IntegrationOptions opt;
      opt.duration_s = 8.0;
      opt.r_stop_min_m = 0.2;
      const auto line = flow::integrate_flowline(m, 3.0, th0, 0.3, 0.0, opt);
      ASSERT_GT(line.size(), 50u);
      // The reflector really moves through the image...
      EXPECT_GT(std::abs(line.back().r_m - 3.0) + std::abs(line.back().theta_rad - th0), 0.1);
      // ...and keeps its invariant.
      for (const auto& p : line) EXPECT_NEAR(flow::linear_invariant(m, p.r_m, p.theta_rad), c0, 1e-9);
    }
  }
}

TEST(Flow, ClosedFormLinearFlowLineMatchesIntegration) {
  for (const SensorMount& m : test::table1_sensors()) {
    const double th0 = 0.6;
    const double c = flow::linear_invariant(m, 2.0, th0);
    flow::IntegrationOptions opt;
    opt.duration_s = 5.0;
    opt.r_stop_min_m = 0.2;
    for (const auto& p : flow::integrate_flowline(m, 2.0, th0, 0.3, 0.0, opt))
      EXPECT_NEAR(flow::linear_flowline_range(m, c, p.theta_rad), p.r_m, 1e-8);
  }
}

TEST(Flow, RotationFlowLinesKeepTheDistanceToTheRobotCentre) {
  for (const SensorMount& m : test::table1_sensors()) {
    for (double r0 : {0.5, 2.0, 4.0}) {
      for (double omega : {0.5, -1.0}) {
        const double rho0 = m.to_robot(r0, 0.3).norm();
        flow::IntegrationOptions opt;
        opt.duration_s = 2.0;
        opt.dt_s = 0.005;
        const auto line = flow::integrate_flowline(m, r0, 0.3, 0.0, omega, opt);
        ASSERT_GT(line.size(), 10u);
        EXPECT_GT(std::abs(line.back().theta_rad - 0.3), 0.05);
        for (const auto& p : line) EXPECT_NEAR(m.to_robot(p.r_m, p.theta_rad).norm(), rho0, 1e-8);
      }
    }
  }
}

TEST(Flow, LateralDistanceOfTheInvariantIsTheRobotFrameY) {
  for (const SensorMount& m : test::table1_sensors()) {
    for (double th : {-1.2, -0.4, 0.2, 1.1}) {
      const double c = flow::linear_invariant(m, 1.7, th);
      EXPECT_NEAR(flow::lateral_distance(m, c), m.to_robot(1.7, th).y(), 1e-12);
      EXPECT_NEAR(flow::invariant_of_lateral_distance(m, flow::lateral_distance(m, c)), c, 1e-12);
    }
  }
}

TEST(Flow, RejectsBadInputNamingTheValue) {
  const SensorMount m(0.0, 0.0, 0.1);
  EXPECT_THROW(flow::velocity(m, 0.0, 0.0, 0.3, 0.0), InvalidArgument);
  EXPECT_THROW(flow::velocity(m, 1.0, NAN, 0.3, 0.0), InvalidArgument);
  EXPECT_THROW(flow::velocity(SensorMount(0.0, 0.0, -0.1), 1.0, 0.0, 0.3, 0.0), InvalidArgument);
  try {
    SensorMount(0.0, 0.0, -0.25).validate();
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("l_m = -0.25"), std::string::npos) << e.what();
  }
  flow::IntegrationOptions bad;
  bad.dt_s = 0.0;
  EXPECT_THROW(flow::integrate_flowline(m, 1.0, 0.0, 0.3, 0.0, bad), InvalidArgument);
}

}  // namespace
}  // namespace afnav
