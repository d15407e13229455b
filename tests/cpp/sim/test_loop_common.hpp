#pragma once
// Shared by the closed-loop tests: a static wall segment added to a LoopSetup's world.
#include <Eigen/Core>

#include "afnav/sim/loop/loop_setup.hpp"

namespace afnav::sim::test {

inline void add_wall(LoopSetup& s, const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m) {
  StaticWall w;
  w.segment.a_m = a_m;
  w.segment.b_m = b_m;
  s.world.walls.push_back(w);
}

}  // namespace afnav::sim::test
