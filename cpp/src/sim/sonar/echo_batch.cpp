#include "afnav/sim/sonar/echo_batch.hpp"

#include <cmath>

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#define AFNAV_ECHO_BATCH_X86 1
#endif

namespace afnav::sim {

EchoBatch::EchoBatch(const ArrayParams& array, const MediumParams& medium, double fs_hz, const PulseTable& pulses,
                     const PolyphasePulses& poly, int n_lo, float tail_threshold)
    : n_mics_(static_cast<int>(array.mic_positions_m.rows())),
      samples_per_m_(fs_hz / medium.speed_of_sound_m_s),  // as for_each_echo
      path_step_m_(pulses.path_step_m()),
      frac_steps_(pulses.fractional_steps()),
      n_paths_(pulses.path_count()),
      half_(pulses.half_length()),
      n_lo_(n_lo),
      log_peak_(pulses.log_peaks()),
      poly_(&poly),
      tail_threshold_(tail_threshold) {
#ifdef AFNAV_ECHO_BATCH_X86
  __builtin_cpu_init();
  const bool cpu = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  const bool cpu = false;
#endif
  available_ = cpu && n_mics_ >= 1 && n_mics_ <= kMaxMics && array.mic_directivity_p == 0.0 && n_paths_ >= 2 &&
               (tail_threshold_ <= 0.0f || poly.tails_descend());
  if (!available_) return;
  for (int m = 0; m < kMaxMics; ++m) {
    const int src = m < n_mics_ ? m : 0;
    mx_[m] = array.mic_positions_m(src, 0);
    my_[m] = array.mic_positions_m(src, 1);
    mz_[m] = array.mic_positions_m(src, 2);
  }
}

#ifdef AFNAV_ECHO_BATCH_X86
namespace {
// 1 + #{u in [1, nv): amplitude * t[u] > threshold}: kept_vectors() when the tails descend.
__attribute__((target("avx2,fma"), always_inline)) inline int kept_count(const float* t, int nv, float amplitude,
                                                                        float threshold) {
  const __m256 a = _mm256_set1_ps(amplitude), thr = _mm256_set1_ps(threshold);
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  int v = 1;
  for (int u = 1; u < nv; u += 8) {
    const __m256i mask = _mm256_cmpgt_epi32(_mm256_set1_epi32(nv - u), lane);  // lanes u + l < nv
    const __m256 tails = _mm256_maskload_ps(t + u, mask);
    const __m256 above = _mm256_and_ps(_mm256_cmp_ps(_mm256_mul_ps(a, tails), thr, _CMP_GT_OQ),
                                       _mm256_castsi256_ps(mask));
    v += __builtin_popcount(static_cast<unsigned>(_mm256_movemask_ps(above)));
  }
  return v;
}

// table[i] for the four indices (the masked form with a zero source: no undefined lanes).
__attribute__((target("avx2,fma"), always_inline)) inline __m256d gather(const double* table, __m128i i) {
  return _mm256_mask_i32gather_pd(_mm256_setzero_pd(), table, i, _mm256_castsi256_pd(_mm256_set1_epi64x(-1)), 8);
}
}  // namespace

__attribute__((target("avx2,fma"))) void EchoBatch::reflector(const PointReflector& r, const EchoSource& src,
                                                              EchoPlacement* out) const {
  const __m256d x = _mm256_set1_pd(r.position_m.x()), y = _mm256_set1_pd(r.position_m.y()),
                z = _mm256_set1_pd(r.position_m.z());
  const __m256d r_e = _mm256_set1_pd(src.r_e_m), sd = _mm256_set1_pd(src.strength_directivity);
  const __m256d zero = _mm256_setzero_pd(), half = _mm256_set1_pd(0.5), one = _mm256_set1_pd(1.0);
  const __m256d spm = _mm256_set1_pd(samples_per_m_), step = _mm256_set1_pd(path_step_m_);
  const __m256d frac_d = _mm256_set1_pd(static_cast<double>(frac_steps_));
  const __m256d x_max = _mm256_set1_pd(n_paths_ - 1.0);
  const __m128i frac_i = _mm_set1_epi32(frac_steps_), j_max = _mm_set1_epi32(n_paths_ - 1),
                k_max = _mm_set1_epi32(n_paths_ - 2), half_i = _mm_set1_epi32(half_), n_lo = _mm_set1_epi32(n_lo_),
                one_i = _mm_set1_epi32(1);
  const float thr = tail_threshold_;
  const int nv = poly_->vectors();
  for (int m0 = 0; m0 < n_mics_; m0 += 4) {
    // echo_path(): v = x - mic, r_m = |v| (Eigen's order: (vx^2 + vy^2) + vz^2), path, spread.
    const __m256d vx = _mm256_sub_pd(x, _mm256_loadu_pd(mx_.data() + m0));
    const __m256d vy = _mm256_sub_pd(y, _mm256_loadu_pd(my_.data() + m0));
    const __m256d vz = _mm256_sub_pd(z, _mm256_loadu_pd(mz_.data() + m0));
    const __m256d sq = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(vx, vx), _mm256_mul_pd(vy, vy)), _mm256_mul_pd(vz, vz));
    const __m256d r_m = _mm256_sqrt_pd(sq);
    const __m256d path = _mm256_add_pd(r_e, r_m);
    const __m256d spread = _mm256_mul_pd(r_e, r_m);
    // amplitude = sd * 1 / spread where spread > 0, else 0 (d_mic = 1: omnidirectional).
    const __m256d amp = _mm256_and_pd(_mm256_div_pd(sd, spread), _mm256_cmp_pd(spread, zero, _CMP_GT_OQ));
    // PulseTable::entry(path, path * samples_per_m).
    const __m256d delay = _mm256_mul_pd(path, spm);
    const __m256d fl = _mm256_floor_pd(delay);
    __m128i n0 = _mm256_cvttpd_epi32(fl);
    __m128i f = _mm256_cvttpd_epi32(_mm256_add_pd(_mm256_mul_pd(_mm256_sub_pd(delay, fl), frac_d), half));
    const __m128i wrap = _mm_cmpgt_epi32(f, _mm_sub_epi32(frac_i, one_i));  // f >= frac_steps
    f = _mm_andnot_si128(wrap, f);
    n0 = _mm_sub_epi32(n0, wrap);  // + 1 where wrapped (wrap = -1)
    const __m256d xs = _mm256_min_pd(_mm256_max_pd(_mm256_div_pd(path, step), zero), x_max);
    const __m128i j = _mm_min_epi32(_mm256_cvttpd_epi32(_mm256_add_pd(xs, half)), j_max);
    const __m128i index = _mm_add_epi32(_mm_mullo_epi32(j, frac_i), f);
    const __m128i first = _mm_sub_epi32(_mm_sub_epi32(n0, half_i), n_lo);
    const __m128i k = _mm_min_epi32(_mm256_cvttpd_epi32(xs), k_max);
    const __m256d w = _mm256_sub_pd(xs, _mm256_cvtepi32_pd(k));
    const __m256d lk = gather(log_peak_, k);
    const __m256d lk1 = gather(log_peak_, _mm_add_epi32(k, one_i));
    const __m256d lj = gather(log_peak_, j);
    const __m256d u = _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(_mm256_sub_pd(one, w), lk), _mm256_mul_pd(w, lk1)), lj);
    // detail::exp_small(u): the same Horner steps; |u| > 0.1 (never for the default table) by std::exp.
    __m256d q = _mm256_mul_pd(u, _mm256_set1_pd(1.0 / 720));
    q = _mm256_mul_pd(u, _mm256_add_pd(_mm256_set1_pd(1.0 / 120), q));
    q = _mm256_mul_pd(u, _mm256_add_pd(_mm256_set1_pd(1.0 / 24), q));
    q = _mm256_mul_pd(u, _mm256_add_pd(_mm256_set1_pd(1.0 / 6), q));
    q = _mm256_mul_pd(u, _mm256_add_pd(half, q));
    q = _mm256_mul_pd(u, _mm256_add_pd(one, q));
    __m256d level = _mm256_add_pd(one, q);
    const __m256d small = _mm256_cmp_pd(_mm256_andnot_pd(_mm256_set1_pd(-0.0), u), _mm256_set1_pd(0.1), _CMP_LE_OQ);
    alignas(32) double level_d[4], u_d[4];
    alignas(16) std::int32_t index_i[4], first_i[4];
    alignas(16) float a_f[4];
    if (_mm256_movemask_pd(small) != 0xF) {
      _mm256_store_pd(level_d, level);
      _mm256_store_pd(u_d, u);
      for (int l = 0; l < 4; ++l)
        if (!(std::abs(u_d[l]) <= 0.1)) level_d[l] = std::exp(u_d[l]);
      level = _mm256_load_pd(level_d);
    }
    // a = float(amplitude) * float(level).
    _mm_store_ps(a_f, _mm_mul_ps(_mm256_cvtpd_ps(amp), _mm256_cvtpd_ps(level)));
    _mm_store_si128(reinterpret_cast<__m128i*>(index_i), index);
    _mm_store_si128(reinterpret_cast<__m128i*>(first_i), first);
    const int valid = _mm256_movemask_pd(_mm256_cmp_pd(amp, zero, _CMP_NEQ_UQ));  // amplitude != 0
    for (int l = 0; l < 4 && m0 + l < n_mics_; ++l) {
      EchoPlacement& e = out[m0 + l];
      e.index = index_i[l];
      e.a = a_f[l];
      e.first = first_i[l];
      e.kept = !((valid >> l) & 1) ? 0
               : thr > 0.0f       ? kept_count(poly_->tails(e.index), nv, std::abs(e.a), thr)
                                  : nv;
    }
  }
}
#else
void EchoBatch::reflector(const PointReflector&, const EchoSource&, EchoPlacement*) const {}
#endif

}  // namespace afnav::sim
