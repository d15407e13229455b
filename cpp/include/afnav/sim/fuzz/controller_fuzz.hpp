#pragma once
// A long randomised run of LayeredController::step (afnav bench fuzz, and a libFuzzer-style entry):
// random layouts (1..8 sensors), grids and parameters, and hostile frames every tick (NaN, +-inf,
// huge, negative, all-zero, missing, stale marks, the same frame again; sprinkles of special values
// in otherwise sensible images), random and non-finite inputs and odometry. Every command must be
// finite and within the limits. Deterministic in the seed.
#include <cstddef>
#include <cstdint>
#include <string>

namespace afnav::sim {

struct ControllerFuzzStats {
  long ticks = 0;              // controller ticks run
  long configs = 0;            // controllers built (layout, grid, parameters)
  long configs_rejected = 0;   // of those, refused by validation (InvalidArgument at construction)
  long frames = 0;             // frames handed over (not nullptr)
  long invalid_frames = 0;     // frames the controller reported invalid (SensorState::invalid)
  long missing_frames = 0;     // nullptr frames
  long stale_sensors = 0;      // sensor-ticks marked stale
  long blind_ticks = 0;        // ticks with no usable sensor
  long bad_commands = 0;       // non-finite or out-of-limit commands, or an inconsistent report
  std::string first_bad;       // what the first bad command was (empty: none)
  void add(const ControllerFuzzStats& o);
};

// `ticks` ticks from `seed`, a new random controller every `ticks_per_config` ticks.
ControllerFuzzStats fuzz_controller(std::uint64_t seed, long ticks, int ticks_per_config = 200);

// One case drawn from bytes (a libFuzzer input): the bytes seed the same generator for a short run.
ControllerFuzzStats fuzz_controller_bytes(const std::uint8_t* data, std::size_t size);

}  // namespace afnav::sim
