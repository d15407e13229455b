#pragma once
// The paper's layered control system (CA > OA > RCF > AFF > input), fused over any sensor layout.
//
//   afnav::LayeredController controller(layout, afnav::PolarGrid{}, afnav::ControllerParams{});
//   const float* scapes[3] = {front, left, nullptr};       // nullptr: sensor missing this tick
//   afnav::ControllerOutput out = controller.step(scapes, v_in_m_s, omega_in_rad_s);
//   drive(out.v_m_s, out.omega_rad_s);
//
// Construction validates everything (throws afnav::InvalidArgument) and precomputes all masks; step()
// never throws and never allocates. Energyscapes: float32, row-major [range, azimuth] over the grid.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "afnav/control/controller/controller_output.hpp"
#include "afnav/control/controller/params.hpp"
#include "afnav/control/controller/remembered_echo.hpp"
#include "afnav/control/polar_grid.hpp"
#include "afnav/control/sensor_mount.hpp"

namespace afnav {

struct Command;  // a (V, omega) pair, private to the library (layer_laws.hpp)

// How many cells and runs a sensor's masks have (where a tick's time goes).
struct MaskStatistics {
  std::size_t ca_cells = 0, ca_rear_cells = 0, oa_cells = 0, rcf_cells = 0, aff_cells = 0;
  std::size_t region_runs = 0;  // runs of all four region masks
  int aff_lines_seen = 0;       // lateral distances whose line this sensor sees
};

class LayeredController {
 public:
  // 1..kMaxSensors mounts. Throws InvalidArgument on an invalid layout, grid or parameters.
  LayeredController(std::vector<SensorMount> layout, PolarGrid grid = {}, ControllerParams params = {});
  // Copies are independent controllers in the same state (masks, echo memory, layer state).
  LayeredController(const LayeredController& other);
  LayeredController& operator=(const LayeredController& other);
  LayeredController(LayeredController&& other) noexcept;
  LayeredController& operator=(LayeredController&& other) noexcept;
  ~LayeredController();

  // One tick. energyscapes[j] for j < sensor_count(): sensor j's energyscape, or nullptr when it is
  // missing this tick. v_in / omega_in: the input velocities [m/s], [rad/s]. A frame with a NaN or
  // infinite value in a cell the tick reads (cells_read) is invalid: that sensor counts as missing
  // (ControllerOutput::sensor_state, sensors_invalid); with no usable sensor the tick is blind.
  ControllerOutput step(const float* const* energyscapes, double v_in_m_s, double omega_in_rad_s);
  // The same, also timing its parts.
  ControllerOutput step_profiled(const float* const* energyscapes, double v_in_m_s,
                                 double omega_in_rad_s, TickProfile& profile);

  // A stale sensor is ignored until marked fresh again. Returns false for an index out of range.
  bool set_stale(int sensor, bool stale);
  bool stale(int sensor) const;
  // Measured motion (wheel odometry) over the time since the last step: the next step moves the
  // echo memory by this instead of by the last command (which a robot held by an obstacle, or
  // slipping, does not follow). Used once; without it the memory moves by the last command.
  // Non-finite values are ignored.
  void set_odometry(double v_m_s, double omega_rad_s);
  // Forgets the CA count, the CA direction, d_p, the echo memory and the last command; stale marks stay.
  void reset();

  int sensor_count() const { return static_cast<int>(layout_.size()); }
  const std::vector<SensorMount>& layout() const { return layout_; }
  const PolarGrid& grid() const { return grid_; }
  const ControllerParams& params() const { return params_; }
  int lateral_distance_count() const { return n_lateral_; }
  double lateral_distance_m(int i) const { return lateral_m_[static_cast<std::size_t>(i)]; }
  MaskStatistics mask_statistics(int sensor) const;
  // Every cell a tick can read from sensor j's energyscape (the CA, CA-rear, OA and RCF region runs,
  // the echo memory's record region and the AFF flow-line cells): flat indices range * n_azimuths +
  // azimuth, sorted, unique. A renderer may leave every other cell out. Throws InvalidArgument for
  // a sensor out of range.
  std::vector<std::uint32_t> cells_read(int sensor) const;

  // State carried between ticks.
  // The echo memory's points after the last tick: this tick's echoes (age 0) and the remembered ones.
  const std::vector<RememberedEcho>& remembered_echoes() const;
  int ca_consecutive() const;
  bool has_previous_wall() const;
  double previous_wall_m() const;

  // The precomputed masks and the state between ticks (private to afnav::control and its tests).
  struct State;
  const State& state() const { return *state_; }

 private:
  template <typename Clock>
  ControllerOutput step_impl(const float* const* energyscapes, double v_in, double omega_in,
                             TickProfile* profile);
  template <typename Clock>
  double fuse_sensors(const float* const* energyscapes, ControllerOutput& out, std::uint32_t& line_sanitised);
  Command select_layer(ControllerOutput& out, const Command& input);

  std::vector<SensorMount> layout_;
  PolarGrid grid_;
  ControllerParams params_;
  int n_lateral_ = 0;
  std::array<double, kMaxLateralDistances> lateral_m_{};
  std::unique_ptr<State> state_;  // allocated once, at construction
};

}  // namespace afnav
