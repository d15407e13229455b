#include "afnav/control/controller/controller_output.hpp"

namespace afnav {

const char* to_string(ActiveLayer layer) {
  switch (layer) {
    case ActiveLayer::input: return "input";
    case ActiveLayer::collision_avoidance: return "collision_avoidance";
    case ActiveLayer::obstacle_avoidance: return "obstacle_avoidance";
    case ActiveLayer::reactive_corridor: return "reactive_corridor";
    case ActiveLayer::flow_single_wall: return "flow_single_wall";
    case ActiveLayer::flow_corridor: return "flow_corridor";
    case ActiveLayer::blind: return "blind";
  }
  return "unknown";
}

const char* to_string(StepStatus status) {
  switch (status) {
    case StepStatus::ok: return "ok";
    case StepStatus::degraded: return "degraded";
    case StepStatus::blind: return "blind";
  }
  return "unknown";
}

const char* to_string(SensorState state) {
  switch (state) {
    case SensorState::used: return "used";
    case SensorState::missing: return "missing";
    case SensorState::stale: return "stale";
    case SensorState::invalid: return "invalid";
  }
  return "unknown";
}

}  // namespace afnav
