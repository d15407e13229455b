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

namespace {
// exp(u) for the small |u| of a level correction (|u| <= 0.1: within 2e-12 relative, far below
// float precision; larger u falls back to std::exp).
inline double exp_small(double u) {
  if (!(std::abs(u) <= 0.1)) return std::exp(u);
  return 1.0 + u * (1.0 + u * (0.5 + u * (1.0 / 6 + u * (1.0 / 24 + u * (1.0 / 120 + u * (1.0 / 720))))));
}
}  // namespace

PulseTable::Entry PulseTable::entry(double path_m, double delay_samples) const {
  // Rounding of non-negative values as floor(x + 0.5) (a conversion instead of a libm call).
  const double fl = std::floor(delay_samples);
  int n0 = static_cast<int>(fl);
  int f = static_cast<int>((delay_samples - fl) * frac_steps_ + 0.5);
  if (f >= frac_steps_) {
    f = 0;
    ++n0;
  }
  const double x = std::clamp(path_m / path_step_m_, 0.0, n_paths_ - 1.0);
  const int j = std::min(static_cast<int>(x + 0.5), n_paths_ - 1);
  Entry e;
  e.index = j * frac_steps_ + f;
  e.pulse = table_.data() + static_cast<std::ptrdiff_t>(e.index) * (2 * half_);
  e.n_first = n0 - half_;
  // peak(path_m) / peak_[j] = exp(log peak(path_m) - log peak_[j]), the exponent small (the path
  // is within half a table step of node j).
  const int k = std::min(static_cast<int>(x), n_paths_ - 2);
  const double w = x - k;
  e.level = static_cast<float>(exp_small((1.0 - w) * log_peak_[k] + w * log_peak_[k + 1] - log_peak_[j]));
  return e;
}

double PulseTable::peak(double path_m) const {
  const double x = std::clamp(path_m / path_step_m_, 0.0, n_paths_ - 1.0);
  const int j = std::min(static_cast<int>(x), n_paths_ - 2);
  const double w = x - j;
  // Absorption is exponential in the path: interpolate the logarithm.
  return std::exp((1.0 - w) * log_peak_[j] + w * log_peak_[j + 1]);
}

}  // namespace afnav::sim
