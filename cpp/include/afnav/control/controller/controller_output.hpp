#pragma once
// What one controller tick returns: the command, the layer that acted, and the diagnostics a person
// needs to understand it. Fixed size (no heap), copyable.
#include <array>
#include <cstdint>

namespace afnav {

// Fixed capacities of the controller's per-tick data, so that a tick never touches the heap.
inline constexpr int kMaxSensors = 8;             // sensors per layout [sensors]
inline constexpr int kMaxLateralDistances = 128;  // AFF lateral distances d, both sides together [count]

// The sums a region layer needs from the masked energyscapes (cells clamped into [0, 1000] as they
// are read, then counted above the clutter floor), fused over the sensors used.
struct RegionSums {
  double peak = 0.0;             // largest cell amplitude E |M| (activation: peak > T) [amplitude]
  double sum = 0.0;              // sum E |M| (unsigned mask) [amplitude]
  double signed_sum = 0.0;       // sum E M (+ left) [amplitude]
  double signed_inv_r2 = 0.0;    // sum E M / r^2, the steering numerator [amplitude / m^2]
  std::uint32_t cells = 0;       // mask cells read
  std::uint32_t sanitised = 0;   // of those, NaN, negative, or above the cap
  std::uint32_t remembered = 0;  // echoes from the echo memory counted in

  void add(const RegionSums& other);  // fusion over sensors (the paper's sum over j; max for peak)
  // sum(E M / r^2) / sum(E |M|) [1/m^2], in [-max 1/r^2, max 1/r^2]; 0 when the region is empty.
  double steering_ratio_per_m2() const;
};

// The best peak of the fused alignment profile Gamma(d) on one side of the robot (AFF layer).
struct WallPeak {
  bool found = false;
  int index = -1;      // index into the lateral distances of the grid peak
  double d_m = 0.0;    // refined lateral distance, signed (+ left) [m]
  double gamma = 0.0;  // Gamma at the grid peak [amplitude sqrt(m)]
};

struct WallPeaks {
  WallPeak left, right;
};

enum class ActiveLayer : std::uint8_t {
  input = 0,            // no layer active: the input velocities (limited) pass through
  collision_avoidance,  // CA
  obstacle_avoidance,   // OA
  reactive_corridor,    // RCF
  flow_single_wall,     // AFF, single wall law
  flow_corridor,        // AFF, corridor law
  blind,                // no usable sensor this tick
};
const char* to_string(ActiveLayer layer);

// The firmware's result code of a tick.
enum class StepStatus : std::uint8_t {
  ok = 0,    // every sensor used
  degraded,  // some sensors missing, stale or invalid; the others were used
  blind,     // no sensor usable: stopped (or input passed through, see stop_when_blind)
};
const char* to_string(StepStatus status);

// What became of one sensor's frame this tick (ControllerOutput::sensor_state).
enum class SensorState : std::uint8_t {
  used = 0,  // read and fused
  missing,   // no frame (nullptr)
  stale,     // marked stale (LayeredController::set_stale)
  invalid,   // a cell the tick reads was NaN or infinite: the frame was not used
};
const char* to_string(SensorState state);

struct LayerReport {
  bool active = false;  // peak > threshold (for the AFF layers: see peaks)
  RegionSums sums;      // fused over the sensors used
};

struct ControllerOutput {
  double v_m_s = 0.0;        // commanded linear velocity [m/s], within the limits
  double omega_rad_s = 0.0;  // commanded angular velocity [rad/s], + left, within the limits
  ActiveLayer layer = ActiveLayer::input;
  StepStatus status = StepStatus::ok;

  double v_in_m_s = 0.0;          // the input as used (non-finite input -> 0)
  double omega_in_rad_s = 0.0;
  bool input_sanitised = false;   // v_in or omega_in was not finite
  bool v_limited = false;         // the layer's V was outside [v_min, v_max]
  bool omega_limited = false;     // the layer's |omega| exceeded omega_max
  bool arc_guarded = false;       // the arc guard lowered V (docs/controller.md "The arc guard")
  double v_unguarded_m_s = 0.0;   // V before the arc guard (within the limits) [m/s]

  LayerReport ca, ca_rear, oa, rcf;
  int ca_consecutive = 0;         // consecutive ticks CA has acted, this one included
  int ca_turn_sign = 0;           // direction CA turns (+1 left, -1 right), 0 when CA is idle

  // Fused Gamma(d) [amplitude sqrt(m)] at the controller's lateral distances (n_lateral of them,
  // LayeredController::lateral_distance_m(i)); lines no used sensor sees are 0.
  int n_lateral = 0;
  std::array<double, kMaxLateralDistances> gamma{};
  WallPeaks peaks;                // on each side, the best Gamma peak (refined d)
  bool has_d_s = false;           // AFF single wall acted on d_s
  double d_s_m = 0.0;             // signed lateral distance of the followed wall [m]
  bool has_d_p = false;           // d_p was usable (so the single-wall law added rotation)
  double d_p_m = 0.0;             // previous wall distance used [m]
  bool has_corridor = false;      // AFF corridor acted on d_l, d_r
  double d_l_m = 0.0;             // distance to the left wall [m], >= 0
  double d_r_m = 0.0;             // distance to the right wall [m], >= 0

  std::uint32_t sensors_used = 0;  // bit j set: sensor j contributed
  int n_sensors_used = 0;
  int n_sensors_missing = 0;       // not used: nullptr, marked stale or an invalid frame
  std::array<SensorState, kMaxSensors> sensor_state{};  // [j], j < sensor_count(): why it was (not) used
  std::uint32_t sensors_invalid = 0;  // bit j set: sensor j's frame was invalid (NaN or inf in a cell read)
  int n_sensors_invalid = 0;          // of n_sensors_missing
  std::uint32_t non_finite_cells = 0; // NaN or infinite cells among those read, summed over the invalid frames
  std::uint32_t negative_cells = 0;   // negative cells among those read of the used frames (read as 0)
  std::uint32_t sanitised_cells = 0;  // masked cell reads of the used frames that were negative or above the cap
  int remembered_echoes = 0;       // echoes the echo memory holds after this tick (0 when it is off)
};

// Time spent in the parts of a tick (LayeredController::step_profiled), for the benchmark.
struct TickProfile {
  double regions_us = 0.0;  // CA, rear guard, OA, RCF region sums over all sensors
  double lines_us = 0.0;    // AFF flow-line sums over all sensors
  double decide_us = 0.0;   // fusion, peaks, laws, limits
};

}  // namespace afnav
