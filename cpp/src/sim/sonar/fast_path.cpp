#include "afnav/sim/sonar/fast_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "afnav/sim/sonar/echo_model.hpp"
#include "afnav/sim/sonar/echo_synthesis.hpp"
#include "fast_path_kernels.hpp"

namespace afnav::sim {

FastPath::FastPath(const ErtisParams& params, const PulseTable& pulses, const NoiseBank* noise, double carrier_hz)
    : array_(params.array),
      medium_(params.medium),
      grid_(params.processing.grid),
      pulses_(&pulses),
      fs_hz_(params.call.fs_hz),
      carrier_hz_(carrier_hz),
      du_(params.fast_path.du),
      half_(params.fast_path.half_length_samples) {
  measure_psf(params, pulses);
  find_tap_windows(params.fast_path.psf_threshold);
  const double c = medium_.speed_of_sound_m_s;
  bin_samples_.resize(static_cast<std::size_t>(grid_.n_ranges));
  for (int i = 0; i < grid_.n_ranges; ++i)
    bin_samples_[i] = static_cast<double>(std::lround(2.0 * grid_.range_m(i) * fs_hz_ / c));
  u_.resize(static_cast<std::size_t>(grid_.n_azimuths));
  for (int k = 0; k < grid_.n_azimuths; ++k) u_[k] = std::sin(grid_.azimuth_rad(k));
  col_q_.assign(static_cast<std::size_t>(grid_.n_azimuths), 0);
  col_w1_.assign(static_cast<std::size_t>(grid_.n_azimuths), 0.0f);
  acc_.assign(grid_.size(), {0.0f, 0.0f});
  mag_.assign(grid_.size(), 0.0f);
  order_.reserve(params.processing.max_reflectors);
  block_ = std::min(params.fast_path.noise_block_bins, grid_.n_ranges);
  if (noise) measure_noise_tiles(params, *noise);
}

void FastPath::measure_psf(const ErtisParams& params, const PulseTable& pulses) {
  const double c = medium_.speed_of_sound_m_s;
  const int n_half_du = static_cast<int>(std::lround(2.0 / du_));
  n_du_ = 2 * n_half_du + 1;
  n_slices_ = 6;
  const int width = 2 * half_ + 1;
  // Taps of neighbouring range bins are D samples apart: store each row as D polyphase
  // components so one reflector reads contiguous memory.
  dec_ = std::max(1, static_cast<int>(std::lround(grid_.range_step_m() * 2.0 * fs_hz_ / c)));
  n_sub_ = (width + dec_ - 1) / dec_;
  row_len_ = dec_ * n_sub_;
  psf_.assign(static_cast<std::size_t>(n_slices_) * n_du_ * row_len_, {0.0f, 0.0f});
  std::vector<Eigen::Vector3d> dirs(static_cast<std::size_t>(n_du_));
  for (int q = 0; q < n_du_; ++q) dirs[q] = Eigen::Vector3d(0.0, (q - n_half_du) * du_, 0.0);
  std::vector<std::complex<float>> beam(static_cast<std::size_t>(width) * n_du_);
  for (int s = 0; s < n_slices_; ++s) {
    const int n_s = static_cast<int>(std::lround(2.0 * params.fast_path.psf_ranges_m[s] * fs_hz_ / c));
    const double r_s = c * n_s / (2.0 * fs_hz_);
    slice_log_r_[s] = std::log(r_s);
    std::vector<double> ranges(static_cast<std::size_t>(width));
    for (int j = 0; j < width; ++j) ranges[j] = c * (n_s - half_ + j) / (2.0 * fs_hz_);
    Beamformer bf(array_, c, fs_hz_, ranges, dirs, 128, carrier_hz_, params.processing.steering);
    PointReflector ref;
    ref.position_m = Eigen::Vector3d(r_s, 0.0, 0.0);
    add_echoes(array_, medium_, fs_hz_, pulses, &ref, 1, bf);
    bf.run_complex(beam.data());
    // Normalise by the level the fast path will multiply back in (see render()).
    const Eigen::Vector3d x = ref.position_m;
    const double r_e = (x - array_.emitter_position_m).norm();
    const double level = directivity(array_.emitter_directivity_p, array_.emitter_position_m, x) *
                         directivity(array_.mic_directivity_p, Eigen::Vector3d::Zero(), x) / (r_e * r_s) *
                         pulses.peak(r_e + r_s);
    ref_peak_[s] = level;
    for (int q = 0; q < n_du_; ++q)
      for (int j = 0; j < width; ++j) {
        // Kept in passband at whole-sample offsets: an echo at fractional offset dn = j + eps from a
        // bin is placed as exp(i w0 eps) psf(j) (the baseband is taken at the nearest sample, the
        // carrier phase is exact), and eps is the same for all bins of one echo.
        const std::complex<double> v = std::complex<double>(beam[static_cast<std::size_t>(j) * n_du_ + q]) / level;
        psf_[psf_at(s, q, j)] =
            std::complex<float>(static_cast<float>(v.real()), static_cast<float>(v.imag()));
      }
  }
}

void FastPath::find_tap_windows(double psf_threshold) {
  const int width = 2 * half_ + 1;
  // Significant tap window of every (slice, du) row: taps above psf_threshold x the slice's peak.
  row_lo_.assign(static_cast<std::size_t>(n_slices_) * n_du_, std::numeric_limits<std::int16_t>::max());
  row_hi_.assign(row_lo_.size(), -1);
  for (int s = 0; s < n_slices_; ++s) {
    const std::complex<float>* slice = psf_.data() + static_cast<std::size_t>(s) * n_du_ * row_len_;
    float peak = 0.0f;
    for (int t = 0; t < n_du_ * row_len_; ++t) peak = std::max(peak, std::abs(slice[t]));  // slice s is contiguous
    const float thr = static_cast<float>(psf_threshold) * peak;
    for (int q = 0; q < n_du_; ++q)
      for (int j = 0; j < width; ++j)
        if (std::abs(psf_[psf_at(s, q, j)]) >= thr) {
          const std::size_t r = static_cast<std::size_t>(s) * n_du_ + q;
          row_lo_[r] = static_cast<std::int16_t>(std::min<int>(row_lo_[r], j));
          row_hi_[r] = static_cast<std::int16_t>(std::max<int>(row_hi_[r], j));
        }
  }
  // Per (slice, tap phase, row pair q / q + 1): the taps of that phase that are significant in
  // either row, as sub-table indices [t_lo, t_hi] (taps ph + D t); t_lo > t_hi: neither row is.
  pair_t_lo_.assign(static_cast<std::size_t>(n_slices_) * dec_ * n_du_, std::numeric_limits<std::int16_t>::max());
  pair_t_hi_.assign(pair_t_lo_.size(), -1);
  for (int s = 0; s < n_slices_; ++s)
    for (int q = 0; q + 1 < n_du_; ++q) {
      const std::size_t rw = static_cast<std::size_t>(s) * n_du_ + q;
      const int lo = std::min(row_lo_[rw], row_lo_[rw + 1]), hi = std::max(row_hi_[rw], row_hi_[rw + 1]);
      if (lo > hi) continue;
      for (int ph = 0; ph < dec_; ++ph) {
        const std::size_t i = (static_cast<std::size_t>(s) * dec_ + ph) * n_du_ + q;
        auto floor_div = [](int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); };
        pair_t_lo_[i] = static_cast<std::int16_t>(-floor_div(ph - lo, dec_));  // ceil((lo - ph) / D)
        pair_t_hi_[i] = static_cast<std::int16_t>(floor_div(hi - ph, dec_));
      }
    }
}

void FastPath::measure_noise_tiles(const ErtisParams& params, const NoiseBank& noise) {
  const double c = medium_.speed_of_sound_m_s;
  std::vector<double> ranges(static_cast<std::size_t>(grid_.n_ranges));
  for (int i = 0; i < grid_.n_ranges; ++i) ranges[i] = grid_.range_m(i);
  std::vector<Eigen::Vector3d> gdirs(static_cast<std::size_t>(grid_.n_azimuths));
  for (int k = 0; k < grid_.n_azimuths; ++k)
    gdirs[k] = Eigen::Vector3d(std::cos(grid_.azimuth_rad(k)), std::sin(grid_.azimuth_rad(k)), 0.0);
  Beamformer bf(array_, c, fs_hz_, ranges, gdirs, params.processing.range_block_bins, carrier_hz_,
                params.processing.steering);
  std::vector<std::complex<float>> img(grid_.size());
  const int na = grid_.n_azimuths, per_image = grid_.n_ranges / block_;
  n_tiles_ = params.fast_path.noise_images * per_image;
  tiles_.resize(static_cast<std::size_t>(n_tiles_) * na * block_);
  for (int b = 0; b < params.fast_path.noise_images; ++b) {
    bf.clear_channels();
    noise.add(0xF00Du + 7919u * b, 1.0f, bf);
    bf.run_complex(img.data());
    for (int j = 0; j < per_image; ++j) {
      std::complex<float>* tile = tiles_.data() + static_cast<std::size_t>(b * per_image + j) * na * block_;
      for (int ii = 0; ii < block_; ++ii)
        for (int k = 0; k < na; ++k)
          tile[static_cast<std::size_t>(ii) * na + k] = img[grid_.index(j * block_ + ii, k)];
    }
  }
}

int FastPath::nearest_slice(double r_m) const {
  const double lr = std::log(r_m);
  int s = 0;
  for (int t = 1; t < n_slices_; ++t)
    if (std::abs(lr - slice_log_r_[t]) < std::abs(lr - slice_log_r_[s])) s = t;
  return s;
}

std::size_t FastPath::memory_bytes() const {
  return (psf_.size() + acc_.size() + tiles_.size()) * sizeof(std::complex<float>) +
         (row_lo_.size() + row_hi_.size()) * sizeof(std::int16_t) + mag_.size() * sizeof(float) +
         (bin_samples_.size() + u_.size()) * sizeof(double);
}

void FastPath::render(const PointReflector* reflectors, std::size_t n, std::uint64_t seed, float noise_std,
                      float scale, float* out, const CellDemand* demand, bool clear_outside) {
  if (demand != nullptr) render_cells(reflectors, n, seed, noise_std, scale, out, *demand, clear_outside);
  else render_whole(reflectors, n, seed, noise_std, scale, out);
}

FastPath::NoiseMix FastPath::next_noise_mix(std::uint64_t& state, float noise_std) const {
  // Fresh noise every frame: per block of range bins, two random tiles mixed with random complex
  // weights (a1, a2), |a1|^2 + |a2|^2 = 1, so the block keeps the full chain's covariance.
  auto uniform = [&state] { return (static_cast<double>(splitmix64(state) >> 11) + 0.5) / 9007199254740992.0; };
  auto gauss = [&] {
    const double r = std::sqrt(-2.0 * std::log(uniform())), ph = 2.0 * M_PI * uniform();
    return std::complex<double>(r * std::cos(ph), r * std::sin(ph));
  };
  const int na = grid_.n_azimuths;
  const int t1 = static_cast<int>(splitmix64(state) % static_cast<std::uint64_t>(n_tiles_));
  int t2 = static_cast<int>(splitmix64(state) % static_cast<std::uint64_t>(n_tiles_));
  if (n_tiles_ > 1 && t2 == t1) t2 = (t1 + 1) % n_tiles_;
  const std::complex<double> g1 = gauss(), g2 = gauss();
  const double norm = noise_std / std::sqrt(std::norm(g1) + std::norm(g2));
  NoiseMix m;
  m.a1r = static_cast<float>(norm * g1.real()), m.a1i = static_cast<float>(norm * g1.imag());
  m.a2r = static_cast<float>(norm * g2.real()), m.a2i = static_cast<float>(norm * g2.imag());
  m.s1 = reinterpret_cast<const float*>(tiles_.data() + static_cast<std::size_t>(t1) * na * block_);
  m.s2 = reinterpret_cast<const float*>(tiles_.data() + static_cast<std::size_t>(t2) * na * block_);
  return m;
}

void FastPath::sort_by_arrival(const PointReflector* reflectors, std::size_t n) {
  const double c = medium_.speed_of_sound_m_s;
  n = std::min(n, order_.capacity());
  order_.clear();
  for (std::size_t r = 0; r < n; ++r) {
    const Eigen::Vector3d& x = reflectors[r].position_m;
    const double r0 = x.norm();
    if (!(r0 > 0.0)) continue;
    // Visit by arrival time: consecutive echoes add into the same range bins of every column, so
    // the accumulator lines they touch stay in cache (measured faster than grouping by PSF table).
    const double s_k = ((x - array_.emitter_position_m).norm() + r0) * fs_hz_ / c;
    order_.push_back({s_k, static_cast<int>(r)});
  }
  std::sort(order_.begin(), order_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
}

bool FastPath::echo_taps(const PointReflector& reflector, EchoTaps& e) {
  const int nr = grid_.n_ranges, na = grid_.n_azimuths;
  const double c = medium_.speed_of_sound_m_s;
  const double n_first = bin_samples_.front();
  const double step = nr > 1 ? (bin_samples_.back() - n_first) / (nr - 1) : 1.0;
  const Eigen::Vector3d& x = reflector.position_m;
  const double r0 = x.norm();
  const double r_e = (x - array_.emitter_position_m).norm();
  const double s_k = (r_e + r0) * fs_hz_ / c;  // arrival at the array origin [samples]
  const double level = reflector.strength * directivity(array_.emitter_directivity_p, array_.emitter_position_m, x) *
                       directivity(array_.mic_directivity_p, Eigen::Vector3d::Zero(), x) / (r_e * r0) *
                       pulses_->peak(r_e + r0);
  if (level == 0.0) return false;
  const double u_k = x.y() / r0;
  e.s = nearest_slice(r0);
  // Range bins within +-H samples of the echo, their PSF taps and carrier phases.
  const double centre = (s_k - n_first) / step;
  const int i_lo = std::max(0, static_cast<int>(std::floor(centre - half_ / step)) - 1);
  const int i_hi = std::min(nr - 1, static_cast<int>(std::ceil(centre + half_ / step)) + 1);
  int nb = 0;
  for (int i = i_lo; i <= i_hi && nb < EchoTaps::kMaxBins; ++i) {
    const double dn = bin_samples_[i] - s_k;
    const int j = static_cast<int>(std::lround(dn));
    if (j < -half_ || j > half_) continue;
    e.bins[nb] = i;
    e.jt[nb] = j + half_;
    e.taps[nb] = (j + half_) / dec_;
    // Exact carrier phase of this bin relative to the echo (the bin's own carrier is common to
    // every echo and drops out of the magnitude): exp(i w0 dn) = exp(i w0 eps) exp(i w0 j), the
    // second factor is in the passband PSF.
    e.frac[nb] = dn - j;
    ++nb;
  }
  e.nb = nb;
  if (nb == 0) return false;
  // Bins one apart and taps one apart (every bin step D samples): one contiguous run per column.
  bool contiguous = true;
  for (int b = 1; b < nb && contiguous; ++b) contiguous = e.bins[b] == e.bins[0] + b && e.jt[b] == e.jt[0] + b * dec_;
  e.contiguous = contiguous;
  // Carrier phases (only bin 0's is used by a contiguous run).
  for (int b = 0; b < (contiguous ? 1 : nb); ++b) {
    const double ph = 2.0 * M_PI * carrier_hz_ * e.frac[b] / fs_hz_;
    e.phases[b] = std::complex<float>(static_cast<float>(level * std::cos(ph)), static_cast<float>(level * std::sin(ph)));
  }
  const int n_half_du = (n_du_ - 1) / 2;
  // Linear interpolation between the two PSF rows around du = u_k(grid) - u_k(reflector).
  fast_path_column_rows(u_.data(), u_k, du_, n_half_du, col_q_.data(), col_w1_.data(), na);
  return true;
}

void FastPath::render_whole(const PointReflector* reflectors, std::size_t n, std::uint64_t seed, float noise_std,
                            float scale, float* out) {
  fill_noise_whole(seed, noise_std);
  sort_by_arrival(reflectors, n);
  EchoTaps e;
  for (const auto& visit : order_)
    if (echo_taps(reflectors[static_cast<std::size_t>(visit.second)], e)) add_echo_whole(e);
  magnitudes_whole(scale, out);
}

void FastPath::fill_noise_whole(std::uint64_t seed, float noise_std) {
  const int nr = grid_.n_ranges, na = grid_.n_azimuths;
  if (noise_std > 0.0f && n_tiles_ > 0) {
    std::uint64_t state = seed ^ 0x51ED270B27F0A5A5ull;
    for (int i0 = 0; i0 < nr; i0 += block_) {
      const int len = std::min(block_, nr - i0);
      const NoiseMix mix = next_noise_mix(state, noise_std);
      for (int ii = 0; ii < len; ++ii) {
        float* d = reinterpret_cast<float*>(acc_.data() + i0 + ii);  // d[2 k nr]: bin i0 + ii of column k
        const float* x = mix.s1 + 2 * static_cast<std::size_t>(ii) * na;  // the tiles' row ii
        const float* y = mix.s2 + 2 * static_cast<std::size_t>(ii) * na;
        const std::size_t col = 2 * static_cast<std::size_t>(nr);
        for (int k = 0; k < na; ++k) {
          d[col * k] = mix.a1r * x[2 * k] - mix.a1i * x[2 * k + 1] + mix.a2r * y[2 * k] - mix.a2i * y[2 * k + 1];
          d[col * k + 1] = mix.a1r * x[2 * k + 1] + mix.a1i * x[2 * k] + mix.a2r * y[2 * k + 1] + mix.a2i * y[2 * k];
        }
      }
    }
  } else {
    std::fill(acc_.begin(), acc_.end(), std::complex<float>(0.0f, 0.0f));
  }
}

void FastPath::add_echo_whole(const EchoTaps& e) {
  const int nr = grid_.n_ranges, na = grid_.n_azimuths;
  const int nb = e.nb, s = e.s;
  const int* bins = e.bins;
  const int* jt = e.jt;
  const int* taps = e.taps;
  const bool contiguous = e.contiguous;
  const float cr = e.phases[0].real(), ci = e.phases[0].imag();
  const std::complex<float>* sub = psf_.data() + psf_at(s, 0, jt[0] % dec_);  // this echo's phase
  const std::size_t pair_base = (static_cast<std::size_t>(s) * dec_ + jt[0] % dec_) * n_du_;
  const int taps0 = jt[0] / dec_;  // a contiguous run's bin b reads sub-table tap taps0 + b
  for (int k = 0; k < na; ++k) {
    const int q = col_q_[static_cast<std::size_t>(k)];
    if (q < 0 || q + 1 >= n_du_) continue;
    int b0 = 0, b1 = nb;  // bins whose taps lie in [lo, hi] of rows q, q + 1 (taps ascend with b)
    if (contiguous) {     // from the tabulated bounds of this phase, without scanning
      b0 = std::max(0, pair_t_lo_[pair_base + q] - taps0);
      b1 = std::min(nb, pair_t_hi_[pair_base + q] - taps0 + 1);
    } else {
      const std::size_t rw = static_cast<std::size_t>(s) * n_du_ + q;
      const int lo = std::min(row_lo_[rw], row_lo_[rw + 1]), hi = std::max(row_hi_[rw], row_hi_[rw + 1]);
      if (lo > hi) continue;  // both rows below the threshold
      while (b0 < b1 && jt[b0] < lo) ++b0;
      while (b1 > b0 && jt[b1 - 1] > hi) --b1;
    }
    if (b0 >= b1) continue;
    const float w1 = col_w1_[static_cast<std::size_t>(k)], w0 = 1.0f - w1;
    float* d = reinterpret_cast<float*>(acc_.data() + static_cast<std::size_t>(k) * nr);
    if (contiguous) {
      const float* r0 = reinterpret_cast<const float*>(sub + static_cast<std::size_t>(q) * n_sub_);
      const float* r1 = r0 + 2 * n_sub_;
      fast_path_two_row_axpy(d + 2 * bins[b0], r0 + 2 * taps[b0], r1 + 2 * taps[b0], w0 * cr, w0 * ci, w1 * cr, w1 * ci,
                   b1 - b0);
      continue;
    }
    const float* ph = reinterpret_cast<const float*>(e.phases);
    for (int b = b0; b < b1; ++b) {  // general case: complex multiply-add, written out
      const std::complex<float> p0 = psf_[psf_at(s, q, jt[b])], p1 = psf_[psf_at(s, q + 1, jt[b])];
      const float wr = w0 * p0.real() + w1 * p1.real(), wi = w0 * p0.imag() + w1 * p1.imag();
      const float pr = ph[2 * b], pi = ph[2 * b + 1];
      d[2 * bins[b]] += pr * wr - pi * wi;
      d[2 * bins[b] + 1] += pr * wi + pi * wr;
    }
  }
}

void FastPath::magnitudes_whole(float scale, float* out) {
  const int nr = grid_.n_ranges, na = grid_.n_azimuths;
  // Magnitudes in the accumulator's [azimuth][range] order (contiguous, vectorised), then a tiled
  // transpose to the energyscape's [range][azimuth].
  fast_path_magnitudes(reinterpret_cast<const float*>(acc_.data()), mag_.data(), nr * na, scale);
  const float* m = mag_.data();
  constexpr int kTile = 32;  // transpose in tiles that stay in L1
  for (int i0 = 0; i0 < nr; i0 += kTile) {
    const int i1 = std::min(nr, i0 + kTile);
    for (int k0 = 0; k0 < na; k0 += kTile) {
      const int k1 = std::min(na, k0 + kTile);
      for (int i = i0; i < i1; ++i) {
        float* o = out + static_cast<std::size_t>(i) * na;
        for (int k = k0; k < k1; ++k) o[k] = m[static_cast<std::size_t>(k) * nr + i];
      }
    }
  }
}

}  // namespace afnav::sim
