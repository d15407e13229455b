#pragma once
// A collision: the robot's body began touching an object (a Box2D contact began).
#include <string>

namespace afnav::sim {

enum class ObjectKind { kWall, kCircle, kAgent };

struct CollisionEvent {
  double t_s = 0.0;          // simulated time of the physics step in which it began [s]
  double x_m = 0.0;          // contact point, world frame [m]
  double y_m = 0.0;
  double robot_x_m = 0.0;    // robot centre at that moment [m]
  double robot_y_m = 0.0;
  ObjectKind kind = ObjectKind::kWall;
  int index = 0;             // index in WorldSpec::walls / circles / agents
  std::string what;          // the object's label
};

const char* to_string(ObjectKind kind);

}  // namespace afnav::sim
