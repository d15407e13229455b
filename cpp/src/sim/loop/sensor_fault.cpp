#include "afnav/sim/loop/sensor_fault.hpp"

#include <cmath>

#include "afnav/control/error.hpp"

namespace afnav::sim {

const char* to_string(FaultKind kind) {
  switch (kind) {
    case FaultKind::dead: return "dead";
    case FaultKind::nan: return "nan";
    case FaultKind::stale: return "stale";
    case FaultKind::noise: return "noise";
    case FaultKind::delay: return "delay";
  }
  return "unknown";
}

FaultKind fault_kind_from_string(const std::string& name) {
  for (FaultKind k : {FaultKind::dead, FaultKind::nan, FaultKind::stale, FaultKind::noise, FaultKind::delay})
    if (name == to_string(k)) return k;
  throw InvalidArgument("SensorFault: kind = " + name + " must be one of dead, nan, stale, noise, delay");
}

void SensorFault::validate() const {
  if (sensor < 0) fail_argument("SensorFault", "sensor", sensor, "must be >= 0");
  if (static_cast<int>(kind) > static_cast<int>(FaultKind::delay))
    fail_argument("SensorFault", "kind", static_cast<int>(kind), "is not a FaultKind");
  require_non_negative("SensorFault", "from_s", from_s);
  if (std::isnan(to_s) || !(to_s > from_s)) fail_argument("SensorFault", "to_s", to_s, "must be > from_s");
  require_non_negative("SensorFault", "factor", factor);
  if (delay_ticks < 1 || delay_ticks > kMaxDelayTicks)
    fail_argument("SensorFault", "delay_ticks", delay_ticks, "must be in [1, " + std::to_string(kMaxDelayTicks) + "]");
}

}  // namespace afnav::sim
