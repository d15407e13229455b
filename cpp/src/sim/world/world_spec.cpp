#include "afnav/sim/world/world_spec.hpp"

#include <string>

#include "afnav/control/error.hpp"

namespace afnav::sim {

void AgentSpec::validate() const {
  const std::string where = "AgentSpec(" + label + ")";
  if (shape == AgentShape::kCircle) {
    require_positive(where, "radius_m", radius_m);
  } else {
    require_positive(where, "length_m", length_m);
    require_positive(where, "width_m", width_m);
  }
  require_positive(where, "speed_m_s", speed_m_s);
  require_positive(where, "turn_rate_rad_s", turn_rate_rad_s);
  require_non_negative(where, "start_delay_s", start_delay_s);
  require_non_negative(where, "reflectivity", reflectivity);
  require_non_negative(where, "yield_distance_m", yield_distance_m);
  require_non_negative(where, "yield_side_margin_m", yield_side_margin_m);
  require_non_negative(where, "yield_patience_s", yield_patience_s);
  require_positive(where, "sidestep_max_m", sidestep_max_m);
  if (reflectivity > 1.0) fail_argument(where, "reflectivity", reflectivity, "must be <= 1");
  if (waypoints_m.size() < 2)
    fail_argument(where, "waypoints_m.size()", waypoints_m.size(), "must be >= 2");
  for (std::size_t i = 0; i < waypoints_m.size(); ++i) {
    for (int k = 0; k < 2; ++k)
      require_finite(where, "waypoints_m[" + std::to_string(i) + "][" + std::to_string(k) + "]", waypoints_m[i][k]);
    const std::size_t next = (i + 1) % waypoints_m.size();
    if ((loop || next != 0) && (waypoints_m[next] - waypoints_m[i]).norm() <= 0.0)
      fail_argument(where, "waypoints_m[" + std::to_string(next) + "]", "(repeat)",
                    "must differ from the waypoint before it");
  }
}

void WorldSpec::validate() const {
  for (std::size_t i = 0; i < walls.size(); ++i) {
    try {
      walls[i].segment.validate();
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("WorldSpec.walls[" + std::to_string(i) + "] (" + walls[i].label + "): " + e.what());
    }
  }
  for (std::size_t i = 0; i < circles.size(); ++i) {
    try {
      circles[i].circle.validate();
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("WorldSpec.circles[" + std::to_string(i) + "] (" + circles[i].label + "): " + e.what());
    }
  }
  for (std::size_t i = 0; i < agents.size(); ++i) {
    try {
      agents[i].validate();
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("WorldSpec.agents[" + std::to_string(i) + "]: " + e.what());
    }
  }
}

}  // namespace afnav::sim
