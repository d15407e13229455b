// Each layer against hand-built truth: point reflectors and walls placed in the robot frame, rendered
// into every sensor of several Table I layouts (including 9, behind the centre, and the asymmetric
// 2, 7, 10; 6 and 10 carry a backward-looking sensor).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "afnav/control/controller/layered_controller.hpp"
#include "test_controller_scene.hpp"

namespace afnav {
namespace {
using test::append;
using test::Reflector;
using test::render_scene;
using test::Scene;
using test::table1_layout;
using test::wall;

constexpr double kVin = 0.25, kOmegaIn = 0.05;
constexpr double kNoise = 1e-3;  // the noise floor of the energy scale

// The paper's laws: CA turns away from the nearer side (afnav's default turns the way the input
// turns, tested in test_ca_commitment.cpp).
ControllerParams paper_ca() {
  ControllerParams p;
  p.ca.turn_toward_input = false;
  return p;
}

// One controller per layout for the whole suite (masks are built once), reset before each use.
LayeredController& controller_for(int layout) {
  static std::vector<std::unique_ptr<LayeredController>> cache(11);
  auto& c = cache.at(static_cast<std::size_t>(layout));
  if (!c) c = std::make_unique<LayeredController>(table1_layout(layout), PolarGrid{}, paper_ca());
  c->reset();
  return *c;
}

ControllerOutput one_tick(int layout, const std::vector<Reflector>& scene, double noise = kNoise) {
  LayeredController& c = controller_for(layout);
  const Scene s = render_scene(c.layout(), c.grid(), scene, noise);
  return c.step(s.data(), kVin, kOmegaIn);
}

class EveryLayout : public ::testing::TestWithParam<int> {};
INSTANTIATE_TEST_SUITE_P(TableI, EveryLayout, ::testing::Range(1, 11));

TEST_P(EveryLayout, EmptyEnergyscapesPassTheInputUnchanged) {
  for (double noise : {0.0, kNoise}) {
    const ControllerOutput o = one_tick(GetParam(), {}, noise);
    EXPECT_EQ(o.layer, ActiveLayer::input) << to_string(o.layer);
    EXPECT_EQ(o.status, StepStatus::ok);
    EXPECT_DOUBLE_EQ(o.v_m_s, kVin);
    EXPECT_DOUBLE_EQ(o.omega_rad_s, kOmegaIn);
    EXPECT_FALSE(o.v_limited || o.omega_limited);
  }
}

TEST_P(EveryLayout, ObstacleAheadLeftTurnsRightAndSlowsDown) {
  const ControllerOutput o = one_tick(GetParam(), {{1.1, 0.15, 1.0}});
  ASSERT_EQ(o.layer, ActiveLayer::obstacle_avoidance) << to_string(o.layer);
  EXPECT_LT(o.omega_rad_s, kOmegaIn - 0.2);  // clearly to the right of the requested turn
  EXPECT_LT(o.v_m_s, kVin);
  EXPECT_GE(o.v_m_s, 0.0);  // OA slows down, never reverses
  EXPECT_GT(o.oa.sums.signed_sum, 0.0);  // the energy is on the left
  // And the mirror image turns left.
  const ControllerOutput m = one_tick(GetParam(), {{1.1, -0.15, 1.0}});
  ASSERT_EQ(m.layer, ActiveLayer::obstacle_avoidance);
  EXPECT_GT(m.omega_rad_s, kOmegaIn + 0.2);
}

TEST_P(EveryLayout, ObstacleInsideTheCaDiscStopsRotatesAwayAndReversesAfterFourTicks) {
  // The paper's CA alone: with the echo memory on, the image's near flank of this obstacle (at the
  // edge of the 0.5 m blind range) would rightly be held after the image clears.
  ControllerParams paper = paper_ca();
  paper.memory.horizon_s = 0.0;
  LayeredController c(table1_layout(GetParam()), PolarGrid{}, paper);
  const Scene s = render_scene(c.layout(), c.grid(), {{0.7, 0.1, 1.0}}, kNoise);
  for (int tick = 1; tick <= 6; ++tick) {
    const ControllerOutput o = c.step(s.data(), kVin, kOmegaIn);
    ASSERT_EQ(o.layer, ActiveLayer::collision_avoidance) << "tick " << tick;
    EXPECT_EQ(o.ca_consecutive, tick);
    EXPECT_DOUBLE_EQ(o.omega_rad_s, -0.5) << "rotate right, away from the left reflector";
    EXPECT_DOUBLE_EQ(o.v_m_s, tick < 4 ? 0.0 : -0.1) << "tick " << tick;
  }
  // Cleared: the count restarts.
  const Scene empty = render_scene(c.layout(), c.grid(), {}, kNoise);
  EXPECT_EQ(c.step(empty.data(), kVin, kOmegaIn).ca_consecutive, 0);
  const ControllerOutput again = c.step(s.data(), kVin, kOmegaIn);
  EXPECT_EQ(again.ca_consecutive, 1);
  EXPECT_DOUBLE_EQ(again.v_m_s, 0.0);
}

// CA reverses at the robot's most negative speed (limits.v_min_m_s).
TEST(CollisionAvoidance, TurnsLeftForAnObstacleOnTheRightAndHonoursTheConfiguredCount) {
  ControllerParams p = paper_ca();
  p.ca.reverse_after_ticks = 2;
  p.ca.omega_rad_s = 0.7;
  p.limits.v_min_m_s = -0.07;
  LayeredController c(table1_layout(4), PolarGrid{}, p);
  const Scene s = render_scene(c.layout(), c.grid(), {{0.65, -0.15, 1.0}}, kNoise);
  ControllerOutput o = c.step(s.data(), kVin, 0.0);
  EXPECT_DOUBLE_EQ(o.omega_rad_s, 0.7);
  EXPECT_DOUBLE_EQ(o.v_m_s, 0.0);
  o = c.step(s.data(), kVin, 0.0);
  EXPECT_DOUBLE_EQ(o.v_m_s, -0.07);
  c.reset();
  EXPECT_EQ(c.step(s.data(), kVin, 0.0).ca_consecutive, 1);
}

TEST(CollisionAvoidance, DoesNotReverseIntoAnObstacleTheRearSensorSees) {
  // Layout 6 has a backward-looking sensor at the centre.
  LayeredController& c = controller_for(6);
  const Scene s = render_scene(c.layout(), c.grid(), {{0.7, 0.1, 1.0}, {-0.6, 0.0, 1.0}}, kNoise);
  for (int tick = 1; tick <= 5; ++tick) {
    const ControllerOutput o = c.step(s.data(), kVin, 0.0);
    ASSERT_EQ(o.layer, ActiveLayer::collision_avoidance);
    EXPECT_TRUE(o.ca_rear.active);
    EXPECT_DOUBLE_EQ(o.v_m_s, 0.0);
  }
}

TEST(CollisionAvoidance, ARearObstacleAloneIsNotACollision) {
  const ControllerOutput o = one_tick(10, {{-0.6, 0.05, 1.0}});
  EXPECT_TRUE(o.ca_rear.active);
  EXPECT_NE(o.layer, ActiveLayer::collision_avoidance);
}

TEST_P(EveryLayout, TwoCloseWallsOffCentreMakeRcfSteerTowardsTheMiddle) {
  std::vector<Reflector> walls = wall(0.45, 0.05);
  append(walls, wall(-0.65, 0.05));
  const ControllerOutput o = one_tick(GetParam(), walls);
  ASSERT_EQ(o.layer, ActiveLayer::reactive_corridor) << to_string(o.layer);
  EXPECT_LT(o.omega_rad_s, kOmegaIn - 0.05) << "left wall closer: turn right";
  EXPECT_DOUBLE_EQ(o.v_m_s, kVin);
  std::vector<Reflector> mirrored = wall(-0.45, 0.05);
  append(mirrored, wall(0.65, 0.05));
  const ControllerOutput m = one_tick(GetParam(), mirrored);
  EXPECT_GT(m.omega_rad_s, o.omega_rad_s + 0.1) << "the mirror image turns further left";
  // Layout 5 sees the ahead-right band only at the edge of its forward-left sensor's field of view;
  // its energy balance is biased to the right, enough to cancel the mirror image's left turn.
  if (GetParam() != 5) {
    EXPECT_GT(m.omega_rad_s, kOmegaIn + 0.05) << "right wall closer: turn left";
  }
}

// RCF balances energy, so it is quiet in the middle only where the layout sees both sides alike:
// the mirror-symmetric layouts. (AFF's corridor law, below, is quiet in the middle for all.)
TEST(ReactiveCorridor, QuietInTheMiddleForSymmetricLayouts) {
  std::vector<Reflector> walls = wall(0.55, 0.05);
  append(walls, wall(-0.55, 0.05));
  for (int layout : {1, 4, 8, 9}) {
    const ControllerOutput o = one_tick(layout, walls, 0.0);
    ASSERT_EQ(o.layer, ActiveLayer::reactive_corridor) << layout;
    EXPECT_NEAR(o.omega_rad_s, kOmegaIn, 0.01) << "layout " << layout;
  }
}

TEST_P(EveryLayout, TwoFarWallsMakeTheCorridorLawSteerToTheMiddleAndBeQuietThere) {
  std::vector<Reflector> centred = wall(1.2, 0.05);
  append(centred, wall(-1.2, 0.05));
  const ControllerOutput mid = one_tick(GetParam(), centred);
  ASSERT_EQ(mid.layer, ActiveLayer::flow_corridor) << to_string(mid.layer);
  EXPECT_NEAR(mid.d_l_m, 1.2, 0.03);
  EXPECT_NEAR(mid.d_r_m, 1.2, 0.03);
  EXPECT_NEAR(mid.omega_rad_s, kOmegaIn, 0.03);
  EXPECT_DOUBLE_EQ(mid.v_m_s, kVin);

  std::vector<Reflector> off = wall(1.0, 0.05);
  append(off, wall(-1.4, 0.05));
  const ControllerOutput o = one_tick(GetParam(), off);
  ASSERT_EQ(o.layer, ActiveLayer::flow_corridor);
  EXPECT_NEAR(o.d_l_m, 1.0, 0.03);
  EXPECT_NEAR(o.d_r_m, 1.4, 0.03);
  EXPECT_NEAR(o.omega_rad_s, kOmegaIn + (o.d_l_m - o.d_r_m), 1e-12);
  EXPECT_LT(o.omega_rad_s, kOmegaIn - 0.3) << "closer to the left wall: turn right";
}

TEST_P(EveryLayout, ASingleWallAtADriftingDistanceIsCorrected) {
  LayeredController& c = controller_for(GetParam());
  // The robot drifts away from a wall on its left: 1.00, 1.02, ... 1.16 m.
  double total_correction = 0.0;
  for (int tick = 0; tick <= 8; ++tick) {
    const double d = 1.0 + 0.02 * tick;
    const Scene s = render_scene(c.layout(), c.grid(), wall(d, 0.05), kNoise);
    const ControllerOutput o = c.step(s.data(), kVin, kOmegaIn);
    ASSERT_EQ(o.layer, ActiveLayer::flow_single_wall) << "tick " << tick << ": " << to_string(o.layer);
    ASSERT_TRUE(o.has_d_s);
    EXPECT_NEAR(o.d_s_m, d, 0.03);
    EXPECT_EQ(o.has_d_p, tick > 0) << "d_p exists from the second consecutive tick";
    if (tick == 0) {
      EXPECT_DOUBLE_EQ(o.omega_rad_s, kOmegaIn);
    }
    if (o.has_d_p) {
      EXPECT_NEAR(o.omega_rad_s, kOmegaIn + (o.d_s_m - o.d_p_m), 1e-12);
    }
    total_correction += o.omega_rad_s - kOmegaIn;
  }
  EXPECT_GT(total_correction, 0.1) << "turned left, back towards the wall it drifts away from";

  // A wall on the right drifting closer (-1.2 -> -1.04) is corrected by turning left too.
  c.reset();
  total_correction = 0.0;
  for (int tick = 0; tick <= 8; ++tick) {
    const Scene s = render_scene(c.layout(), c.grid(), wall(-1.2 + 0.02 * tick, 0.05), kNoise);
    const ControllerOutput o = c.step(s.data(), kVin, kOmegaIn);
    ASSERT_EQ(o.layer, ActiveLayer::flow_single_wall);
    total_correction += o.omega_rad_s - kOmegaIn;
  }
  EXPECT_GT(total_correction, 0.1);
}

TEST(Subsumption, CollisionAvoidanceWinsOverEverything) {
  std::vector<Reflector> scene = wall(0.5, 0.05);
  append(scene, wall(-1.2, 0.05));
  scene.push_back({1.2, 0.0, 1.0});
  scene.push_back({0.7, -0.1, 1.0});
  const ControllerOutput o = one_tick(4, scene);
  EXPECT_EQ(o.layer, ActiveLayer::collision_avoidance);
  EXPECT_TRUE(o.oa.active && o.rcf.active);
  EXPECT_DOUBLE_EQ(o.omega_rad_s, 0.5);  // away from the right-hand reflector
}

TEST(Subsumption, ObstacleAvoidanceWinsOverCorridors) {
  std::vector<Reflector> scene = wall(0.5, 0.05);
  append(scene, wall(-0.6, 0.05));
  scene.push_back({1.3, -0.1, 1.0});
  const ControllerOutput o = one_tick(1, scene);
  EXPECT_EQ(o.layer, ActiveLayer::obstacle_avoidance);
  EXPECT_TRUE(o.rcf.active);
}

// The same situation through two different layouts: the same decision.
TEST(SameSituationDifferentLayouts, GiveTheSameDecision) {
  struct Situation {
    const char* name;
    std::vector<Reflector> scene;
  };
  std::vector<Reflector> corridor = wall(0.9, 0.05);
  append(corridor, wall(-1.3, 0.05));
  const std::vector<Situation> situations = {
      {"obstacle ahead-left", {{1.1, 0.15, 1.0}}},
      {"obstacle ahead-right", {{1.1, -0.2, 1.0}}},
      {"collision left", {{0.68, 0.12, 1.0}}},
      {"single wall right", wall(-1.1, 0.05)},
      {"corridor", corridor},
  };
  const std::vector<std::pair<int, int>> pairs = {{1, 4}, {2, 7}, {9, 10}, {3, 8}, {5, 6}};
  for (const Situation& s : situations) {
    for (auto [a, b] : pairs) {
      const ControllerOutput oa = one_tick(a, s.scene), ob = one_tick(b, s.scene);
      EXPECT_EQ(oa.layer, ob.layer) << s.name << ": layouts " << a << " and " << b << ": "
                                    << to_string(oa.layer) << " vs " << to_string(ob.layer);
      const double ta = oa.omega_rad_s - kOmegaIn, tb = ob.omega_rad_s - kOmegaIn;
      EXPECT_EQ(ta > 1e-3, tb > 1e-3) << s.name << " " << a << "/" << b;
      EXPECT_EQ(ta < -1e-3, tb < -1e-3) << s.name << " " << a << "/" << b;
      EXPECT_EQ(oa.v_m_s < kVin, ob.v_m_s < kVin) << s.name;
      if (oa.has_corridor && ob.has_corridor) {
        EXPECT_NEAR(oa.d_l_m, ob.d_l_m, 0.03);
        EXPECT_NEAR(oa.d_r_m, ob.d_r_m, 0.03);
        EXPECT_NEAR(oa.omega_rad_s, ob.omega_rad_s, 0.06);
      }
    }
  }
}

}  // namespace
}  // namespace afnav
