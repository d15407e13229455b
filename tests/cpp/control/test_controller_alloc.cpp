// step() does no heap allocation: this translation unit replaces the global operator new (for the
// whole test executable) with one that counts while a flag is set, and ticks through every layer.
#include <gtest/gtest.h>

#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/control/guidance/route_follower.hpp"
#include "test_controller_scene.hpp"

#include "../counting_new.hpp"  // this file is the executable's one includer

namespace afnav {
namespace {
using test::append;
using test::Reflector;
using test::wall;

struct CountAllocations {
  CountAllocations() {
    g_allocations = 0;
    g_counting = true;
  }
  ~CountAllocations() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};

TEST(ControllerAllocation, TheCounterSeesAnAllocation) {
  long n = 0;
  {
    CountAllocations counter;
    auto* v = new std::vector<int>(100);
    n = counter.count();
    delete v;
  }
  EXPECT_GE(n, 2);
}

TEST(ControllerAllocation, StepNeverAllocatesInAnyLayer) {
  LayeredController c(test::table1_layout(2));
  std::vector<std::vector<Reflector>> scenes;
  scenes.push_back({});                                     // input
  scenes.push_back({{0.7, 0.1, 1.0}});                      // CA
  scenes.push_back({{1.1, 0.15, 1.0}});                     // OA
  std::vector<Reflector> rcf = wall(0.45, 0.05);
  append(rcf, wall(-0.65, 0.05));
  scenes.push_back(rcf);                                    // RCF
  std::vector<Reflector> corridor = wall(1.0, 0.05);
  append(corridor, wall(-1.4, 0.05));
  scenes.push_back(corridor);                               // AFF corridor
  scenes.push_back(wall(1.1, 0.05));                        // AFF single
  std::vector<test::Scene> rendered;
  for (const auto& s : scenes) rendered.push_back(test::render_scene(c.layout(), c.grid(), s, 1e-3));
  std::vector<float> poisoned(c.grid().size(), std::numeric_limits<float>::quiet_NaN());
  const float* with_missing[3] = {rendered[1].pointers[0], nullptr, poisoned.data()};

  std::vector<ActiveLayer> layers;
  layers.reserve(64);
  TickProfile profile;
  long allocations = 0;
  {
    CountAllocations counter;
    for (int round = 0; round < 5; ++round) {
      for (const auto& s : rendered) layers.push_back(c.step(s.data(), 0.2, 0.0).layer);
    }
    layers.push_back(c.step(with_missing, 0.2, 0.0).layer);
    c.set_stale(0, true);
    layers.push_back(c.step(rendered[2].data(), 0.2, 0.0).layer);
    c.set_stale(0, false);
    layers.push_back(c.step_profiled(rendered[3].data(), 0.2, 0.0, profile).layer);
    c.reset();
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  // And the ticks went through every layer.
  for (ActiveLayer l : {ActiveLayer::input, ActiveLayer::collision_avoidance, ActiveLayer::obstacle_avoidance,
                        ActiveLayer::reactive_corridor, ActiveLayer::flow_corridor, ActiveLayer::flow_single_wall})
    EXPECT_NE(std::find(layers.begin(), layers.end(), l), layers.end()) << to_string(l);
}

TEST(ControllerAllocation, RouteFollowerStepNeverAllocates) {
  RouteFollower f;
  f.set_route({{0.0, 0.0}, {5.0, 0.0}, {5.0, 5.0}, {0.0, 5.0}});
  CountAllocations counter;
  for (int k = 0; k < 200; ++k) f.step(0.05 * k, 0.3 * std::sin(0.1 * k), 0.2 * std::cos(0.07 * k));
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace afnav
