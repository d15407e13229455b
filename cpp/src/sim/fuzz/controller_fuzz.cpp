#include "afnav/sim/fuzz/controller_fuzz.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/control/error.hpp"
#include "afnav/sim/loop/seeding.hpp"

namespace afnav::sim {

void ControllerFuzzStats::add(const ControllerFuzzStats& o) {
  ticks += o.ticks;
  configs += o.configs;
  configs_rejected += o.configs_rejected;
  frames += o.frames;
  invalid_frames += o.invalid_frames;
  missing_frames += o.missing_frames;
  stale_sensors += o.stale_sensors;
  blind_ticks += o.blind_ticks;
  bad_commands += o.bad_commands;
  if (first_bad.empty()) first_bad = o.first_bad;
}

namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// SplitMix64 stream (seeding.hpp): the same draws on every platform.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : state_(splitmix64(seed ^ 0x46555A5Aull)) {}
  std::uint64_t next() { return state_ = splitmix64(state_); }
  double unit() { return unit_interval(next()); }                      // [0, 1)
  double uniform(double a, double b) { return a + (b - a) * unit(); }
  int integer(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1)); }
  bool chance(double p) { return unit() < p; }

 private:
  std::uint64_t state_;
};

double hostile_double(Draw& d) {
  switch (d.integer(0, 9)) {
    case 0: return std::numeric_limits<double>::quiet_NaN();
    case 1: return std::numeric_limits<double>::infinity();
    case 2: return -std::numeric_limits<double>::infinity();
    case 3: return 1e300 * (d.chance(0.5) ? 1 : -1);
    case 4: return 0.0;
    case 5: return std::numeric_limits<double>::denorm_min();
    default: return d.uniform(-2.0, 2.0);
  }
}

float special_float(Draw& d) {
  const float s[] = {kNaN, kInf, -kInf, -1e30f, 3.4e38f, 1e-40f, -0.f, 0.f, 1e3f, 5.f, -1.f};
  return s[d.integer(0, 10)];
}

// A random layout, grid and parameters; false if validation refused them.
bool make_controller(Draw& d, std::vector<LayeredController>& slot) {
  const int n = d.integer(1, kMaxSensors);
  std::vector<SensorMount> layout;
  for (int j = 0; j < n; ++j)
    layout.emplace_back(d.uniform(-M_PI, M_PI), d.uniform(-M_PI / 2, M_PI / 2), d.uniform(0.0, 0.3));
  PolarGrid g;
  g.n_ranges = d.integer(2, 120);
  g.n_azimuths = d.integer(2, 61);
  g.r_min_m = d.chance(0.8) ? d.uniform(0.05, 1.0) : 0.5;
  g.r_max_m = g.r_min_m + d.uniform(0.2, 5.0);
  const double half = d.uniform(0.2, M_PI);
  g.az_min_rad = -half;
  g.az_max_rad = half * d.uniform(0.3, 1.0);
  ControllerParams p;
  if (d.chance(0.3)) p.memory.horizon_s = 0.0;
  if (d.chance(0.2)) p.clutter_floor = d.uniform(0.0, 0.2);
  if (d.chance(0.2)) p.steering_full_speed_m_s = 0.0;
  if (d.chance(0.2)) p.stop_when_blind = false;
  if (d.chance(0.2)) p.guard.horizon_s = d.uniform(0.0, 3.0);
  if (d.chance(0.1)) p.limits.v_min_m_s = d.uniform(-0.5, 0.0), p.limits.v_max_m_s = d.uniform(0.05, 2.0);
  try {
    slot.clear();
    slot.emplace_back(layout, g, p);
    return true;
  } catch (const InvalidArgument&) {
    return false;
  }
}

void fill_frame(Draw& d, std::vector<float>& f, const std::vector<std::uint32_t>& read) {
  const int kind = d.integer(0, 11);
  switch (kind) {
    case 0: std::fill(f.begin(), f.end(), kNaN); break;                  // all NaN
    case 1: std::fill(f.begin(), f.end(), 0.f); break;                   // all zero
    case 2: std::fill(f.begin(), f.end(), d.chance(0.5) ? kInf : -kInf); break;
    case 3: std::fill(f.begin(), f.end(), 3.4e38f); break;               // huge
    case 4: for (float& v : f) v = static_cast<float>(d.uniform(-10.0, 0.0)); break;  // negative
    default: {                                                           // sensible, maybe sprinkled
      const double scale = std::pow(10.0, d.uniform(-4.0, 1.0));
      for (float& v : f) v = static_cast<float>(scale * d.unit() * d.unit());
      if (kind >= 8 && !read.empty()) {
        const int sprinkles = d.integer(1, 8);
        for (int q = 0; q < sprinkles; ++q) f[read[d.next() % read.size()]] = special_float(d);
      }
      if (kind == 7) for (int q = 0; q < 5; ++q) f[d.next() % f.size()] = kNaN;  // anywhere (maybe unread)
    }
  }
}

void check(const ControllerOutput& o, const LayeredController& c, const float* const* frames, ControllerFuzzStats& s,
           long tick) {
  const RobotLimits& l = c.params().limits;
  std::string why;
  if (!std::isfinite(o.v_m_s) || !std::isfinite(o.omega_rad_s)) why = "non-finite command";
  else if (o.v_m_s < l.v_min_m_s || o.v_m_s > l.v_max_m_s || std::abs(o.omega_rad_s) > l.omega_max_rad_s)
    why = "command outside the limits";
  else if (o.n_sensors_used + o.n_sensors_missing != c.sensor_count()) why = "sensor counts do not add up";
  else if ((o.n_sensors_used == 0) != (o.status == StepStatus::blind)) why = "blind status inconsistent";
  for (int j = 0; why.empty() && j < c.sensor_count(); ++j) {
    const SensorState st = o.sensor_state[static_cast<std::size_t>(j)];
    if (frames[j] == nullptr && st != SensorState::missing) why = "nullptr not reported missing";
    if (((o.sensors_used >> j) & 1u) != (st == SensorState::used ? 1u : 0u)) why = "sensors_used disagrees with sensor_state";
  }
  for (int n = 0; why.empty() && n < o.n_lateral; ++n)
    if (!std::isfinite(o.gamma[static_cast<std::size_t>(n)])) why = "non-finite Gamma";
  if (why.empty()) return;
  ++s.bad_commands;
  if (s.first_bad.empty())
    s.first_bad = why + " at tick " + std::to_string(tick) + ": v = " + std::to_string(o.v_m_s) +
                  ", omega = " + std::to_string(o.omega_rad_s) + ", layer " + to_string(o.layer) + " (limits v " +
                  std::to_string(l.v_min_m_s) + " .. " + std::to_string(l.v_max_m_s) + ", omega " +
                  std::to_string(l.omega_max_rad_s) + "; before the arc guard v = " + std::to_string(o.v_unguarded_m_s) +
                  (o.arc_guarded ? ", guarded" : "") + ")";
}

ControllerFuzzStats run(Draw& d, long ticks, int ticks_per_config) {
  ControllerFuzzStats s;
  std::vector<LayeredController> slot;  // the controller of the current configuration (0 or 1)
  std::vector<std::vector<float>> frames;
  std::vector<std::vector<std::uint32_t>> read;
  std::vector<const float*> ptr;
  long left = 0;
  for (long t = 0; t < ticks; ++t) {
    if (left == 0) {
      ++s.configs;
      int tries = 0;
      while (!make_controller(d, slot)) {
        ++s.configs_rejected;
        ++s.configs;
        if (++tries > 100) return s;
      }
      LayeredController& c = slot.front();
      frames.assign(static_cast<std::size_t>(c.sensor_count()), std::vector<float>(c.grid().size(), 0.f));
      read.clear();
      for (int j = 0; j < c.sensor_count(); ++j) read.push_back(c.cells_read(j));
      ptr.assign(frames.size(), nullptr);
      left = ticks_per_config;
    }
    --left;
    LayeredController& c = slot.front();
    for (int j = 0; j < c.sensor_count(); ++j) {
      const std::size_t q = static_cast<std::size_t>(j);
      const double r = d.unit();
      if (r < 0.1) {
        ptr[q] = nullptr;  // missing
      } else if (r < 0.2 && ptr[q] != nullptr) {
        // the same frame again (a stale driver)
      } else {
        fill_frame(d, frames[q], read[q]);
        ptr[q] = frames[q].data();
      }
      if (d.chance(0.02)) c.set_stale(j, d.chance(0.5));
      if (c.stale(j)) ++s.stale_sensors;
      if (ptr[q] == nullptr) ++s.missing_frames;
      else ++s.frames;
    }
    if (d.chance(0.5)) c.set_odometry(hostile_double(d), hostile_double(d));
    if (d.chance(0.005)) c.reset();
    const double v = d.chance(0.7) ? d.uniform(-0.2, 0.4) : hostile_double(d);
    const double w = d.chance(0.7) ? d.uniform(-1.5, 1.5) : hostile_double(d);
    const ControllerOutput o = c.step(d.chance(0.01) ? nullptr : ptr.data(), v, w);
    ++s.ticks;
    s.invalid_frames += o.n_sensors_invalid;
    s.blind_ticks += o.status == StepStatus::blind ? 1 : 0;
    if (o.layer != ActiveLayer::blind || o.n_sensors_used == 0) check(o, c, ptr.data(), s, t);
    else check(o, c, ptr.data(), s, t);
  }
  return s;
}
}  // namespace

ControllerFuzzStats fuzz_controller(std::uint64_t seed, long ticks, int ticks_per_config) {
  if (ticks < 0) fail_argument("fuzz_controller", "ticks", ticks, "must be >= 0");
  if (ticks_per_config < 1) fail_argument("fuzz_controller", "ticks_per_config", ticks_per_config, "must be >= 1");
  Draw d(seed);
  return run(d, ticks, ticks_per_config);
}

ControllerFuzzStats fuzz_controller_bytes(const std::uint8_t* data, std::size_t size) {
  std::uint64_t seed = 0x9E3779B97F4A7C15ull;
  for (std::size_t i = 0; i < size; ++i) seed = splitmix64(seed ^ data[i]);
  Draw d(seed);
  return run(d, 20, 20);
}

}  // namespace afnav::sim
