#include "afnav/sim/sonar/call.hpp"

#include <cmath>

#include "afnav/control/error.hpp"

namespace afnav::sim {

void CallParams::validate() const {
  const char* where = "CallParams";
  require_positive(where, "f_start_hz", f_start_hz);
  require_positive(where, "f_end_hz", f_end_hz);
  require_positive(where, "duration_s", duration_s);
  require_non_negative(where, "taper_fraction", taper_fraction);
  if (taper_fraction > 0.5) fail_argument(where, "taper_fraction", taper_fraction, "must be <= 0.5");
  require_positive(where, "fs_hz", fs_hz);
  if (fs_hz < 2.0 * f_max_hz())
    fail_argument(where, "fs_hz", fs_hz,
                  "must be >= twice the sweep's top frequency (" + detail::to_text(2.0 * f_max_hz()) + " Hz)");
  if (n_samples() < 16) fail_argument(where, "duration_s", duration_s, "gives fewer than 16 samples at fs_hz");
}

int CallParams::n_samples() const { return static_cast<int>(std::lround(duration_s * fs_hz)); }

double CallParams::instantaneous_frequency_hz(double t_s) const {
  const double t0 = 1.0 / f_start_hz, t1 = 1.0 / f_end_hz;
  return 1.0 / (t0 + (t1 - t0) * t_s / duration_s);
}

std::vector<float> hyperbolic_call(const CallParams& call) {
  call.validate();
  const int n = call.n_samples();
  const double period0 = 1.0 / call.f_start_hz, period1 = 1.0 / call.f_end_hz;
  const double k = (period1 - period0) / call.duration_s;  // dT/dt
  const int n_taper = static_cast<int>(std::lround(call.taper_fraction * n));
  std::vector<float> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = i / call.fs_hz;
    // phase = 2 pi integral 1 / T(t) dt with T = T0 + k t.
    const double phase = (std::abs(k) < 1e-18) ? 2.0 * M_PI * t / period0
                                               : 2.0 * M_PI / k * std::log((period0 + k * t) / period0);
    double w = 1.0;
    if (n_taper > 0) {
      if (i < n_taper) w = 0.5 - 0.5 * std::cos(M_PI * i / n_taper);
      else if (i >= n - n_taper) w = 0.5 - 0.5 * std::cos(M_PI * (n - 1 - i) / n_taper);
    }
    out[static_cast<std::size_t>(i)] = static_cast<float>(w * std::sin(phase));
  }
  return out;
}

}  // namespace afnav::sim
