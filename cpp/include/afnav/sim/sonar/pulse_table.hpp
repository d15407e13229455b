#pragma once
// The analytic matched-filter output of one echo, tabulated for the echo-domain synthesis of the
// full chain. An echo x(t) = A h_R(t - tau) (the call after two-way path R of air absorption)
// gives z(t) = A p_R(t - tau) after the matched filter and the analytic signal, with
//   p_R(t) = IFT{ 2 |C(f)|^2 10^(-alpha(f) R / 20) for f > 0, 0 for f <= 0 }(t),
// exactly what process() computes from microphone data (same FFT normalisation). The table holds
// p_R at samples (l - H - f / F) / fs, l = 0..2H-1, for paths R = j dR and sub-sample offsets f / F.
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "afnav/sim/sonar/call.hpp"
#include "afnav/sim/sonar/medium.hpp"

namespace afnav::sim {

class PulseTable {
 public:
  PulseTable(const std::vector<float>& call_samples, const CallParams& call, const MediumParams& medium,
             double max_path_m, double path_step_m, int fractional_steps, int half_length_samples);

  struct Entry {
    const std::complex<float>* pulse;  // 2H samples; pulse[l] belongs to sample n_first + l
    int n_first;                       // first sample index
    float level;                       // peak(path) / peak of the tabulated path (exp of a small log difference, by polynomial)
    int index;                         // which tabulated pulse (0 .. count() - 1)
  };
  // The pulse of an echo whose delay is delay_samples (at fs) after a two-way path of path_m.
  Entry entry(double path_m, double delay_samples) const;

  int half_length() const { return half_; }
  int length() const { return 2 * half_; }
  int count() const { return n_paths_ * frac_steps_; }  // tabulated pulses
  const std::complex<float>* pulse(int index) const { return table_.data() + static_cast<std::ptrdiff_t>(index) * 2 * half_; }
  // |p_R(0)|: the matched-filter peak of an echo of amplitude 1 after path_m (interpolated).
  double peak(double path_m) const;
  std::size_t memory_bytes() const { return table_.size() * sizeof(std::complex<float>); }
  // What entry() computes with (for EchoBatch, which does the same per microphone, four at once).
  double path_step_m() const { return path_step_m_; }
  int fractional_steps() const { return frac_steps_; }
  int path_count() const { return n_paths_; }
  const double* log_peaks() const { return log_peak_.data(); }  // [path_count()]

 private:
  int half_, frac_steps_, n_paths_;
  double path_step_m_;
  std::vector<std::complex<float>> table_;  // [path][frac][2H]
  std::vector<double> peak_;                // [path]
  std::vector<double> log_peak_;            // [path]: log(peak_), for the interpolation in peak()
};

// Inline: called once per echo (reflector x microphone) of every energyscape.
namespace detail {
// exp(u) for the small |u| of a level correction (|u| <= 0.1: within 2e-12 relative, far below
// float precision; larger u falls back to std::exp).
inline double exp_small(double u) {
  if (!(std::abs(u) <= 0.1)) return std::exp(u);
  return 1.0 + u * (1.0 + u * (0.5 + u * (1.0 / 6 + u * (1.0 / 24 + u * (1.0 / 120 + u * (1.0 / 720))))));
}
}  // namespace detail

inline PulseTable::Entry PulseTable::entry(double path_m, double delay_samples) const {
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
  e.level = static_cast<float>(detail::exp_small((1.0 - w) * log_peak_[k] + w * log_peak_[k + 1] - log_peak_[j]));
  return e;
}

}  // namespace afnav::sim
