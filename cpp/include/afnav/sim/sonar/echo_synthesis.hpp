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
  std::size_t memory_bytes() const { return (table_.size() + tail_.size() / 2) * sizeof(std::complex<float>); }

  // Per-echo truncation: an echo may add only elements [kept_begin(v), kept_begin(v) + 4 v) of
  // every sub-pulse (v = 1 .. vectors(); v = vectors() is the whole pulse), the 4 v samples per
  // phase nearest the pulse's centre. tail(index, v) is the largest |sample| of pulse `index` left
  // out that way (0 for v = vectors()). kept_vectors() is the smallest v whose left-out samples,
  // scaled by `amplitude`, stay at or below `threshold` (vectors() when threshold is 0).
  int vectors() const { return stride_ / 4; }
  bool tails_descend() const { return tails_descend_; }  // tail(index, v) never increases with v
  int kept_begin(int v) const { return begin_[static_cast<std::size_t>(v)]; }
  float tail(int index, int v) const { return tail_[static_cast<std::size_t>(index) * (vectors() + 1) + v]; }
  const float* tails(int index) const { return tail_.data() + static_cast<std::size_t>(index) * (vectors() + 1); }  // [v <= vectors()]
  int kept_vectors(int index, float amplitude, float threshold) const {
    const float* t = tail_.data() + static_cast<std::size_t>(index) * (vectors() + 1);
    if (tails_descend_) {
      // amplitude * t[v] > threshold holds for v = 1 .. (answer - 1) and for no larger v (t does
      // not increase with v, nor does its product with a positive amplitude): count them, without
      // the unpredictable exit of the search below.
      int v = 1;
      for (int u = 1; u < vectors(); ++u) v += amplitude * t[u] > threshold;
      return v;
    }
    int v = 1;
    while (v < vectors() && amplitude * t[v] > threshold) ++v;
    return v;
  }

 private:
  int dec_, length_, stride_;
  std::vector<std::complex<float>> table_;  // [pulse][phase j][t < stride_]
  std::vector<int> begin_;                  // [v]: first kept element of a sub-pulse
  std::vector<float> tail_;                 // [pulse][v]: largest |left-out sample|
  bool tails_descend_ = false;              // tail(index, v) never increases with v (every pulse)
};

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
