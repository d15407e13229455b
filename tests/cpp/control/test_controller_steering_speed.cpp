// With steering_full_speed_m_s > 0 (default 0), steering corrections fade out below that speed
// (ControllerParams): the paper's law at and above it, proportionally less below, none when the input
// turns on the spot (so OA and RCF cannot cancel a turn in place and hold the robot still); 0: the
// paper's law at every speed.
#include <gtest/gtest.h>

#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/control/error.hpp"
#include "test_controller_scene.hpp"

namespace afnav {
namespace {
using test::append;
using test::Reflector;
using test::render_scene;
using test::table1_layout;
using test::wall;

struct Case {
  std::vector<Reflector> scene;
  ActiveLayer layer;
};

// An obstacle ahead-left (OA) and two close walls off centre (RCF).
std::vector<Case> cases() {
  std::vector<Reflector> walls = wall(0.45, 0.05);
  append(walls, wall(-0.65, 0.05));
  return {{{{1.1, 0.15, 1.0}}, ActiveLayer::obstacle_avoidance}, {walls, ActiveLayer::reactive_corridor}};
}
}  // namespace

TEST(SteeringFullSpeed, CorrectionFadesBelowItAndVanishesWhenTurningOnTheSpot) {
  for (int layout : {1, 4, 7}) {
    ControllerParams faded;
    faded.steering_full_speed_m_s = 0.05;
    ControllerParams paper;
    paper.steering_full_speed_m_s = 0.0;
    LayeredController c(table1_layout(layout), PolarGrid{}, faded);
    LayeredController d(table1_layout(layout), PolarGrid{}, paper);
    const double v_full = faded.steering_full_speed_m_s, omega_in = -0.3;
    for (const Case& k : cases()) {
      const auto s = render_scene(c.layout(), c.grid(), k.scene, 1e-3);
      auto tick = [&](LayeredController& ctl, double v) {
        ctl.reset();
        return ctl.step(s.data(), v, omega_in);
      };
      // At and above the full-steering speed: exactly the paper's law.
      for (double v : {v_full, 0.2, 0.3}) {
        const ControllerOutput a = tick(c, v), b = tick(d, v);
        ASSERT_EQ(a.layer, k.layer) << layout << " " << to_string(a.layer);
        EXPECT_DOUBLE_EQ(a.omega_rad_s, b.omega_rad_s);
      }
      // Turning on the spot (V_i = 0): the input's turn passes unchanged; the paper's law changes it.
      const ControllerOutput spot = tick(c, 0.0), spot_paper = tick(d, 0.0);
      EXPECT_EQ(spot.layer, k.layer);
      EXPECT_DOUBLE_EQ(spot.omega_rad_s, omega_in);
      EXPECT_GT(std::abs(spot_paper.omega_rad_s - omega_in), 0.05) << "the paper's law corrects a turn in place";
      // Below it: the correction in proportion (when the paper's correction is not clamped).
      const ControllerOutput slow = tick(c, 0.4 * v_full), slow_paper = tick(d, 0.4 * v_full);
      if (!slow_paper.omega_limited) {
        EXPECT_NEAR(slow.omega_rad_s - omega_in, 0.4 * (slow_paper.omega_rad_s - omega_in), 1e-9);
      } else {
        EXPECT_LT(std::abs(slow.omega_rad_s - omega_in), std::abs(slow_paper.omega_rad_s - omega_in));
      }
    }
  }
  ControllerParams bad;
  bad.steering_full_speed_m_s = -0.1;
  EXPECT_THROW(bad.validate(), InvalidArgument);
}

}  // namespace afnav
