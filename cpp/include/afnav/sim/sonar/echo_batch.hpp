#pragma once
// The echoes of one reflector at every microphone at once, for the per-tick polyphase synthesis
// (add_echoes_polyphase): four microphones per AVX2 step instead of one echo at a time. Per echo
// the same double operations as echo_path() + PulseTable::entry() (IEEE add, multiply, divide,
// sqrt, floor and truncating conversions, none fused) and the same float comparisons as
// PolyphasePulses::kept_vectors(), so the pulse, amplitude, first sample and kept part are
// bit-identical (tested against them).
//
// Only for omnidirectional microphones (mic_directivity_p = 0, the eRTIS default), at most
// kMaxMics microphones, and per-echo cuts whose tails never grow (tails_descend()) or no cut; on
// a CPU without AVX2 + FMA available() is false and the caller keeps the echo-by-echo path.
#include <array>
#include <cstdint>

#include "afnav/sim/sonar/array.hpp"
#include "afnav/sim/sonar/echo_model.hpp"
#include "afnav/sim/sonar/medium.hpp"
#include "afnav/sim/sonar/polyphase_pulses.hpp"
#include "afnav/sim/sonar/pulse_table.hpp"
#include "afnav/sim/sonar/reflector.hpp"

namespace afnav::sim {

struct EchoPlacement {
  std::int32_t index = 0;  // tabulated pulse (PulseTable::Entry::index)
  float a = 0.0f;          // amplitude x level, as placed
  std::int32_t first = 0;  // window index of the pulse's sample 0 (Entry::n_first - window start)
  std::int32_t kept = 0;   // kept vectors per sub-pulse (kept_vectors(), or vectors() without a cut); 0: no echo
};

class EchoBatch {
 public:
  static constexpr int kMaxMics = 64;
  // n_lo: the beamformer's window start; tail_threshold as for add_echoes_polyphase (0: no cut).
  // Allocates nothing.
  EchoBatch(const ArrayParams& array, const MediumParams& medium, double fs_hz, const PulseTable& pulses,
            const PolyphasePulses& poly, int n_lo, float tail_threshold);
  bool available() const { return available_; }
  // out[m], m < microphones: the echo of reflector r at microphone m (kept = 0 where its amplitude is
  // 0, as echo_path() gives). src = echo_source(array, r). Only when available().
  void reflector(const PointReflector& r, const EchoSource& src, EchoPlacement* out) const;

 private:
  bool available_ = false;
  int n_mics_ = 0;
  std::array<double, kMaxMics> mx_{}, my_{}, mz_{};  // microphone positions [m], padded with microphone 0
  double samples_per_m_ = 0.0, path_step_m_ = 0.0;
  int frac_steps_ = 1, n_paths_ = 2, half_ = 0, n_lo_ = 0;
  const double* log_peak_ = nullptr;
  const PolyphasePulses* poly_ = nullptr;
  float tail_threshold_ = 0.0f;
};

}  // namespace afnav::sim
