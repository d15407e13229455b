#include "afnav/sim/sonar/ertis_simulator.hpp"

#include <algorithm>
#include <cmath>

#include "afnav/control/error.hpp"
#include "afnav/sim/sonar/fft.hpp"

namespace afnav::sim {

Eigen::Vector3d steering_vector(double azimuth_rad, double elevation_rad) {
  return {std::cos(elevation_rad) * std::cos(azimuth_rad), std::cos(elevation_rad) * std::sin(azimuth_rad),
          std::sin(elevation_rad)};
}

namespace {
const ErtisParams& validated(const ErtisParams& p) {
  p.validate();
  return p;
}

std::vector<double> grid_ranges(const PolarGrid& g) {
  std::vector<double> r(static_cast<std::size_t>(g.n_ranges));
  for (int i = 0; i < g.n_ranges; ++i) r[i] = g.range_m(i);
  return r;
}

std::vector<Eigen::Vector3d> grid_directions(const PolarGrid& g) {
  std::vector<Eigen::Vector3d> d(static_cast<std::size_t>(g.n_azimuths));
  for (int k = 0; k < g.n_azimuths; ++k) d[k] = steering_vector(g.azimuth_rad(k), 0.0);
  return d;
}

// Largest distance of a transducer from the array origin [m].
double aperture_radius_m(const ArrayParams& a) {
  double r = a.emitter_position_m.norm();
  for (Eigen::Index m = 0; m < a.mic_positions_m.rows(); ++m) r = std::max(r, a.mic_positions_m.row(m).norm());
  return r;
}

double max_path_m(const ErtisParams& p) {
  return 2.0 * std::max(p.reflectors.max_range_m, p.processing.grid.r_max_m) + 2.0 * aperture_radius_m(p.array) + 0.5;
}

// Power centroid of |C(f)|^2, the matched-filter output's spectrum [Hz].
double power_centroid_hz(const std::vector<float>& call, double fs_hz) {
  const int n = next_fft_size(2 * static_cast<int>(call.size()));
  std::vector<float> x(static_cast<std::size_t>(n), 0.0f);
  std::copy(call.begin(), call.end(), x.begin());
  std::vector<std::complex<float>> spec(static_cast<std::size_t>(n / 2 + 1));
  RealFft(n).forward(x.data(), spec.data());
  double sf = 0.0, s = 0.0;
  for (int k = 1; k < n / 2; ++k) {
    const double p = std::norm(std::complex<double>(spec[k]));
    sf += p * k * fs_hz / n;
    s += p;
  }
  return s > 0.0 ? sf / s : 0.0;
}

int recording_length(const ErtisParams& p, int n_call) {
  const double t = (2.0 * (p.processing.grid.r_max_m + 0.2) + 2.0 * aperture_radius_m(p.array)) /
                   p.medium.speed_of_sound_m_s;
  return static_cast<int>(std::ceil(t * p.call.fs_hz)) + n_call + 64;
}
}  // namespace

ErtisSimulator::ErtisSimulator(const ErtisParams& params)
    : params_(validated(params)),
      call_(hyperbolic_call(params_.call)),
      carrier_hz_(power_centroid_hz(call_, params_.call.fs_hz)),
      pulses_(call_, params_.call, params_.medium, max_path_m(params_), params_.processing.pulse_table_path_step_m,
              params_.processing.fractional_delay_steps, params_.processing.pulse_half_length_samples),
      beamformer_(params_.array, params_.medium.speed_of_sound_m_s, params_.call.fs_hz,
                  grid_ranges(params_.processing.grid), grid_directions(params_.processing.grid),
                  params_.processing.range_block_bins, carrier_hz_, params_.processing.steering,
                  params_.processing.single_tap_max_abs_azimuth_rad),
      poly_pulses_(pulses_, beamformer_.decimation()),
      extractor_(params_.reflectors, params_.processing.max_reflectors),
      mic_(params_.array, params_.call, params_.medium, call_, recording_length(params_, static_cast<int>(call_.size())),
           max_path_m(params_) / params_.medium.speed_of_sound_m_s) {
  if (params_.noise_std > 0.0)
    noise_ = std::make_unique<NoiseBank>(call_, n_mics(), beamformer_.window_length());
  by_arrival_.reserve(params_.processing.max_reflectors);
  sorted_.reserve(params_.processing.max_reflectors);
  if (noise_) noise_->prepare_polyphase(beamformer_.decimation());

  // Calibration: the reference reflector (strength 1, 1 m, boresight) through the same synthesis
  // and beamformer, sampled at every sample around its echo; its envelope peak becomes 1.
  const double c = params_.medium.speed_of_sound_m_s, fs = params_.call.fs_hz;
  std::vector<double> ranges;
  for (int n = static_cast<int>(2.0 * 0.97 * fs / c); n <= static_cast<int>(2.0 * 1.03 * fs / c); ++n)
    ranges.push_back(c * n / (2.0 * fs));
  Beamformer ref(params_.array, c, fs, ranges, {Eigen::Vector3d(1.0, 0.0, 0.0)}, 1024, carrier_hz_,
                 params_.processing.steering, params_.processing.single_tap_max_abs_azimuth_rad);
  PointReflector unit;
  add_echoes(params_.array, params_.medium, fs, pulses_, &unit, 1, ref);
  std::vector<std::complex<float>> beam(ranges.size());
  ref.run_complex(beam.data());
  double peak = 0.0;
  for (const auto& b : beam) peak = std::max(peak, static_cast<double>(std::abs(b)));
  if (!(peak > 0.0)) throw InvalidArgument("ErtisSimulator: the reference reflector gives no echo (check the array)");
  calibration_ = 1.0 / peak;

  fast_ = std::make_unique<FastPath>(params_, pulses_, noise_.get(), carrier_hz_);
}

std::vector<float> ErtisSimulator::sidelobe_envelope(double max_range_m, double du_step, double window_m) {
  const char* where = "ErtisSimulator::sidelobe_envelope";
  if (!(max_range_m >= 0.6 && max_range_m <= grid().r_max_m))
    throw InvalidArgument(std::string(where) + ": max_range_m = " + std::to_string(max_range_m) +
                          " must be in [0.6, the grid's last range]");
  if (!(du_step > 0.0 && du_step <= 0.1))
    throw InvalidArgument(std::string(where) + ": du_step = " + std::to_string(du_step) + " must be in (0, 0.1]");
  if (!(window_m > 0.0 && window_m <= 0.5))
    throw InvalidArgument(std::string(where) + ": window_m = " + std::to_string(window_m) + " must be in (0, 0.5]");
  const PolarGrid& g = grid();
  const int half = static_cast<int>(std::lround(2.0 / du_step)), n = 2 * half + 1;
  const int window_rows = std::max(1, static_cast<int>(std::lround(window_m / g.range_step_m())));
  std::vector<float> env(static_cast<std::size_t>(n), 0.0f);
  std::vector<float> img(g.size());
  std::vector<double> u(static_cast<std::size_t>(g.n_azimuths));
  for (int k = 0; k < g.n_azimuths; ++k) u[static_cast<std::size_t>(k)] = std::sin(g.azimuth_rad(k));
  const double noise = params_.noise_std;
  params_.noise_std = 0.0;  // noise-free images (restored below, also on a throw)
  struct Restore {
    double& x;
    double v;
    ~Restore() { x = v; }
  } restore{params_.noise_std, noise};
  for (double r = 0.6; r <= max_range_m + 1e-9; r += 0.15) {
    for (int a_deg = -85; a_deg <= 85; a_deg += 5) {
      const double a = a_deg * M_PI / 180.0;
      PointReflector ref;
      ref.position_m = Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.0);
      energyscape(&ref, 1, 0, img.data(), SonarMode::full_chain);
      const auto peak_it = std::max_element(img.begin(), img.end());
      if (!(*peak_it > 0.0f)) continue;
      const int i0 = static_cast<int>((peak_it - img.begin()) / g.n_azimuths);
      const int i_lo = std::max(0, i0 - window_rows), i_hi = std::min(g.n_ranges - 1, i0 + window_rows);
      for (int k = 0; k < g.n_azimuths; ++k) {
        float m = 0.0f;
        for (int i = i_lo; i <= i_hi; ++i) m = std::max(m, img[static_cast<std::size_t>(g.index(i, k))]);
        const int j = static_cast<int>(std::lround((u[static_cast<std::size_t>(k)] - std::sin(a)) / du_step)) + half;
        if (j >= 0 && j < n) env[static_cast<std::size_t>(j)] = std::max(env[static_cast<std::size_t>(j)], m / *peak_it);
      }
    }
  }
  // The main lobe: du = 0 out to the first minimum on each side (bins no reflector reached, 0, end it).
  int right = half, left = half;
  while (right + 1 < n && env[static_cast<std::size_t>(right) + 1] > 0.0f &&
         env[static_cast<std::size_t>(right) + 1] <= env[static_cast<std::size_t>(right)])
    ++right;
  while (left > 0 && env[static_cast<std::size_t>(left) - 1] > 0.0f &&
         env[static_cast<std::size_t>(left) - 1] <= env[static_cast<std::size_t>(left)])
    --left;
  for (int q = left; q <= right; ++q) env[static_cast<std::size_t>(q)] = 0.0f;
  return env;
}

std::size_t ErtisSimulator::memory_bytes() const {
  return pulses_.memory_bytes() + poly_pulses_.memory_bytes() + beamformer_.memory_bytes() +
         (noise_ ? noise_->memory_bytes() : 0) +
         fast_->memory_bytes() + call_.size() * sizeof(float);
}

const std::vector<PointReflector>& ErtisSimulator::reflectors(const Scene& scene, const Pose2D& pose) {
  return extractor_.extract(scene, pose);
}

void ErtisSimulator::energyscape(const Scene& scene, const Pose2D& pose, std::uint64_t seed, float* out, SonarMode mode,
                                 const CellDemand* demand, bool clear_outside) {
  if (demand != nullptr) demand->require_shape("ErtisSimulator.energyscape", grid().n_ranges, grid().n_azimuths);
  const auto& r = extractor_.extract(scene, pose);
  energyscape(r.data(), r.size(), seed, out, mode, demand, clear_outside);
}

void ErtisSimulator::energyscape(const PointReflector* reflectors, std::size_t n, std::uint64_t seed, float* out,
                                 SonarMode mode, const CellDemand* demand, bool clear_outside) {
  if (demand != nullptr) demand->require_shape("ErtisSimulator.energyscape", grid().n_ranges, grid().n_azimuths);
  n = std::min(n, params_.processing.max_reflectors);
  const float sigma = static_cast<float>(params_.noise_std * noise_scale_);
  if (mode == SonarMode::fast_path) {
    fast_->render(reflectors, n, seed, sigma, static_cast<float>(calibration_), out, demand, clear_outside);
    return;
  }
  // Straight into the delay-and-sum's polyphase channels: noise (every sample, so no clear), then
  // the echoes; the same values as the linear channels + run() of process().
  // Echoes by arrival time (emitter -> reflector -> array origin): consecutive echoes then add into
  // neighbouring samples of every channel and use neighbouring pulses of the table (both stay in
  // cache). The order is fixed by the reflectors alone, so runs stay reproducible.
  by_arrival_.clear();
  for (std::size_t r = 0; r < n; ++r) {
    const Eigen::Vector3d& x = reflectors[r].position_m;
    by_arrival_.push_back({(x - params_.array.emitter_position_m).norm() + x.norm(), static_cast<std::uint32_t>(r)});
  }
  std::sort(by_arrival_.begin(), by_arrival_.end());
  sorted_.clear();
  for (const auto& v : by_arrival_) sorted_.push_back(reflectors[v.second]);
  if (noise_) noise_->set_polyphase(seed, sigma, beamformer_);
  else beamformer_.clear_polyphase();
  add_echoes_polyphase(params_.array, params_.medium, params_.call.fs_hz, pulses_, poly_pulses_, sorted_.data(), n,
                       beamformer_, pulse_tail_threshold());
  beamformer_.run_polyphase(static_cast<float>(calibration_), out, demand, clear_outside);
}

void ErtisSimulator::set_noise_scale(double factor) {
  if (!(factor >= 0.0) || !std::isfinite(factor))
    fail_argument("ErtisSimulator.set_noise_scale", "factor", factor, "must be finite and >= 0");
  noise_scale_ = factor;
}

float ErtisSimulator::pulse_tail_threshold() const {
  const double sigma = params_.noise_std * noise_scale_;
  // A left-out sample of at most t in every microphone changes a beam by at most M t (the steering
  // taps' weights have |w0| + |w1| = 1), the beam's noise RMS is sqrt(M) sigma rms(bank): so
  // t = fraction x sigma rms(bank) / sqrt(M) keeps every cell within fraction x its noise RMS.
  if (!noise_ || !(sigma > 0.0)) return 0.0f;
  return static_cast<float>(params_.processing.pulse_tail_noise_fraction * sigma * noise_->rms() /
                            std::sqrt(static_cast<double>(n_mics())));
}

void ErtisSimulator::mic_signals(const Scene& scene, const Pose2D& pose, std::uint64_t seed, float* out) {
  const auto& r = extractor_.extract(scene, pose);
  mic_signals(r.data(), r.size(), seed, out);
}

void ErtisSimulator::mic_signals(const PointReflector* reflectors, std::size_t n, std::uint64_t seed, float* out) {
  mic_.synthesize(reflectors, n, seed, static_cast<float>(params_.noise_std), out);
}

void ErtisSimulator::check_recording(int channels, int samples) const {
  if (channels != n_mics())
    fail_argument("ErtisSimulator.process", "channels", channels,
                  "must equal the array's microphone count (" + std::to_string(n_mics()) + ")");
  if (samples < static_cast<int>(call_.size()))
    fail_argument("ErtisSimulator.process", "samples", samples,
                  "must be at least the call's length (" + std::to_string(call_.size()) + ")");
}

MatchedFilter& ErtisSimulator::matched_filter(int samples, int window_end) {
  if (!matched_ || matched_->n_samples() != samples) matched_ = std::make_unique<MatchedFilter>(call_, samples, window_end);
  return *matched_;
}

void ErtisSimulator::process(const float* recording, int channels, int samples, float* out) {
  check_recording(channels, samples);
  const int window_end = beamformer_.window_start() + beamformer_.window_length();
  matched_filter(samples, window_end).apply(recording, beamformer_);
  beamformer_.run(static_cast<float>(calibration_), out);
}

void ErtisSimulator::process_directions(const float* recording, int channels, int samples,
                                        const std::vector<Eigen::Vector2d>& az_el, float* out) {
  check_recording(channels, samples);
  if (az_el.empty()) fail_argument("ErtisSimulator.process_directions", "directions", 0, "must not be empty");
  std::vector<Eigen::Vector3d> dirs;
  dirs.reserve(az_el.size());
  for (std::size_t i = 0; i < az_el.size(); ++i) {
    require_finite("ErtisSimulator.process_directions", "azimuth_rad[" + std::to_string(i) + "]", az_el[i].x());
    require_finite("ErtisSimulator.process_directions", "elevation_rad[" + std::to_string(i) + "]", az_el[i].y());
    dirs.push_back(steering_vector(az_el[i].x(), az_el[i].y()));
  }
  Beamformer bf(params_.array, params_.medium.speed_of_sound_m_s, params_.call.fs_hz, grid_ranges(grid()), dirs,
                params_.processing.range_block_bins, carrier_hz_, params_.processing.steering,
                params_.processing.single_tap_max_abs_azimuth_rad);
  MatchedFilter mf(call_, samples, bf.window_start() + bf.window_length());
  mf.apply(recording, bf);
  bf.run(static_cast<float>(calibration_), out);
}

}  // namespace afnav::sim
