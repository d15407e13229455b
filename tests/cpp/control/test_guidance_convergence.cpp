// The Aicardi et al. (1995) waypoint law: converges, respects its limits, walks the list in order.
#include <gtest/gtest.h>

#include <cmath>

#include "afnav/control/error.hpp"
#include "afnav/control/guidance/waypoint_guidance.hpp"

using afnav::GuidanceOutput;
using afnav::GuidanceParams;
using afnav::WaypointGuidance;

namespace {
struct Unicycle {
  double x = 0, y = 0, h = 0;
  void move(double v, double w, double dt) {  // exact arc
    if (std::abs(w) < 1e-12) {
      x += v * dt * std::cos(h);
      y += v * dt * std::sin(h);
    } else {
      x += v / w * (std::sin(h + w * dt) - std::sin(h));
      y -= v / w * (std::cos(h + w * dt) - std::cos(h));
    }
    h += w * dt;
  }
};
}  // namespace

TEST(GuidanceConvergence, ReachesAWaypointFromEveryDirectionWithinLimits) {
  const GuidanceParams p;
  for (int ix = -2; ix <= 2; ++ix) {
    for (int iy = -2; iy <= 2; ++iy) {
      for (int ih = 0; ih < 8; ++ih) {
        if (ix == 0 && iy == 0) continue;
        WaypointGuidance g({{0.0, 0.0}}, p);
        Unicycle r{2.0 * ix, 2.0 * iy, ih * M_PI / 4};
        double prev_v = 0, prev_w = 0;
        bool done = false;
        for (int k = 0; k < 600 && !done; ++k) {  // 60 s
          const GuidanceOutput o = g.step(r.x, r.y, r.h, 0.1);
          ASSERT_LE(o.v_m_s, p.v_max_m_s);
          ASSERT_GE(o.v_m_s, 0.0);
          ASSERT_LE(std::abs(o.omega_rad_s), p.omega_max_rad_s);
          ASSERT_LE(std::abs(o.v_m_s - prev_v), p.accel_max_m_s2 * 0.1 + 1e-12);
          ASSERT_LE(std::abs(o.omega_rad_s - prev_w), p.angular_accel_max_rad_s2 * 0.1 + 1e-12);
          prev_v = o.v_m_s;
          prev_w = o.omega_rad_s;
          done = o.finished;
          r.move(o.v_m_s, o.omega_rad_s, 0.1);
        }
        EXPECT_TRUE(done) << "start " << 2 * ix << ", " << 2 * iy << ", heading " << ih * 45 << " deg";
        // Time-optimal bound: a detour-free path at v_max plus turning on the spot takes ~20 s here.
      }
    }
  }
}

TEST(GuidanceConvergence, WalksTheListInOrderWithoutSlowingAtIntermediateWaypoints) {
  // The Aicardi law itself (turn_in_place_rad = 0) slows for the corners' turns but never stops; the
  // default turns on the spot at a 90 deg corner (the bearing error passes a0 = 1.2 rad) and still
  // walks the list.
  for (const double a0 : {0.0, GuidanceParams{}.turn_in_place_rad}) {
    GuidanceParams p;
    p.turn_in_place_rad = a0;
    WaypointGuidance g({{3.0, 0.0}, {3.0, 3.0}, {0.0, 3.0}}, p);
    Unicycle r;
    int last_count = 0;
    double min_v_between = 1.0;
    for (int k = 0; k < 1000; ++k) {
      const GuidanceOutput o = g.step(r.x, r.y, r.h, 0.1);
      EXPECT_GE(o.reached_count, last_count);
      EXPECT_LE(o.reached_count, last_count + 1);
      last_count = o.reached_count;
      if (o.finished) break;
      if (k > 20 && o.reached_count < 2) min_v_between = std::min(min_v_between, o.v_m_s);
      r.move(o.v_m_s, o.omega_rad_s, 0.1);
    }
    EXPECT_TRUE(g.finished()) << a0;
    EXPECT_EQ(last_count, 3);
    if (a0 == 0.0) EXPECT_GT(min_v_between, 0.1);
    else EXPECT_LT(min_v_between, 0.05) << "turns (nearly) on the spot at the corner";
    EXPECT_LT(std::hypot(r.x - 0.0, r.y - 3.0), p.acceptance_radius_m + 0.05);
  }
}

TEST(GuidanceConvergence, BearingErrorDecaysAtRateK) {
  // Away from saturation the law makes d(alpha)/dt = -k alpha exactly (Aicardi et al., h = 0).
  GuidanceParams p;
  p.omega_max_rad_s = 100.0;
  p.angular_accel_max_rad_s2 = 1e6;
  p.accel_max_m_s2 = 1e6;
  WaypointGuidance g({{20.0, 0.0}}, p);
  Unicycle r{0.0, 0.0, 0.3};
  const double dt = 1e-3;
  for (int k = 0; k < 1000; ++k) {
    const GuidanceOutput o = g.step(r.x, r.y, r.h, dt);
    r.move(o.v_m_s, o.omega_rad_s, dt);
  }
  const double alpha = std::atan2(-r.y, 20.0 - r.x) - r.h;
  EXPECT_NEAR(alpha, -0.3 * std::exp(-p.k_1_s * 1.0), 2e-3);
}

TEST(GuidanceConvergence, BadInputsAreRejectedOrSafe) {
  GuidanceParams p;
  p.acceptance_radius_m = 0.0;
  try {
    WaypointGuidance g({{1.0, 0.0}}, p);
    FAIL();
  } catch (const afnav::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("acceptance_radius_m = 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(WaypointGuidance({}, GuidanceParams{}), afnav::InvalidArgument);
  EXPECT_THROW(WaypointGuidance({{NAN, 0.0}}, GuidanceParams{}), afnav::InvalidArgument);
  WaypointGuidance g({{1.0, 0.0}});
  const GuidanceOutput o = g.step(NAN, 0.0, 0.0, 0.1);
  EXPECT_TRUE(std::isfinite(o.v_m_s) && std::isfinite(o.omega_rad_s));
}
