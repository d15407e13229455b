// The layered controller as the closed loop's policy (layered_policy.hpp): the obstacle points it
// hands the guidance's slide are the echo memory's up to horizon_s, while an echo kept longer beside
// the robot (near_horizon_s) still holds it in CA. Hand-built: one forward sonar (layout 1, 0.18 m
// ahead), a post seen once, then inside the sonar's 0.5 m blind range; Gaussian-blob energyscapes.
#include <gtest/gtest.h>

#include <vector>

#include "../control/test_controller_scene.hpp"
#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/sim/loop/layered_policy.hpp"

namespace afnav::sim {
namespace {

struct Seen {
  std::size_t remembered = 0, slide_points = 0;
  ControllerOutput out;
};

// The post at (x, 0) is seen on tick 0; odometry then puts the robot 0.3 m nearer in one tick (the
// post 0.34 m from the sonar: blind) and holds it still for `ticks` more. Images from the true pose.
Seen run(double near_horizon_s, int ticks) {
  ControllerParams params;
  params.memory.near_horizon_s = near_horizon_s;
  params.memory.record_peak_m = 0.02;
  LayeredController c(test::table1_layout(1), PolarGrid{}, params);
  LayeredPolicy policy(c);
  double post_x_m = 0.85;
  auto tick = [&] {
    const auto scene = test::render_scene(c.layout(), c.grid(), {{post_x_m, 0.0, 0.3}}, 1e-3);
    return c.step(scene.data(), 0.3, 0.0);
  };
  tick();
  EXPECT_GT(c.memory().size(), 0u) << "the post was recorded";
  c.set_odometry(3.0, 0.0);
  post_x_m -= 0.3;
  Seen s;
  s.out = tick();
  for (int k = 0; k < ticks; ++k) {
    c.set_odometry(0.0, 0.0);
    s.out = tick();
  }
  std::vector<Eigen::Vector2d> points;
  policy.obstacle_points(points);
  s.remembered = c.memory().size();
  s.slide_points = points.size();
  return s;
}

}  // namespace

TEST(LayeredPolicy, TheSlideGetsEchoesUpToTheHorizonWhileCaKeepsTheNearOnes) {
  const Seen early = run(10.0, 20);  // 2.1 s after it was seen
  EXPECT_GT(early.remembered, 0u);
  EXPECT_EQ(early.slide_points, early.remembered);
  EXPECT_EQ(early.out.layer, ActiveLayer::collision_avoidance);

  const Seen late = run(10.0, 35);  // 3.6 s: past horizon_s = 3 s, within near_horizon_s = 10 s
  EXPECT_GT(late.remembered, 0u);
  EXPECT_EQ(late.slide_points, 0u);
  EXPECT_EQ(late.out.layer, ActiveLayer::collision_avoidance);
  EXPECT_LE(late.out.v_m_s, 0.0);

  const Seen without = run(0.0, 35);  // no near horizon: forgotten at 3 s, CA lets the robot go
  EXPECT_EQ(without.remembered, 0u);
  EXPECT_NE(without.out.layer, ActiveLayer::collision_avoidance);
  EXPECT_GT(without.out.v_m_s, 0.0);
}

}  // namespace afnav::sim
