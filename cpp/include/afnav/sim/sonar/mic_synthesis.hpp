#pragma once
// Time-domain microphone signals, the literal first half of the chain: for every reflector and
// microphone, the call delayed by the exact (sub-sample) two-way travel time, scaled by spreading,
// directivity and strength, and filtered by air absorption over its own path; plus white Gaussian
// noise. Each echo is built exactly in the frequency domain (a delay is a phase ramp, absorption a
// real gain per bin), so sub-sample delays carry no interpolation error; one inverse real FFT per
// microphone gives the signals.
#include <complex>
#include <cstdint>
#include <vector>

#include "afnav/sim/sonar/array.hpp"
#include "afnav/sim/sonar/call.hpp"
#include "afnav/sim/sonar/fft.hpp"
#include "afnav/sim/sonar/medium.hpp"
#include "afnav/sim/sonar/reflector.hpp"

namespace afnav::sim {

class MicSynthesizer {
 public:
  MicSynthesizer(const ArrayParams& array, const CallParams& call, const MediumParams& medium,
                 const std::vector<float>& call_samples, int n_samples, double max_delay_s);

  int n_samples() const { return n_samples_; }
  int n_mics() const { return static_cast<int>(array_.mic_positions_m.rows()); }
  // out[m * n_samples() + t]; noise_std: white noise per sample. Reflectors whose echo would not
  // fit in the transform are skipped.
  void synthesize(const PointReflector* reflectors, std::size_t n, std::uint64_t noise_seed, float noise_std,
                  float* out);

 private:
  ArrayParams array_;
  MediumParams medium_;
  double fs_hz_;
  int n_samples_, n_call_, n_fft_, k_lo_, k_hi_;
  RealInverseFft ifft_;
  std::vector<std::complex<float>> call_spectrum_;
  std::vector<std::complex<double>> spectrum_;  // one microphone
  std::vector<std::complex<float>> spectrum_f_;
  std::vector<float> time_;
};

}  // namespace afnav::sim
