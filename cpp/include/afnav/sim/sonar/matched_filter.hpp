#pragma once
// The first processing step for recorded (or synthesised) microphone data: matched filter in the
// frequency domain and the analytic signal, z = IFFT(2 X conj(C) on f > 0) / N, written into a
// Beamformer's linear channel window. A channel's samples beyond the recording count as zero.
#include <complex>
#include <vector>

#include "afnav/sim/sonar/beamformer.hpp"
#include "afnav/sim/sonar/fft.hpp"

namespace afnav::sim {

class MatchedFilter {
 public:
  // n_samples: recording length this plan is for.
  MatchedFilter(const std::vector<float>& call_samples, int n_samples, int window_end);
  int n_samples() const { return n_samples_; }
  // recording[m * n_samples + t], channels = bf.n_mics().
  void apply(const float* recording, Beamformer& bf);

 private:
  int n_samples_, n_fft_;
  RealFft rfft_;
  ComplexFft ifft_;
  std::vector<std::complex<float>> call_conj_;
  std::vector<float> x_;
  std::vector<std::complex<float>> spec_, full_, z_;
};

}  // namespace afnav::sim
