// Point reflectors against physics: energy scale, localisation, resolution, level vs range.
#include <gtest/gtest.h>

#include <array>
#include <complex>
#include <iostream>

#include "test_sonar_common.hpp"

namespace afnav::sim {
namespace {
using testing::argmax;
using testing::at_polar;
using testing::default_sim;
using testing::kDeg;

// Local maxima of a profile above `floor`.
std::vector<int> local_maxima(const std::vector<float>& v, float floor) {
  std::vector<int> out;
  for (int i = 1; i + 1 < static_cast<int>(v.size()); ++i)
    if (v[i] > floor && v[i] > v[i - 1] && v[i] >= v[i + 1]) out.push_back(i);
  return out;
}

// Full width [units of the index] at -3 dB of the peak of v, linearly interpolated.
double width_3db(const std::vector<float>& v) {
  int k = 0;
  for (int i = 0; i < static_cast<int>(v.size()); ++i)
    if (v[i] > v[k]) k = i;
  const double level = v[k] / std::sqrt(2.0);
  int lo = k, hi = k;
  while (lo > 0 && v[lo - 1] >= level) --lo;
  while (hi + 1 < static_cast<int>(v.size()) && v[hi + 1] >= level) ++hi;
  const double l = lo > 0 ? lo - (v[lo] - level) / (v[lo] - v[lo - 1]) : lo;
  const double h = hi + 1 < static_cast<int>(v.size()) ? hi + (v[hi] - level) / (v[hi] - v[hi + 1]) : hi;
  return h - l;
}

// Emitted-call power spectrum P(f) = |C(f)|^2 by a direct DFT (independent of the simulator's FFTs).
struct CallPower {
  std::vector<double> f_hz, power;
};
CallPower call_power(const CallParams& call) {
  const std::vector<float> c = hyperbolic_call(call);
  CallPower out;
  for (double f = 10e3; f <= 100e3; f += 250.0) {
    std::complex<double> s = 0.0;
    for (std::size_t n = 0; n < c.size(); ++n) s += double(c[n]) * std::polar(1.0, -2 * M_PI * f * n / call.fs_hz);
    out.f_hz.push_back(f);
    out.power.push_back(std::norm(s));
  }
  return out;
}

// A grid with one bin per sample (no scalloping) around ranges [r0, r1] and a few azimuths.
ErtisParams fine_grid_params(double r0, double r1, double az_half_deg, int n_az) {
  ErtisParams p = testing::default_params();
  const double step = p.medium.speed_of_sound_m_s / (2.0 * p.call.fs_hz);
  p.processing.grid.r_min_m = r0;
  p.processing.grid.n_ranges = static_cast<int>(std::round((r1 - r0) / step)) + 1;
  p.processing.grid.r_max_m = r0 + (p.processing.grid.n_ranges - 1) * step;
  p.processing.grid.az_min_rad = -az_half_deg * kDeg;
  p.processing.grid.az_max_rad = az_half_deg * kDeg;
  p.processing.grid.n_azimuths = n_az;
  return p;
}

TEST(SonarPoint, UnitReflectorAtOneMetreGivesOne) {
  ErtisSimulator& sim = default_sim();
  const PolarGrid& g = sim.grid();
  const int i1 = g.nearest_range_index(1.0);
  const double r = g.range_m(i1);  // on a bin centre, so no scalloping
  const PointReflector ref = at_polar(r, 0.0);
  std::vector<float> img(g.size());
  for (SonarMode mode : {SonarMode::full_chain, SonarMode::fast_path}) {
    sim.energyscape(&ref, 1, 0, img.data(), mode);
    const auto pk = argmax(img, g);
    // Spreading from exactly 1 m to r changes the level by (1 / r)^2 (absorption: < 0.01 dB).
    EXPECT_NEAR(pk.value, 1.0 / (r * r), 0.01) << "mode " << int(mode);
    EXPECT_EQ(pk.range_index, i1);
    EXPECT_EQ(pk.azimuth_index, g.nearest_azimuth_index(0.0));
  }
  // The literal chain: time-domain microphone signals, then process().
  std::vector<float> rec(static_cast<std::size_t>(sim.n_mics()) * sim.recording_samples());
  sim.mic_signals(&ref, 1, 0, rec.data());
  sim.process(rec.data(), sim.n_mics(), sim.recording_samples(), img.data());
  EXPECT_NEAR(argmax(img, g).value, 1.0 / (r * r), 0.01);
  EXPECT_GT(sim.calibration(), 0.0);
}

TEST(SonarPoint, SingleReflectorAnywhereIsFoundWithinTwoBinsAndTwoDegrees) {
  // Issue item 7: anywhere in 0.6..4.8 m and -80..80 degrees, the maximum within 2 range bins and
  // 2 degrees. Scattered cases plus a dense sweep of the endfire sectors 70..80 degrees (off-grid
  // azimuths), where the beam is widest and flattest.
  ErtisSimulator& sim = default_sim();
  const PolarGrid& g = sim.grid();
  std::vector<float> img(g.size());
  std::vector<std::array<double, 2>> cases = {{0.6, 0.0},   {0.6, 80.0},  {0.6, -80.0}, {1.23, 37.3}, {1.9, -62.6},
                                              {2.47, 11.1}, {3.1, -5.5},  {3.6, 71.4},  {4.2, -44.9}, {4.8, 80.0},
                                              {4.8, -80.0}, {0.85, -23.7}, {2.0, 80.0}, {3.3, -80.0}, {1.5, 78.0}};
  for (double r : {0.6, 1.37, 2.91, 4.8})
    for (double a = 70.3; a <= 80.0; a += 0.9) {
      cases.push_back({r, a});
      cases.push_back({r + 0.0017, -a - 0.2});
    }
  double worst_deg = 0.0;
  for (const auto& c : cases) {
    const PointReflector p = at_polar(c[0], c[1] * kDeg);
    for (SonarMode mode : {SonarMode::full_chain, SonarMode::fast_path}) {
      sim.energyscape(&p, 1, 0, img.data(), mode);
      const auto pk = argmax(img, g);
      const double err_deg = std::abs(g.azimuth_rad(pk.azimuth_index) / kDeg - c[1]);
      if (mode == SonarMode::full_chain) worst_deg = std::max(worst_deg, err_deg);
      EXPECT_LE(std::abs(g.range_m(pk.range_index) - c[0]), 2.0 * g.range_step_m())
          << "r " << c[0] << " az " << c[1] << " mode " << int(mode);
      EXPECT_LE(err_deg, 2.0) << "r " << c[0] << " az " << c[1] << " mode " << int(mode);
    }
  }
  std::cout << "[measured] point reflector localisation, " << cases.size()
            << " cases in 0.6..4.8 m, -80..80 deg: worst azimuth error (full chain) " << worst_deg << " deg\n";
}

TEST(SonarPoint, TwoReflectorsTwiceTheBeamwidthApartInAzimuthShowTwoPeaks) {
  // 0.25 degree azimuth bins to measure the -3 dB beamwidth at boresight, and one range bin per
  // sample, so the profile (max over range) takes every column at its envelope peak: on the default
  // grid (10 samples per bin) the bin sampling lowers the on-beam peak more than the smeared
  // off-beam echoes and the beam reads wider (7.4 deg at 2.0 m).
  ErtisParams p = fine_grid_params(1.97, 2.04, 30.0, 241);
  ErtisSimulator sim(p);
  const PolarGrid& g = sim.grid();
  std::vector<float> img(g.size());
  auto azimuth_profile = [&] {  // max over range of every azimuth column
    std::vector<float> prof(g.n_azimuths, 0.0f);
    for (int i = 0; i < g.n_ranges; ++i)
      for (int k = 0; k < g.n_azimuths; ++k) prof[k] = std::max(prof[k], img[g.index(i, k)]);
    return prof;
  };
  const PointReflector one = at_polar(2.0, 0.0);
  sim.energyscape(&one, 1, 0, img.data());
  const double bw_deg = width_3db(azimuth_profile()) * (g.azimuth_step_rad() / kDeg);
  std::cout << "[measured] -3 dB beamwidth at boresight: " << bw_deg << " deg\n";

  // Independent far-field prediction: |sum_m sum_f P(f) exp(i 2 pi f y_m sin(theta) / c)|.
  const CallPower cp = call_power(p.call);
  std::vector<float> theory;
  for (int k = 0; k < g.n_azimuths; ++k) {
    const double u = std::sin(g.azimuth_rad(k));
    std::complex<double> s = 0.0;
    for (Eigen::Index m = 0; m < p.array.mic_positions_m.rows(); ++m)
      for (std::size_t j = 0; j < cp.f_hz.size(); ++j)
        s += cp.power[j] * std::polar(1.0, 2 * M_PI * cp.f_hz[j] * p.array.mic_positions_m(m, 1) * u / 343.0);
    theory.push_back(static_cast<float>(std::abs(s)));
  }
  const double bw_theory = width_3db(theory) * (g.azimuth_step_rad() / kDeg);
  EXPECT_NEAR(bw_deg, bw_theory, 0.15 * bw_theory);

  const PointReflector two[2] = {at_polar(2.0, -bw_deg * kDeg), at_polar(2.0, bw_deg * kDeg)};
  sim.energyscape(two, 2, 0, img.data());
  const auto prof = azimuth_profile();
  // One peak on each side, near the reflectors, with a clear dip at boresight between them.
  const int mid = g.nearest_azimuth_index(0.0);
  const int left = static_cast<int>(std::max_element(prof.begin(), prof.begin() + mid) - prof.begin());
  const int right = static_cast<int>(std::max_element(prof.begin() + mid + 1, prof.end()) - prof.begin());
  EXPECT_NEAR(g.azimuth_rad(left) / kDeg, -bw_deg, 0.35 * bw_deg);
  EXPECT_NEAR(g.azimuth_rad(right) / kDeg, bw_deg, 0.35 * bw_deg);
  const float dip = *std::min_element(prof.begin() + left, prof.begin() + right);
  EXPECT_LT(dip, 0.7f * std::min(prof[left], prof[right]));
}

TEST(SonarPoint, TwoReflectorsTwiceTheRangeResolutionApartShowTwoPeaks) {
  ErtisParams p = fine_grid_params(1.97, 2.04, 2.0, 5);
  ErtisSimulator sim(p);
  const PolarGrid& g = sim.grid();
  std::vector<float> img(g.size());
  const int k0 = g.nearest_azimuth_index(0.0);
  auto column = [&] {
    std::vector<float> col(g.n_ranges);
    for (int i = 0; i < g.n_ranges; ++i) col[i] = img[g.index(i, k0)];
    return col;
  };
  const double bandwidth_hz = p.call.f_start_hz - p.call.f_end_hz;
  const double resolution_m = 343.0 / (2.0 * bandwidth_hz);  // c / (2 B) = 3.1 mm
  const PointReflector one = at_polar(2.0, 0.0);
  sim.energyscape(&one, 1, 0, img.data());
  const double width_m = width_3db(column()) * g.range_step_m();
  std::cout << "[measured] -3 dB range resolution: " << width_m * 1e3 << " mm (c / 2B = " << resolution_m * 1e3
            << " mm)\n";
  EXPECT_LT(width_m, 1.5 * resolution_m);

  const PointReflector two[2] = {at_polar(2.0, 0.0), at_polar(2.0 + 2.0 * resolution_m, 0.0)};
  sim.energyscape(two, 2, 0, img.data());
  const auto col = column();
  const float top = *std::max_element(col.begin(), col.end());
  const auto peaks = local_maxima(col, 0.5f * top);
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_NEAR((peaks[1] - peaks[0]) * g.range_step_m(), 2.0 * resolution_m, 0.5 * resolution_m);
}

TEST(SonarPoint, EchoLevelFollowsSpreadingAndAbsorption) {
  ErtisParams p = fine_grid_params(0.45, 5.05, 1.0, 3);
  ErtisSimulator sim(p);
  const PolarGrid& g = sim.grid();
  std::vector<float> img(g.size());
  // Model: amplitude 1 / r^2 (two-way spherical spreading), each frequency absorbed by
  // 10^(-alpha(f) 2 r / 20) with alpha(f) = 0.038 f[kHz] - 0.3 dB/m; the matched-filter peak
  // weights frequencies by the call's power spectrum. Normalised to 1 at 1 m.
  const CallPower cp = call_power(p.call);
  auto absorbed = [&](double path_m) {
    double s = 0.0;
    for (std::size_t j = 0; j < cp.f_hz.size(); ++j)
      s += cp.power[j] * std::pow(10.0, -std::max(0.0, 0.038 * cp.f_hz[j] / 1e3 - 0.3) * path_m / 20.0);
    return s;
  };
  for (double r : {0.5, 0.7, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0}) {
    const PointReflector one = at_polar(r, 0.0);
    sim.energyscape(&one, 1, 0, img.data());
    const double model = absorbed(2.0 * r) / absorbed(2.0) / (r * r);
    const double err_db = 20.0 * std::log10(argmax(img, g).value / model);
    EXPECT_LT(std::abs(err_db), 1.0) << "r = " << r << " m: " << err_db << " dB";
  }
}

}  // namespace
}  // namespace afnav::sim
