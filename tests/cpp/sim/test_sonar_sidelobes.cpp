// The azimuth sidelobes of the eRTIS array (the irregular 32-microphone layout with the wideband
// call): every column of an echo's image, far from the echo, holds a range tap well above -40 dB
// of the peak. This is why a per-echo cut of the PSF where |PSF| x amplitude < 0.1 x the noise RMS
// (branch fastcut, docs/sonar.md "Fast path: a per-echo sidelobe cut") leaves almost every column
// of a typical echo in place: only echoes within a few noise RMS of the floor lose columns. Truth:
// the full chain (echo synthesis and delay-and-sum, no PSF table); the fast path must reproduce the
// same far sidelobe floor (a cut that dropped it without a bound would fail here).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "test_sonar_common.hpp"

namespace afnav::sim {
namespace {
using testing::at_polar;
using testing::default_sim;
using testing::kDeg;

struct Far {
  double min_rel = 1.0, median_rel = 0.0, above_005 = 0.0;  // column maxima / image peak, columns > 10 deg off
};

Far far_columns(const std::vector<float>& img, const PolarGrid& g, double az_rad) {
  float peak = 0.0f;
  std::vector<float> col(static_cast<std::size_t>(g.n_azimuths), 0.0f);
  for (int i = 0; i < g.n_ranges; ++i)
    for (int k = 0; k < g.n_azimuths; ++k) col[k] = std::max(col[k], img[g.index(i, k)]);
  for (float v : col) peak = std::max(peak, v);
  std::vector<double> rel;
  for (int k = 0; k < g.n_azimuths; ++k)
    if (std::abs(g.azimuth_rad(k) - az_rad) > 10.0 * kDeg) rel.push_back(col[k] / peak);
  Far f;
  std::sort(rel.begin(), rel.end());
  f.min_rel = rel.front();
  f.median_rel = rel[rel.size() / 2];
  f.above_005 = static_cast<double>(rel.end() - std::lower_bound(rel.begin(), rel.end(), 0.05)) / rel.size();
  return f;
}

TEST(SonarSidelobes, EveryFarColumnHoldsATapAboveMinus30dBInBothModes) {
  ErtisSimulator& sim = default_sim();
  const PolarGrid& g = sim.grid();
  std::vector<float> full(g.size()), fast(g.size());
  for (const auto& [r, az_deg] : std::vector<std::pair<double, double>>{{2.0, 0.0}, {1.0, 30.0}, {3.5, -50.0}}) {
    const PointReflector p = at_polar(r, az_deg * kDeg);
    sim.energyscape(&p, 1, 0, full.data(), SonarMode::full_chain);
    sim.energyscape(&p, 1, 0, fast.data(), SonarMode::fast_path);
    const Far a = far_columns(full, g, az_deg * kDeg), b = far_columns(fast, g, az_deg * kDeg);
    std::printf("[measured] sidelobes %.1f m, %.0f deg: far columns' max / peak: full min %.3f median %.3f (%.0f %% > 0.05), "
                "fast min %.3f median %.3f (%.0f %% > 0.05)\n",
                r, az_deg, a.min_rel, a.median_rel, 100 * a.above_005, b.min_rel, b.median_rel, 100 * b.above_005);
    // The array's floor: no far column below -30 dB, most above -26 dB (0.05).
    EXPECT_GT(a.min_rel, 0.03);
    EXPECT_GT(a.above_005, 0.85);
    // The fast path keeps it (within 15 % on the median, 20 % on the weakest column).
    EXPECT_NEAR(b.median_rel, a.median_rel, 0.15 * a.median_rel);
    EXPECT_NEAR(b.min_rel, a.min_rel, 0.2 * a.min_rel);
    EXPECT_GT(b.above_005, 0.85);
  }
}

}  // namespace
}  // namespace afnav::sim
