#include "afnav/sim/sonar/fast_path.hpp"

#include <algorithm>
#include <cmath>

#include "afnav/sim/sonar/echo_model.hpp"
#include "afnav/sim/sonar/echo_synthesis.hpp"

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
        // Remove the carrier: baseband PSF varies slowly along j.
        const double ph = -2.0 * M_PI * carrier_hz_ * (j - half_) / fs_hz_;
        const std::complex<double> v = std::complex<double>(beam[static_cast<std::size_t>(j) * n_du_ + q]) *
                                       std::polar(1.0 / level, ph);
        psf_[(static_cast<std::size_t>(s) * n_du_ + q) * row_len_ + tap_address(j)] =
            std::complex<float>(static_cast<float>(v.real()), static_cast<float>(v.imag()));
      }
  }
  bin_samples_.resize(static_cast<std::size_t>(grid_.n_ranges));
  for (int i = 0; i < grid_.n_ranges; ++i)
    bin_samples_[i] = static_cast<double>(std::lround(2.0 * grid_.range_m(i) * fs_hz_ / c));
  u_.resize(static_cast<std::size_t>(grid_.n_azimuths));
  for (int k = 0; k < grid_.n_azimuths; ++k) u_[k] = std::sin(grid_.azimuth_rad(k));
  acc_.assign(grid_.size(), {0.0f, 0.0f});
  order_.reserve(params.processing.max_reflectors);

  if (noise) {
    std::vector<double> ranges(static_cast<std::size_t>(grid_.n_ranges));
    for (int i = 0; i < grid_.n_ranges; ++i) ranges[i] = grid_.range_m(i);
    std::vector<Eigen::Vector3d> gdirs(static_cast<std::size_t>(grid_.n_azimuths));
    for (int k = 0; k < grid_.n_azimuths; ++k)
      gdirs[k] = Eigen::Vector3d(std::cos(grid_.azimuth_rad(k)), std::sin(grid_.azimuth_rad(k)), 0.0);
    Beamformer bf(array_, c, fs_hz_, ranges, gdirs, params.processing.range_block_bins, carrier_hz_,
                  params.processing.steering);
    std::vector<std::complex<float>> img(grid_.size());
    noise_img_.resize(grid_.size());
    for (int b = 0; b < 1; ++b) {
      bf.clear_channels();
      noise->add(0xF00Du + b, 1.0f, bf);
      bf.run_complex(img.data());
      for (int i = 0; i < grid_.n_ranges; ++i)
        for (int k = 0; k < grid_.n_azimuths; ++k)
          noise_img_[b * grid_.size() + static_cast<std::size_t>(k) * grid_.n_ranges + i] = img[grid_.index(i, k)];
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
  return (psf_.size() + acc_.size() + noise_img_.size()) * sizeof(std::complex<float>) +
         (bin_samples_.size() + u_.size()) * sizeof(double);
}

void FastPath::render(const PointReflector* reflectors, std::size_t n, std::uint64_t seed, float noise_std,
                      float scale, float* out) {
  const int nr = grid_.n_ranges, na = grid_.n_azimuths;
  const double c = medium_.speed_of_sound_m_s;
  std::fill(acc_.begin(), acc_.end(), std::complex<float>(0.0f, 0.0f));
  const double n_first = bin_samples_.front();
  const double step = nr > 1 ? (bin_samples_.back() - n_first) / (nr - 1) : 1.0;
  constexpr int kMaxBins = 512;
  int bins[kMaxBins], taps[kMaxBins];
  std::complex<float> phases[kMaxBins];
  // Visit reflectors by (PSF slice, u) so consecutive ones read the same PSF rows from cache.
  n = std::min(n, order_.capacity());
  order_.clear();
  for (std::size_t r = 0; r < n; ++r) {
    const Eigen::Vector3d& x = reflectors[r].position_m;
    const double r0 = x.norm();
    if (!(r0 > 0.0)) continue;
    order_.push_back({static_cast<double>(nearest_slice(r0)) * 4.0 + x.y() / r0, static_cast<int>(r)});
  }
  std::sort(order_.begin(), order_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& visit : order_) {
    const std::size_t r = static_cast<std::size_t>(visit.second);
    const Eigen::Vector3d& x = reflectors[r].position_m;
    const double r0 = x.norm();
    const double r_e = (x - array_.emitter_position_m).norm();
    const double s_k = (r_e + r0) * fs_hz_ / c;  // arrival at the array origin [samples]
    const double level = reflectors[r].strength *
                         directivity(array_.emitter_directivity_p, array_.emitter_position_m, x) *
                         directivity(array_.mic_directivity_p, Eigen::Vector3d::Zero(), x) / (r_e * r0) *
                         pulses_->peak(r_e + r0);
    if (level == 0.0) continue;
    const double u_k = x.y() / r0;
    const int s = nearest_slice(r0);
    // Range bins within +-H samples of the echo, their PSF taps and carrier phases.
    const double centre = (s_k - n_first) / step;
    const int i_lo = std::max(0, static_cast<int>(std::floor(centre - half_ / step)) - 1);
    const int i_hi = std::min(nr - 1, static_cast<int>(std::ceil(centre + half_ / step)) + 1);
    int nb = 0;
    for (int i = i_lo; i <= i_hi && nb < kMaxBins; ++i) {
      const double dn = bin_samples_[i] - s_k;
      const int j = static_cast<int>(std::lround(dn));
      if (j < -half_ || j > half_) continue;
      bins[nb] = i;
      taps[nb] = tap_address(j + half_);
      // Exact carrier phase of this bin relative to the echo (the bin's own carrier is common to
      // every echo and drops out of the magnitude).
      const double ph = 2.0 * M_PI * carrier_hz_ * dn / fs_hz_;
      phases[nb] = std::complex<float>(static_cast<float>(level * std::cos(ph)), static_cast<float>(level * std::sin(ph)));
      ++nb;
    }
    if (nb == 0) continue;
    const std::complex<float>* slice = psf_.data() + static_cast<std::size_t>(s) * n_du_ * row_len_;
    const int n_half_du = (n_du_ - 1) / 2;
    for (int k = 0; k < na; ++k) {
      // Linear interpolation between the two PSF rows around du = u_k(grid) - u_k(reflector).
      const double x = (u_[k] - u_k) / du_ + n_half_du;
      const int q = static_cast<int>(std::floor(x));
      if (q < 0 || q + 1 >= n_du_) continue;
      const float w1 = static_cast<float>(x - q), w0 = 1.0f - w1;
      const float* r0 = reinterpret_cast<const float*>(slice + static_cast<std::size_t>(q) * row_len_);
      const float* r1 = r0 + 2 * row_len_;
      float* d = reinterpret_cast<float*>(acc_.data() + static_cast<std::size_t>(k) * nr);
      const float* ph = reinterpret_cast<const float*>(phases);
      for (int b = 0; b < nb; ++b) {  // complex multiply-add, written out (no NaN-checking __mulsc3)
        const int t = 2 * taps[b];
        const float wr = w0 * r0[t] + w1 * r1[t], wi = w0 * r0[t + 1] + w1 * r1[t + 1];
        const float pr = ph[2 * b], pi = ph[2 * b + 1];
        d[2 * bins[b]] += pr * wr - pi * wi;
        d[2 * bins[b] + 1] += pr * wi + pi * wr;
      }
    }
  }
  if (noise_std > 0.0f && !noise_img_.empty()) {
    std::uint64_t state = seed ^ 0x51ED270B27F0A5A5ull;
    const std::size_t sz = grid_.size();
    for (int b = 0; b < 1; ++b) {
      const int shift = static_cast<int>(splitmix64(state) % static_cast<std::uint64_t>(nr));
      const double phi = 2.0 * M_PI * static_cast<double>(splitmix64(state) >> 11) / 9007199254740992.0;
      const std::complex<float> w = std::polar(noise_std, static_cast<float>(phi));
      const std::complex<float>* img = noise_img_.data() + b * sz;
      const float wr = w.real(), wi = w.imag();
      for (int k = 0; k < na; ++k) {
        float* dst = reinterpret_cast<float*>(acc_.data() + static_cast<std::size_t>(k) * nr);
        const float* src = reinterpret_cast<const float*>(img + static_cast<std::size_t>(k) * nr);
        for (int i = 0; i < nr; ++i) {
          const int j = i + shift < nr ? i + shift : i + shift - nr;
          dst[2 * i] += wr * src[2 * j] - wi * src[2 * j + 1];
          dst[2 * i + 1] += wr * src[2 * j + 1] + wi * src[2 * j];
        }
      }
    }
  }
  const float* a = reinterpret_cast<const float*>(acc_.data());
  constexpr int kTile = 32;  // transpose in tiles that stay in L1
  for (int i0 = 0; i0 < nr; i0 += kTile)
    for (int k0 = 0; k0 < na; k0 += kTile)
      for (int k = k0; k < std::min(na, k0 + kTile); ++k)
        for (int i = i0; i < std::min(nr, i0 + kTile); ++i) {
          const std::size_t src = 2 * (static_cast<std::size_t>(k) * nr + i);
          out[grid_.index(i, k)] = scale * std::sqrt(a[src] * a[src] + a[src + 1] * a[src + 1]);
        }
}

}  // namespace afnav::sim
