#include "afnav/control/controller/layered_controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "afnav/control/error.hpp"
#include "control/controller/arc_guard.hpp"
#include "control/controller/controller_state.hpp"
#include "control/controller/layer_laws.hpp"
#include "control/controller/region_sums.hpp"
#include "control/controller/wall_peaks.hpp"

namespace afnav {
namespace {
void validate_layout(const std::vector<SensorMount>& layout) {
  const int n = static_cast<int>(layout.size());
  if (n < 1 || n > kMaxSensors)
    fail_argument("LayeredController", "layout size", n, "must be in [1, " + std::to_string(kMaxSensors) + "]");
  for (int j = 0; j < n; ++j) {
    try {
      layout[static_cast<std::size_t>(j)].validate();
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("LayeredController: layout[" + std::to_string(j) + "]: " + e.what());
    }
  }
}

void validate_grid_size(const PolarGrid& grid) {
  grid.validate();
  if (grid.n_azimuths > 65535) fail_argument("LayeredController", "grid.n_azimuths", grid.n_azimuths, "must be <= 65535");
  if (static_cast<double>(grid.n_ranges) * grid.n_azimuths > 4.0e9)
    fail_argument("LayeredController", "grid.n_ranges", grid.n_ranges, "makes more than 4e9 cells");
}

// CA follows an input turn of at least this [rad/s]; a smaller one is no choice of side (a guidance
// that steers to free headings turns by more), so CA keeps the paper's rule for it.
constexpr double kCaFollowsInputTurnMin_rad_s = 0.05;

// No timing (the firmware path) or steady_clock timing (the benchmark path).
struct NoClock {
  using time_point = int;
  static time_point now() { return 0; }
  static double micros(time_point, time_point) { return 0.0; }
};
struct SteadyClock {
  using time_point = std::chrono::steady_clock::time_point;
  static time_point now() { return std::chrono::steady_clock::now(); }
  static double micros(time_point a, time_point b) {
    return std::chrono::duration<double, std::micro>(b - a).count();
  }
};
}  // namespace

LayeredController::LayeredController(std::vector<SensorMount> layout, PolarGrid grid, ControllerParams params)
    : layout_(std::move(layout)), grid_(grid), params_(std::move(params)) {
  validate_layout(layout_);
  validate_grid_size(grid_);
  params_.validate();
  state_ = std::make_unique<State>(grid_, params_);
  State& st = *state_;
  const FlowFollowingParams& aff = params_.aff;
  const int per_side = aff.lateral_distance_count() / 2;
  n_lateral_ = 2 * per_side;
  for (int q = 0; q < per_side; ++q) {
    const double d = aff.d_min_m + q * aff.d_step_m;
    lateral_m_[static_cast<std::size_t>(per_side - 1 - q)] = -d;  // right side, ascending
    lateral_m_[static_cast<std::size_t>(per_side + q)] = d;       // left side, ascending
  }
  st.regions = params_.regions();
  st.masks.reserve(layout_.size());
  Region record;
  record.include = {Disc{params_.memory.record_radius_m, 0.0, 0.0}};
  const bool remember = params_.memory.horizon_s > 0.0;
  for (const SensorMount& mount : layout_)
    st.masks.push_back(build_sensor_masks(mount, grid_, st.regions, lateral_m_.data(), n_lateral_,
                                          remember ? &record : nullptr));
  st.read_runs.reserve(layout_.size());
  st.unscanned_runs.reserve(layout_.size());
  for (int j = 0; j < sensor_count(); ++j) {
    const std::vector<std::uint32_t> read = cells_read(j);
    st.read_runs.push_back(CellRuns::from_sorted(read));
    // The cells no region or flow-line scan reads (the echo memory's record disc): a frame whose
    // scans clamped nothing needs only these checked.
    const SensorMasks& m = st.masks[static_cast<std::size_t>(j)];
    std::vector<unsigned char> scanned(grid_.size(), 0);
    for (const RunMask* r : {&m.ca, &m.ca_rear, &m.oa, &m.rcf})
      for (const MaskRun& run : r->runs)
        for (std::uint32_t c = 0; c < run.length; ++c) scanned[run.start + c] = 1;
    for (std::uint32_t c : m.aff.cell) scanned[c] = 1;
    std::vector<std::uint32_t> rest;
    for (std::uint32_t c : read)
      if (!scanned[c]) rest.push_back(c);
    st.unscanned_runs.push_back(CellRuns::from_sorted(rest));
  }
  st.row_floor.assign(static_cast<std::size_t>(grid_.n_ranges), static_cast<float>(params_.clutter_floor));
}

LayeredController::LayeredController(const LayeredController& o)
    : layout_(o.layout_), grid_(o.grid_), params_(o.params_), n_lateral_(o.n_lateral_), lateral_m_(o.lateral_m_),
      state_(std::make_unique<State>(*o.state_)) {}

LayeredController& LayeredController::operator=(const LayeredController& o) {
  if (this != &o) *this = LayeredController(o);
  return *this;
}

LayeredController::LayeredController(LayeredController&&) noexcept = default;
LayeredController& LayeredController::operator=(LayeredController&&) noexcept = default;
LayeredController::~LayeredController() = default;

const std::vector<RememberedEcho>& LayeredController::remembered_echoes() const { return state_->memory.echoes(); }
int LayeredController::ca_consecutive() const { return state_->ca_consecutive; }
bool LayeredController::has_previous_wall() const { return state_->has_d_p; }
double LayeredController::previous_wall_m() const { return state_->d_p_m; }

bool LayeredController::set_stale(int sensor, bool stale) {
  if (sensor < 0 || sensor >= sensor_count()) return false;
  state_->stale[static_cast<std::size_t>(sensor)] = stale;
  return true;
}

void LayeredController::set_odometry(double v_m_s, double omega_rad_s) {
  if (!std::isfinite(v_m_s) || !std::isfinite(omega_rad_s)) return;
  state_->odometry = Command{v_m_s, omega_rad_s};
  state_->has_odometry = true;
}

bool LayeredController::stale(int sensor) const {
  return sensor >= 0 && sensor < sensor_count() && state_->stale[static_cast<std::size_t>(sensor)];
}

void LayeredController::reset() {
  State& st = *state_;
  st.ca_consecutive = 0;
  st.ca_turn_sign = 1;
  st.ca_acted_last_seen_tick = false;
  st.has_d_p = false;
  st.d_p_m = 0.0;
  st.memory.clear();
  st.last_command = Command{};
  st.has_odometry = false;
}

MaskStatistics LayeredController::mask_statistics(int sensor) const {
  MaskStatistics s;
  if (sensor < 0 || sensor >= sensor_count()) return s;
  const SensorMasks& m = state_->masks[static_cast<std::size_t>(sensor)];
  s.ca_cells = m.ca.cells;
  s.ca_rear_cells = m.ca_rear.cells;
  s.oa_cells = m.oa.cells;
  s.rcf_cells = m.rcf.cells;
  s.aff_cells = m.aff.cell.size();
  s.region_runs = m.ca.runs.size() + m.ca_rear.runs.size() + m.oa.runs.size() + m.rcf.runs.size();
  for (int n = 0; n < m.aff.lines(); ++n) s.aff_lines_seen += m.aff.count(n) > 0 ? 1 : 0;
  return s;
}

ControllerOutput LayeredController::step(const float* const* energyscapes, double v_in_m_s,
                                         double omega_in_rad_s) {
  return step_impl<NoClock>(energyscapes, v_in_m_s, omega_in_rad_s, nullptr);
}

ControllerOutput LayeredController::step_profiled(const float* const* energyscapes, double v_in_m_s,
                                                  double omega_in_rad_s, TickProfile& profile) {
  return step_impl<SteadyClock>(energyscapes, v_in_m_s, omega_in_rad_s, &profile);
}

// The tick (One tick in docs/controller.md): the input, the memory's prediction, the sensors
// (fuse_sensors), the memory's points in the safety regions, the layers (select_layer), the limits
// and the arc guard.
template <typename Clock>
ControllerOutput LayeredController::step_impl(const float* const* energyscapes, double v_in,
                                              double omega_in, TickProfile* profile) {
  const ControllerParams& p = params_;
  State& st = *state_;
  ControllerOutput out;
  out.n_lateral = n_lateral_;

  // Input: a non-finite request is treated as 0 (stop / no turn).
  out.input_sanitised = !std::isfinite(v_in) || !std::isfinite(omega_in);
  const Command input{std::isfinite(v_in) ? v_in : 0.0, std::isfinite(omega_in) ? omega_in : 0.0};
  out.v_in_m_s = input.v_m_s;
  out.omega_in_rad_s = input.omega_rad_s;

  const auto t0 = Clock::now();
  // Echo memory (echo_memory.hpp): move what it holds by the last motion; fuse_sensors then lets
  // each used sensor add this tick's echoes and drop the older ones it can observe now.
  const bool remember = p.memory.horizon_s > 0.0;
  if (remember) {
    const Command& moved = st.has_odometry ? st.odometry : st.last_command;
    st.memory.predict(moved.v_m_s, moved.omega_rad_s, p.memory.tick_period_s);
  }
  std::uint32_t line_sanitised = 0;
  const double lines_us = fuse_sensors<Clock>(energyscapes, out, line_sanitised);
  const auto t1 = Clock::now();

  // Echo memory: what it still holds (seen before this tick, unobservable now) counts in the regions
  // of the safety layers, CA (and its rear guard) and OA. RCF, which only aligns the robot with a
  // corridor, reads the live images alone.
  if (remember) {
    st.memory.add_to(st.regions.ca, out.ca.sums);
    st.memory.add_to(st.regions.ca_rear, out.ca_rear.sums);
    st.memory.add_to(st.regions.oa, out.oa.sums);
  }
  out.remembered_echoes = static_cast<int>(st.memory.size());
  const auto t2 = Clock::now();

  out.sanitised_cells = out.ca.sums.sanitised + out.ca_rear.sums.sanitised + out.oa.sums.sanitised +
                        out.rcf.sums.sanitised + line_sanitised;
  out.ca.active = out.ca.sums.peak > p.ca.threshold;
  out.ca_rear.active = out.ca_rear.sums.peak > p.ca.threshold;
  out.oa.active = out.oa.sums.peak > p.oa.threshold;
  out.rcf.active = out.rcf.sums.peak > p.rcf.threshold;
  out.peaks = find_wall_peaks(lateral_m_.data(), out.gamma.data(), n_lateral_);
  out.status = out.n_sensors_missing == 0 ? StepStatus::ok : StepStatus::degraded;

  LimitedCommand limited = limit_command(select_layer(out, input), p.limits);
  out.v_unguarded_m_s = limited.command.v_m_s;
  if (remember && out.n_sensors_used > 0) {
    // The arc guard: V no larger than leaves guard.horizon_s of the commanded arc free of every
    // obstacle point the memory holds (this tick's echoes included); omega is kept.
    const GuardedSpeed g = guard_speed(st.memory.echoes(), limited.command.v_m_s, limited.command.omega_rad_s,
                                       p.geometry.robot_radius_m, p.guard);
    out.arc_guarded = g.limited;
    // Within the limits again: the guard's V at its top step is v x steps / steps, which can round
    // one ulp above v (afnav bench fuzz found V = v_max + 1 ulp); at the default 0.3 m/s it is exact.
    limited.command.v_m_s = std::clamp(g.v_m_s, p.limits.v_min_m_s, p.limits.v_max_m_s);
  }
  out.v_m_s = limited.command.v_m_s;
  out.omega_rad_s = limited.command.omega_rad_s;
  st.last_command = limited.command;
  st.has_odometry = false;
  out.v_limited = limited.v_limited;
  out.omega_limited = limited.omega_limited;
  const auto t3 = Clock::now();
  if (profile != nullptr) {
    profile->regions_us += Clock::micros(t0, t1) - lines_us;
    profile->lines_us += lines_us + Clock::micros(t1, t2);
    profile->decide_us += Clock::micros(t2, t3);
  }
  return out;
}

// Region sums and Gamma_j(d) of every sensor, fused over the sensors used (the paper's sum over
// j), with each frame's check, and the echo memory's recording and forgetting. Returns the time
// the flow lines took [us] (0 without a clock).
template <typename Clock>
double LayeredController::fuse_sensors(const float* const* energyscapes, ControllerOutput& out,
                                       std::uint32_t& line_sanitised) {
  State& st = *state_;
  const bool remember = params_.memory.horizon_s > 0.0;
  double lines_us = 0.0;
  std::array<double, kMaxLateralDistances> gamma_j{};
  std::array<bool, kMaxLateralDistances> visible_j{};
  for (int j = 0; j < sensor_count(); ++j) {
    const std::size_t sj = static_cast<std::size_t>(j);
    const float* e = energyscapes != nullptr ? energyscapes[j] : nullptr;
    SensorState state = e == nullptr ? SensorState::missing : st.stale[sj] ? SensorState::stale : SensorState::used;
    RegionSums sums[4];
    std::uint32_t sensor_line_sanitised = 0;
    const SensorMasks& m = st.masks[sj];
    if (state == SensorState::used) {
      const RunMask* region_masks[4] = {&m.ca, &m.ca_rear, &m.oa, &m.rcf};
      for (int q = 0; q < 4; ++q) sums[q] = scan_region(*region_masks[q], e, kEnergyCap, st.row_floor.data());
      const auto l0 = Clock::now();
      scan_flow_lines(m.aff, e, kEnergyCap, gamma_j.data(), visible_j.data(), &sensor_line_sanitised);
      lines_us += Clock::micros(l0, Clock::now());
      // Is the frame valid? A NaN or inf in any cell the tick reads makes it unusable: a broken
      // sensor must not read as free space. The region and line scans count every cell they had to
      // clamp; a frame with none there needs only its other cells (the echo memory's) checked,
      // otherwise every cell read is (and its negatives counted).
      const std::uint32_t clamped = sums[0].sanitised + sums[1].sanitised + sums[2].sanitised + sums[3].sanitised +
                                    sensor_line_sanitised;
      const FrameCheck c = check_frame(clamped > 0 ? st.read_runs[sj] : st.unscanned_runs[sj], e);
      if (!c.valid()) {
        state = SensorState::invalid;
        out.sensors_invalid |= 1u << j;
        ++out.n_sensors_invalid;
        out.non_finite_cells += c.non_finite;
      } else {
        out.negative_cells += c.negative;
      }
    }
    out.sensor_state[sj] = state;
    if (state != SensorState::used) {
      ++out.n_sensors_missing;
      continue;
    }
    ++out.n_sensors_used;
    out.sensors_used |= 1u << j;
    LayerReport* reports[4] = {&out.ca, &out.ca_rear, &out.oa, &out.rcf};
    for (int q = 0; q < 4; ++q) reports[q]->sums.add(sums[q]);
    line_sanitised += sensor_line_sanitised;
    for (int n = 0; n < n_lateral_; ++n) out.gamma[static_cast<std::size_t>(n)] += gamma_j[static_cast<std::size_t>(n)];
    if (remember) {
      st.recorder.record(m.record, layout_[sj], e, st.memory);
      // What this sensor observes now, it speaks for: older echoes there go (this tick's just added stay).
      st.memory.forget_observable_by(layout_[sj], grid_);
    }
  }
  return lines_us;
}

// The subsumption (paper): the first active layer of CA, OA, RCF, AFF corridor and AFF single wall
// gives the command, else the input; with no usable sensor the tick is blind. Updates CA's count
// and turn and d_p.
Command LayeredController::select_layer(ControllerOutput& out, const Command& input) {
  const ControllerParams& p = params_;
  State& st = *state_;
  Command command = input;
  bool single_wall_acted = false;
  const double steer = p.steering_full_speed_m_s > 0.0
                           ? std::clamp(input.v_m_s / p.steering_full_speed_m_s, 0.0, 1.0)
                           : 1.0;  // see ControllerParams::steering_full_speed_m_s
  if (out.n_sensors_used == 0) {
    out.status = StepStatus::blind;
    out.layer = ActiveLayer::blind;
    command = p.stop_when_blind ? Command{0.0, 0.0} : input;
    st.ca_consecutive = 0;
  } else if (out.ca.active) {
    // A CA episode that blind ticks alone interrupted keeps its turn.
    if (st.ca_consecutive == 0 && !st.ca_acted_last_seen_tick) {
      st.ca_turn_sign = p.ca.turn_toward_input && std::abs(input.omega_rad_s) >= kCaFollowsInputTurnMin_rad_s
                          ? (input.omega_rad_s > 0.0 ? 1 : -1)
                          : collision_turn_sign(out.ca.sums, st.ca_turn_sign);
    }
    if (st.ca_consecutive < 1000000) ++st.ca_consecutive;
    st.ca_acted_last_seen_tick = true;
    out.layer = ActiveLayer::collision_avoidance;
    out.ca_turn_sign = st.ca_turn_sign;
    command = collision_avoidance(st.ca_consecutive, st.ca_turn_sign, out.ca_rear.active, p.ca, p.limits.v_min_m_s);
  } else {
    st.ca_consecutive = 0;
    st.ca_acted_last_seen_tick = false;
    const WallPeak& l = out.peaks.left;
    const WallPeak& r = out.peaks.right;
    if (out.oa.active) {
      out.layer = ActiveLayer::obstacle_avoidance;
      command = obstacle_avoidance(out.oa.sums, p.oa, input, steer);
    } else if (out.rcf.active) {
      out.layer = ActiveLayer::reactive_corridor;
      command = reactive_corridor(out.rcf.sums, p.rcf, input, steer);
    } else if (l.found && r.found && l.gamma > p.aff.threshold_corridor && r.gamma > p.aff.threshold_corridor) {
      out.layer = ActiveLayer::flow_corridor;
      out.has_corridor = true;
      out.d_l_m = std::abs(l.d_m);
      out.d_r_m = std::abs(r.d_m);
      command = flow_corridor(out.d_l_m, out.d_r_m, p.aff, input, steer);
    } else {
      const WallPeak* best = nullptr;
      if (l.found && l.gamma > p.aff.threshold_single) best = &l;
      if (r.found && r.gamma > p.aff.threshold_single && (best == nullptr || r.gamma > best->gamma)) best = &r;
      if (best != nullptr) {
        out.layer = ActiveLayer::flow_single_wall;
        out.has_d_s = true;
        out.d_s_m = best->d_m;
        const bool same_side = st.has_d_p && ((st.d_p_m > 0.0) == (best->d_m > 0.0));
        out.has_d_p = same_side && std::abs(best->d_m - st.d_p_m) <= p.aff.max_wall_jump_m;
        out.d_p_m = out.has_d_p ? st.d_p_m : 0.0;
        command = flow_single_wall(best->d_m, out.has_d_p, st.d_p_m, p.aff, input);
        st.d_p_m = best->d_m;
        single_wall_acted = true;
      }
    }
  }
  st.has_d_p = single_wall_acted;
  out.ca_consecutive = st.ca_consecutive;
  return command;
}

}  // namespace afnav
