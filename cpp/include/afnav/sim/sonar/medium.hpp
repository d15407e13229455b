#pragma once
// Air: speed of sound and frequency-dependent absorption alpha(f) = slope * f[kHz] + offset [dB/m]
// (the model of the eRTIS lab's ray tracers; 0.038 f[kHz] - 0.3 dB/m), clamped at >= 0.
#include <algorithm>

namespace afnav::sim {

struct MediumParams {
  double speed_of_sound_m_s = 343.0;          // c [m/s]
  double absorption_db_per_m_per_khz = 0.038;  // slope of alpha(f) [dB/m per kHz]
  double absorption_offset_db_per_m = -0.3;    // offset of alpha(f) [dB/m]

  void validate() const;  // throws InvalidArgument: c <= 0, non-finite values, slope < 0

  // alpha(f) [dB/m] of pressure amplitude, >= 0.
  double absorption_db_per_m(double f_hz) const {
    return std::max(0.0, absorption_db_per_m_per_khz * f_hz * 1e-3 + absorption_offset_db_per_m);
  }
};

}  // namespace afnav::sim
