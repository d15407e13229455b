#pragma once
// Echo-domain synthesis for the full chain: by linearity, the matched-filtered analytic signal of
// a microphone is the sum over reflectors of their matched-filter pulses p_R (PulseTable) placed at
// the exact sub-sample delays, plus matched-filtered noise (NoiseBank). This equals running the
// matched filter on the time-domain microphone signals (up to the pulse truncation and
// 1/16-sample delay steps; tests check it against process(mic_signals(...))) and skips the
// 2 x 32 FFTs of 16k points per energyscape.
#include <cstdint>
#include <vector>

#include "afnav/sim/sonar/array.hpp"
#include "afnav/sim/sonar/beamformer.hpp"
#include "afnav/sim/sonar/call.hpp"
#include "afnav/sim/sonar/medium.hpp"
#include "afnav/sim/sonar/pulse_table.hpp"
#include "afnav/sim/sonar/reflector.hpp"

namespace afnav::sim {

// Adds the pulses of n reflectors to the linear channels of bf (which must hold all microphones).
void add_echoes(const ArrayParams& array, const MediumParams& medium, double fs_hz, const PulseTable& pulses,
                const PointReflector* reflectors, std::size_t n, Beamformer& bf);

// The pulse table split by sample phase for a beamformer of decimation D: sub-pulse j of every
// pulse holds pulse[j + D t], t < ceil((2H - j) / D), zero-padded to sub_stride() (a multiple of
// 4 complex samples, so an echo adds whole AVX vectors), so an echo adds into the beamformer's
// polyphase rows as D contiguous runs (no copy from linear channels afterwards). The padding adds
// zeros: values change at most in the sign of a zero, magnitudes not at all.
class PolyphasePulses {
 public:
  PolyphasePulses(const PulseTable& pulses, int decimation);
  int decimation() const { return dec_; }
  int sub_stride() const { return stride_; }  // complex samples per sub-pulse, padding included
  const std::complex<float>* sub(int index, int j) const {
    return table_.data() + (static_cast<std::ptrdiff_t>(index) * dec_ + j) * stride_;
  }
  std::size_t memory_bytes() const { return table_.size() * sizeof(std::complex<float>); }

 private:
  int dec_, length_, stride_;
  std::vector<std::complex<float>> table_;  // [pulse][phase j][t < stride_]
};

// add_echoes() into the polyphase channels of bf (decimation must be poly.decimation()): the same
// operations on every sample, so run_polyphase() afterwards equals add_echoes() + run().
void add_echoes_polyphase(const ArrayParams& array, const MediumParams& medium, double fs_hz, const PulseTable& pulses,
                          const PolyphasePulses& poly, const PointReflector* reflectors, std::size_t n, Beamformer& bf);

// A bank of matched-filtered analytic white noise (unit variance per microphone sample before
// the filter), made at construction by the same FFT matched filter as process(). Each call takes,
// for every microphone, a different bank channel at a seeded random circular offset.
class NoiseBank {
 public:
  NoiseBank(const std::vector<float>& call_samples, int n_channels, int min_length);
  // Adds sigma * noise to every channel of bf.
  void add(std::uint64_t seed, float sigma, Beamformer& bf) const;
  // Sets every channel of bf to sigma * noise (the same draws as add(); no clear needed first).
  void set(std::uint64_t seed, float sigma, Beamformer& bf) const;
  // The same, written into bf's polyphase channels (for run_polyphase()).
  void set_polyphase(std::uint64_t seed, float sigma, Beamformer& bf) const;
  std::size_t memory_bytes() const { return bank_.size() * sizeof(std::complex<float>); }
  int length() const { return length_; }

 private:
  int n_channels_, length_;
  std::vector<std::complex<float>> bank_;  // [channel][length]
};

// splitmix64: a tiny, well-mixed generator for seeds and hash-based positions.
inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace afnav::sim
