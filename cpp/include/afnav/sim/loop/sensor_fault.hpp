#pragma once
// A sensor fault in the closed loop, part of a scenario ([[faults]], docs/world.md "Sensor
// faults"): from from_s to to_s, sensor j of the layout delivers no frame, all-NaN frames, its last
// frame again and again, frames with more noise, or late frames. The controller is not told: it
// sees what a robot's driver would hand it.
#include <cstdint>
#include <limits>
#include <string>

namespace afnav::sim {

enum class FaultKind : std::uint8_t {
  dead = 0,  // no frame (the policy gets nullptr)
  nan,       // every cell NaN
  stale,     // the last frame before the fault, repeated (zeros if the fault starts at t = 0)
  noise,     // rendered with the sonar's noise standard deviation times `factor`
  delay,     // the frame rendered delay_ticks ticks earlier (the first tick's frame before that)
};
const char* to_string(FaultKind kind);
// "dead", "nan", "stale", "noise", "delay"; throws InvalidArgument for another name.
FaultKind fault_kind_from_string(const std::string& name);

struct SensorFault {
  int sensor = 0;                  // index into the layout, >= 0 (and < the layout's size: LoopSetup)
  FaultKind kind = FaultKind::dead;
  double from_s = 0.0;             // active from this simulated time on [s], >= 0
  double to_s = std::numeric_limits<double>::infinity();  // until this time (exclusive) [s], > from_s; inf: to the end
  double factor = 1.0;             // noise: the noise standard deviation's factor, >= 0 (kind noise only)
  int delay_ticks = 1;             // delay: how many ticks late, in [1, kMaxDelayTicks] (kind delay only)
  static constexpr int kMaxDelayTicks = 100;

  // Active at the tick that starts at t_s.
  bool active(double t_s) const { return t_s >= from_s && t_s < to_s; }
  void validate() const;  // throws afnav::InvalidArgument("SensorFault: <field> = <value> ...")
};

}  // namespace afnav::sim
