// The per-tick synthesis places the echoes of a few consecutive reflectors microphone by
// microphone (for cache locality) and finds each echo's kept pulse part by counting instead of
// searching. Neither may change a sample: every sample must still get its echoes in reflector
// order, and the kept part must be the one its definition (PolyphasePulses::kept_vectors) gives.
#include <gtest/gtest.h>

#include <random>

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

TEST(SonarSynthesisOrder, GroupedPlacementEqualsReflectorByReflector) {
  const Fixture s;
  const double c = s.p.medium.speed_of_sound_m_s, fs = s.p.call.fs_hz;
  Beamformer bf(s.p.array, c, fs, s.ranges, s.dirs, s.p.processing.range_block_bins, 41000.0, s.p.processing.steering,
                s.p.processing.single_tap_max_abs_azimuth_rad);
  const PulseTable pulses(s.call, s.p.call, s.p.medium, 11.0, s.p.processing.pulse_table_path_step_m,
                          s.p.processing.fractional_delay_steps, s.p.processing.pulse_half_length_samples);
  const PolyphasePulses poly(pulses, bf.decimation());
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

}  // namespace
}  // namespace afnav::sim
