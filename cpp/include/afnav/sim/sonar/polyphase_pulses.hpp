#pragma once
// The matched-filter pulse table split by sample phase, for the polyphase synthesis of the full
// chain (add_echoes_polyphase in echo_synthesis.hpp, EchoBatch in echo_batch.hpp).
#include <complex>
#include <cstddef>
#include <vector>

#include "afnav/sim/sonar/pulse_table.hpp"

namespace afnav::sim {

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

}  // namespace afnav::sim
