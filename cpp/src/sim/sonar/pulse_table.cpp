#include "afnav/sim/sonar/pulse_table.hpp"

#include <algorithm>
#include <cmath>

#include "afnav/control/error.hpp"
#include "afnav/sim/sonar/fft.hpp"

namespace afnav::sim {

PulseTable::PulseTable(const std::vector<float>& call_samples, const CallParams& call,
                       const MediumParams& medium, double max_path_m, double path_step_m,
                       int fractional_steps, int half_length_samples)
    : half_(half_length_samples), frac_steps_(fractional_steps), path_step_m_(path_step_m) {
  require_positive("PulseTable", "max_path_m", max_path_m);
  n_paths_ = static_cast<int>(std::ceil(max_path_m / path_step_m)) + 2;
  const int n_call = static_cast<int>(call_samples.size());
  const int n = next_fft_size(2 * (n_call + half_) + 16);
  RealFft rfft(n);
  ComplexFft ifft(n, true);
  std::vector<float> padded(static_cast<std::size_t>(n), 0.0f);
  std::copy(call_samples.begin(), call_samples.end(), padded.begin());
  std::vector<std::complex<float>> spectrum(static_cast<std::size_t>(n / 2 + 1));
  rfft.forward(padded.data(), spectrum.data());

  const int len = 2 * half_;
  table_.assign(static_cast<std::size_t>(n_paths_) * frac_steps_ * len, {0.0f, 0.0f});
  peak_.assign(static_cast<std::size_t>(n_paths_), 0.0);
  log_peak_.assign(peak_.size(), 0.0);
  std::vector<std::complex<float>> shaped(static_cast<std::size_t>(n)), out(static_cast<std::size_t>(n));
  std::vector<double> power(static_cast<std::size_t>(n / 2));
  for (int k = 1; k < n / 2; ++k) power[k] = 2.0 * std::norm(std::complex<double>(spectrum[k]));
  const double df = call.fs_hz / n;
  for (int j = 0; j < n_paths_; ++j) {
    const double path = j * path_step_m_;
    double peak = 0.0;
    std::vector<double> weighted(static_cast<std::size_t>(n / 2), 0.0);
    for (int k = 1; k < n / 2; ++k) {
      weighted[k] = power[k] * std::pow(10.0, -medium.absorption_db_per_m(k * df) * path / 20.0);
      peak += weighted[k];
    }
    peak_[j] = peak / n;
    log_peak_[j] = std::log(peak_[j]);
    for (int f = 0; f < frac_steps_; ++f) {
      const double shift = half_ + static_cast<double>(f) / frac_steps_;  // delay in samples
      std::fill(shaped.begin(), shaped.end(), std::complex<float>(0.0f, 0.0f));
      for (int k = 1; k < n / 2; ++k) {
        const double ph = -2.0 * M_PI * k * shift / n;
        shaped[k] = std::complex<float>(static_cast<float>(weighted[k] * std::cos(ph) / n),
                                        static_cast<float>(weighted[k] * std::sin(ph) / n));
      }
      ifft.transform(shaped.data(), out.data());
      std::copy(out.begin(), out.begin() + len,
                table_.begin() + (static_cast<std::ptrdiff_t>(j) * frac_steps_ + f) * len);
    }
  }
}

double PulseTable::peak(double path_m) const {
  const double x = std::clamp(path_m / path_step_m_, 0.0, n_paths_ - 1.0);
  const int j = std::min(static_cast<int>(x), n_paths_ - 2);
  const double w = x - j;
  // Absorption is exponential in the path: interpolate the logarithm.
  return std::exp((1.0 - w) * log_peak_[j] + w * log_peak_[j + 1]);
}

}  // namespace afnav::sim
