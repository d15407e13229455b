// CA's turn direction (CollisionAvoidanceParams): picked when an episode begins, by the paper's
// rule or the input's turn. Hand-built point obstacles in the robot frame; the echo memory is off
// so that an emptied image is empty to every layer.
#include <vector>

#include <gtest/gtest.h>

#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/control/error.hpp"
#include "test_controller_scene.hpp"

namespace afnav {
namespace {
using test::render_scene;
using test::Scene;
using test::table1_layout;

constexpr double kNoise = 1e-3;

ControllerParams params() {
  ControllerParams p;
  p.memory.horizon_s = 0.0;
  p.ca.turn_toward_input = false;  // the paper's rule picks the turn
  return p;
}

struct Scenes {
  Scene right, left, empty;  // an obstacle 0.67 m ahead, 0.15 m to the right / left; nothing
  explicit Scenes(const LayeredController& c)
      : right(render_scene(c.layout(), c.grid(), {{0.65, -0.15, 1.0}}, kNoise)),
        left(render_scene(c.layout(), c.grid(), {{0.65, 0.15, 1.0}}, kNoise)),
        empty(render_scene(c.layout(), c.grid(), {}, kNoise)) {}
};

// The turn sign of a CA episode on `left` after one on `right` and `gap` ticks between them, each
// empty (a sensor sees nothing) or blind (no frame at all).
int second_turn(int gap, bool blind) {
  LayeredController c(table1_layout(4), PolarGrid{}, params());
  const Scenes s(c);
  EXPECT_EQ(c.step(s.right.data(), 0.2, 0.0).ca_turn_sign, 1);  // obstacle right: turn left
  const std::vector<const float*> none(static_cast<std::size_t>(c.sensor_count()), nullptr);
  for (int k = 0; k < gap; ++k) {
    const ControllerOutput o = blind ? c.step(none.data(), 0.2, 0.0) : c.step(s.empty.data(), 0.2, 0.0);
    EXPECT_NE(o.layer, ActiveLayer::collision_avoidance);
  }
  const ControllerOutput o = c.step(s.left.data(), 0.2, 0.0);
  EXPECT_EQ(o.layer, ActiveLayer::collision_avoidance);
  return o.ca_turn_sign;
}
}  // namespace

TEST(CaTurn, ANewEpisodePicksItsTurnAfreshAfterATickWithoutCa) {
  EXPECT_EQ(second_turn(1, false), -1) << "the paper: obstacle on the left, turn right";
  EXPECT_EQ(second_turn(3, false), -1);
}

TEST(CaTurn, AnEpisodeThatOnlyBlindTicksInterruptedKeepsItsTurn) {
  EXPECT_EQ(second_turn(1, true), 1);
  EXPECT_EQ(second_turn(3, true), 1);
}

}  // namespace afnav

namespace afnav {
TEST(CaTurnTowardInput, TurnsTheWayTheInputTurnsWhenItTurnsEnough) {
  ControllerParams p = params();
  p.ca.turn_toward_input = true;
  LayeredController c(test::table1_layout(4), PolarGrid{}, p);
  const Scenes s(c);  // obstacle on the right: the paper's rule turns left
  EXPECT_EQ(c.step(s.right.data(), 0.2, -0.3).ca_turn_sign, -1) << "the input turns right";
  c.reset();
  EXPECT_EQ(c.step(s.right.data(), 0.2, 0.01).ca_turn_sign, 1) << "too small a turn: the nearer side";
  c.reset();
  EXPECT_EQ(c.step(s.left.data(), 0.2, 0.3).ca_turn_sign, 1);
  // The smallest input turn CA follows is 0.05 rad/s.
  c.reset();
  EXPECT_EQ(c.step(s.right.data(), 0.2, -0.05).ca_turn_sign, -1) << "0.05 rad/s: followed";
  c.reset();
  EXPECT_EQ(c.step(s.right.data(), 0.2, -0.049).ca_turn_sign, 1) << "below 0.05 rad/s: the nearer side";
}
}  // namespace afnav
