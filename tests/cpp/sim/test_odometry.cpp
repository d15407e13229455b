// arc_odometry against exact unicycle arcs: poses integrated in closed form from known (v, omega)
// give those (v, omega) back, forwards and backwards, straight, turning on the spot, across the
// +-pi heading seam; a robot that does not move reports zero.
#include <gtest/gtest.h>

#include <cmath>

#include "afnav/sim/loop/odometry.hpp"

using afnav::sim::arc_odometry;
using afnav::sim::Pose2D;

namespace {
Pose2D after(const Pose2D& p, double v, double w, double dt) {
  if (std::abs(w) < 1e-15) return {p.x_m + v * dt * std::cos(p.heading_rad), p.y_m + v * dt * std::sin(p.heading_rad), p.heading_rad};
  const double r = v / w, h1 = p.heading_rad + w * dt;
  return {p.x_m + r * (std::sin(h1) - std::sin(p.heading_rad)), p.y_m - r * (std::cos(h1) - std::cos(p.heading_rad)), h1};
}
}  // namespace

TEST(ArcOdometry, RecoversTheVelocitiesOfExactArcs) {
  const Pose2D starts[] = {{0.0, 0.0, 0.0}, {3.0, -2.0, 2.9}, {-1.0, 4.0, -3.1}};
  const double vs[] = {0.3, -0.1, 0.0, 0.17};
  const double ws[] = {0.0, 1.0, -0.5, 0.01};
  for (const Pose2D& s : starts)
    for (double v : vs)
      for (double w : ws) {
        Pose2D e = after(s, v, w, 0.1);
        e.heading_rad = std::remainder(e.heading_rad, 2.0 * M_PI);  // as the world reports it
        const auto o = arc_odometry(s, e, 0.1);
        EXPECT_NEAR(o.v_m_s, v, 1e-9) << v << " " << w;
        EXPECT_NEAR(o.omega_rad_s, w, 1e-9) << v << " " << w;
      }
}

TEST(ArcOdometry, StillAndDegenerate) {
  const Pose2D p{1.0, 2.0, 0.5};
  const auto o = arc_odometry(p, p, 0.1);
  EXPECT_DOUBLE_EQ(o.v_m_s, 0.0);
  EXPECT_DOUBLE_EQ(o.omega_rad_s, 0.0);
  const auto z = arc_odometry(p, {5.0, 5.0, 1.0}, 0.0);
  EXPECT_DOUBLE_EQ(z.v_m_s, 0.0);
  // A purely sideways push (no arc explains it) reports no forward speed.
  const auto side = arc_odometry({0.0, 0.0, 0.0}, {0.0, 0.05, 0.0}, 0.1);
  EXPECT_NEAR(side.v_m_s, 0.0, 1e-12);
}
