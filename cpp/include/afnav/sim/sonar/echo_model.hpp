#pragma once
// One echo from a point reflector to one microphone: two-way path, delay, and the
// frequency-independent part of its amplitude (strength, spherical spreading, directivity).
// Air absorption, the frequency-dependent part, is applied by whoever makes the waveform.
#include <algorithm>

#include <Eigen/Core>

#include "afnav/sim/sonar/array.hpp"
#include "afnav/sim/sonar/reflector.hpp"

namespace afnav::sim {

// (1 - P) + P cos(angle off +x), clamped at 0 behind a cosine transducer.
inline double directivity(double p, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d v = to - from;
  const double r = v.norm();
  const double cos_angle = r > 0.0 ? v.x() / r : 1.0;
  return std::max(0.0, (1.0 - p) + p * cos_angle);
}

struct EchoPath {
  double path_m = 0.0;     // emitter -> reflector -> microphone [m]
  double amplitude = 0.0;  // strength * D_emitter * D_mic / (r_emitter * r_mic), before absorption
};

// The emitter -> reflector half of every microphone's path (the same for all microphones).
struct EchoSource {
  double r_e_m = 0.0;                // emitter -> reflector [m]
  double strength_directivity = 0.0;  // strength * D_emitter
};

inline EchoSource echo_source(const ArrayParams& array, const PointReflector& reflector) {
  const Eigen::Vector3d& x = reflector.position_m;
  return {(x - array.emitter_position_m).norm(),
          reflector.strength * directivity(array.emitter_directivity_p, array.emitter_position_m, x)};
}

// echo_path() with the emitter half given (the same numbers, computed once per reflector). The
// microphone's directivity reuses r_m (directivity() computes the same norm) and is exactly 1 for
// an omnidirectional microphone (p = 0), so it is skipped then: bit-identical to echo_path().
inline EchoPath echo_path(const ArrayParams& array, int mic, const PointReflector& reflector, const EchoSource& src) {
  const Eigen::Vector3d& x = reflector.position_m;
  const Eigen::Vector3d mic_p = array.mic_positions_m.row(mic).transpose();
  const Eigen::Vector3d v = x - mic_p;
  const double r_m = v.norm();
  EchoPath e;
  e.path_m = src.r_e_m + r_m;
  const double spread = src.r_e_m * r_m;
  if (!(spread > 0.0)) return e;
  const double p = array.mic_directivity_p;
  const double d_mic = p == 0.0 ? 1.0 : std::max(0.0, (1.0 - p) + p * (r_m > 0.0 ? v.x() / r_m : 1.0));
  e.amplitude = src.strength_directivity * d_mic / spread;
  return e;
}

inline EchoPath echo_path(const ArrayParams& array, int mic, const PointReflector& reflector) {
  const Eigen::Vector3d& x = reflector.position_m;
  const Eigen::Vector3d mic_p = array.mic_positions_m.row(mic).transpose();
  const double r_e = (x - array.emitter_position_m).norm();
  const double r_m = (x - mic_p).norm();
  EchoPath e;
  e.path_m = r_e + r_m;
  const double spread = r_e * r_m;
  e.amplitude = spread > 0.0 ? reflector.strength * directivity(array.emitter_directivity_p, array.emitter_position_m, x) *
                                   directivity(array.mic_directivity_p, mic_p, x) / spread
                             : 0.0;
  return e;
}

}  // namespace afnav::sim
