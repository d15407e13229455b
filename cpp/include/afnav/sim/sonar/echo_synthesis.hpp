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
#include "afnav/sim/sonar/polyphase_pulses.hpp"
#include "afnav/sim/sonar/pulse_table.hpp"
#include "afnav/sim/sonar/reflector.hpp"

namespace afnav::sim {

// Adds the pulses of n reflectors to the linear channels of bf (which must hold all microphones).
void add_echoes(const ArrayParams& array, const MediumParams& medium, double fs_hz, const PulseTable& pulses,
                const PointReflector* reflectors, std::size_t n, Beamformer& bf);

// add_echoes() into the polyphase channels of bf (decimation must be poly.decimation()): the same
// operations on every sample, so run_polyphase() afterwards equals add_echoes() + run().
// tail_threshold > 0 truncates each echo (PolyphasePulses::kept_vectors): the samples of its pulse
// left out are all at most tail_threshold in magnitude (channel units); 0 keeps every pulse whole.
// Echoes clipped at the window's ends are always kept whole.
void add_echoes_polyphase(const ArrayParams& array, const MediumParams& medium, double fs_hz, const PulseTable& pulses,
                          const PolyphasePulses& poly, const PointReflector* reflectors, std::size_t n, Beamformer& bf,
                          float tail_threshold = 0.0f);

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
  // Keeps a copy of the bank split by sample phase for beamformers of this decimation, so that
  // set_polyphase() writes every polyphase row as contiguous runs (the same values).
  void prepare_polyphase(int decimation);
  std::size_t memory_bytes() const { return (bank_.size() + poly_bank_.size()) * sizeof(std::complex<float>); }
  int length() const { return length_; }
  // RMS magnitude of one bank sample (complex): sigma * rms() is a channel's noise RMS.
  double rms() const { return rms_; }

 private:
  int n_channels_, length_;
  double rms_ = 0.0;
  std::vector<std::complex<float>> bank_;  // [channel][length]
  int poly_dec_ = 0, poly_stride_ = 0;
  std::vector<std::complex<float>> poly_bank_;  // [channel][phase][poly_stride_]: bank sample phase + D e
};

// splitmix64: a tiny, well-mixed generator for seeds and hash-based positions.
inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace afnav::sim
