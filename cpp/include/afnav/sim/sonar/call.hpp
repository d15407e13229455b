#pragma once
// The emitted call: a hyperbolic FM sweep (the period changes linearly in time), Hann-tapered at
// both ends, sampled at the processing rate. eRTIS defaults: 2.5 ms, 80 -> 25 kHz, 10 % tapers, 450 kHz.
#include <vector>

namespace afnav::sim {

struct CallParams {
  double f_start_hz = 80e3;      // frequency at the start of the sweep [Hz]
  double f_end_hz = 25e3;        // frequency at the end of the sweep [Hz]
  double duration_s = 2.5e-3;    // sweep length [s]
  double taper_fraction = 0.1;   // Hann taper at each end, as a fraction of the length, in [0, 0.5]
  double fs_hz = 450e3;          // sampling rate of the microphone signals [Hz]

  // Throws InvalidArgument naming the field and value: non-finite or non-positive values, a taper
  // outside [0, 0.5], fs_hz below twice the sweep's top frequency, fewer than 16 samples.
  void validate() const;

  int n_samples() const;              // samples in the call
  double f_max_hz() const { return f_start_hz > f_end_hz ? f_start_hz : f_end_hz; }
  double f_min_hz() const { return f_start_hz < f_end_hz ? f_start_hz : f_end_hz; }
  // Instantaneous frequency f(t) = 1 / T(t), T linear in t [Hz], for t in [0, duration_s].
  double instantaneous_frequency_hz(double t_s) const;
};

// The call's samples, peak amplitude 1 (before tapering): sin(phase(t)) * taper(t).
std::vector<float> hyperbolic_call(const CallParams& call);

}  // namespace afnav::sim
