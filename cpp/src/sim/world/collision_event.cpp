#include "afnav/sim/world/collision_event.hpp"

namespace afnav::sim {

const char* to_string(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::kWall: return "wall";
    case ObjectKind::kCircle: return "circle";
    case ObjectKind::kAgent: return "agent";
  }
  return "unknown";
}

}  // namespace afnav::sim
