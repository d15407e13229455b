#include "afnav/sim/sonar/beamformer.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

#include "afnav/control/error.hpp"

// The hot loop is compiled twice, for AVX2 and for baseline x86-64 (SSE2), and picked at load time
// (GCC function multi-versioning), so a default build (no -march=native) still uses AVX2 where the
// CPU has it.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define AFNAV_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define AFNAV_CLONES
#endif

namespace afnav::sim {
namespace {
constexpr int kChunk = 16;  // complex bins summed in registers

// Eight floats; GCC/Clang vector extensions compile it to one AVX or two SSE instructions.
// aligned(4) allows unaligned loads, may_alias makes reading float arrays through it legal.
typedef float V8 __attribute__((vector_size(32), aligned(4), may_alias));

// beam[0 .. 2 count) = sum over microphones of the complex runs starting at zp + 2 off[m]
// (reads up to kChunk - 1 complex samples beyond each run; the buffers are padded for it).
AFNAV_CLONES void sum_runs(const float* zp, const std::int32_t* off, int n_mics, int count, float* beam) {
  for (int c0 = 0; c0 < count; c0 += kChunk) {
    V8 a0 = {}, a1 = {}, a2 = {}, a3 = {};
    for (int m = 0; m < n_mics; ++m) {
      const V8* src = reinterpret_cast<const V8*>(zp + 2 * (static_cast<std::ptrdiff_t>(off[m]) + c0));
      a0 += src[0];
      a1 += src[1];
      a2 += src[2];
      a3 += src[3];
    }
    V8* dst = reinterpret_cast<V8*>(beam + 2 * c0);
    dst[0] = a0;
    dst[1] = a1;
    dst[2] = a2;
    dst[3] = a3;
  }
}
}  // namespace

Beamformer::Beamformer(const ArrayParams& array, double c, double fs, const std::vector<double>& ranges_m,
                       const std::vector<Eigen::Vector3d>& directions, int range_block_bins)
    : n_mics_(static_cast<int>(array.mic_positions_m.rows())),
      n_dirs_(static_cast<int>(directions.size())),
      n_ranges_(static_cast<int>(ranges_m.size())) {
  if (n_ranges_ < 1) fail_argument("Beamformer", "ranges", n_ranges_, "must hold at least one range");
  if (n_dirs_ < 1) fail_argument("Beamformer", "directions", n_dirs_, "must hold at least one direction");
  std::vector<int> n(ranges_m.size());
  for (std::size_t i = 0; i < ranges_m.size(); ++i) {
    n[i] = static_cast<int>(std::lround(2.0 * ranges_m[i] * fs / c));
    if (i > 0 && n[i] < n[i - 1]) fail_argument("Beamformer", "ranges_m", ranges_m[i], "must be ascending");
  }
  std::vector<int> k(static_cast<std::size_t>(n_dirs_) * n_mics_);
  int k_min = INT_MAX, k_max = INT_MIN;
  for (int d = 0; d < n_dirs_; ++d)
    for (int m = 0; m < n_mics_; ++m) {
      const Eigen::Vector3d p = array.mic_positions_m.row(m).transpose() + array.emitter_position_m;
      const int kk = static_cast<int>(std::lround(-fs * p.dot(directions[d]) / c));
      k[static_cast<std::size_t>(d) * n_mics_ + m] = kk;
      k_min = std::min(k_min, kk);
      k_max = std::max(k_max, kk);
    }
  decimation_ = n_ranges_ > 1 ? std::max(1, static_cast<int>(std::lround(double(n.back() - n.front()) / (n_ranges_ - 1)))) : 1;
  n_lo_ = n.front() + k_min;
  length_ = n.back() + k_max - n_lo_ + 1;
  poly_length_ = length_ / decimation_ + 2 + kChunk;

  // Runs of bins whose sample indices step by exactly D, cut to cache-sized blocks.
  for (int i = 0; i < n_ranges_;) {
    int j = i + 1;
    while (j < n_ranges_ && j - i < range_block_bins && n[j] == n[i] + decimation_ * (j - i)) ++j;
    runs_.push_back({i, j - i});
    i = j;
  }
  offsets_.resize(runs_.size() * n_dirs_ * n_mics_);
  std::size_t o = 0;
  for (const Run& r : runs_)
    for (int d = 0; d < n_dirs_; ++d)
      for (int m = 0; m < n_mics_; ++m) {
        const int g = n[r.i_first] + k[static_cast<std::size_t>(d) * n_mics_ + m] - n_lo_;
        offsets_[o++] = (m * decimation_ + g % decimation_) * poly_length_ + g / decimation_;
      }
  lin_.assign(static_cast<std::size_t>(n_mics_) * length_, {0.0f, 0.0f});
  poly_.assign(static_cast<std::size_t>(n_mics_) * decimation_ * poly_length_, {0.0f, 0.0f});
  int longest = 0;
  for (const Run& r : runs_) longest = std::max(longest, r.count);
  beam_.assign(static_cast<std::size_t>(longest + kChunk), {0.0f, 0.0f});
}

void Beamformer::clear_channels() { std::fill(lin_.begin(), lin_.end(), std::complex<float>(0.0f, 0.0f)); }

std::size_t Beamformer::memory_bytes() const {
  return offsets_.size() * sizeof(std::int32_t) + (lin_.size() + poly_.size()) * sizeof(std::complex<float>);
}

void Beamformer::to_polyphase() {
  const int dec = decimation_;
  for (int m = 0; m < n_mics_; ++m) {
    const std::complex<float>* src = lin_.data() + static_cast<std::ptrdiff_t>(m) * length_;
    std::complex<float>* dst = poly_.data() + static_cast<std::ptrdiff_t>(m) * dec * poly_length_;
    for (int p = 0; p < dec; ++p) {
      std::complex<float>* row = dst + static_cast<std::ptrdiff_t>(p) * poly_length_;
      int q = 0;
      for (int g = p; g < length_; g += dec) row[q++] = src[g];
    }
  }
}

template <bool Complex>
void Beamformer::run_impl(float scale, float* out_mag, std::complex<float>* out_cpx) {
  to_polyphase();
  const float* zp = reinterpret_cast<const float*>(poly_.data());
  const std::int32_t* off = offsets_.data();
  float* beam = reinterpret_cast<float*>(beam_.data());
  for (const Run& r : runs_) {
    for (int d = 0; d < n_dirs_; ++d, off += n_mics_) {
      sum_runs(zp, off, n_mics_, r.count, beam);
      for (int t = 0; t < r.count; ++t) {
        const std::size_t idx = static_cast<std::size_t>(r.i_first + t) * n_dirs_ + d;
        const float re = beam[2 * t], im = beam[2 * t + 1];
        if constexpr (Complex) {
          out_cpx[idx] = {re, im};
        } else {
          out_mag[idx] = scale * std::sqrt(re * re + im * im);
        }
      }
    }
  }
}

void Beamformer::run(float scale, float* out) { run_impl<false>(scale, out, nullptr); }
void Beamformer::run_complex(std::complex<float>* out) { run_impl<true>(1.0f, nullptr, out); }

}  // namespace afnav::sim
