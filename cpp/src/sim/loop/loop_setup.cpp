#include "afnav/sim/loop/loop_setup.hpp"

#include <string>

#include "afnav/control/error.hpp"

namespace afnav::sim {

void StartZone::validate() const {
  require_finite("StartZone", "x_min_m", x_min_m);
  require_finite("StartZone", "x_max_m", x_max_m);
  require_finite("StartZone", "y_min_m", y_min_m);
  require_finite("StartZone", "y_max_m", y_max_m);
  require_finite("StartZone", "heading_min_rad", heading_min_rad);
  require_finite("StartZone", "heading_max_rad", heading_max_rad);
  if (x_max_m < x_min_m) fail_argument("StartZone", "x_max_m", x_max_m, "must be >= x_min_m");
  if (y_max_m < y_min_m) fail_argument("StartZone", "y_max_m", y_max_m, "must be >= y_min_m");
  if (heading_max_rad < heading_min_rad)
    fail_argument("StartZone", "heading_max_rad", heading_max_rad, "must be >= heading_min_rad");
  require_non_negative("StartZone", "min_clearance_m", min_clearance_m);
}

void LoopParams::validate() const {
  require_positive("LoopParams", "tick_s", tick_s);
  if (physics_substeps < 1) fail_argument("LoopParams", "physics_substeps", physics_substeps, "must be >= 1");
  require_positive("LoopParams", "timeout_s", timeout_s);
  if (record_every_ticks < 0) fail_argument("LoopParams", "record_every_ticks", record_every_ticks, "must be >= 0");
  if (record_range_pool < 1) fail_argument("LoopParams", "record_range_pool", record_range_pool, "must be >= 1");
}

void LoopSetup::validate() const {
  auto prefixed = [](const char* field, auto&& check) {
    try {
      check();
    } catch (const InvalidArgument& e) {
      throw InvalidArgument(std::string("LoopSetup.") + field + ": " + e.what());
    }
  };
  prefixed("world", [&] { world.validate(); });
  prefixed("robot", [&] { robot.validate(); });
  prefixed("start_zone", [&] { start_zone.validate(); });
  prefixed("guidance", [&] { guidance.validate(); });
  prefixed("loop", [&] { loop.validate(); });
  if (!route_grid.empty()) prefixed("route_grid", [&] { route_grid.validate(); });
  if (waypoints_m.empty()) fail_argument("LoopSetup", "waypoints_m.size()", 0, "must be >= 1");
  for (std::size_t i = 0; i < waypoints_m.size(); ++i)
    for (int k = 0; k < 2; ++k)
      require_finite("LoopSetup", "waypoints_m[" + std::to_string(i) + "][" + std::to_string(k) + "]",
                     waypoints_m[i][k]);
  for (std::size_t j = 0; j < sensors.size(); ++j)
    prefixed(("sensors[" + std::to_string(j) + "]").c_str(), [&] { sensors[j].validate(); });
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const std::string name = "faults[" + std::to_string(i) + "]";
    prefixed(name.c_str(), [&] { faults[i].validate(); });
    if (faults[i].sensor >= static_cast<int>(sensors.size()))
      fail_argument("LoopSetup", name + ".sensor", faults[i].sensor,
                    "must be < the number of sensors (" + std::to_string(sensors.size()) + ")");
    for (std::size_t k = 0; k < i; ++k)
      if (faults[k].sensor == faults[i].sensor && faults[k].from_s < faults[i].to_s && faults[i].from_s < faults[k].to_s)
        fail_argument("LoopSetup", name + ".from_s", faults[i].from_s,
                      "overlaps faults[" + std::to_string(k) + "] of the same sensor in time");
  }
}

}  // namespace afnav::sim
