#include "afnav/sim/sonar/beam_cells.hpp"

#include <cstddef>
#include <cstring>

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#define AFNAV_BEAM_CELLS_X86 1
#endif

namespace afnav::sim {
namespace {

// Per cell four fma chains (the correctly rounded fmaf: the same bits as hardware FMA).
void sum_beam_cells_baseline(const BeamCell* cells, int count, int n_runs, float* sums) {
  for (int k = 0; k < count; ++k) {
    const BeamCell& c = cells[k];
    float ar = 0.0f, ai = 0.0f, br = 0.0f, bi = 0.0f;
    for (int j = 0; j < n_runs; ++j) {
      const float* z = c.z + 2 * static_cast<std::ptrdiff_t>(c.off[j]);
      const float wr = c.wdup[4 * j], wi = c.wdup[4 * j + 2];
      ar = __builtin_fmaf(wr, z[0], ar);
      ai = __builtin_fmaf(wr, z[1], ai);
      br = __builtin_fmaf(wi, z[0], br);
      bi = __builtin_fmaf(wi, z[1], bi);
    }
    sums[4 * k] = ar;
    sums[4 * k + 1] = ai;
    sums[4 * k + 2] = br;
    sums[4 * k + 3] = bi;
  }
}

#ifdef AFNAV_BEAM_CELLS_X86
// {re, im, re, im} of the complex sample at p.
__attribute__((target("avx2,fma"), always_inline)) inline __m128 dup_sample(const float* p) {
  double d;
  std::memcpy(&d, p, sizeof d);
  return _mm_castpd_ps(_mm_set1_pd(d));
}

// Cells (0, 1) in one vector, (2, 3) in another (Pairs = 2): lanes {wr, wr, wi, wi} x {re, im, re, im}.
template <int Pairs>
__attribute__((target("avx2,fma"), always_inline)) inline void sum_pairs(const BeamCell* c, int n_runs, __m256* acc) {
  for (int j = 0; j < n_runs; ++j)
    for (int q = 0; q < Pairs; ++q) {
      const BeamCell& u = c[2 * q];
      const BeamCell& v = c[2 * q + 1];
      const __m256 z = _mm256_insertf128_ps(
          _mm256_castps128_ps256(dup_sample(u.z + 2 * static_cast<std::ptrdiff_t>(u.off[j]))),
          dup_sample(v.z + 2 * static_cast<std::ptrdiff_t>(v.off[j])), 1);
      const __m256 w =
          _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(u.wdup + 4 * j)), _mm_loadu_ps(v.wdup + 4 * j), 1);
      acc[q] = _mm256_fmadd_ps(w, z, acc[q]);
    }
}

static_assert(kBeamCellBatch == 4, "sum_beam_cells_avx2 takes two pairs");
__attribute__((target("avx2,fma"))) void sum_beam_cells_avx2(const BeamCell* cells, int count, int n_runs,
                                                             float* sums) {
  // Missing cells of the last pair repeat cell 0 (valid memory; their sums are dropped).
  const BeamCell c[kBeamCellBatch] = {cells[0], cells[count > 1 ? 1 : 0], cells[count > 2 ? 2 : 0],
                                      cells[count > 3 ? 3 : 0]};
  __m256 acc[2] = {_mm256_setzero_ps(), _mm256_setzero_ps()};
  if (count > 2) sum_pairs<2>(c, n_runs, acc);
  else sum_pairs<1>(c, n_runs, acc);
  // Lanes {a_re, a_im, b_re, b_im} of cells (0, 1) and (2, 3), stored for the count cells only by
  // masks (a memcpy of a variable size was a libc call per batch, ~1 % of a demand render).
  const __m256i lane = _mm256_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1);
  _mm256_maskstore_ps(sums, _mm256_cmpgt_epi32(_mm256_set1_epi32(count), lane), acc[0]);
  _mm256_maskstore_ps(sums + 8, _mm256_cmpgt_epi32(_mm256_set1_epi32(count - 2), lane), acc[1]);
}

using SumBeamCells = void (*)(const BeamCell*, int, int, float*);
SumBeamCells pick_sum_beam_cells() {
  __builtin_cpu_init();
  return (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) ? sum_beam_cells_avx2
                                                                            : sum_beam_cells_baseline;
}
const SumBeamCells sum_beam_cells_impl = pick_sum_beam_cells();
#else
void (*const sum_beam_cells_impl)(const BeamCell*, int, int, float*) = sum_beam_cells_baseline;
#endif
}  // namespace

void sum_beam_cells(const BeamCell* cells, int count, int n_runs, float* sums) {
  sum_beam_cells_impl(cells, count, n_runs, sums);
}

}  // namespace afnav::sim
