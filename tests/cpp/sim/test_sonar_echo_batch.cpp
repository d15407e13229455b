// EchoBatch computes every microphone's echo of a reflector at once (AVX2). Truth: the
// echo-by-echo definition (echo_path, PulseTable::entry, PolyphasePulses::kept_vectors), which
// must be met bit for bit, over strengths of 12 decades, paths beyond the table, reflectors on the
// emitter or a microphone (no echo), behind the array, and a coarse table whose level correction
// leaves the polynomial's range (std::exp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "afnav/sim/sonar/echo_batch.hpp"
#include "test_sonar_common.hpp"

namespace afnav::sim {
namespace {

struct Reference {
  int echoes = 0, outside_polynomial = 0;
};

// Compares batch.reflector() with the definition for every microphone of r.
void expect_same(const EchoBatch& batch, const ArrayParams& array, const PulseTable& pulses,
                 const PolyphasePulses& poly, double samples_per_m, int n_lo, float threshold,
                 const PointReflector& r, Reference& count) {
  const EchoSource src = echo_source(array, r);
  EchoPlacement out[EchoBatch::kMaxMics];
  batch.reflector(r, src, out);
  for (int m = 0; m < static_cast<int>(array.mic_positions_m.rows()); ++m) {
    const EchoPath e = echo_path(array, m, r, src);
    if (e.amplitude == 0.0) {
      ASSERT_EQ(out[m].kept, 0) << "microphone " << m;
      continue;
    }
    const PulseTable::Entry p = pulses.entry(e.path_m, e.path_m * samples_per_m);
    const float a = static_cast<float>(e.amplitude) * p.level;
    const int kept = threshold > 0.0f ? poly.kept_vectors(p.index, std::abs(a), threshold) : poly.vectors();
    ASSERT_EQ(out[m].index, p.index) << "microphone " << m << " path " << e.path_m;
    ASSERT_EQ(std::memcmp(&out[m].a, &a, sizeof a), 0) << out[m].a << " vs " << a;
    ASSERT_EQ(out[m].first, p.n_first - n_lo);
    ASSERT_EQ(out[m].kept, kept);
    ++count.echoes;
    const double x = std::clamp(e.path_m / pulses.path_step_m(), 0.0, pulses.path_count() - 1.0);
    const int j = std::min(static_cast<int>(x + 0.5), pulses.path_count() - 1);
    const int k = std::min(static_cast<int>(x), pulses.path_count() - 2);
    const double w = x - k, *lp = pulses.log_peaks();
    if (std::abs((1.0 - w) * lp[k] + w * lp[k + 1] - lp[j]) > 0.1) ++count.outside_polynomial;
  }
}

TEST(SonarEchoBatch, EqualsTheEchoByEchoDefinition) {
  const ErtisParams p = testing::default_params(0.01);
  const std::vector<float> call = hyperbolic_call(p.call);
  const double fs = p.call.fs_hz, spm = fs / p.medium.speed_of_sound_m_s;
  const int n_lo = 310;
  const PulseTable fine(call, p.call, p.medium, 11.0, p.processing.pulse_table_path_step_m,
                        p.processing.fractional_delay_steps, p.processing.pulse_half_length_samples);
  const PulseTable coarse(call, p.call, p.medium, 11.0, 2.0, 4, 64);  // level steps beyond |u| = 0.1
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const PulseTable* table : {&fine, &coarse}) {
    const PolyphasePulses poly(*table, 10);
    for (float threshold : {0.0f, 1e-5f, 3e-3f}) {
      const EchoBatch batch(p.array, p.medium, fs, *table, poly, n_lo, threshold);
      if (!batch.available()) {
        GTEST_SKIP() << "no AVX2 + FMA: the echo-by-echo path is used";
      }
      Reference count;
      std::vector<PointReflector> refl;
      for (int q = 0; q < 400; ++q) {
        PointReflector r;
        const double range = 0.02 + 6.0 * unit(rng), az = (unit(rng) - 0.5) * 2.0 * M_PI, el = (unit(rng) - 0.5);
        r.position_m = range * Eigen::Vector3d(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el));
        r.strength = std::pow(10.0, -9.0 + 12.0 * unit(rng));
        refl.push_back(r);
      }
      PointReflector special;
      special.position_m = p.array.emitter_position_m;  // on the emitter: no echo
      refl.push_back(special);
      special.position_m = p.array.mic_positions_m.row(5).transpose();  // on microphone 5: none there
      refl.push_back(special);
      special.position_m = Eigen::Vector3d(2.0, 0.3, 0.0);
      special.strength = 0.0;  // no echo at all
      refl.push_back(special);
      special.position_m = Eigen::Vector3d(9.0, 0.0, 0.0);  // paths beyond the fine table
      special.strength = 1.0;
      refl.push_back(special);
      for (const PointReflector& r : refl)
        expect_same(batch, p.array, *table, poly, spm, n_lo, threshold, r, count);
      EXPECT_GT(count.echoes, 350 * 32);
      if (table == &coarse) {
        EXPECT_GT(count.outside_polynomial, 100);
      }
    }
  }
}

}  // namespace
}  // namespace afnav::sim
