// CA turn commitment (params.hpp, CollisionAvoidanceParams): the turn memory keeps CA's direction
// across episodes that follow closely; the follow-through mirrors an on-the-spot input turn that
// would turn the robot straight back into what CA turned it away from. Hand-built point obstacles
// in the robot frame; the echo memory is off so that an emptied image is empty to every layer.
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

ControllerParams params(int memory_ticks, int follow_ticks) {
  ControllerParams p;
  p.memory.horizon_s = 0.0;
  p.ca.turn_toward_input = false;  // the paper's rule picks the turn; the commitment keeps it
  p.ca.turn_memory_ticks = memory_ticks;
  p.ca.follow_through_ticks = follow_ticks;
  return p;
}

struct Scenes {
  Scene right, left, empty;  // an obstacle 0.67 m ahead, 0.15 m to the right / left; nothing
  explicit Scenes(const LayeredController& c)
      : right(render_scene(c.layout(), c.grid(), {{0.65, -0.15, 1.0}}, kNoise)),
        left(render_scene(c.layout(), c.grid(), {{0.65, 0.15, 1.0}}, kNoise)),
        empty(render_scene(c.layout(), c.grid(), {}, kNoise)) {}
};

// The turn sign of a CA episode on `second` after one on `first` and `gap` empty ticks.
int second_turn(int memory_ticks, int gap) {
  LayeredController c(table1_layout(4), PolarGrid{}, params(memory_ticks, 0));
  const Scenes s(c);
  EXPECT_EQ(c.step(s.right.data(), 0.2, 0.0).ca_turn_sign, 1);  // obstacle right: turn left
  for (int k = 0; k < gap; ++k) EXPECT_NE(c.step(s.empty.data(), 0.2, 0.0).layer, ActiveLayer::collision_avoidance);
  const ControllerOutput o = c.step(s.left.data(), 0.2, 0.0);
  EXPECT_EQ(o.layer, ActiveLayer::collision_avoidance);
  return o.ca_turn_sign;
}
}  // namespace

TEST(CaTurnMemory, KeepsTheTurnOfAnEpisodeThatEndedWithinTheMemory) {
  EXPECT_EQ(second_turn(0, 1), -1) << "the paper: obstacle on the left, turn right";
  EXPECT_EQ(second_turn(3, 1), 1);
  EXPECT_EQ(second_turn(3, 3), 1);   // 3 empty ticks: the new episode begins 3 ticks after the last CA
  EXPECT_EQ(second_turn(3, 4), -1);  // 4: past the memory, picked afresh
}

TEST(CaFollowThrough, MirrorsAnOnTheSpotTurnAgainstCaForAtMostTheConfiguredTicks) {
  LayeredController c(table1_layout(4), PolarGrid{}, params(0, 3));
  const Scenes s(c);
  ASSERT_EQ(c.step(s.right.data(), 0.0, -0.4).ca_turn_sign, 1);  // CA turns left, the input wants right
  for (int k = 0; k < 3; ++k) {
    const ControllerOutput o = c.step(s.empty.data(), 0.0, -0.4);
    EXPECT_EQ(o.layer, ActiveLayer::input);
    EXPECT_TRUE(o.ca_follow_through) << "tick " << k;
    EXPECT_DOUBLE_EQ(o.omega_rad_s, 0.4) << "tick " << k;
    EXPECT_DOUBLE_EQ(o.v_m_s, 0.0);
    EXPECT_DOUBLE_EQ(o.omega_in_rad_s, -0.4) << "the report keeps the input as given";
  }
  const ControllerOutput after = c.step(s.empty.data(), 0.0, -0.4);
  EXPECT_FALSE(after.ca_follow_through);
  EXPECT_DOUBLE_EQ(after.omega_rad_s, -0.4);
}

TEST(CaFollowThrough, EndsWhenTheInputDrivesOrTurnsCasWay) {
  for (const double v_in : {0.2, 0.0}) {
    const double omega_first = v_in > 0.0 ? -0.4 : 0.3;  // drives (against CA) / turns CA's way
    LayeredController c(table1_layout(4), PolarGrid{}, params(0, 50));
    const Scenes s(c);
    ASSERT_EQ(c.step(s.right.data(), 0.0, -0.4).ca_turn_sign, 1);
    const ControllerOutput first = c.step(s.empty.data(), v_in, omega_first);
    EXPECT_FALSE(first.ca_follow_through);
    EXPECT_DOUBLE_EQ(first.omega_rad_s, omega_first);
    // Ended: a later on-the-spot turn against CA is the input's own.
    const ControllerOutput later = c.step(s.empty.data(), 0.0, -0.4);
    EXPECT_FALSE(later.ca_follow_through);
    EXPECT_DOUBLE_EQ(later.omega_rad_s, -0.4);
  }
}

TEST(CaFollowThrough, OffByDefaultAndValidated) {
  LayeredController c(table1_layout(4), PolarGrid{}, params(0, 0));
  const Scenes s(c);
  ASSERT_EQ(c.step(s.right.data(), 0.0, -0.4).layer, ActiveLayer::collision_avoidance);
  EXPECT_DOUBLE_EQ(c.step(s.empty.data(), 0.0, -0.4).omega_rad_s, -0.4);
  ControllerParams bad;
  bad.ca.follow_through_ticks = -1;
  EXPECT_THROW(bad.validate(), InvalidArgument);
  bad = ControllerParams{};
  bad.ca.turn_memory_ticks = -2;
  EXPECT_THROW(bad.validate(), InvalidArgument);
  bad = ControllerParams{};
  bad.ca.follow_through_max_v_m_s = -0.1;
  EXPECT_THROW(bad.validate(), InvalidArgument);
}

}  // namespace afnav

namespace afnav {
TEST(CaTurnTowardInput, TurnsTheWayTheInputTurnsWhenItTurnsEnough) {
  ControllerParams p = params(0, 0);
  p.ca.turn_toward_input = true;
  LayeredController c(test::table1_layout(4), PolarGrid{}, p);
  const Scenes s(c);  // obstacle on the right: the paper's rule turns left
  EXPECT_EQ(c.step(s.right.data(), 0.2, -0.3).ca_turn_sign, -1) << "the input turns right";
  c.reset();
  EXPECT_EQ(c.step(s.right.data(), 0.2, 0.01).ca_turn_sign, 1) << "too small a turn: the nearer side";
  c.reset();
  EXPECT_EQ(c.step(s.left.data(), 0.2, 0.3).ca_turn_sign, 1);
  ControllerParams bad;
  bad.ca.turn_toward_input_min_rad_s = -1.0;
  EXPECT_THROW(bad.validate(), InvalidArgument);
}
}  // namespace afnav
