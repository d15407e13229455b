// Per-echo pulse truncation (ProcessingParams::pulse_tail_noise_fraction): with noise, each echo's
// pulse is cut where every left-out sample stays below the fraction of the image's noise RMS. The
// truth here is the same simulator with every pulse whole (fraction 0) and the same noise draws:
// no cell may differ by more than the fraction of the measured noise RMS for a single echo, weak
// or strong, and a corridor scene's image (many overlapping echoes) changes far below the noise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "afnav/control/error.hpp"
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
    b.processing.pulse_tail_noise_fraction = 0.0;
    return Pair{std::make_unique<ErtisSimulator>(a), std::make_unique<ErtisSimulator>(b)};
  }();
  return p;
}

// RMS over all cells of a noise-only full-chain image (the noise floor the fraction refers to).
double noise_rms(ErtisSimulator& sim) {
  std::vector<float> img(sim.grid().size());
  double s2 = 0.0;
  std::size_t n = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    sim.energyscape(nullptr, 0, seed, img.data(), SonarMode::full_chain);
    for (float v : img) s2 += double(v) * v, ++n;
  }
  return std::sqrt(s2 / n);
}

double max_abs_diff(const std::vector<float>& a, const std::vector<float>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(double(a[i]) - b[i]));
  return d;
}

TEST(SonarPulseTail, NoNoiseKeepsEveryPulseWhole) {
  EXPECT_EQ(testing::default_sim().pulse_tail_threshold(), 0.0f);
  EXPECT_GT(sims().cut->pulse_tail_threshold(), 0.0f);
  EXPECT_EQ(sims().whole->pulse_tail_threshold(), 0.0f);
  ErtisParams bad = testing::default_params(0.01);
  bad.processing.pulse_tail_noise_fraction = -0.1;
  EXPECT_THROW(bad.validate(), afnav::InvalidArgument);
  bad.processing.pulse_tail_noise_fraction = std::nan("");
  EXPECT_THROW(bad.validate(), afnav::InvalidArgument);
}

TEST(SonarPulseTail, EverySingleEchoStaysWithinTheFractionOfTheNoiseRms) {
  ErtisSimulator& cut = *sims().cut;
  ErtisSimulator& whole = *sims().whole;
  const double sigma = noise_rms(whole), fraction = cut.params().processing.pulse_tail_noise_fraction;
  // Prediction of the noise floor (docs/sonar.md): 1.51e-4 for noise 0.01.
  EXPECT_NEAR(sigma, 1.52e-4, 0.1e-4);
  std::vector<float> a(cut.grid().size()), b(a.size());
  int cut_somewhere = 0;
  double worst = 0.0;
  for (double strength : {0.001, 0.003, 0.01, 0.03, 0.1, 0.3, 1.0})
    for (double r : {0.6, 1.3, 2.5, 4.6})
      for (double az_deg : {-75.0, -20.0, 0.0, 35.0, 80.0}) {
        const PointReflector p = testing::at_polar(r, az_deg * testing::kDeg, strength);
        // (through int64: r * 10 + az_deg is negative for some; a negative double cast straight to
        // an unsigned type is undefined, UBSan's float-cast-overflow; the seeds are those it gave)
        const std::uint64_t seed = 11 + static_cast<std::uint64_t>(static_cast<std::int64_t>(r * 10 + az_deg));
        cut.energyscape(&p, 1, seed, a.data(), SonarMode::full_chain);
        whole.energyscape(&p, 1, seed, b.data(), SonarMode::full_chain);
        const double d = max_abs_diff(a, b);
        worst = std::max(worst, d / sigma);
        cut_somewhere += d > 0.0;
        EXPECT_LE(d, fraction * sigma) << "strength " << strength << " at " << r << " m, " << az_deg << " deg";
      }
  std::printf("[measured] pulse tail: worst single-echo change %.3f x noise RMS (allowed %.2f), %d of 140 echoes cut\n",
              worst, fraction, cut_somewhere);
  EXPECT_GT(cut_somewhere, 20) << "the truncation is active for weak echoes";
}

TEST(SonarPulseTail, CorridorImageChangesFarBelowTheNoise) {
  ErtisSimulator& cut = *sims().cut;
  ErtisSimulator& whole = *sims().whole;
  const double sigma = noise_rms(whole), fraction = cut.params().processing.pulse_tail_noise_fraction;
  const Scene scene = testing::corridor();
  std::vector<float> a(cut.grid().size()), b(a.size());
  double worst_rms = 0.0, worst_max = 0.0;
  for (const Pose2D& pose : {Pose2D{-0.5, -0.2, 0.17}, Pose2D{0.5, 0.4, -0.3}, Pose2D{1.5, 0.0, 0.0}}) {
    cut.energyscape(scene, pose, 5, a.data(), SonarMode::full_chain);
    whole.energyscape(scene, pose, 5, b.data(), SonarMode::full_chain);
    double s2 = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) s2 += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
    const double rms = std::sqrt(s2 / a.size());
    worst_rms = std::max(worst_rms, rms / sigma);
    worst_max = std::max(worst_max, max_abs_diff(a, b) / sigma);
    EXPECT_LE(rms, 0.25 * fraction * sigma);
    EXPECT_LT(max_abs_diff(a, b), 3.0 * fraction * sigma);
    const auto pa = testing::argmax(a, cut.grid()), pb = testing::argmax(b, cut.grid());
    EXPECT_EQ(pa.range_index, pb.range_index);
    EXPECT_EQ(pa.azimuth_index, pb.azimuth_index);
  }
  std::printf("[measured] pulse tail, corridor: change RMS %.4f, max %.3f x noise RMS\n", worst_rms, worst_max);
}

}  // namespace
}  // namespace afnav::sim
