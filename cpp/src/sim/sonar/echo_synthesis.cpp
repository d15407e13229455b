#include "afnav/sim/sonar/echo_synthesis.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "afnav/control/error.hpp"
#include "afnav/sim/sonar/echo_batch.hpp"
#include "afnav/sim/sonar/echo_model.hpp"
#include "afnav/sim/sonar/fft.hpp"

#include "simd_dispatch.hpp"

namespace afnav::sim {
namespace {
// y = fma(a, x, y) for n floats: the same rounding as the polyphase synthesis (axpy_phases).
void axpy_baseline(float a, const float* x, float* y, int n) {
  for (int t = 0; t < n; ++t) y[t] = __builtin_fmaf(a, x[t], y[t]);
}
using Axpy = void (*)(float, const float*, float*, int);
#if defined(__GNUC__) && defined(__x86_64__)
__attribute__((target("avx2,fma"))) void axpy_avx2(float a, const float* x, float* y, int n) {
  for (int t = 0; t < n; ++t) y[t] = __builtin_fmaf(a, x[t], y[t]);
}
Axpy pick_axpy() {
  __builtin_cpu_init();
  return (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) ? axpy_avx2 : axpy_baseline;
}
const Axpy axpy = pick_axpy();
#else
const Axpy axpy = axpy_baseline;
#endif

// The vector counts 1..10 unrolled by a kernel template KERNEL<V>, longer echoes by the generic
// body: one switch for every instruction-set clone (expanded inside each, so the clone's target
// attributes apply to the inlined kernel).
#define AFNAV_AXPY_PHASES_DISPATCH(KERNEL)                                                  \
  switch (n_vec) {                                                                          \
    case 1: return KERNEL<1>(a, sub, stride, rows, row_step, first, dec, begin);            \
    case 2: return KERNEL<2>(a, sub, stride, rows, row_step, first, dec, begin);            \
    case 3: return KERNEL<3>(a, sub, stride, rows, row_step, first, dec, begin);            \
    case 4: return KERNEL<4>(a, sub, stride, rows, row_step, first, dec, begin);            \
    case 5: return KERNEL<5>(a, sub, stride, rows, row_step, first, dec, begin);            \
    case 6: return KERNEL<6>(a, sub, stride, rows, row_step, first, dec, begin);            \
    case 7: return KERNEL<7>(a, sub, stride, rows, row_step, first, dec, begin);            \
    case 8: return KERNEL<8>(a, sub, stride, rows, row_step, first, dec, begin);            \
    case 9: return KERNEL<9>(a, sub, stride, rows, row_step, first, dec, begin);            \
    case 10: return KERNEL<10>(a, sub, stride, rows, row_step, first, dec, begin);          \
    default: axpy_phases_body(a, sub, stride, rows, row_step, first, dec, begin, n_vec);    \
  }

// One echo into D polyphase rows: sub-pulse j (sub + j * 2 stride floats, 2 stride floats, stride
// a multiple of 4) goes to row (first + j) % D from element (first + j) / D on; rows are row_step
// floats apart.
// Only elements [begin, begin + 4 n_vec) of each sub-pulse are added (the whole sub-pulse when
// begin = 0 and n_vec = stride / 4), y = fma(a, x, y) per float: one rounding, the same on every
// CPU (hardware FMA in the AVX2 build, the correctly rounded fmaf otherwise).
inline __attribute__((always_inline)) void axpy_phases_body(float a, const float* sub, int stride, float* rows,
                                                            std::ptrdiff_t row_step, int first, int dec, int begin,
                                                            int n_vec) {
  const int n = 2 * stride, len = 8 * n_vec;
  int row = first % dec, q = first / dec;  // of sample first + j, stepped without divisions
  for (int j = 0; j < dec; ++j, ++row) {
    if (row == dec) {
      row = 0;
      ++q;
    }
    const float* x = sub + static_cast<std::ptrdiff_t>(j) * n + 2 * begin;
    float* y = rows + row * row_step + 2 * (static_cast<std::ptrdiff_t>(q) + begin);
    for (int t0 = 0; t0 < len; t0 += 8)
      for (int t = t0; t < t0 + 8; ++t) y[t] = __builtin_fmaf(a, x[t], y[t]);
  }
}
using AxpyPhases = void (*)(float, const float*, int, float*, std::ptrdiff_t, int, int, int, int);
void axpy_phases_baseline(float a, const float* sub, int stride, float* rows, std::ptrdiff_t row_step, int first,
                          int dec, int begin, int n_vec) {
  axpy_phases_body(a, sub, stride, rows, row_step, first, dec, begin, n_vec);
}
#if defined(__GNUC__) && defined(__x86_64__)
// axpy_phases_body() with the vector count a constant: each row's loop is unrolled, so the only
// data-dependent branch of an echo is the switch below (a loop of n_vec steps per row let its
// exit be mispredicted row after row). The same fused multiply-adds.
template <int V>
inline __attribute__((always_inline)) void axpy_phases_fixed(float a, const float* sub, int stride, float* rows,
                                                             std::ptrdiff_t row_step, int first, int dec, int begin) {
  axpy_phases_body(a, sub, stride, rows, row_step, first, dec, begin, V);
}
__attribute__((target("avx2,fma"))) void axpy_phases_avx2(float a, const float* sub, int stride, float* rows,
                                                          std::ptrdiff_t row_step, int first, int dec, int begin,
                                                          int n_vec) {
  AFNAV_AXPY_PHASES_DISPATCH(axpy_phases_fixed)
}
// The same with 16 floats per fused multiply-add where the CPU has AVX-512 (the same operation
// per float, so the same bits; an odd vector count ends with one 8-float step). Measured ~4 %
// less CPU time on the full-chain loop than the AVX2 kernel (9ffd89d; docs/results/sonar/speed.csv).
template <int V>
__attribute__((target("avx512f,avx512vl,avx2,fma"), always_inline)) inline void axpy_phases_512(
    float a, const float* sub, int stride, float* rows, std::ptrdiff_t row_step, int first, int dec, int begin) {
  const int n = 2 * stride;
  const __m512 a16 = _mm512_set1_ps(a);
  int row = first % dec, q = first / dec;
  for (int j = 0; j < dec; ++j, ++row) {
    if (row == dec) {
      row = 0;
      ++q;
    }
    const float* x = sub + static_cast<std::ptrdiff_t>(j) * n + 2 * begin;
    float* y = rows + row * row_step + 2 * (static_cast<std::ptrdiff_t>(q) + begin);
    for (int t = 0; t + 16 <= 8 * V; t += 16)
      _mm512_storeu_ps(y + t, _mm512_fmadd_ps(a16, _mm512_loadu_ps(x + t), _mm512_loadu_ps(y + t)));
    if constexpr (V % 2 == 1) {
      const int t = 8 * (V - 1);
      _mm256_storeu_ps(y + t, _mm256_fmadd_ps(_mm256_set1_ps(a), _mm256_loadu_ps(x + t), _mm256_loadu_ps(y + t)));
    }
  }
}
__attribute__((target("avx512f,avx512vl,avx2,fma"))) void axpy_phases_avx512(float a, const float* sub, int stride,
                                                                             float* rows, std::ptrdiff_t row_step,
                                                                             int first, int dec, int begin, int n_vec) {
  AFNAV_AXPY_PHASES_DISPATCH(axpy_phases_512)
}
AxpyPhases pick_axpy_phases() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl")) return axpy_phases_avx512;
  return (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) ? axpy_phases_avx2 : axpy_phases_baseline;
}
const AxpyPhases axpy_phases = pick_axpy_phases();
#else
const AxpyPhases axpy_phases = axpy_phases_baseline;
#endif

// Calls place(r, m, pulse, amplitude, first) for every echo (reflector x microphone) with a non-zero
// amplitude; first is the window index of the pulse's sample 0 (relative to window start n_lo). The
// emitter half of each path is computed once per reflector. Shared by both channel layouts.
// Reflectors all of whose echoes lie outside the window [0, len) (beyond the grid's last range)
// are skipped whole: |x - mic| is within the largest microphone radius of |x|, so their paths and
// pulses need not be computed (place() would add nothing).
// Calls visit(r, src) for every reflector r with an echo possibly inside the window [0, len)
// (src = echo_source(array, reflectors[r]): the emitter half of its paths).
// Reflectors all of whose echoes lie outside the window (beyond the grid's last range) are
// skipped whole: |x - mic| is within the largest microphone radius of |x|, so their paths and
// pulses need not be computed (no echo would be added).
template <typename Visit>
inline void for_each_reflector(const ArrayParams& array, const MediumParams& medium, double fs_hz,
                               const PulseTable& pulses, const PointReflector* reflectors, std::size_t n, int n_mics,
                               int n_lo, int len, Visit&& visit) {
  const double samples_per_m = fs_hz / medium.speed_of_sound_m_s;
  double mic_radius_m = 0.0;
  for (int m = 0; m < n_mics; ++m) mic_radius_m = std::max(mic_radius_m, array.mic_positions_m.row(m).norm());
  const double margin = mic_radius_m * samples_per_m + 2.0;  // samples, with rounding to spare
  for (std::size_t r = 0; r < n; ++r) {
    const EchoSource src = echo_source(array, reflectors[r]);
    const double centre = (src.r_e_m + reflectors[r].position_m.norm()) * samples_per_m - pulses.half_length() - n_lo;
    if (centre - margin >= len || centre + margin + pulses.length() <= 0.0) continue;
    visit(r, src);
  }
}

// Calls place(r, m, pulse, amplitude, first) for every echo (reflector x microphone) with a non-zero
// amplitude; first is the window index of the pulse's sample 0 (relative to window start n_lo). The
// emitter half of each path is computed once per reflector. Shared by both channel layouts.
template <typename Place>
inline void for_each_echo(const ArrayParams& array, const MediumParams& medium, double fs_hz, const PulseTable& pulses,
                          const PointReflector* reflectors, std::size_t n, int n_mics, int n_lo, int len,
                          Place&& place) {
  const double samples_per_m = fs_hz / medium.speed_of_sound_m_s;
  for_each_reflector(array, medium, fs_hz, pulses, reflectors, n, n_mics, n_lo, len,
                     [&](std::size_t r, const EchoSource& src) {
                       for (int m = 0; m < n_mics; ++m) {
                         const EchoPath e = echo_path(array, m, reflectors[r], src);
                         if (e.amplitude == 0.0) continue;
                         const PulseTable::Entry p = pulses.entry(e.path_m, e.path_m * samples_per_m);
                         place(r, m, p, static_cast<float>(e.amplitude) * p.level, p.n_first - n_lo);
                       }
                     });
}
}  // namespace

void add_echoes(const ArrayParams& array, const MediumParams& medium, double fs_hz, const PulseTable& pulses,
                const PointReflector* reflectors, std::size_t n, Beamformer& bf) {
  const int n_lo = bf.window_start(), len = bf.window_length(), plen = pulses.length();
  for_each_echo(array, medium, fs_hz, pulses, reflectors, n, bf.n_mics(), n_lo, len,
                [&](std::size_t, int m, const PulseTable::Entry& p, float a, int first) {
                  const int l0 = std::max(0, -first), l1 = std::min(plen, len - first);
                  if (l0 >= l1) return;
                  float* dst = reinterpret_cast<float*>(bf.channel(m) + first + l0);
                  axpy(a, reinterpret_cast<const float*>(p.pulse + l0), dst, 2 * (l1 - l0));
                });
}

namespace {
// One echo (tabulated pulse `index`, amplitude a, pulse sample 0 at window index first) into
// microphone m's polyphase rows; kept: its kept vectors per sub-pulse (whole pulses where clipped).
inline void place_polyphase(const PulseTable& pulses, const PolyphasePulses& poly, Beamformer& bf, int m, int index,
                            float a, int first, int kept) {
  const int len = bf.window_length(), plen = pulses.length(), dec = poly.decimation();
  if (first >= 0 && first + dec * poly.sub_stride() <= len) {
    // Samples l = j + D t of the pulse go to window index first + j + D t: row
    // (first + j) % D, elements from (first + j) / D on, contiguous.
    float* rows = reinterpret_cast<float*>(bf.poly_row(m, 0));
    const std::ptrdiff_t row_step = dec > 1 ? reinterpret_cast<float*>(bf.poly_row(m, 1)) - rows : 0;
    axpy_phases(a, reinterpret_cast<const float*>(poly.sub(index, 0)), poly.sub_stride(), rows, row_step, first, dec,
                poly.kept_begin(kept), kept);
    return;
  }
  // Clipped at the window's ends: the same sub-pulse runs, each cut to the window's samples.
  if (first >= len || first + plen <= 0) return;
  const int stride = poly.sub_stride();
  for (int j = 0; j < dec; ++j) {
    const int g0 = first + j;                                  // window index of sub-pulse element 0
    const int row = ((g0 % dec) + dec) % dec, q = (g0 - row) / dec;  // g0 = row + D q (q may be < 0)
    const int n_row = (len - row + dec - 1) / dec;               // elements of this row in the window
    // Elements t of sub-pulse j: pulse sample j + D t < plen, window element q + t in [0, n_row).
    const int t0 = std::max(0, -q), t1 = std::min({(plen - j + dec - 1) / dec, n_row - q, stride});
    if (t0 >= t1) continue;
    float* y = reinterpret_cast<float*>(bf.poly_row(m, row) + q);
    const float* x = reinterpret_cast<const float*>(poly.sub(index, j));
    axpy(a, x + 2 * t0, y + 2 * t0, 2 * (t1 - t0));
  }
}

inline int kept_of(const PolyphasePulses& poly, int index, float a, float tail_threshold) {
  return tail_threshold > 0.0f ? poly.kept_vectors(index, std::abs(a), tail_threshold) : poly.vectors();
}

void check_decimation(const char* where, const PolyphasePulses& poly, const Beamformer& bf) {
  if (poly.decimation() != bf.decimation())
    fail_argument(where, "decimation", poly.decimation(), "must equal the beamformer's " + std::to_string(bf.decimation()));
}
}  // namespace

void add_echoes_polyphase(const ArrayParams& array, const MediumParams& medium, double fs_hz, const PulseTable& pulses,
                          const PolyphasePulses& poly, const PointReflector* reflectors, std::size_t n, Beamformer& bf,
                          float tail_threshold) {
  check_decimation("add_echoes_polyphase", poly, bf);
  // Echoes of kGroup consecutive reflectors are placed microphone by microphone: a microphone's
  // rows then stay in L1 over the group's echoes (reflector after reflector, each row was evicted
  // by the other 31 microphones' rows and pulses before it came round again). Each sample still
  // gets its echoes in reflector order (only one microphone's echoes reach it), so the sums are
  // the same.
  constexpr int kGroup = 8, kSlots = 512;
  const int n_mics = bf.n_mics();
  if (n_mics > kSlots / kGroup) {
    for_each_echo(array, medium, fs_hz, pulses, reflectors, n, n_mics, bf.window_start(), bf.window_length(),
                  [&](std::size_t, int m, const PulseTable::Entry& p, float a, int first) {
                    place_polyphase(pulses, poly, bf, m, p.index, a, first, kept_of(poly, p.index, a, tail_threshold));
                  });
    return;
  }
  const EchoBatch batch(array, medium, fs_hz, pulses, poly, bf.window_start(), tail_threshold);
  if (batch.available()) {
    // Every microphone's echo of a reflector at once (echo_batch.hpp: the same values), groups of
    // kGroup reflectors with an echo placed microphone by microphone as below.
    static_assert(kGroup * EchoBatch::kMaxMics <= kSlots, "slots for a group");
    EchoPlacement slots[kSlots];
    int in_group = 0;
    auto flush = [&] {
      for (int m = 0; m < n_mics; ++m)
        for (int g = 0; g < in_group; ++g) {
          const EchoPlacement& e = slots[g * n_mics + m];
          if (e.kept > 0) place_polyphase(pulses, poly, bf, m, e.index, e.a, e.first, e.kept);
        }
      in_group = 0;
    };
    for_each_reflector(array, medium, fs_hz, pulses, reflectors, n, n_mics, bf.window_start(), bf.window_length(),
                       [&](std::size_t r, const EchoSource& src) {
                         batch.reflector(reflectors[r], src, slots + in_group * n_mics);
                         if (++in_group == kGroup) flush();
                       });
    flush();
    return;
  }
  struct Slot {
    PulseTable::Entry p;
    float a;
    int first;
    bool used;
  };
  Slot slots[kSlots];
  for (Slot& sl : slots) sl.used = false;
  std::size_t group_first = 0;
  bool any = false;
  auto flush = [&] {
    for (int m = 0; m < n_mics; ++m)
      for (int g = 0; g < kGroup; ++g) {
        Slot& sl = slots[g * n_mics + m];
        if (!sl.used) continue;
        place_polyphase(pulses, poly, bf, m, sl.p.index, sl.a, sl.first, kept_of(poly, sl.p.index, sl.a, tail_threshold));
        sl.used = false;
      }
    any = false;
  };
  for_each_echo(array, medium, fs_hz, pulses, reflectors, n, n_mics, bf.window_start(), bf.window_length(),
                [&](std::size_t r, int m, const PulseTable::Entry& p, float a, int first) {
                  if (any && r >= group_first + kGroup) flush();
                  if (!any) group_first = r;
                  any = true;
                  slots[(r - group_first) * n_mics + m] = {p, a, first, true};
                });
  if (any) flush();
}

NoiseBank::NoiseBank(const std::vector<float>& call_samples, int n_channels, int min_length)
    : n_channels_(n_channels) {
  const int n_call = static_cast<int>(call_samples.size());
  length_ = next_fft_size(std::max(min_length, 2 * n_call));
  RealFft rfft(length_);
  ComplexFft ifft(length_, true);
  std::vector<float> buf(static_cast<std::size_t>(length_), 0.0f);
  std::copy(call_samples.begin(), call_samples.end(), buf.begin());
  std::vector<std::complex<float>> c(static_cast<std::size_t>(length_ / 2 + 1)), x(c.size());
  rfft.forward(buf.data(), c.data());
  std::mt19937_64 gen(0x5EED5EEDull);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  bank_.resize(static_cast<std::size_t>(n_channels_) * length_);
  std::vector<std::complex<float>> spec(static_cast<std::size_t>(length_));
  for (int ch = 0; ch < n_channels_; ++ch) {
    for (float& v : buf) v = normal(gen);
    rfft.forward(buf.data(), x.data());
    std::fill(spec.begin(), spec.end(), std::complex<float>(0.0f, 0.0f));
    const float norm = 2.0f / static_cast<float>(length_);
    for (int k = 1; k < length_ / 2; ++k) spec[k] = norm * x[k] * std::conj(c[k]);
    ifft.transform(spec.data(), bank_.data() + static_cast<std::ptrdiff_t>(ch) * length_);
  }
  double power = 0.0;
  for (const std::complex<float>& v : bank_) power += std::norm(std::complex<double>(v));
  rms_ = bank_.empty() ? 0.0 : std::sqrt(power / static_cast<double>(bank_.size()));
}

namespace {
// dst[j] (+)= sigma * bank[(pos + j) % length] for j < len, with the bank channel and pos of
// microphone m drawn from state exactly as add() always did.
template <bool Add>
void noise_into(const std::vector<std::complex<float>>& bank, int n_channels, int length, std::uint64_t seed,
                float sigma, Beamformer& bf) {
  std::uint64_t state = seed ^ 0xA0761D6478BD642Full;
  const int shift = static_cast<int>(splitmix64(state) % static_cast<std::uint64_t>(n_channels));
  const int len = bf.window_length();
  for (int m = 0; m < bf.n_mics(); ++m) {
    const std::complex<float>* src = bank.data() + static_cast<std::ptrdiff_t>((m + shift) % n_channels) * length;
    int pos = static_cast<int>(splitmix64(state) % static_cast<std::uint64_t>(length));
    std::complex<float>* dst = bf.channel(m);
    for (int j = 0; j < len;) {
      const int run = std::min(len - j, length - pos);
      if constexpr (Add) {
        for (int t = 0; t < run; ++t) dst[j + t] += sigma * src[pos + t];
      } else {
        for (int t = 0; t < run; ++t) dst[j + t] = sigma * src[pos + t];
      }
      j += run;
      pos = 0;
    }
  }
}
}  // namespace

void NoiseBank::prepare_polyphase(int decimation) {
  if (decimation < 1) fail_argument("NoiseBank.prepare_polyphase", "decimation", decimation, "must be >= 1");
  poly_dec_ = decimation;
  poly_stride_ = (length_ + decimation - 1) / decimation;
  poly_bank_.assign(static_cast<std::size_t>(n_channels_) * decimation * poly_stride_, {0.0f, 0.0f});
  for (int ch = 0; ch < n_channels_; ++ch)
    for (int s = 0; s < length_; ++s)
      poly_bank_[(static_cast<std::size_t>(ch) * decimation + s % decimation) * poly_stride_ + s / decimation] =
          bank_[static_cast<std::size_t>(ch) * length_ + s];
}

namespace {
// d[e] = sigma * s[e], e < n (complex values as float pairs; vectorised).
AFNAV_CLONES void scale_copy(float sigma, const float* __restrict s, float* __restrict d, int n) {
  for (int e = 0; e < 2 * n; ++e) d[e] = sigma * s[e];
}
}  // namespace

void NoiseBank::set_polyphase(std::uint64_t seed, float sigma, Beamformer& bf) const {
  std::uint64_t state = seed ^ 0xA0761D6478BD642Full;  // the draws of noise_into()
  const int shift = static_cast<int>(splitmix64(state) % static_cast<std::uint64_t>(n_channels_));
  const int len = bf.window_length(), dec = bf.decimation();
  for (int m = 0; m < bf.n_mics(); ++m) {
    const int ch = (m + shift) % n_channels_;
    const std::complex<float>* src = bank_.data() + static_cast<std::ptrdiff_t>(ch) * length_;
    int pos = static_cast<int>(splitmix64(state) % static_cast<std::uint64_t>(length_));
    std::complex<float>* rows = bf.poly_row(m, 0);
    const std::ptrdiff_t row_step = bf.poly_row(m, 1 % dec) - rows;  // 0 when dec == 1
    if (dec == poly_dec_ && len <= length_) {
      // Row p holds window samples g = p + D e, i.e. bank samples pos + p + D e (mod length): one
      // contiguous run of the bank's phase (pos + p) % D, and a second one after the wrap.
      for (int p = 0; p < dec && p < len; ++p) {
        const int n_row = (len - p + dec - 1) / dec;
        std::complex<float>* d = rows + p * row_step;
        int s = pos + p, e = 0;
        while (e < n_row) {
          if (s >= length_) s -= length_;
          const int count = std::min(n_row - e, (length_ - s + dec - 1) / dec);
          const std::complex<float>* b =
              poly_bank_.data() + (static_cast<std::size_t>(ch) * dec + s % dec) * poly_stride_ + s / dec;
          scale_copy(sigma, reinterpret_cast<const float*>(b), reinterpret_cast<float*>(d + e), count);
          e += count;
          s += dec * count;
        }
      }
      continue;
    }
    for (int j = 0; j < len;) {
      const int run = std::min(len - j, length_ - pos);
      const std::complex<float>* s = src + pos - j;  // window index g reads s[g]
      int g = j;
      const int end = j + run;
      for (; g < end && g % dec != 0; ++g) rows[(g % dec) * row_step + g / dec] = sigma * s[g];
      for (; g + dec <= end; g += dec) {  // one element of every row
        std::complex<float>* d = rows + g / dec;
        for (int p = 0; p < dec; ++p) d[p * row_step] = sigma * s[g + p];
      }
      for (; g < end; ++g) rows[(g % dec) * row_step + g / dec] = sigma * s[g];
      j = end;
      pos = 0;
    }
  }
}

void NoiseBank::add(std::uint64_t seed, float sigma, Beamformer& bf) const {
  noise_into<true>(bank_, n_channels_, length_, seed, sigma, bf);
}

void NoiseBank::set(std::uint64_t seed, float sigma, Beamformer& bf) const {
  noise_into<false>(bank_, n_channels_, length_, seed, sigma, bf);
}

}  // namespace afnav::sim
