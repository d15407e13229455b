// Per-echo PSF cut of the fast path (FastPathParams::psf_cut_noise_fraction): with noise, the taps
// and azimuth columns whose contribution |PSF| x amplitude stays below the fraction of the noise RMS
// per cell are skipped. Truth: the same simulator with the cut off (fraction 0) and the same noise
// draws; no cell of a single echo may move by more than the fraction of the measured noise RMS.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "test_sonar_common.hpp"

namespace afnav::sim {
namespace {

struct Pair {
  std::unique_ptr<ErtisSimulator> cut, whole;
};

const Pair& sims() {
  static const Pair p = [] {
    ErtisParams a = testing::default_params(0.01);
    ErtisParams b = a;
    b.fast_path.psf_cut_noise_fraction = 0.0;
    return Pair{std::make_unique<ErtisSimulator>(a), std::make_unique<ErtisSimulator>(b)};
  }();
  return p;
}

double fast_noise_rms(ErtisSimulator& sim) {
  std::vector<float> img(sim.grid().size());
  double s2 = 0.0;
  std::size_t n = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    sim.energyscape(nullptr, 0, seed, img.data(), SonarMode::fast_path);
    for (float v : img) s2 += double(v) * v, ++n;
  }
  return std::sqrt(s2 / n);
}

double max_abs_diff(const std::vector<float>& a, const std::vector<float>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(double(a[i]) - b[i]));
  return d;
}

TEST(FastPathCut, EverySingleEchoStaysWithinTheFractionOfTheNoiseRms) {
  ErtisSimulator& cut = *sims().cut;
  ErtisSimulator& whole = *sims().whole;
  const double sigma = fast_noise_rms(whole), fraction = cut.params().fast_path.psf_cut_noise_fraction;
  std::vector<float> a(cut.grid().size()), b(a.size());
  int changed = 0;
  double worst = 0.0;
  for (double strength : {0.001, 0.003, 0.01, 0.03, 0.1, 0.3, 1.0})
    for (double r : {0.6, 1.3, 2.5, 4.6})
      for (double az_deg : {-75.0, -20.0, 0.0, 35.0, 80.0}) {
        const PointReflector p = testing::at_polar(r, az_deg * testing::kDeg, strength);
        const std::uint64_t seed = 11 + static_cast<std::uint64_t>(r * 10 + az_deg);
        cut.energyscape(&p, 1, seed, a.data(), SonarMode::fast_path);
        whole.energyscape(&p, 1, seed, b.data(), SonarMode::fast_path);
        const double d = max_abs_diff(a, b);
        worst = std::max(worst, d / sigma);
        changed += d > 0.0;
        EXPECT_LE(d, fraction * sigma) << "strength " << strength << " at " << r << " m, " << az_deg << " deg";
      }
  std::printf("[measured] fast-path cut: worst single-echo change %.3f x noise RMS (allowed %.2f), %d of 140 echoes cut\n",
              worst, fraction, changed);
  EXPECT_GT(changed, 20);
}

TEST(FastPathCut, WithoutNoiseNothingIsCut) {
  ErtisParams p = testing::default_params(0.0);
  ErtisParams q = p;
  q.fast_path.psf_cut_noise_fraction = 0.0;
  ErtisSimulator a(p), b(q);
  std::vector<float> x(a.grid().size()), y(x.size());
  const PointReflector r = testing::at_polar(3.0, 0.4, 0.002);
  a.energyscape(&r, 1, 0, x.data(), SonarMode::fast_path);
  b.energyscape(&r, 1, 0, y.data(), SonarMode::fast_path);
  EXPECT_EQ(x, y);
}

}  // namespace
}  // namespace afnav::sim
