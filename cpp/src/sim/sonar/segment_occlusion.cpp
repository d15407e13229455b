#include "afnav/sim/sonar/segment_occlusion.hpp"

#include <cmath>

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#endif

namespace afnav::sim {
namespace {
// ray_from_origin_hits_before's operations with e = b - a given.
inline bool hits(double ax, double ay, double ex, double ey, double px, double py, double t_max) {
  const double den = px * ey - py * ex;
  if (std::abs(den) < 1e-300) return false;
  const double cwd = ax * py - ay * px;
  if (std::abs(cwd) > 2.0 * std::abs(den)) return false;
  const double s = cwd / den;
  if (s < 0.0 || s > 1.0) return false;
  const double t = (ax * ey - ay * ex) / den;
  if (t <= 0.0) return false;
  return t < t_max;
}

int first_blocking_baseline(const double* ax, const double* ay, const double* ex, const double* ey, int n, double px,
                            double py, int skip_a, int skip_b, double t_max) {
  for (int i = 0; i < n; ++i) {
    if (i == skip_a || i == skip_b) continue;
    if (hits(ax[i], ay[i], ex[i], ey[i], px, py, t_max)) return i;
  }
  return -1;
}

#if defined(__GNUC__) && defined(__x86_64__)
// Each scalar "return false" becomes a lane mask: a lane stays set only where the scalar test
// would go on (comparisons negated with their unordered forms, so NaN goes on as in the scalar
// code); the divisions only when a lane passed the division-free tests.
__attribute__((target("avx2"))) int first_blocking_avx2(const double* ax, const double* ay, const double* ex,
                                                        const double* ey, int n, double px, double py, int skip_a,
                                                        int skip_b, double t_max) {
  const __m256d PX = _mm256_set1_pd(px), PY = _mm256_set1_pd(py), TINY = _mm256_set1_pd(1e-300),
                TWO = _mm256_set1_pd(2.0), ZERO = _mm256_setzero_pd(), ONE = _mm256_set1_pd(1.0),
                TMAX = _mm256_set1_pd(t_max), ABS = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7FFFFFFFFFFFFFFFll));
  for (int i = 0; i < n; i += kSegmentLanes) {
    const __m256d AX = _mm256_loadu_pd(ax + i), AY = _mm256_loadu_pd(ay + i), EX = _mm256_loadu_pd(ex + i),
                  EY = _mm256_loadu_pd(ey + i);
    const __m256d den = _mm256_sub_pd(_mm256_mul_pd(PX, EY), _mm256_mul_pd(PY, EX));
    const __m256d cwd = _mm256_sub_pd(_mm256_mul_pd(AX, PY), _mm256_mul_pd(AY, PX));
    const __m256d aden = _mm256_and_pd(den, ABS);
    __m256d m = _mm256_and_pd(_mm256_cmp_pd(aden, TINY, _CMP_NLT_UQ),
                              _mm256_cmp_pd(_mm256_and_pd(cwd, ABS), _mm256_mul_pd(TWO, aden), _CMP_NGT_UQ));
    int bits = _mm256_movemask_pd(m);
    if (bits == 0) continue;
    const __m256d s = _mm256_div_pd(cwd, den);
    const __m256d t = _mm256_div_pd(_mm256_sub_pd(_mm256_mul_pd(AX, EY), _mm256_mul_pd(AY, EX)), den);
    m = _mm256_and_pd(m, _mm256_and_pd(_mm256_cmp_pd(s, ZERO, _CMP_NLT_UQ), _mm256_cmp_pd(s, ONE, _CMP_NGT_UQ)));
    m = _mm256_and_pd(m, _mm256_and_pd(_mm256_cmp_pd(t, ZERO, _CMP_NLE_UQ), _mm256_cmp_pd(t, TMAX, _CMP_LT_OQ)));
    bits = _mm256_movemask_pd(m);
    if (skip_a >= i && skip_a < i + kSegmentLanes) bits &= ~(1 << (skip_a - i));
    if (skip_b >= i && skip_b < i + kSegmentLanes) bits &= ~(1 << (skip_b - i));
    if (bits != 0) {
      const int k = i + __builtin_ctz(static_cast<unsigned>(bits));
      if (k < n) return k;
    }
  }
  return -1;
}
#endif
}  // namespace

int first_blocking_segment(const double* ax, const double* ay, const double* ex, const double* ey, int n, double px,
                           double py, int skip_a, int skip_b, double t_max) {
#if defined(__GNUC__) && defined(__x86_64__)
  static const bool avx2 = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
  if (avx2) return first_blocking_avx2(ax, ay, ex, ey, n, px, py, skip_a, skip_b, t_max);
#endif
  return first_blocking_baseline(ax, ay, ex, ey, n, px, py, skip_a, skip_b, t_max);
}

}  // namespace afnav::sim
