// Holding for an approaching mover (MoverHoldParams): a reflector walking at a still robot's
// forward sonar closes on it by 0.05 m per 0.1 s tick; once the memory has measured that on two
// ticks in a row within radius_m of the robot's centre, V is held at most 0 until hold_s after the
// last such tick. Truth: the reflector's own track (where it is, when it moves), and a twin
// controller with the hold off fed the same images, whose command the held one must equal outside
// the hold. A wall the robot drives up to measures no closing and never holds it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/control/error.hpp"
#include "test_controller_scene.hpp"
#include "validation_error.hpp"

namespace afnav {
namespace {
using test::render_scene;
using test::table1_layout;
using test::validation_error;

ControllerParams with_hold(double hold_s) {
  ControllerParams p;
  p.mover_hold.hold_s = hold_s;
  return p;
}

TEST(MoverHold, AReflectorWalkingUpHoldsTheRobotForHoldSecondsAfterItStops) {
  const double hold_s = 3.0, step_m = 0.05;  // 0.5 m/s
  LayeredController held(table1_layout(1), PolarGrid{}, with_hold(hold_s));
  LayeredController twin(table1_layout(1), PolarGrid{}, with_hold(0.0));
  const double radius_m = held.params().mover_hold.radius_m;
  double x_m = 1.40;                     // the person's near side, robot frame, straight ahead
  const double stop_m = 0.80;            // where it stops (a person yielding)
  int ticks_inside = 0;                  // ticks it has been seen within radius_m
  int last_closing_tick = -1, first_hold = -1, last_hold = -1;
  for (int k = 0; k < 80; ++k) {
    const bool moving = x_m > stop_m + 1e-9;
    if (k > 0 && moving) x_m -= step_m;
    if (x_m <= radius_m + 1e-9) ++ticks_inside;
    if (k > 0 && moving) last_closing_tick = k;
    const auto scene = render_scene(held.layout(), held.grid(), {{x_m, 0.0, 0.3}}, 1e-3);
    held.set_odometry(0.0, 0.0);  // the robot stands: it is held, or the test moves nothing
    twin.set_odometry(0.0, 0.0);
    const ControllerOutput h = held.step(scene.data(), 0.3, 0.0);
    const ControllerOutput t = twin.step(scene.data(), 0.3, 0.0);
    ASSERT_FALSE(t.mover_hold);
    EXPECT_DOUBLE_EQ(h.omega_rad_s, t.omega_rad_s) << "tick " << k << ": the hold never turns the robot";
    if (h.mover_hold) {
      if (first_hold < 0) first_hold = k;
      last_hold = k;
      EXPECT_LE(h.v_m_s, 0.0) << "tick " << k;
      EXPECT_DOUBLE_EQ(h.v_m_s, std::min(t.v_m_s, 0.0)) << "tick " << k;
    } else {
      EXPECT_DOUBLE_EQ(h.v_m_s, t.v_m_s) << "tick " << k << ": outside the hold, the twin's command";
    }
    if (first_hold < 0) {
      EXPECT_LT(ticks_inside, 3) << "tick " << k << ": three sightings inside make two closings";
    }
  }
  ASSERT_GE(first_hold, 0) << "never held";
  // Remembered within 0.9 m of the centre from 0.85 m on (the blob's rising edge at 0.90 m lies just
  // inside): sightings at 0.90, 0.85 and 0.80 m make two closings, so the hold starts with the last
  // step, which is also the last closing.
  EXPECT_EQ(last_closing_tick, 12);
  EXPECT_EQ(first_hold, last_closing_tick);
  // Held for hold_s after the last closing tick: that tick and the 29 after it (30 ticks of 0.1 s).
  EXPECT_EQ(last_hold, last_closing_tick + static_cast<int>(std::lround(hold_s / 0.1)) - 1);
}

TEST(MoverHold, AWallTheRobotDrivesUpToNeverHoldsIt) {
  LayeredController c(table1_layout(1), PolarGrid{}, with_hold(3.0));
  double x_m = 1.40;  // a post straight ahead, fixed in the world
  for (int k = 0; k < 20; ++k) {
    const auto scene = render_scene(c.layout(), c.grid(), {{x_m, 0.0, 0.3}, {x_m, 0.3, 0.3}, {x_m, -0.3, 0.3}}, 1e-3);
    const ControllerOutput o = c.step(scene.data(), 0.3, 0.0);
    EXPECT_FALSE(o.mover_hold) << "tick " << k << ", the post " << x_m << " m ahead";
    c.set_odometry(0.3, 0.0);  // the robot drove 0.03 m towards it
    x_m -= 0.03;
  }
}

// Backing away (reverse_v_m_s < 0), layout 6 (a front sonar and one looking back from the centre):
// a walker coming up ahead, with nothing behind, makes V at most reverse_v_m_s while the hold
// lasts; with a post 0.6 m behind the rear sonar (CA's rear guard sees it), or with the walker
// coming up from behind, the robot stands (V at most 0). Outside the hold: the twin's command.
struct ReverseCase {
  double walker_sign;  // +1: it comes up ahead, -1: from behind
  bool post_behind;
  double expected_v_max_m_s;
};

TEST(MoverHold, WithReverseItBacksAwayFromAMoverAheadWhileNothingIsBehind) {
  const double reverse_v_m_s = -0.1;
  for (const ReverseCase c : {ReverseCase{1.0, false, reverse_v_m_s}, ReverseCase{1.0, true, 0.0},
                              ReverseCase{-1.0, false, 0.0}}) {
    ControllerParams p = with_hold(3.0);
    p.mover_hold.reverse_v_m_s = reverse_v_m_s;
    LayeredController held(table1_layout(6), PolarGrid{}, p);
    LayeredController twin(table1_layout(6), PolarGrid{}, with_hold(0.0));
    const std::string what = std::string(c.walker_sign > 0 ? "ahead" : "behind") + (c.post_behind ? ", post behind" : "");
    double x_m = 1.40;  // distance of the walker's near side from the robot's centre
    int holds = 0;
    for (int k = 0; k < 60; ++k) {
      if (k > 0 && x_m > 0.80 + 1e-9) x_m -= 0.05;
      std::vector<test::Reflector> scene = {{c.walker_sign * x_m, 0.0, 0.3}};
      if (c.post_behind) scene.push_back({-0.60, 0.0, 0.3});
      const auto images = render_scene(held.layout(), held.grid(), scene, 1e-3);
      held.set_odometry(0.0, 0.0);
      twin.set_odometry(0.0, 0.0);
      const ControllerOutput h = held.step(images.data(), 0.3, 0.0);
      const ControllerOutput t = twin.step(images.data(), 0.3, 0.0);
      EXPECT_DOUBLE_EQ(h.omega_rad_s, t.omega_rad_s) << what << ", tick " << k;
      if (c.post_behind) {
        EXPECT_TRUE(t.ca_rear.active) << what << ", tick " << k << ": the rear guard sees the post";
      }
      if (h.mover_hold) {
        ++holds;
        EXPECT_DOUBLE_EQ(h.v_m_s, std::min(t.v_m_s, c.expected_v_max_m_s)) << what << ", tick " << k;
      } else {
        EXPECT_DOUBLE_EQ(h.v_m_s, t.v_m_s) << what << ", tick " << k;
      }
    }
    EXPECT_GE(holds, 30) << what << ": held from the walker's last step on";
  }
}

TEST(MoverHold, ParamsValidateNameTheField) {
  EXPECT_EQ(validation_error(MoverHoldParams{}), "");
  MoverHoldParams p;
  for (double bad : {-0.1, std::nan("")}) {
    p = MoverHoldParams{};
    p.hold_s = bad;
    EXPECT_NE(validation_error(p).find("hold_s"), std::string::npos) << bad << ": " << validation_error(p);
  }
  p = MoverHoldParams{};
  p.radius_m = 0.0;
  EXPECT_NE(validation_error(p).find("radius_m"), std::string::npos) << validation_error(p);
  p = MoverHoldParams{};
  p.min_ticks = 0;
  EXPECT_NE(validation_error(p).find("min_ticks"), std::string::npos) << validation_error(p);
  for (double bad : {0.05, -1.5, std::nan("")}) {
    p = MoverHoldParams{};
    p.reverse_v_m_s = bad;
    EXPECT_NE(validation_error(p).find("reverse_v_m_s"), std::string::npos) << bad << ": " << validation_error(p);
  }
  ControllerParams c = with_hold(3.0);
  c.memory.horizon_s = 0.0;  // no memory: nothing measures the closing speeds
  const std::string message = validation_error(c);
  EXPECT_NE(message.find("mover_hold.hold_s"), std::string::npos) << message;
  EXPECT_NE(message.find("memory.horizon_s"), std::string::npos) << message;
}

}  // namespace
}  // namespace afnav
