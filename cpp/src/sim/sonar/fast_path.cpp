#include "afnav/sim/sonar/fast_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "afnav/sim/sonar/echo_model.hpp"
#include "afnav/sim/sonar/echo_synthesis.hpp"
#include "simd_dispatch.hpp"

namespace afnav::sim {
namespace {
// d[b] += c0 x[b] + c1 y[b] for n complex values (interleaved re, im), written out so it
// vectorises (no NaN-checking complex multiply).
AFNAV_CLONES void two_row_axpy(float* __restrict d, const float* __restrict x, const float* __restrict y, float c0r,
                               float c0i, float c1r, float c1i, int n) {
  for (int b = 0; b < n; ++b) {
    const float xr = x[2 * b], xi = x[2 * b + 1], yr = y[2 * b], yi = y[2 * b + 1];
    d[2 * b] += c0r * xr - c0i * xi + c1r * yr - c1i * yi;
    d[2 * b + 1] += c0r * xi + c0i * xr + c1r * yi + c1i * yr;
  }
}

// For n azimuths, x = (u[k] - u_k) / du + offset: PSF row q[k] = floor(x) and weight w1[k] = x - q
// (vectorised; the same operations as one by one).
void column_rows_baseline(const double* __restrict u, double u_k, double du, double offset, int* __restrict q,
                          float* __restrict w1, int n) {
  for (int k = 0; k < n; ++k) {
    const double x = (u[k] - u_k) / du + offset;
    const double f = std::floor(x);
    q[k] = static_cast<int>(f);
    w1[k] = static_cast<float>(x - f);
  }
}
#if defined(__GNUC__) && defined(__x86_64__)
// The same IEEE operations four azimuths at a time (GCC does not vectorise floor by itself).
__attribute__((target("avx2"))) void column_rows_avx2(const double* __restrict u, double u_k, double du,
                                                      double offset, int* __restrict q, float* __restrict w1, int n) {
  const __m256d vk = _mm256_set1_pd(u_k), vd = _mm256_set1_pd(du), vo = _mm256_set1_pd(offset);
  int k = 0;
  for (; k + 4 <= n; k += 4) {
    const __m256d x = _mm256_add_pd(_mm256_div_pd(_mm256_sub_pd(_mm256_loadu_pd(u + k), vk), vd), vo);
    const __m256d f = _mm256_floor_pd(x);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(q + k), _mm256_cvttpd_epi32(f));
    _mm_storeu_ps(w1 + k, _mm256_cvtpd_ps(_mm256_sub_pd(x, f)));
  }
  column_rows_baseline(u + k, u_k, du, offset, q + k, w1 + k, n - k);
}
void column_rows(const double* u, double u_k, double du, double offset, int* q, float* w1, int n) {
  static const bool avx2 = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
  (avx2 ? column_rows_avx2 : column_rows_baseline)(u, u_k, du, offset, q, w1, n);
}
#else
void column_rows(const double* u, double u_k, double du, double offset, int* q, float* w1, int n) {
  column_rows_baseline(u, u_k, du, offset, q, w1, n);
}
#endif

// acc[2 c], acc[2 c + 1] = a1 x[k] + a2 y[k] (complex, written out) for the cells c in [c0, c1) of
// one range bin, k = col[c] their columns, x and y the bin's rows of the two noise tiles.
void noise_cells_baseline(const std::uint32_t* __restrict col, std::uint32_t c0, std::uint32_t c1,
                          const float* __restrict x, const float* __restrict y, float a1r, float a1i, float a2r,
                          float a2i, float* __restrict acc) {
  for (std::uint32_t c = c0; c < c1; ++c) {
    const std::size_t k = col[c];
    const float xr = x[2 * k], xi = x[2 * k + 1], yr = y[2 * k], yi = y[2 * k + 1];
    acc[2 * c] = a1r * xr - a1i * xi + a2r * yr - a2i * yi;
    acc[2 * c + 1] = a1r * xi + a1i * xr + a2r * yi + a2i * yr;
  }
}
#if defined(__GNUC__) && defined(__x86_64__)
// The same IEEE operations eight cells at a time (gathers of the tiles, separate multiplies and
// adds in the scalar order; no fused multiply-add).
__attribute__((target("avx2"))) void noise_cells_avx2(const std::uint32_t* __restrict col, std::uint32_t c0,
                                                      std::uint32_t c1, const float* __restrict x,
                                                      const float* __restrict y, float a1r, float a1i, float a2r,
                                                      float a2i, float* __restrict acc) {
  const __m256 A1R = _mm256_set1_ps(a1r), A1I = _mm256_set1_ps(a1i), A2R = _mm256_set1_ps(a2r),
               A2I = _mm256_set1_ps(a2i);
  std::uint32_t c = c0;
  for (; c + 8 <= c1; c += 8) {
    const __m256i k2 = _mm256_slli_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(col + c)), 1);
    const __m256 xr = _mm256_i32gather_ps(x, k2, 4), xi = _mm256_i32gather_ps(x + 1, k2, 4);
    const __m256 yr = _mm256_i32gather_ps(y, k2, 4), yi = _mm256_i32gather_ps(y + 1, k2, 4);
    const __m256 re = _mm256_sub_ps(
        _mm256_add_ps(_mm256_sub_ps(_mm256_mul_ps(A1R, xr), _mm256_mul_ps(A1I, xi)), _mm256_mul_ps(A2R, yr)),
        _mm256_mul_ps(A2I, yi));
    const __m256 im = _mm256_add_ps(
        _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(A1R, xi), _mm256_mul_ps(A1I, xr)), _mm256_mul_ps(A2R, yi)),
        _mm256_mul_ps(A2I, yr));
    const __m256 lo = _mm256_unpacklo_ps(re, im), hi = _mm256_unpackhi_ps(re, im);  // cells 0 1 4 5, 2 3 6 7
    _mm256_storeu_ps(acc + 2 * c, _mm256_permute2f128_ps(lo, hi, 0x20));
    _mm256_storeu_ps(acc + 2 * c + 8, _mm256_permute2f128_ps(lo, hi, 0x31));
  }
  noise_cells_baseline(col, c, c1, x, y, a1r, a1i, a2r, a2i, acc);
}
void noise_cells_impl(const std::uint32_t* col, std::uint32_t c0, std::uint32_t c1, const float* x, const float* y,
                      float a1r, float a1i, float a2r, float a2i, float* acc) {
  static const bool avx2 = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
  (avx2 ? noise_cells_avx2 : noise_cells_baseline)(col, c0, c1, x, y, a1r, a1i, a2r, a2i, acc);
}
#else
void noise_cells_impl(const std::uint32_t* col, std::uint32_t c0, std::uint32_t c1, const float* x, const float* y,
                      float a1r, float a1i, float a2r, float a2i, float* acc) {
  noise_cells_baseline(col, c0, c1, x, y, a1r, a1i, a2r, a2i, acc);
}
#endif

// The noise of runs of cells in consecutive columns: cell c = run.cell + t is column run.column + t,
// so its tile values are x[2 (run.column + t)] (contiguous) and its accumulator acc[2 c].
void noise_runs_baseline(const CellRun* r0, const CellRun* r1, const float* __restrict x, const float* __restrict y,
                         float a1r, float a1i, float a2r, float a2i, float* __restrict acc) {
  for (const CellRun* r = r0; r != r1; ++r) {
    const float* xr0 = x + 2 * static_cast<std::size_t>(r->column);
    const float* yr0 = y + 2 * static_cast<std::size_t>(r->column);
    float* d = acc + 2 * static_cast<std::size_t>(r->cell);
    for (std::uint32_t t = 0; t < r->length; ++t) {
      const float xr = xr0[2 * t], xi = xr0[2 * t + 1], yr = yr0[2 * t], yi = yr0[2 * t + 1];
      d[2 * t] = a1r * xr - a1i * xi + a2r * yr - a2i * yi;
      d[2 * t + 1] = a1r * xi + a1i * xr + a2r * yi + a2i * yr;
    }
  }
}
#if defined(__GNUC__) && defined(__x86_64__)
// Four interleaved complex values per vector: addsub of (a1r x, a1i swap(x)) gives
// (a1r xr - a1i xi, a1r xi + a1i xr), then + a2r y, then addsub with a2i swap(y): the scalar
// expressions, left to right, as separate multiplies and adds (no fused multiply-add).
__attribute__((target("avx2"))) void noise_runs_avx2(const CellRun* r0, const CellRun* r1, const float* __restrict x,
                                                     const float* __restrict y, float a1r, float a1i, float a2r,
                                                     float a2i, float* __restrict acc) {
  const __m256 A1R = _mm256_set1_ps(a1r), A1I = _mm256_set1_ps(a1i), A2R = _mm256_set1_ps(a2r),
               A2I = _mm256_set1_ps(a2i);
  for (const CellRun* r = r0; r != r1; ++r) {
    const float* xr0 = x + 2 * static_cast<std::size_t>(r->column);
    const float* yr0 = y + 2 * static_cast<std::size_t>(r->column);
    float* d = acc + 2 * static_cast<std::size_t>(r->cell);
    const std::uint32_t n = r->length;
    std::uint32_t t = 0;
    for (; t + 4 <= n; t += 4) {
      const __m256 X = _mm256_loadu_ps(xr0 + 2 * t), Y = _mm256_loadu_ps(yr0 + 2 * t);
      __m256 v = _mm256_addsub_ps(_mm256_mul_ps(A1R, X), _mm256_mul_ps(A1I, _mm256_permute_ps(X, 0xB1)));
      v = _mm256_add_ps(v, _mm256_mul_ps(A2R, Y));
      v = _mm256_addsub_ps(v, _mm256_mul_ps(A2I, _mm256_permute_ps(Y, 0xB1)));
      _mm256_storeu_ps(d + 2 * t, v);
    }
    for (; t < n; ++t) {
      const float xr = xr0[2 * t], xi = xr0[2 * t + 1], yr = yr0[2 * t], yi = yr0[2 * t + 1];
      d[2 * t] = a1r * xr - a1i * xi + a2r * yr - a2i * yi;
      d[2 * t + 1] = a1r * xi + a1i * xr + a2r * yi + a2i * yr;
    }
  }
}
void noise_runs_impl(const CellRun* r0, const CellRun* r1, const float* x, const float* y, float a1r, float a1i,
                     float a2r, float a2i, float* acc) {
  static const bool avx2 = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
  (avx2 ? noise_runs_avx2 : noise_runs_baseline)(r0, r1, x, y, a1r, a1i, a2r, a2i, acc);
}
#else
void noise_runs_impl(const CellRun* r0, const CellRun* r1, const float* x, const float* y, float a1r, float a1i,
                     float a2r, float a2i, float* acc) {
  noise_runs_baseline(r0, r1, x, y, a1r, a1i, a2r, a2i, acc);
}
#endif

// m[t] = scale |a[t]| for n interleaved complex values.
void magnitudes_baseline(const float* a, float* m, int n, float scale) {
  for (int t = 0; t < n; ++t) m[t] = scale * std::sqrt(a[2 * t] * a[2 * t] + a[2 * t + 1] * a[2 * t + 1]);
}
#if defined(__GNUC__) && defined(__x86_64__)
__attribute__((target("avx2"))) void magnitudes_avx2(const float* a, float* m, int n, float scale) {
  const __m256 sc = _mm256_set1_ps(scale);
  int t = 0;
  for (; t + 8 <= n; t += 8) {
    const __m256 x = _mm256_loadu_ps(a + 2 * t), y = _mm256_loadu_ps(a + 2 * t + 8);
    const __m256 x2 = _mm256_mul_ps(x, x), y2 = _mm256_mul_ps(y, y);
    // hadd pairs (re^2 + im^2) within 128-bit lanes, then fix the lane order.
    const __m256 h = _mm256_hadd_ps(x2, y2);
    const __m256 p = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(h), 0xD8));
    _mm256_storeu_ps(m + t, _mm256_mul_ps(sc, _mm256_sqrt_ps(p)));
  }
  magnitudes_baseline(a + 2 * t, m + t, n - t, scale);
}
void magnitudes_impl(const float* a, float* m, int n, float scale) {
  static const bool avx2 = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
  (avx2 ? magnitudes_avx2 : magnitudes_baseline)(a, m, n, scale);
}
void magnitude_runs_baseline(const CellRun* r0, const CellRun* r1, const float* acc, float scale, float* out_row) {
  for (const CellRun* r = r0; r != r1; ++r)
    magnitudes_baseline(acc + 2 * static_cast<std::size_t>(r->cell), out_row + r->column, static_cast<int>(r->length),
                        scale);
}
__attribute__((target("avx2"))) void magnitude_runs_avx2(const CellRun* r0, const CellRun* r1, const float* acc,
                                                         float scale, float* out_row) {
  for (const CellRun* r = r0; r != r1; ++r)
    magnitudes_avx2(acc + 2 * static_cast<std::size_t>(r->cell), out_row + r->column, static_cast<int>(r->length),
                    scale);
}
void magnitude_runs_impl(const CellRun* r0, const CellRun* r1, const float* acc, float scale, float* out_row) {
  static const bool avx2 = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
  (avx2 ? magnitude_runs_avx2 : magnitude_runs_baseline)(r0, r1, acc, scale, out_row);
}
#else
void magnitudes_impl(const float* a, float* m, int n, float scale) { magnitudes_baseline(a, m, n, scale); }
void magnitude_runs_impl(const CellRun* r0, const CellRun* r1, const float* acc, float scale, float* out_row) {
  for (const CellRun* r = r0; r != r1; ++r)
    magnitudes_baseline(acc + 2 * static_cast<std::size_t>(r->cell), out_row + r->column, static_cast<int>(r->length),
                        scale);
}
#endif
}  // namespace

void fast_path_noise_runs(const CellRun* r0, const CellRun* r1, const float* x, const float* y, float a1r, float a1i,
                          float a2r, float a2i, float* acc) {
  noise_runs_impl(r0, r1, x, y, a1r, a1i, a2r, a2i, acc);
}
void fast_path_magnitude_runs(const CellRun* r0, const CellRun* r1, const float* acc, float scale, float* out_row) {
  magnitude_runs_impl(r0, r1, acc, scale, out_row);
}

void fast_path_magnitudes(const float* a, float* m, int n, float scale) { magnitudes_impl(a, m, n, scale); }
void fast_path_noise_cells(const std::uint32_t* col, std::uint32_t c0, std::uint32_t c1, const float* x,
                           const float* y, float a1r, float a1i, float a2r, float a2i, float* acc) {
  noise_cells_impl(col, c0, c1, x, y, a1r, a1i, a2r, a2i, acc);
}

FastPath::FastPath(const ErtisParams& params, const PulseTable& pulses, const NoiseBank* noise, double carrier_hz)
    : array_(params.array),
      medium_(params.medium),
      grid_(params.processing.grid),
      pulses_(&pulses),
      fs_hz_(params.call.fs_hz),
      carrier_hz_(carrier_hz),
      du_(params.fast_path.du),
      half_(params.fast_path.half_length_samples) {
  const double c = medium_.speed_of_sound_m_s;
  const int n_half_du = static_cast<int>(std::lround(2.0 / du_));
  n_du_ = 2 * n_half_du + 1;
  n_slices_ = 6;
  const int width = 2 * half_ + 1;
  // Taps of neighbouring range bins are D samples apart: store each row as D polyphase
  // components so one reflector reads contiguous memory.
  dec_ = std::max(1, static_cast<int>(std::lround(grid_.range_step_m() * 2.0 * fs_hz_ / c)));
  n_sub_ = (width + dec_ - 1) / dec_;
  row_len_ = dec_ * n_sub_;
  psf_.assign(static_cast<std::size_t>(n_slices_) * n_du_ * row_len_, {0.0f, 0.0f});
  std::vector<Eigen::Vector3d> dirs(static_cast<std::size_t>(n_du_));
  for (int q = 0; q < n_du_; ++q) dirs[q] = Eigen::Vector3d(0.0, (q - n_half_du) * du_, 0.0);
  std::vector<std::complex<float>> beam(static_cast<std::size_t>(width) * n_du_);
  for (int s = 0; s < n_slices_; ++s) {
    const int n_s = static_cast<int>(std::lround(2.0 * params.fast_path.psf_ranges_m[s] * fs_hz_ / c));
    const double r_s = c * n_s / (2.0 * fs_hz_);
    slice_log_r_[s] = std::log(r_s);
    std::vector<double> ranges(static_cast<std::size_t>(width));
    for (int j = 0; j < width; ++j) ranges[j] = c * (n_s - half_ + j) / (2.0 * fs_hz_);
    Beamformer bf(array_, c, fs_hz_, ranges, dirs, 128, carrier_hz_, params.processing.steering);
    PointReflector ref;
    ref.position_m = Eigen::Vector3d(r_s, 0.0, 0.0);
    add_echoes(array_, medium_, fs_hz_, pulses, &ref, 1, bf);
    bf.run_complex(beam.data());
    // Normalise by the level the fast path will multiply back in (see render()).
    const Eigen::Vector3d x = ref.position_m;
    const double r_e = (x - array_.emitter_position_m).norm();
    const double level = directivity(array_.emitter_directivity_p, array_.emitter_position_m, x) *
                         directivity(array_.mic_directivity_p, Eigen::Vector3d::Zero(), x) / (r_e * r_s) *
                         pulses.peak(r_e + r_s);
    ref_peak_[s] = level;
    for (int q = 0; q < n_du_; ++q)
      for (int j = 0; j < width; ++j) {
        // Kept in passband at whole-sample offsets: an echo at fractional offset dn = j + eps from a
        // bin is placed as exp(i w0 eps) psf(j) (the baseband is taken at the nearest sample, the
        // carrier phase is exact), and eps is the same for all bins of one echo.
        const std::complex<double> v = std::complex<double>(beam[static_cast<std::size_t>(j) * n_du_ + q]) / level;
        psf_[psf_at(s, q, j)] =
            std::complex<float>(static_cast<float>(v.real()), static_cast<float>(v.imag()));
      }
  }
  // Significant tap window of every (slice, du) row: taps above psf_threshold x the slice's peak.
  row_lo_.assign(static_cast<std::size_t>(n_slices_) * n_du_, std::numeric_limits<std::int16_t>::max());
  row_hi_.assign(row_lo_.size(), -1);
  for (int s = 0; s < n_slices_; ++s) {
    const std::complex<float>* slice = psf_.data() + static_cast<std::size_t>(s) * n_du_ * row_len_;
    float peak = 0.0f;
    for (int t = 0; t < n_du_ * row_len_; ++t) peak = std::max(peak, std::abs(slice[t]));  // slice s is contiguous
    const float thr = static_cast<float>(params.fast_path.psf_threshold) * peak;
    for (int q = 0; q < n_du_; ++q)
      for (int j = 0; j < width; ++j)
        if (std::abs(psf_[psf_at(s, q, j)]) >= thr) {
          const std::size_t r = static_cast<std::size_t>(s) * n_du_ + q;
          row_lo_[r] = static_cast<std::int16_t>(std::min<int>(row_lo_[r], j));
          row_hi_[r] = static_cast<std::int16_t>(std::max<int>(row_hi_[r], j));
        }
  }
  // Per (slice, tap phase, row pair q / q + 1): the taps of that phase that are significant in
  // either row, as sub-table indices [t_lo, t_hi] (taps ph + D t); t_lo > t_hi: neither row is.
  pair_t_lo_.assign(static_cast<std::size_t>(n_slices_) * dec_ * n_du_, std::numeric_limits<std::int16_t>::max());
  pair_t_hi_.assign(pair_t_lo_.size(), -1);
  for (int s = 0; s < n_slices_; ++s)
    for (int q = 0; q + 1 < n_du_; ++q) {
      const std::size_t rw = static_cast<std::size_t>(s) * n_du_ + q;
      const int lo = std::min(row_lo_[rw], row_lo_[rw + 1]), hi = std::max(row_hi_[rw], row_hi_[rw + 1]);
      if (lo > hi) continue;
      for (int ph = 0; ph < dec_; ++ph) {
        const std::size_t i = (static_cast<std::size_t>(s) * dec_ + ph) * n_du_ + q;
        auto floor_div = [](int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); };
        pair_t_lo_[i] = static_cast<std::int16_t>(-floor_div(ph - lo, dec_));  // ceil((lo - ph) / D)
        pair_t_hi_[i] = static_cast<std::int16_t>(floor_div(hi - ph, dec_));
      }
    }
  bin_samples_.resize(static_cast<std::size_t>(grid_.n_ranges));
  for (int i = 0; i < grid_.n_ranges; ++i)
    bin_samples_[i] = static_cast<double>(std::lround(2.0 * grid_.range_m(i) * fs_hz_ / c));
  u_.resize(static_cast<std::size_t>(grid_.n_azimuths));
  for (int k = 0; k < grid_.n_azimuths; ++k) u_[k] = std::sin(grid_.azimuth_rad(k));
  col_q_.assign(static_cast<std::size_t>(grid_.n_azimuths), 0);
  col_w1_.assign(static_cast<std::size_t>(grid_.n_azimuths), 0.0f);
  acc_.assign(grid_.size(), {0.0f, 0.0f});
  mag_.assign(grid_.size(), 0.0f);
  order_.reserve(params.processing.max_reflectors);

  block_ = std::min(params.fast_path.noise_block_bins, grid_.n_ranges);
  if (noise) {
    std::vector<double> ranges(static_cast<std::size_t>(grid_.n_ranges));
    for (int i = 0; i < grid_.n_ranges; ++i) ranges[i] = grid_.range_m(i);
    std::vector<Eigen::Vector3d> gdirs(static_cast<std::size_t>(grid_.n_azimuths));
    for (int k = 0; k < grid_.n_azimuths; ++k)
      gdirs[k] = Eigen::Vector3d(std::cos(grid_.azimuth_rad(k)), std::sin(grid_.azimuth_rad(k)), 0.0);
    Beamformer bf(array_, c, fs_hz_, ranges, gdirs, params.processing.range_block_bins, carrier_hz_,
                  params.processing.steering);
    std::vector<std::complex<float>> img(grid_.size());
    const int na = grid_.n_azimuths, per_image = grid_.n_ranges / block_;
    n_tiles_ = params.fast_path.noise_images * per_image;
    tiles_.resize(static_cast<std::size_t>(n_tiles_) * na * block_);
    for (int b = 0; b < params.fast_path.noise_images; ++b) {
      bf.clear_channels();
      noise->add(0xF00Du + 7919u * b, 1.0f, bf);
      bf.run_complex(img.data());
      for (int j = 0; j < per_image; ++j) {
        std::complex<float>* tile = tiles_.data() + static_cast<std::size_t>(b * per_image + j) * na * block_;
        for (int ii = 0; ii < block_; ++ii)
          for (int k = 0; k < na; ++k)
            tile[static_cast<std::size_t>(ii) * na + k] = img[grid_.index(j * block_ + ii, k)];
      }
    }
  }
}

int FastPath::nearest_slice(double r_m) const {
  const double lr = std::log(r_m);
  int s = 0;
  for (int t = 1; t < n_slices_; ++t)
    if (std::abs(lr - slice_log_r_[t]) < std::abs(lr - slice_log_r_[s])) s = t;
  return s;
}

std::size_t FastPath::memory_bytes() const {
  return (psf_.size() + acc_.size() + tiles_.size()) * sizeof(std::complex<float>) +
         (row_lo_.size() + row_hi_.size()) * sizeof(std::int16_t) + mag_.size() * sizeof(float) +
         (bin_samples_.size() + u_.size()) * sizeof(double);
}

void FastPath::render(const PointReflector* reflectors, std::size_t n, std::uint64_t seed, float noise_std,
                      float scale, float* out, const CellDemand* demand, bool clear_outside) {
  if (demand != nullptr) render_cells(reflectors, n, seed, noise_std, scale, out, *demand, clear_outside);
  else render_whole(reflectors, n, seed, noise_std, scale, out);
}

FastPath::NoiseMix FastPath::next_noise_mix(std::uint64_t& state, float noise_std) const {
  // Fresh noise every frame: per block of range bins, two random tiles mixed with random complex
  // weights (a1, a2), |a1|^2 + |a2|^2 = 1, so the block keeps the full chain's covariance.
  auto uniform = [&state] { return (static_cast<double>(splitmix64(state) >> 11) + 0.5) / 9007199254740992.0; };
  auto gauss = [&] {
    const double r = std::sqrt(-2.0 * std::log(uniform())), ph = 2.0 * M_PI * uniform();
    return std::complex<double>(r * std::cos(ph), r * std::sin(ph));
  };
  const int na = grid_.n_azimuths;
  const int t1 = static_cast<int>(splitmix64(state) % static_cast<std::uint64_t>(n_tiles_));
  int t2 = static_cast<int>(splitmix64(state) % static_cast<std::uint64_t>(n_tiles_));
  if (n_tiles_ > 1 && t2 == t1) t2 = (t1 + 1) % n_tiles_;
  const std::complex<double> g1 = gauss(), g2 = gauss();
  const double norm = noise_std / std::sqrt(std::norm(g1) + std::norm(g2));
  NoiseMix m;
  m.a1r = static_cast<float>(norm * g1.real()), m.a1i = static_cast<float>(norm * g1.imag());
  m.a2r = static_cast<float>(norm * g2.real()), m.a2i = static_cast<float>(norm * g2.imag());
  m.s1 = reinterpret_cast<const float*>(tiles_.data() + static_cast<std::size_t>(t1) * na * block_);
  m.s2 = reinterpret_cast<const float*>(tiles_.data() + static_cast<std::size_t>(t2) * na * block_);
  return m;
}

void FastPath::sort_by_arrival(const PointReflector* reflectors, std::size_t n) {
  const double c = medium_.speed_of_sound_m_s;
  n = std::min(n, order_.capacity());
  order_.clear();
  for (std::size_t r = 0; r < n; ++r) {
    const Eigen::Vector3d& x = reflectors[r].position_m;
    const double r0 = x.norm();
    if (!(r0 > 0.0)) continue;
    // Visit by arrival time: consecutive echoes add into the same range bins of every column, so
    // the accumulator lines they touch stay in cache (measured faster than grouping by PSF table).
    const double s_k = ((x - array_.emitter_position_m).norm() + r0) * fs_hz_ / c;
    order_.push_back({s_k, static_cast<int>(r)});
  }
  std::sort(order_.begin(), order_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
}

bool FastPath::echo_taps(const PointReflector& reflector, EchoTaps& e) {
  const int nr = grid_.n_ranges, na = grid_.n_azimuths;
  const double c = medium_.speed_of_sound_m_s;
  const double n_first = bin_samples_.front();
  const double step = nr > 1 ? (bin_samples_.back() - n_first) / (nr - 1) : 1.0;
  const Eigen::Vector3d& x = reflector.position_m;
  const double r0 = x.norm();
  const double r_e = (x - array_.emitter_position_m).norm();
  const double s_k = (r_e + r0) * fs_hz_ / c;  // arrival at the array origin [samples]
  const double level = reflector.strength * directivity(array_.emitter_directivity_p, array_.emitter_position_m, x) *
                       directivity(array_.mic_directivity_p, Eigen::Vector3d::Zero(), x) / (r_e * r0) *
                       pulses_->peak(r_e + r0);
  if (level == 0.0) return false;
  const double u_k = x.y() / r0;
  e.s = nearest_slice(r0);
  // Range bins within +-H samples of the echo, their PSF taps and carrier phases.
  const double centre = (s_k - n_first) / step;
  const int i_lo = std::max(0, static_cast<int>(std::floor(centre - half_ / step)) - 1);
  const int i_hi = std::min(nr - 1, static_cast<int>(std::ceil(centre + half_ / step)) + 1);
  int nb = 0;
  for (int i = i_lo; i <= i_hi && nb < EchoTaps::kMaxBins; ++i) {
    const double dn = bin_samples_[i] - s_k;
    const int j = static_cast<int>(std::lround(dn));
    if (j < -half_ || j > half_) continue;
    e.bins[nb] = i;
    e.jt[nb] = j + half_;
    e.taps[nb] = (j + half_) / dec_;
    // Exact carrier phase of this bin relative to the echo (the bin's own carrier is common to
    // every echo and drops out of the magnitude): exp(i w0 dn) = exp(i w0 eps) exp(i w0 j), the
    // second factor is in the passband PSF.
    e.frac[nb] = dn - j;
    ++nb;
  }
  e.nb = nb;
  if (nb == 0) return false;
  // Bins one apart and taps one apart (every bin step D samples): one contiguous run per column.
  bool contiguous = true;
  for (int b = 1; b < nb && contiguous; ++b) contiguous = e.bins[b] == e.bins[0] + b && e.jt[b] == e.jt[0] + b * dec_;
  e.contiguous = contiguous;
  // Carrier phases (only bin 0's is used by a contiguous run).
  for (int b = 0; b < (contiguous ? 1 : nb); ++b) {
    const double ph = 2.0 * M_PI * carrier_hz_ * e.frac[b] / fs_hz_;
    e.phases[b] = std::complex<float>(static_cast<float>(level * std::cos(ph)), static_cast<float>(level * std::sin(ph)));
  }
  const int n_half_du = (n_du_ - 1) / 2;
  // Linear interpolation between the two PSF rows around du = u_k(grid) - u_k(reflector).
  column_rows(u_.data(), u_k, du_, n_half_du, col_q_.data(), col_w1_.data(), na);
  return true;
}

void FastPath::render_whole(const PointReflector* reflectors, std::size_t n, std::uint64_t seed, float noise_std,
                            float scale, float* out) {
  const int nr = grid_.n_ranges, na = grid_.n_azimuths;
  if (noise_std > 0.0f && n_tiles_ > 0) {
    std::uint64_t state = seed ^ 0x51ED270B27F0A5A5ull;
    for (int i0 = 0; i0 < nr; i0 += block_) {
      const int len = std::min(block_, nr - i0);
      const NoiseMix mix = next_noise_mix(state, noise_std);
      for (int ii = 0; ii < len; ++ii) {
        float* d = reinterpret_cast<float*>(acc_.data() + i0 + ii);  // d[2 k nr]: bin i0 + ii of column k
        const float* x = mix.s1 + 2 * static_cast<std::size_t>(ii) * na;  // the tiles' row ii
        const float* y = mix.s2 + 2 * static_cast<std::size_t>(ii) * na;
        const std::size_t col = 2 * static_cast<std::size_t>(nr);
        for (int k = 0; k < na; ++k) {
          d[col * k] = mix.a1r * x[2 * k] - mix.a1i * x[2 * k + 1] + mix.a2r * y[2 * k] - mix.a2i * y[2 * k + 1];
          d[col * k + 1] = mix.a1r * x[2 * k + 1] + mix.a1i * x[2 * k] + mix.a2r * y[2 * k + 1] + mix.a2i * y[2 * k];
        }
      }
    }
  } else {
    std::fill(acc_.begin(), acc_.end(), std::complex<float>(0.0f, 0.0f));
  }
  sort_by_arrival(reflectors, n);
  EchoTaps e;
  for (const auto& visit : order_) {
    if (!echo_taps(reflectors[static_cast<std::size_t>(visit.second)], e)) continue;
    const int nb = e.nb, s = e.s;
    const int* bins = e.bins;
    const int* jt = e.jt;
    const int* taps = e.taps;
    const bool contiguous = e.contiguous;
    const float cr = e.phases[0].real(), ci = e.phases[0].imag();
    const std::complex<float>* sub = psf_.data() + psf_at(s, 0, jt[0] % dec_);  // this echo's phase
    const std::size_t pair_base = (static_cast<std::size_t>(s) * dec_ + jt[0] % dec_) * n_du_;
    const int taps0 = jt[0] / dec_;  // a contiguous run's bin b reads sub-table tap taps0 + b
    for (int k = 0; k < na; ++k) {
      const int q = col_q_[static_cast<std::size_t>(k)];
      if (q < 0 || q + 1 >= n_du_) continue;
      int b0 = 0, b1 = nb;  // bins whose taps lie in [lo, hi] of rows q, q + 1 (taps ascend with b)
      if (contiguous) {     // from the tabulated bounds of this phase, without scanning
        b0 = std::max(0, pair_t_lo_[pair_base + q] - taps0);
        b1 = std::min(nb, pair_t_hi_[pair_base + q] - taps0 + 1);
      } else {
        const std::size_t rw = static_cast<std::size_t>(s) * n_du_ + q;
        const int lo = std::min(row_lo_[rw], row_lo_[rw + 1]), hi = std::max(row_hi_[rw], row_hi_[rw + 1]);
        if (lo > hi) continue;  // both rows below the threshold
        while (b0 < b1 && jt[b0] < lo) ++b0;
        while (b1 > b0 && jt[b1 - 1] > hi) --b1;
      }
      if (b0 >= b1) continue;
      const float w1 = col_w1_[static_cast<std::size_t>(k)], w0 = 1.0f - w1;
      float* d = reinterpret_cast<float*>(acc_.data() + static_cast<std::size_t>(k) * nr);
      if (contiguous) {
        const float* r0 = reinterpret_cast<const float*>(sub + static_cast<std::size_t>(q) * n_sub_);
        const float* r1 = r0 + 2 * n_sub_;
        two_row_axpy(d + 2 * bins[b0], r0 + 2 * taps[b0], r1 + 2 * taps[b0], w0 * cr, w0 * ci, w1 * cr, w1 * ci,
                     b1 - b0);
        continue;
      }
      const float* ph = reinterpret_cast<const float*>(e.phases);
      for (int b = b0; b < b1; ++b) {  // general case: complex multiply-add, written out
        const std::complex<float> p0 = psf_[psf_at(s, q, jt[b])], p1 = psf_[psf_at(s, q + 1, jt[b])];
        const float wr = w0 * p0.real() + w1 * p1.real(), wi = w0 * p0.imag() + w1 * p1.imag();
        const float pr = ph[2 * b], pi = ph[2 * b + 1];
        d[2 * bins[b]] += pr * wr - pi * wi;
        d[2 * bins[b] + 1] += pr * wi + pi * wr;
      }
    }
  }
  // Magnitudes in the accumulator's [azimuth][range] order (contiguous, vectorised), then a tiled
  // transpose to the energyscape's [range][azimuth].
  fast_path_magnitudes(reinterpret_cast<const float*>(acc_.data()), mag_.data(), nr * na, scale);
  const float* m = mag_.data();
  constexpr int kTile = 32;  // transpose in tiles that stay in L1
  for (int i0 = 0; i0 < nr; i0 += kTile) {
    const int i1 = std::min(nr, i0 + kTile);
    for (int k0 = 0; k0 < na; k0 += kTile) {
      const int k1 = std::min(na, k0 + kTile);
      for (int i = i0; i < i1; ++i) {
        float* o = out + static_cast<std::size_t>(i) * na;
        for (int k = k0; k < k1; ++k) o[k] = m[static_cast<std::size_t>(k) * nr + i];
      }
    }
  }
}

}  // namespace afnav::sim
