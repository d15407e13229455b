#include "afnav/sim/sonar/mic_synthesis.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "afnav/sim/sonar/echo_model.hpp"

namespace afnav::sim {

MicSynthesizer::MicSynthesizer(const ArrayParams& array, const CallParams& call, const MediumParams& medium,
                               const std::vector<float>& call_samples, int n_samples, double max_delay_s)
    : array_(array),
      medium_(medium),
      fs_hz_(call.fs_hz),
      n_samples_(n_samples),
      n_call_(static_cast<int>(call_samples.size())),
      n_fft_(next_fft_size(std::max(n_samples, static_cast<int>(std::ceil(max_delay_s * call.fs_hz))) +
                           2 * static_cast<int>(call_samples.size()) + 64)),
      ifft_(n_fft_) {
  RealFft rfft(n_fft_);
  std::vector<float> padded(static_cast<std::size_t>(n_fft_), 0.0f);
  std::copy(call_samples.begin(), call_samples.end(), padded.begin());
  call_spectrum_.resize(static_cast<std::size_t>(n_fft_ / 2 + 1));
  rfft.forward(padded.data(), call_spectrum_.data());
  // Bins that carry the call (above -100 dB of its peak); the rest stay zero.
  double peak = 0.0;
  for (const auto& c : call_spectrum_) peak = std::max(peak, static_cast<double>(std::abs(c)));
  k_lo_ = 1;
  k_hi_ = n_fft_ / 2 - 1;
  while (k_lo_ < k_hi_ && std::abs(call_spectrum_[k_lo_]) < 1e-5 * peak) ++k_lo_;
  while (k_hi_ > k_lo_ && std::abs(call_spectrum_[k_hi_]) < 1e-5 * peak) --k_hi_;
  spectrum_.resize(call_spectrum_.size());
  spectrum_f_.resize(call_spectrum_.size());
  time_.resize(static_cast<std::size_t>(n_fft_));
}

void MicSynthesizer::synthesize(const PointReflector* reflectors, std::size_t n, std::uint64_t noise_seed,
                                float noise_std, float* out) {
  const double c = medium_.speed_of_sound_m_s;
  const double df = fs_hz_ / n_fft_;
  const double np_per_db = std::log(10.0) / 20.0;
  std::mt19937_64 gen(noise_seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  const double max_delay = n_fft_ - n_call_ - 1.0;  // later echoes would wrap around
  for (int m = 0; m < n_mics(); ++m) {
    std::fill(spectrum_.begin(), spectrum_.end(), std::complex<double>(0.0, 0.0));
    for (std::size_t r = 0; r < n; ++r) {
      const EchoPath e = echo_path(array_, m, reflectors[r]);
      const double delay = e.path_m / c * fs_hz_;  // samples
      if (e.amplitude == 0.0 || delay > max_delay) continue;
      // Gain and phase per bin: A 10^(-alpha(f) R / 20) exp(-i 2 pi f tau). alpha is linear in f
      // above its zero, so both advance geometrically from bin to bin.
      const double f_lo = k_lo_ * df;
      const double slope = medium_.absorption_db_per_m_per_khz * 1e-3, offset = medium_.absorption_offset_db_per_m;
      const double f_zero = offset < 0.0 ? -offset / std::max(slope, 1e-300) : 0.0;
      const std::complex<double> rot = std::polar(1.0, -2.0 * M_PI * delay / n_fft_);
      std::complex<double> ph = std::polar(1.0, -2.0 * M_PI * delay * k_lo_ / n_fft_);
      const double decay = std::exp(-np_per_db * slope * df * e.path_m);
      double gain = e.amplitude * std::exp(-np_per_db * medium_.absorption_db_per_m(f_lo) * e.path_m);
      for (int k = k_lo_; k <= k_hi_; ++k) {
        const double f = k * df;
        spectrum_[k] += gain * ph * std::complex<double>(call_spectrum_[k]);
        ph *= rot;
        if (f >= f_zero) gain *= decay;
      }
    }
    for (std::size_t k = 0; k < spectrum_.size(); ++k)
      spectrum_f_[k] = std::complex<float>(static_cast<float>(spectrum_[k].real() / n_fft_),
                                           static_cast<float>(spectrum_[k].imag() / n_fft_));
    ifft_.inverse(spectrum_f_.data(), time_.data());
    float* dst = out + static_cast<std::ptrdiff_t>(m) * n_samples_;
    for (int t = 0; t < n_samples_; ++t) dst[t] = time_[t] + (noise_std > 0.0f ? noise_std * normal(gen) : 0.0f);
  }
}

}  // namespace afnav::sim
