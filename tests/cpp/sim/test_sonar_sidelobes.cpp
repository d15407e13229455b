// The azimuth sidelobes of the eRTIS array (the irregular 32-microphone layout with the wideband
// call): every column of an echo's image, far from the echo, holds a range tap well above -40 dB
// of the peak. This is why a per-echo cut of the PSF where |PSF| x amplitude < 0.1 x the noise RMS
// (b0505ed, reverted; docs/sonar.md "Known limits", docs/results/sonar/not_kept.csv) leaves almost every column
// of a typical echo in place: only echoes within a few noise RMS of the floor lose columns. Truth:
// the full chain (echo synthesis and delay-and-sum, no PSF table); the fast path must reproduce the
// same far sidelobe floor (a cut that dropped it without a bound would fail here).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/control/error.hpp"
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


// ErtisSimulator::sidelobe_envelope (the echo memory's ghost test) bounds the far columns of point
// echoes it was not built from (ranges and azimuths between its own 0.15 m / 5 deg steps), in the
// full chain: each column's largest cell within 4.5 cm of the echo's range, over the echo's peak,
// at most G(du) + 0.03. The far sidelobes sit near the array's -19..-21 dB (0.09-0.11).
TEST(SonarSidelobes, TheEnvelopeBoundsTheFarColumnsOfPointEchoesOffItsOwnGrid) {
  ErtisSimulator& sim = default_sim();
  const PolarGrid& g = sim.grid();
  const std::vector<float> env = sim.sidelobe_envelope(1.2);
  ASSERT_EQ(env.size(), 401u);
  const int half = 200;
  EXPECT_EQ(env[half], 0.0f);  // the main lobe
  EXPECT_EQ(env[half + 10], 0.0f);
  EXPECT_EQ(env[half - 10], 0.0f);
  std::vector<float> far;
  for (int j = 0; j < 401; ++j)
    if (std::abs(j - half) > 60 && env[j] > 0.0f) far.push_back(env[j]);
  ASSERT_GT(far.size(), 250u);  // of 340: du near +-2 needs an echo at the very edge
  std::sort(far.begin(), far.end());
  EXPECT_GT(far[far.size() / 2], 0.06f);
  EXPECT_LT(far[far.size() / 2], 0.2f);
  EXPECT_LT(far.back(), 0.3f);
  const int window = static_cast<int>(std::lround(0.045 / g.range_step_m()));
  std::vector<float> img(g.size());
  double worst = -1.0;
  for (const auto& [r, az_deg] : std::vector<std::pair<double, double>>{{0.63, 37.0}, {0.81, -52.0}, {1.07, 8.0}, {0.7, -78.0}, {0.95, 63.0}}) {
    const PointReflector p = at_polar(r, az_deg * kDeg);
    sim.energyscape(&p, 1, 0, img.data(), SonarMode::full_chain);
    const auto it = std::max_element(img.begin(), img.end());
    const int i0 = static_cast<int>((it - img.begin()) / g.n_azimuths);
    for (int k = 0; k < g.n_azimuths; ++k) {
      const int j = static_cast<int>(std::lround((std::sin(g.azimuth_rad(k)) - std::sin(az_deg * kDeg)) / 0.01)) + half;
      if (j < 0 || j > 400 || env[j] == 0.0f) continue;
      float m = 0.0f;
      for (int i = std::max(0, i0 - window); i <= std::min(g.n_ranges - 1, i0 + window); ++i) m = std::max(m, img[g.index(i, k)]);
      worst = std::max(worst, static_cast<double>(m / *it - env[j]));
      EXPECT_LE(m / *it, env[j] + 0.03) << r << " m, " << az_deg << " deg, column " << k;
    }
  }
  std::printf("[measured] sidelobe envelope: far median %.3f, max %.3f; worst excess of an off-grid echo %.3f\n",
              far[far.size() / 2], far.back(), worst);
  EXPECT_THROW(sim.sidelobe_envelope(0.3), InvalidArgument);
  EXPECT_THROW(sim.sidelobe_envelope(1.2, 0.0), InvalidArgument);
}

// The ghost test in the controller's echo memory, on a full-chain image with noise: a wall across
// the sonar's view 0.6 m ahead (its specular echo ~1.5) and a post at the same range, 55 deg to the
// left. Without the envelope, the wall's sidelobes put a ring of phantom echoes (more than 0.1 m off
// the wall and the post) into the memory; with it (margin 1.5) none, and the post is still there.
TEST(SonarSidelobes, TheGhostTestKeepsTheWallAndThePostAndDropsTheRing) {
  ErtisSimulator sim(testing::default_params(0.01));
  Scene scene;
  WallSegment wall;
  wall.a_m = Eigen::Vector2d(0.6, -1.5);
  wall.b_m = Eigen::Vector2d(0.6, 1.5);
  scene.segments.push_back(wall);
  CircleObstacle post;
  post.center_m = Eigen::Vector2d(0.72 * std::cos(55 * kDeg), 0.72 * std::sin(55 * kDeg));
  post.radius_m = 0.08;
  scene.circles.push_back(post);
  std::vector<float> img(sim.grid().size());
  sim.energyscape(scene, Pose2D{}, 7, img.data(), SonarMode::full_chain);
  auto phantoms_and_post = [&](bool ghost_test) {
    ControllerParams p;
    if (ghost_test) {
      p.memory.sidelobe_envelope = sim.sidelobe_envelope(1.2);
      p.memory.ghost_margin = 1.5;
    }
    LayeredController c({SensorMount(0.0, 0.0, 0.0)}, sim.grid(), p);
    const float* images[1] = {img.data()};
    c.step(images, 0.0, 0.0);
    int phantom = 0, on_post = 0;
    for (const RememberedEcho& e : c.remembered_echoes()) {
      const double d_wall = std::abs(e.position_m.x() - 0.6);
      const double d_post = std::abs((e.position_m - post.center_m).norm() - post.radius_m);
      phantom += std::min(d_wall, d_post) > 0.1;
      on_post += d_post < 0.05;
    }
    return std::pair<int, int>{phantom, on_post};
  };
  const auto [phantom_off, post_off] = phantoms_and_post(false);
  const auto [phantom_on, post_on] = phantoms_and_post(true);
  std::printf("[measured] memory after one tick: phantoms %d without the ghost test, %d with; post points %d, %d\n",
              phantom_off, phantom_on, post_off, post_on);
  EXPECT_GE(phantom_off, 10);
  EXPECT_EQ(phantom_on, 0);
  EXPECT_GE(post_on, 1);
}

}  // namespace
}  // namespace afnav::sim
