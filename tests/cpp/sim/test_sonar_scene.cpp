// Scenes: reflector extraction, occlusion, a wall's flow line, and the three paths agreeing.
#include <gtest/gtest.h>

#include <iostream>

#include "afnav/control/flow.hpp"
#include "afnav/control/sensor_mount.hpp"
#include "test_sonar_common.hpp"

namespace afnav::sim {
namespace {
using testing::corridor;
using testing::wall;
using testing::argmax;
using testing::correlation;
using testing::default_sim;
using testing::kDeg;

Pose2D sensor_pose(const SensorMount& mount, const Pose2D& robot) {
  const Eigen::Vector2d p = mount.position_m();
  const double ch = std::cos(robot.heading_rad), sh = std::sin(robot.heading_rad);
  return {robot.x_m + ch * p.x() - sh * p.y(), robot.y_m + sh * p.x() + ch * p.y(), robot.heading_rad + mount.delta_rad()};
}

std::size_t count_kind(const std::vector<PointReflector>& r, ReflectorKind k) {
  return static_cast<std::size_t>(std::count_if(r.begin(), r.end(), [&](const auto& p) { return p.kind == k; }));
}

TEST(SonarScene, WallGivesItsMirrorPointAndRoughScatterers) {
  Scene s;
  s.segments.push_back(wall(1.0, -3.0, 1.0, 3.0));  // 1 m ahead, across the boresight
  SceneReflectors ex(ReflectorModelParams{}, 4096);
  const auto& r = ex.extract(s, Pose2D{});
  ASSERT_EQ(count_kind(r, ReflectorKind::specular), 1u);
  const auto spec = *std::find_if(r.begin(), r.end(), [](const auto& p) { return p.kind == ReflectorKind::specular; });
  EXPECT_NEAR(spec.position_m.x(), 1.0, 1e-12);
  EXPECT_NEAR(spec.position_m.y(), 0.0, 1e-12);
  EXPECT_NEAR(spec.strength, 0.5, 1e-12);  // image source at 2 m: echo 1 / 2 = 0.5 / 1^2
  EXPECT_GT(count_kind(r, ReflectorKind::diffuse), 100u);
  EXPECT_EQ(count_kind(r, ReflectorKind::edge), 2u);  // free ends
  // Seen from a moved pose, the scatterers stay at the same world points.
  Pose2D moved;
  moved.y_m = 0.3;
  const auto before = r;
  const auto& after = ex.extract(s, moved);
  int matched = 0;
  for (const auto& a : after)
    if (a.kind == ReflectorKind::diffuse)
      for (const auto& b : before)
        if (b.kind == ReflectorKind::diffuse && (a.position_m + Eigen::Vector3d(0, 0.3, 0) - b.position_m).norm() < 1e-9) {
          ++matched;
          break;
        }
  EXPECT_GT(matched, 100);
}

TEST(SonarScene, ConcaveCornerIsStrongConvexCornerIsAnEdge) {
  Scene s;
  s.segments.push_back(wall(2, -1, 2, 1));
  s.segments.push_back(wall(2, 1, 0, 1));
  SceneReflectors ex(ReflectorModelParams{}, 4096);
  const auto& inside = ex.extract(s, Pose2D{});  // sensor inside the corner's wedge
  ASSERT_EQ(count_kind(inside, ReflectorKind::corner), 1u);
  Pose2D outside;
  outside.x_m = 3.0;
  outside.y_m = 2.0;
  outside.heading_rad = std::atan2(-1.0, -1.0);  // looking at the corner's outside
  const auto& out = ex.extract(s, outside);
  EXPECT_EQ(count_kind(out, ReflectorKind::corner), 0u);
  EXPECT_GE(count_kind(out, ReflectorKind::edge), 1u);
}

TEST(SonarScene, OccludedReflectorDoesNotAppear) {
  ErtisSimulator& sim = default_sim();
  const PolarGrid& g = sim.grid();
  Scene s;
  CircleObstacle c;
  c.center_m = {3.0, 0.0};
  c.radius_m = 0.2;
  s.circles.push_back(c);
  std::vector<float> open(g.size()), blocked(g.size());
  sim.energyscape(s, Pose2D{}, 0, open.data());
  EXPECT_EQ(count_kind(sim.reflectors(s, Pose2D{}), ReflectorKind::circle), 1u);
  WallSegment screen = wall(1.5, -0.3, 1.5, 0.3);
  screen.roughness = 0.0;
  s.segments.push_back(screen);
  EXPECT_EQ(count_kind(sim.reflectors(s, Pose2D{}), ReflectorKind::circle), 0u);
  sim.energyscape(s, Pose2D{}, 0, blocked.data());
  // Around the cylinder's echo (2.8 m, 0 deg) the screened image holds nothing.
  float peak_open = 0.0f, peak_blocked = 0.0f;
  for (int i = g.nearest_range_index(2.7); i <= g.nearest_range_index(2.9); ++i)
    for (int k = g.nearest_azimuth_index(-5 * kDeg); k <= g.nearest_azimuth_index(5 * kDeg); ++k) {
      peak_open = std::max(peak_open, open[g.index(i, k)]);
      peak_blocked = std::max(peak_blocked, blocked[g.index(i, k)]);
    }
  EXPECT_GT(peak_open, 0.01f);
  EXPECT_LT(peak_blocked, 0.01f * peak_open);
}

// Mean over azimuth columns of the energy on the linear flow line of lateral distance d (the
// largest value within +-1 range bin of r(theta)), over |theta| <= 75 deg and r <= 4.5 m.
double flowline_energy(const std::vector<float>& img, const PolarGrid& g, const SensorMount& mount, double d) {
  const std::vector<double> line = flow::lateral_flowline(mount, d, g);
  double sum = 0.0;
  int n = 0;
  for (int k = 0; k < g.n_azimuths; ++k) {
    if (!std::isfinite(line[k]) || std::abs(g.azimuth_rad(k)) > 75 * kDeg || line[k] > 4.5) continue;
    const int i = g.nearest_range_index(line[k]);
    float best = 0.0f;
    for (int j = std::max(0, i - 1); j <= std::min(g.n_ranges - 1, i + 1); ++j) best = std::max(best, img[g.index(j, k)]);
    sum += best;
    ++n;
  }
  return n ? sum / n : 0.0;
}

TEST(SonarScene, WallParallelToTheMotionLightsItsFlowLine) {
  ErtisSimulator& sim = default_sim();
  const PolarGrid& g = sim.grid();
  const SensorMount mount(M_PI / 2, -0.3, 0.2);  // on the left side, turned a little forward
  const double lateral_m = 1.2;                  // wall y = 1.2 m in the robot frame
  Scene s;
  s.segments.push_back(wall(-8, lateral_m, 8, lateral_m));
  std::vector<float> img(g.size());
  sim.energyscape(s, sensor_pose(mount, Pose2D{}), 0, img.data());
  // Of all lateral distances, the wall's own flow line carries by far the most energy.
  const double on = flowline_energy(img, g, mount, lateral_m);
  double best_other = 0.0;
  for (double d = 0.4; d <= 2.5; d += 0.02)
    if (std::abs(d - lateral_m) > 0.03) best_other = std::max(best_other, flowline_energy(img, g, mount, d));
  EXPECT_GT(on, 3.0 * best_other) << "on " << on << " best other " << best_other;

  // A rough wall without its mirror echo: every column's strongest echo lies on the flow line
  // within the beam, i.e. at r(theta') for some theta' within half a -3 dB beamwidth
  // (3.5 deg / cos(theta)) of the column.
  ErtisParams p = testing::default_params();
  p.reflectors.specular_gain = 0.0;
  ErtisSimulator rough(p);
  rough.energyscape(s, sensor_pose(mount, Pose2D{}), 0, img.data());
  int checked = 0, on_line = 0;
  for (int k = 0; k < g.n_azimuths; ++k) {
    const double th = g.azimuth_rad(k);
    const double r_line = flow::linear_flowline_range(mount, flow::invariant_of_lateral_distance(mount, lateral_m), th);
    // Beyond ~1.6 m the wall's echoes are weaker than the azimuth sidelobes of its near part.
    if (!std::isfinite(r_line) || std::abs(th) > 70 * kDeg || r_line > 1.6) continue;
    int best = 0;
    for (int i = 0; i < g.n_ranges; ++i)
      if (img[g.index(i, k)] > img[g.index(best, k)]) best = i;
    const double half_beam = 3.5 * kDeg / std::cos(th);
    double miss = 1e9;
    for (double t = th - half_beam; t <= th + half_beam; t += 0.1 * kDeg) {
      const double r = flow::linear_flowline_range(mount, flow::invariant_of_lateral_distance(mount, lateral_m), t);
      if (std::isfinite(r)) miss = std::min(miss, std::abs(g.range_m(best) - r));
    }
    ++checked;
    if (miss < 2.0 * g.range_step_m()) ++on_line;
  }
  ASSERT_GT(checked, 40);
  EXPECT_GE(on_line, 0.95 * checked) << on_line << " of " << checked;
}

TEST(SonarScene, FullChainEqualsProcessingTheMicrophoneSignals) {
  ErtisSimulator& sim = default_sim();
  const PolarGrid& g = sim.grid();
  const Scene s = corridor();
  Pose2D pose;
  pose.heading_rad = 0.1;
  std::vector<float> full(g.size()), literal(g.size());
  std::vector<float> rec(static_cast<std::size_t>(sim.n_mics()) * sim.recording_samples());
  sim.energyscape(s, pose, 0, full.data());
  sim.mic_signals(s, pose, 0, rec.data());
  sim.process(rec.data(), sim.n_mics(), sim.recording_samples(), literal.data());
  const double corr = correlation(full, literal);
  std::cout << "[measured] full chain vs process(mic_signals): correlation " << corr << "\n";
  EXPECT_GT(corr, 0.995);
  const auto a = argmax(full, g), b = argmax(literal, g);
  EXPECT_EQ(a.range_index, b.range_index);
  EXPECT_EQ(a.azimuth_index, b.azimuth_index);
  EXPECT_NEAR(a.value, b.value, 0.02 * a.value);
}

TEST(SonarScene, FastPathAgreesWithTheFullChain) {
  ErtisSimulator& sim = default_sim();
  const PolarGrid& g = sim.grid();
  const Scene s = corridor();
  std::vector<float> full(g.size()), fast(g.size());
  double worst = 1.0;
  for (double x : {-1.0, 0.5}) {
    for (double heading : {0.0, 0.6, -1.2}) {
      Pose2D pose;
      pose.x_m = x;
      pose.y_m = 0.2;
      pose.heading_rad = heading;
      sim.energyscape(s, pose, 0, full.data(), SonarMode::full_chain);
      sim.energyscape(s, pose, 0, fast.data(), SonarMode::fast_path);
      const double corr = correlation(full, fast);
      worst = std::min(worst, corr);
      // Peak positions: each image's maximum lies where the other is within 1 dB of its maximum.
      const auto a = argmax(full, g), b = argmax(fast, g);
      EXPECT_GT(fast[g.index(a.range_index, a.azimuth_index)], 0.89f * b.value);
      EXPECT_GT(full[g.index(b.range_index, b.azimuth_index)], 0.89f * a.value);
      EXPECT_NEAR(b.value, a.value, 0.1 * a.value);
    }
  }
  std::cout << "[measured] fast path vs full chain, corridor from 6 poses: worst correlation " << worst << "\n";
  EXPECT_GT(worst, 0.9);
}

TEST(SonarScene, NoiseIsSeededAndAtTheConfiguredLevel) {
  ErtisSimulator sim(testing::default_params(0.01));
  const PolarGrid& g = sim.grid();
  std::vector<float> a(g.size()), b(g.size()), c(g.size());
  sim.energyscape(nullptr, 0, 7, a.data());
  sim.energyscape(nullptr, 0, 7, b.data());
  sim.energyscape(nullptr, 0, 8, c.data());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // White noise sigma per sample: after the matched filter and the analytic signal each channel
  // has E|z|^2 = 2 sigma^2 E_call (E_call the call's energy); the sum over M independent channels
  // has M times that; calibration() scales raw sums to the energy scale.
  double e_call = 0.0;
  for (float v : sim.call()) e_call += double(v) * v;
  double ms = 0.0;
  for (float v : a) ms += double(v) * v;
  const double rms = std::sqrt(ms / a.size());
  const double expected = 0.01 * std::sqrt(2.0 * e_call * sim.n_mics()) * sim.calibration();
  std::cout << "[measured] noise floor RMS " << rms << " for noise_std 0.01 (predicted " << expected << ")\n";
  EXPECT_NEAR(rms, expected, 0.3 * expected);

  // The fast path's noise: the same level, fresh every frame (successive seeds uncorrelated).
  sim.energyscape(nullptr, 0, 7, a.data(), SonarMode::fast_path);
  sim.energyscape(nullptr, 0, 8, b.data(), SonarMode::fast_path);
  sim.energyscape(nullptr, 0, 7, c.data(), SonarMode::fast_path);
  EXPECT_EQ(a, c);
  double ms_fast = 0.0;
  for (float v : a) ms_fast += double(v) * v;
  const double rms_fast = std::sqrt(ms_fast / a.size());
  const double corr_frames = correlation(a, b);
  std::cout << "[measured] fast path noise RMS " << rms_fast << ", correlation of successive frames " << corr_frames
            << "\n";
  EXPECT_NEAR(rms_fast, expected, 0.3 * expected);
  EXPECT_LT(std::abs(corr_frames), 0.05);
}

}  // namespace
}  // namespace afnav::sim
