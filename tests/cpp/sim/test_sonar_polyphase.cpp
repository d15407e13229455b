// The per-tick full chain synthesises noise and echoes straight into the delay-and-sum's polyphase
// channels; that must give exactly what the linear channels + run() give (the path process() and
// the tables use), including echoes clipped at the ends of the window.
#include <gtest/gtest.h>

#include <random>

#include "afnav/sim/sonar/echo_synthesis.hpp"
#include "test_sonar_common.hpp"

namespace afnav::sim {
namespace {

TEST(SonarPolyphase, DirectPolyphaseSynthesisEqualsLinearChannelsThenRun) {
  const ErtisParams p = testing::default_params(0.01);
  const std::vector<float> call = hyperbolic_call(p.call);
  const PolarGrid& g = p.processing.grid;
  std::vector<double> ranges;
  for (int i = 0; i < g.n_ranges; ++i) ranges.push_back(g.range_m(i));
  std::vector<Eigen::Vector3d> dirs;
  for (int k = 0; k < g.n_azimuths; ++k) dirs.push_back(steering_vector(g.azimuth_rad(k), 0.0));
  const double c = p.medium.speed_of_sound_m_s, fs = p.call.fs_hz;
  Beamformer bf(p.array, c, fs, ranges, dirs, p.processing.range_block_bins, 41000.0, p.processing.steering);
  const PulseTable pulses(call, p.call, p.medium, 11.0, p.processing.pulse_table_path_step_m,
                          p.processing.fractional_delay_steps, p.processing.pulse_half_length_samples);
  const PolyphasePulses poly(pulses, bf.decimation());
  const NoiseBank noise(call, bf.n_mics(), bf.window_length());
  ASSERT_GT(bf.decimation(), 1);

  std::vector<PointReflector> refl;
  for (double r : {0.40, 0.45, 0.5, 1.3, 4.95, 5.05, 5.2})  // before, at and after the window's ends
    for (double az : {-1.4, 0.0, 0.9}) refl.push_back(testing::at_polar(r, az, 0.7));
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> ur(0.5, 5.0), ua(-1.5, 1.5);
  for (int q = 0; q < 40; ++q) refl.push_back(testing::at_polar(ur(rng), ua(rng), 0.3));

  std::vector<float> linear(g.size()), direct(g.size());
  for (float sigma : {0.0f, 0.01f}) {
    bf.clear_channels();
    if (sigma > 0.0f) noise.add(77, sigma, bf);
    add_echoes(p.array, p.medium, fs, pulses, refl.data(), refl.size(), bf);
    bf.run(1.0f, linear.data());
    if (sigma > 0.0f) noise.set_polyphase(77, sigma, bf);
    else bf.clear_polyphase();
    add_echoes_polyphase(p.array, p.medium, fs, pulses, poly, refl.data(), refl.size(), bf);
    bf.run_polyphase(1.0f, direct.data());
    std::size_t differ = 0;
    for (std::size_t q = 0; q < linear.size(); ++q) differ += linear[q] != direct[q];
    EXPECT_EQ(differ, 0u) << "noise " << sigma;
  }
}

}  // namespace
}  // namespace afnav::sim
