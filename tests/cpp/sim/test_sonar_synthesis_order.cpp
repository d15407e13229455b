// The per-tick synthesis places the echoes of a few consecutive reflectors microphone by
// microphone (for cache locality) and finds each echo's kept pulse part by counting instead of
// searching. Neither may change a sample: every sample must still get its echoes in reflector
// order, and the kept part must be the one its definition (PolyphasePulses::kept_vectors) gives.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "afnav/sim/sonar/echo_model.hpp"
#include "afnav/sim/sonar/echo_synthesis.hpp"
#include "test_sonar_common.hpp"

namespace afnav::sim {
namespace {

struct Fixture {
  ErtisParams p = testing::default_params(0.01);
  std::vector<float> call = hyperbolic_call(p.call);
  std::vector<double> ranges;
  std::vector<Eigen::Vector3d> dirs;
  Fixture() {
    const PolarGrid& g = p.processing.grid;
    for (int i = 0; i < g.n_ranges; ++i) ranges.push_back(g.range_m(i));
    for (int k = 0; k < g.n_azimuths; ++k) dirs.push_back(steering_vector(g.azimuth_rad(k), 0.0));
  }
};

// The per-tick chain's parts: the beamformer, the pulse table and its split by sample phase.
class SonarSynthesisChain : public ::testing::Test {
 protected:
  const Fixture s;
  const double c = s.p.medium.speed_of_sound_m_s, fs = s.p.call.fs_hz;
  Beamformer bf{s.p.array, c, fs, s.ranges, s.dirs, s.p.processing.range_block_bins, 41000.0,
                s.p.processing.steering, s.p.processing.single_tap_max_abs_azimuth_rad};
  const PulseTable pulses{s.call, s.p.call, s.p.medium, 11.0, s.p.processing.pulse_table_path_step_m,
                          s.p.processing.fractional_delay_steps, s.p.processing.pulse_half_length_samples};
  const PolyphasePulses poly{pulses, bf.decimation()};
};

TEST(SonarSynthesisOrder, KeptVectorsIsTheSmallestPartWhoseTailStaysBelowTheThreshold) {
  const Fixture s;
  const PulseTable pulses(s.call, s.p.call, s.p.medium, 11.0, s.p.processing.pulse_table_path_step_m,
                          s.p.processing.fractional_delay_steps, s.p.processing.pulse_half_length_samples);
  const PolyphasePulses poly(pulses, 10);
  EXPECT_TRUE(poly.tails_descend());  // the kept windows are nested, so the counting form applies
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> log_a(-6.0, 1.0);
  const float threshold = 1e-4f;
  int checked = 0;
  for (int e = 0; e < pulses.count(); e += 7)
    for (int q = 0; q < 20; ++q, ++checked) {
      const float a = static_cast<float>(std::pow(10.0, log_a(rng)));
      int want = poly.vectors();  // definition: the smallest v whose left-out samples stay <= threshold
      for (int v = 1; v <= poly.vectors(); ++v)
        if (!(a * poly.tail(e, v) > threshold)) {
          want = v;
          break;
        }
      ASSERT_EQ(poly.kept_vectors(e, a, threshold), want) << "pulse " << e << " amplitude " << a;
    }
  EXPECT_GT(checked, 1000);
}

TEST_F(SonarSynthesisChain, GroupedPlacementEqualsReflectorByReflector) {
  const NoiseBank noise(s.call, bf.n_mics(), bf.window_length());
  // Dense: many reflectors within a few centimetres of range, so echoes of one group overlap in
  // every microphone; plus reflectors clipped at the window's ends; strengths over 4 decades so
  // the pulse cut varies.
  std::vector<PointReflector> refl;
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> ua(-1.5, 1.5), ur(0.0, 0.05), ls(-3.0, 0.0);
  for (double r0 : {0.42, 1.0, 2.5, 4.98})
    for (int q = 0; q < 30; ++q) refl.push_back(testing::at_polar(r0 + ur(rng), ua(rng), std::pow(10.0, ls(rng))));
  const float tail = 2e-5f;
  std::vector<float> grouped(s.ranges.size() * s.dirs.size()), single(grouped.size());
  for (float sigma : {0.0f, 0.01f}) {
    // Reference: reflector after reflector, every microphone each (no groups); then grouped.
    if (sigma > 0.0f) noise.set_polyphase(5, sigma, bf);
    else bf.clear_polyphase();
    for (const PointReflector& r : refl)
      add_echoes_polyphase(s.p.array, s.p.medium, fs, pulses, poly, &r, 1, bf, tail);
    bf.run_polyphase(1.0f, single.data());
    if (sigma > 0.0f) noise.set_polyphase(5, sigma, bf);
    else bf.clear_polyphase();
    add_echoes_polyphase(s.p.array, s.p.medium, fs, pulses, poly, refl.data(), refl.size(), bf, tail);
    bf.run_polyphase(1.0f, grouped.data());
    std::size_t differ = 0;
    for (std::size_t q = 0; q < grouped.size(); ++q) differ += grouped[q] != single[q];
    EXPECT_EQ(differ, 0u) << "noise " << sigma;
  }
}

// The vectorised placement (one unrolled kernel per kept-vector count) against plain scalar code:
// every echo's kept sub-pulse elements added with std::fma, element by element.
TEST_F(SonarSynthesisChain, PolyphasePlacementEqualsScalarFusedMultiplyAdds) {
  std::vector<PointReflector> refl;
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> ua(-1.5, 1.5), ur(1.0, 4.0), ls(-9.0, 0.5);
  for (int q = 0; q < 300; ++q) refl.push_back(testing::at_polar(ur(rng), ua(rng), std::pow(10.0, ls(rng))));
  const float tail = 2e-5f;
  const int dec = bf.decimation(), len = bf.window_length();
  const double samples_per_m = fs / c;
  bf.clear_polyphase();
  std::vector<int> kept_count(static_cast<std::size_t>(poly.vectors()) + 1, 0);
  for (const PointReflector& r : refl) {
    const EchoSource src = echo_source(s.p.array, r);
    for (int m = 0; m < bf.n_mics(); ++m) {
      const EchoPath e = echo_path(s.p.array, m, r, src);
      if (e.amplitude == 0.0) continue;
      const PulseTable::Entry pe = pulses.entry(e.path_m, e.path_m * samples_per_m);
      const float a = static_cast<float>(e.amplitude) * pe.level;
      const int first = pe.n_first - bf.window_start();
      ASSERT_TRUE(first >= 0 && first + dec * poly.sub_stride() <= len);  // not clipped at the window's ends
      const int v = poly.kept_vectors(pe.index, std::abs(a), tail), b = poly.kept_begin(v);
      ++kept_count[static_cast<std::size_t>(v)];
      for (int j = 0; j < dec; ++j) {
        const int g = first + j;
        std::complex<float>* y = bf.poly_row(m, g % dec) + g / dec;
        const std::complex<float>* x = poly.sub(pe.index, j);
        for (int t = b; t < b + 4 * v; ++t)
          y[t] = {std::fma(a, x[t].real(), y[t].real()), std::fma(a, x[t].imag(), y[t].imag())};
      }
    }
  }
  std::vector<float> want(s.ranges.size() * s.dirs.size()), got(want.size());
  bf.run_polyphase(1.0f, want.data());
  bf.clear_polyphase();
  add_echoes_polyphase(s.p.array, s.p.medium, fs, pulses, poly, refl.data(), refl.size(), bf, tail);
  bf.run_polyphase(1.0f, got.data());
  std::size_t differ = 0;
  for (std::size_t q = 0; q < want.size(); ++q) differ += want[q] != got[q];
  EXPECT_EQ(differ, 0u);
  for (int v = 1; v <= poly.vectors(); ++v) EXPECT_GT(kept_count[static_cast<std::size_t>(v)], 0) << "no echo kept " << v;
}

}  // namespace
}  // namespace afnav::sim
