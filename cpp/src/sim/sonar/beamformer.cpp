#include "afnav/sim/sonar/beamformer.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

#include "afnav/control/error.hpp"


// The hot loop is compiled twice, for AVX2 + FMA and for baseline x86-64 (SSE2), and picked once
// at load time from the CPU's features (__builtin_cpu_supports), so a default build (no
// -march=native) still uses AVX2 and FMA where the CPU has them. (GCC's target_clones cannot ask
// for "avx2 and fma" by feature; "arch=haswell" tests the CPU model and misses newer CPUs.)
#if defined(__GNUC__) && defined(__x86_64__)
#define AFNAV_X86_DISPATCH 1
#endif

namespace afnav::sim {
namespace {
constexpr int kChunk = 16;  // complex bins summed in registers

// Eight floats; GCC/Clang vector extensions compile it to one AVX or two SSE instructions.
// aligned(4) allows unaligned loads, may_alias makes reading float arrays through it legal.
typedef float V8 __attribute__((vector_size(32), aligned(4), may_alias));

constexpr int kNarrowChunk = 4;  // complex bins per step of the tail loop (short demand spans)

// acc + w * s as one fused multiply-add per float (one rounding), the same on every CPU: hardware
// FMA in the AVX2 build, the correctly rounded fmaf in the baseline one.
// acc + w * s as one fused multiply-add per float (one rounding), the same on every CPU: in the
// AVX2 + FMA build the loop becomes one vfmadd, in the baseline build it calls the correctly
// rounded fmaf.
inline __attribute__((always_inline)) void fma8(V8& acc, float w, const V8& s) {
  for (int i = 0; i < 8; ++i) acc[i] = __builtin_fmaf(w, s[i], acc[i]);
}

// For every run j < n_runs (microphones x taps) with complex weight w = wr + i wi:
//   beam_a[0 .. 2 count) += wr * run,   beam_b[0 .. 2 count) += wi * run
// over the complex runs starting at zp + 2 off[j]; the caller forms a + i b (the complex
// product without shuffles in the loop). Bins go kChunk at a time while more than 12 remain, then
// kNarrowChunk at a time (every bin's sum has the same terms in the same order either way). Reads
// up to kChunk - 1 complex samples beyond each run; the buffers are padded for it.
inline __attribute__((always_inline)) void sum_runs_body(const float* zp, const std::int32_t* off, const float* w,
                                                         int n_runs, int count, float* beam_a, float* beam_b) {
  int c0 = 0;
  for (; count - c0 > 12; c0 += kChunk) {
    V8 a0 = {}, a1 = {}, a2 = {}, a3 = {}, b0 = {}, b1 = {}, b2 = {}, b3 = {};
    for (int m = 0; m < n_runs; ++m) {
      const V8* src = reinterpret_cast<const V8*>(zp + 2 * (static_cast<std::ptrdiff_t>(off[m]) + c0));
      const float wr = w[2 * m], wi = w[2 * m + 1];
      const V8 s0 = src[0], s1 = src[1], s2 = src[2], s3 = src[3];
      fma8(a0, wr, s0);
      fma8(a1, wr, s1);
      fma8(a2, wr, s2);
      fma8(a3, wr, s3);
      fma8(b0, wi, s0);
      fma8(b1, wi, s1);
      fma8(b2, wi, s2);
      fma8(b3, wi, s3);
    }
    V8* da = reinterpret_cast<V8*>(beam_a + 2 * c0);
    V8* db = reinterpret_cast<V8*>(beam_b + 2 * c0);
    da[0] = a0;
    da[1] = a1;
    da[2] = a2;
    da[3] = a3;
    db[0] = b0;
    db[1] = b1;
    db[2] = b2;
    db[3] = b3;
  }
  for (; c0 < count; c0 += kNarrowChunk) {
    V8 a0 = {}, b0 = {};
    for (int m = 0; m < n_runs; ++m) {
      const V8 s0 = *reinterpret_cast<const V8*>(zp + 2 * (static_cast<std::ptrdiff_t>(off[m]) + c0));
      fma8(a0, w[2 * m], s0);
      fma8(b0, w[2 * m + 1], s0);
    }
    *reinterpret_cast<V8*>(beam_a + 2 * c0) = a0;
    *reinterpret_cast<V8*>(beam_b + 2 * c0) = b0;
  }
}

using SumRuns = void (*)(const float*, const std::int32_t*, const float*, int, int, float*, float*);
void sum_runs_baseline(const float* zp, const std::int32_t* off, const float* w, int n_mics, int count, float* a,
                       float* b) {
  sum_runs_body(zp, off, w, n_mics, count, a, b);
}
#ifdef AFNAV_X86_DISPATCH
__attribute__((target("avx2,fma"))) void sum_runs_avx2(const float* zp, const std::int32_t* off, const float* w,
                                                       int n_mics, int count, float* a, float* b) {
  sum_runs_body(zp, off, w, n_mics, count, a, b);
}
// sum_runs_body() with the 16-bin chunks as two 16-float vectors per part where the CPU has
// AVX-512 (F + VL): the same fused multiply-add per float and bin, so the same sums.
typedef float V16 __attribute__((vector_size(64), aligned(4), may_alias));
__attribute__((target("avx512f,avx512vl,avx2,fma"), always_inline)) inline void fma16(V16& acc, float w, const V16& s) {
  for (int i = 0; i < 16; ++i) acc[i] = __builtin_fmaf(w, s[i], acc[i]);
}
__attribute__((target("avx512f,avx512vl,avx2,fma"))) void sum_runs_avx512(const float* zp, const std::int32_t* off,
                                                                          const float* w, int n_runs, int count,
                                                                          float* beam_a, float* beam_b) {
  int c0 = 0;
  for (; count - c0 > 12; c0 += kChunk) {
    V16 a0 = {}, a1 = {}, b0 = {}, b1 = {};
    for (int m = 0; m < n_runs; ++m) {
      const V16* src = reinterpret_cast<const V16*>(zp + 2 * (static_cast<std::ptrdiff_t>(off[m]) + c0));
      const float wr = w[2 * m], wi = w[2 * m + 1];
      const V16 s0 = src[0], s1 = src[1];
      fma16(a0, wr, s0);
      fma16(a1, wr, s1);
      fma16(b0, wi, s0);
      fma16(b1, wi, s1);
    }
    V16* da = reinterpret_cast<V16*>(beam_a + 2 * c0);
    V16* db = reinterpret_cast<V16*>(beam_b + 2 * c0);
    da[0] = a0;
    da[1] = a1;
    db[0] = b0;
    db[1] = b1;
  }
  if (c0 < count) sum_runs_body(zp + 2 * c0, off, w, n_runs, count - c0, beam_a + 2 * c0, beam_b + 2 * c0);
}
SumRuns pick_sum_runs() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl")) return sum_runs_avx512;
  return (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) ? sum_runs_avx2 : sum_runs_baseline;
}
const SumRuns sum_runs = pick_sum_runs();
#else
const SumRuns sum_runs = sum_runs_baseline;
#endif
}  // namespace

Beamformer::Beamformer(const ArrayParams& array, double c, double fs, const std::vector<double>& ranges_m,
                       const std::vector<Eigen::Vector3d>& directions, int range_block_bins, double carrier_hz,
                       Steering steering, double single_tap_max_abs_azimuth_rad)
    : n_mics_(static_cast<int>(array.mic_positions_m.rows())),
      n_dirs_(static_cast<int>(directions.size())),
      n_ranges_(static_cast<int>(ranges_m.size())),
      n_taps_(steering == Steering::linear_baseband ? 2 : 1) {
  if (n_ranges_ < 1) fail_argument("Beamformer", "ranges", n_ranges_, "must hold at least one range");
  if (n_dirs_ < 1) fail_argument("Beamformer", "directions", n_dirs_, "must hold at least one direction");
  std::vector<int> n(ranges_m.size());
  for (std::size_t i = 0; i < ranges_m.size(); ++i) {
    n[i] = static_cast<int>(std::lround(2.0 * ranges_m[i] * fs / c));
    if (i > 0 && n[i] < n[i - 1]) fail_argument("Beamformer", "ranges_m", ranges_m[i], "must be ascending");
  }
  if (!(carrier_hz >= 0.0 && carrier_hz < 0.5 * fs))
    fail_argument("Beamformer", "carrier_hz", carrier_hz, "must be in [0, fs / 2)");
  int k_min = 0, k_max = 0;
  const std::vector<int> k = steer(array, c, fs, directions, carrier_hz, steering, single_tap_max_abs_azimuth_rad,
                                   k_min, k_max);
  duplicate_weights();
  decimation_ = n_ranges_ > 1 ? std::max(1, static_cast<int>(std::lround(double(n.back() - n.front()) / (n_ranges_ - 1)))) : 1;
  n_lo_ = n.front() + k_min;
  length_ = n.back() + k_max - n_lo_ + 1;
  poly_length_ = length_ / decimation_ + 2 + kChunk;

  cut_runs(n, k, range_block_bins);
  lin_.assign(static_cast<std::size_t>(n_mics_) * length_, {0.0f, 0.0f});
  poly_.assign(static_cast<std::size_t>(n_mics_) * decimation_ * poly_length_, {0.0f, 0.0f});
  int longest = 0;
  for (const Run& r : runs_) longest = std::max(longest, r.count);
  beam_.assign(2 * static_cast<std::size_t>(longest + kChunk), {0.0f, 0.0f});
  span_cursor_.assign(static_cast<std::size_t>(n_dirs_), 0);
}

std::vector<int> Beamformer::steer(const ArrayParams& array, double c, double fs,
                                   const std::vector<Eigen::Vector3d>& directions, double carrier_hz, Steering steering,
                                   double single_tap_max_abs_azimuth_rad, int& k_min, int& k_max) {
  // Tap 0 at whole-sample delay k (tap 1 at k + 1), with the complex weights of the header comment.
  std::vector<int> k(static_cast<std::size_t>(n_dirs_) * n_mics_);
  weights_.assign(static_cast<std::size_t>(n_dirs_) * n_mics_ * 2 * n_taps_, 0.0f);
  const double w0 = 2.0 * M_PI * carrier_hz / fs;
  k_min = INT_MAX, k_max = INT_MIN;
  // Directions within single_tap_max_abs_azimuth_rad of boresight take one tap (carrier phase),
  // stored compactly at the start of their blocks of offsets and weights.
  taps_.assign(static_cast<std::size_t>(n_dirs_), n_taps_);
  if (n_taps_ == 2)
    for (int d = 0; d < n_dirs_; ++d)
      if (directions[d].x() > 0.0 &&
          std::abs(std::atan2(directions[d].y(), directions[d].x())) < single_tap_max_abs_azimuth_rad)
        taps_[d] = 1;
  for (int d = 0; d < n_dirs_; ++d)
    for (int m = 0; m < n_mics_; ++m) {
      const Eigen::Vector3d p = array.mic_positions_m.row(m).transpose() + array.emitter_position_m;
      const double tau = -fs * p.dot(directions[d]) / c;
      const std::size_t dm = static_cast<std::size_t>(d) * n_mics_ + m;
      float* w = weights_.data() + 2 * n_taps_ * dm;
      int kk;
      if (taps_[d] == 1 && n_taps_ == 2) {
        kk = static_cast<int>(std::lround(tau));
        const std::complex<double> t0 = std::polar(1.0, w0 * (tau - kk));
        w = weights_.data() + static_cast<std::size_t>(d) * n_mics_ * 2 * n_taps_ + 2 * m;
        w[0] = static_cast<float>(t0.real());
        w[1] = static_cast<float>(t0.imag());
      } else if (steering == Steering::linear_baseband) {
        kk = static_cast<int>(std::floor(tau));
        const double f = tau - kk;
        const std::complex<double> t0 = std::polar(1.0 - f, w0 * f), t1 = std::polar(f, -w0 * (1.0 - f));
        w[0] = static_cast<float>(t0.real());
        w[1] = static_cast<float>(t0.imag());
        w[2] = static_cast<float>(t1.real());
        w[3] = static_cast<float>(t1.imag());
      } else {
        kk = static_cast<int>(std::lround(tau));
        const std::complex<double> t0 =
            steering == Steering::carrier_phase ? std::polar(1.0, w0 * (tau - kk)) : std::complex<double>(1.0);
        w[0] = static_cast<float>(t0.real());
        w[1] = static_cast<float>(t0.imag());
      }
      k[dm] = kk;
      k_min = std::min(k_min, kk);
      k_max = std::max(k_max, kk + taps_[d] - 1);
    }
  return k;
}

void Beamformer::duplicate_weights() {
  // The same weights as {wr, wr, wi, wi} per (direction, run j < taps * mics), for sum_beam_cells().
  weights_dup_.assign(2 * weights_.size(), 0.0f);
  for (int d = 0; d < n_dirs_; ++d)
    for (int j = 0; j < taps_[d] * n_mics_; ++j) {
      const std::size_t at = static_cast<std::size_t>(d) * n_mics_ * n_taps_ + j;
      const float wr = weights_[2 * at], wi = weights_[2 * at + 1];
      float* dup = weights_dup_.data() + 4 * at;
      dup[0] = wr;
      dup[1] = wr;
      dup[2] = wi;
      dup[3] = wi;
    }
}

void Beamformer::cut_runs(const std::vector<int>& n, const std::vector<int>& k, int range_block_bins) {
  // Runs of bins whose sample indices step by exactly D, cut to cache-sized blocks.
  for (int i = 0; i < n_ranges_;) {
    int j = i + 1;
    while (j < n_ranges_ && j - i < range_block_bins && n[j] == n[i] + decimation_ * (j - i)) ++j;
    runs_.push_back({i, j - i});
    i = j;
  }
  offsets_.resize(runs_.size() * n_dirs_ * n_mics_ * n_taps_);
  std::size_t o = 0;
  for (const Run& r : runs_)
    for (int d = 0; d < n_dirs_; ++d) {
      const std::size_t block = o;
      for (int m = 0; m < n_mics_; ++m)
        for (int tap = 0; tap < n_taps_; ++tap) {
          const int g = n[r.i_first] + k[static_cast<std::size_t>(d) * n_mics_ + m] + std::min(tap, taps_[d] - 1) - n_lo_;
          const std::int32_t off = (m * decimation_ + g % decimation_) * poly_length_ + g / decimation_;
          if (taps_[d] == n_taps_) {
            offsets_[o++] = off;
          } else {  // one tap: microphone m at block + m (the rest of the block repeats valid offsets)
            offsets_[block + m] = off;
            offsets_[block + n_mics_ + m] = off;
            ++o;
          }
        }
    }
}

void Beamformer::clear_channels() { std::fill(lin_.begin(), lin_.end(), std::complex<float>(0.0f, 0.0f)); }

std::size_t Beamformer::memory_bytes() const {
  return offsets_.size() * sizeof(std::int32_t) + weights_.size() * sizeof(float) + (lin_.size() + poly_.size()) * sizeof(std::complex<float>);
}

void Beamformer::to_polyphase() {
  // Sample g of a channel goes to row g % D, element g / D: read the channel once, in order, and
  // write D rows side by side (each row a sequential stream).
  const int dec = decimation_;
  const int full_q = length_ / dec;  // rows complete up to here
  for (int m = 0; m < n_mics_; ++m) {
    const std::uint64_t* src = reinterpret_cast<const std::uint64_t*>(lin_.data() + static_cast<std::ptrdiff_t>(m) * length_);
    std::uint64_t* dst = reinterpret_cast<std::uint64_t*>(poly_.data() + static_cast<std::ptrdiff_t>(m) * dec * poly_length_);
    for (int q = 0; q < full_q; ++q, src += dec)
      for (int p = 0; p < dec; ++p) dst[static_cast<std::ptrdiff_t>(p) * poly_length_ + q] = src[p];
    for (int p = 0; p < length_ - full_q * dec; ++p) dst[static_cast<std::ptrdiff_t>(p) * poly_length_ + full_q] = src[p];
  }
}

void Beamformer::clear_polyphase() { std::fill(poly_.begin(), poly_.end(), std::complex<float>(0.0f, 0.0f)); }

template <bool Complex>
void Beamformer::run_impl(float scale, float* out_mag, std::complex<float>* out_cpx) {
  const float* zp = reinterpret_cast<const float*>(poly_.data());
  const std::int32_t* off = offsets_.data();
  float* beam_a = reinterpret_cast<float*>(beam_.data());
  float* beam_b = beam_a + beam_.size();  // second half
  for (const Run& r : runs_) {
    for (int d = 0; d < n_dirs_; ++d, off += n_taps_ * n_mics_) {
      sum_runs(zp, off, weights_.data() + static_cast<std::size_t>(d) * n_mics_ * n_taps_ * 2, taps_[d] * n_mics_,
               r.count, beam_a, beam_b);
      for (int t = 0; t < r.count; ++t) {
        const std::size_t idx = static_cast<std::size_t>(r.i_first + t) * n_dirs_ + d;
        // sum of w z = sum (wr z) + i sum (wi z)
        const float re = beam_a[2 * t] - beam_b[2 * t + 1], im = beam_a[2 * t + 1] + beam_b[2 * t];
        if constexpr (Complex) {
          out_cpx[idx] = {re, im};
        } else {
          out_mag[idx] = scale * std::sqrt(re * re + im * im);
        }
      }
    }
  }
}

void Beamformer::run(float scale, float* out) {
  to_polyphase();
  run_impl<false>(scale, out, nullptr);
}

void Beamformer::run(float scale, float* out, const CellDemand& demand) {
  demand.require_shape("Beamformer.run", n_ranges_, n_dirs_);
  to_polyphase();
  run_demand(scale, out, demand);
}

void Beamformer::run_polyphase(float scale, float* out, const CellDemand* demand, bool clear_outside) {
  if (demand == nullptr) {
    run_impl<false>(scale, out, nullptr);
    return;
  }
  demand->require_shape("Beamformer.run_polyphase", n_ranges_, n_dirs_);
  run_demand(scale, out, *demand, clear_outside);
}

void Beamformer::run_demand(float scale, float* out, const CellDemand& demand, bool clear_outside) {
  if (clear_outside) std::fill(out, out + static_cast<std::size_t>(n_ranges_) * n_dirs_, 0.0f);
  const float* zp = reinterpret_cast<const float*>(poly_.data());
  const std::int32_t* off = offsets_.data();
  float* beam_a = reinterpret_cast<float*>(beam_.data());
  float* beam_b = beam_a + beam_.size();  // second half
  // Spans of each direction, cut at the runs (range blocks); bins within a run step by one
  // polyphase sample, so bin first + t reads the run's offsets + t.
  for (int d = 0; d < n_dirs_; ++d) span_cursor_[static_cast<std::size_t>(d)] = 0;
  for (const Run& r : runs_) {
    const int r_end = r.i_first + r.count;
    for (int d = 0; d < n_dirs_; ++d, off += n_taps_ * n_mics_) {
      const RangeInterval* sb = demand.spans_begin(d);
      const RangeInterval* se = demand.spans_end(d);
      std::uint32_t& cursor = span_cursor_[static_cast<std::size_t>(d)];
      while (sb + cursor < se && sb[cursor].end <= r.i_first) ++cursor;
      const float* w = weights_.data() + static_cast<std::size_t>(d) * n_mics_ * n_taps_ * 2;
      const RangeInterval* ib = demand.intervals_begin(d);
      const RangeInterval* ie = demand.intervals_end(d);
      for (const RangeInterval* sp = sb + cursor; sp < se && sp->begin < r_end; ++sp) {
        const int a = std::max(sp->begin, r.i_first), b = std::min(sp->end, r_end);
        if (b - a == 1 && (a == sp->begin || b == sp->end)) {
          // One demanded bin (a span begins and ends with demanded bins): batched with other such
          // cells of this range block and the same tap count, the same sums (beam_cells.hpp).
          PendingCells& p = pending_[taps_[d] - 1];
          p.cells[p.count] = {zp + 2 * static_cast<std::ptrdiff_t>(a - r.i_first), off,
                              weights_dup_.data() + static_cast<std::size_t>(d) * n_mics_ * n_taps_ * 4};
          p.out_index[p.count] = static_cast<std::size_t>(a) * n_dirs_ + d;
          if (++p.count == kBeamCellBatch) flush_cells(p, taps_[d] * n_mics_, scale, out);
          continue;
        }
        sum_runs(zp + 2 * static_cast<std::ptrdiff_t>(a - r.i_first), off, w, taps_[d] * n_mics_, b - a, beam_a,
                 beam_b);
        // The demanded cells of [a, b): the intervals inside this span.
        const RangeInterval* iv = std::upper_bound(ib, ie, a, [](int i, const RangeInterval& x) { return i < x.end; });
        for (; iv < ie && iv->begin < b; ++iv) {
          const int c0 = std::max(iv->begin, a), c1 = std::min(iv->end, b);
          for (int i = c0; i < c1; ++i) {
            const int t = i - a;
            const float re = beam_a[2 * t] - beam_b[2 * t + 1], im = beam_a[2 * t + 1] + beam_b[2 * t];
            out[static_cast<std::size_t>(i) * n_dirs_ + d] = scale * std::sqrt(re * re + im * im);
          }
        }
      }
    }
    for (int g = 0; g < 2; ++g) flush_cells(pending_[g], (g + 1) * n_mics_, scale, out);  // within the block
  }
}

void Beamformer::flush_cells(PendingCells& p, int n_runs, float scale, float* out) {
  if (p.count == 0) return;
  float sums[4 * kBeamCellBatch];
  sum_beam_cells(p.cells, p.count, n_runs, sums);
  for (int k = 0; k < p.count; ++k) {
    const float* s = sums + 4 * k;  // {a_re, a_im, b_re, b_im}: beam = a + i b
    const float re = s[0] - s[3], im = s[1] + s[2];
    out[p.out_index[k]] = scale * std::sqrt(re * re + im * im);
  }
  p.count = 0;
}
void Beamformer::run_complex(std::complex<float>* out) {
  to_polyphase();
  run_impl<true>(1.0f, nullptr, out);
}

}  // namespace afnav::sim
