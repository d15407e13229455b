#include "fast_path_kernels.hpp"

#include <cmath>

#include "afnav/sim/sonar/fast_path.hpp"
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

void fast_path_two_row_axpy(float* d, const float* x, const float* y, float c0r, float c0i, float c1r, float c1i,
                            int n) {
  two_row_axpy(d, x, y, c0r, c0i, c1r, c1i, n);
}
void fast_path_column_rows(const double* u, double u_k, double du, double offset, int* q, float* w1, int n) {
  column_rows(u, u_k, du, offset, q, w1, n);
}

}  // namespace afnav::sim
