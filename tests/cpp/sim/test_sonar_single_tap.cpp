// One delay-and-sum tap near boresight (ProcessingParams::single_tap_max_abs_azimuth_rad), two
// beyond: the grid columns switch at the threshold, and a point reflector swept across it is found
// at its azimuth with a level that does not jump (truth: its position and the two-tap image).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "test_sonar_common.hpp"

namespace afnav::sim {
namespace {

TEST(SonarSingleTap, ColumnsNearBoresightTakeOneTap) {
  ErtisParams p = testing::default_params();
  const PolarGrid& g = p.processing.grid;
  std::vector<double> ranges{1.0, 2.0};
  std::vector<Eigen::Vector3d> dirs;
  for (int k = 0; k < g.n_azimuths; ++k) dirs.push_back(steering_vector(g.azimuth_rad(k), 0.0));
  const Beamformer bf(p.array, 343.0, 450e3, ranges, dirs, 96, 41000.0, Steering::linear_baseband,
                      p.processing.single_tap_max_abs_azimuth_rad);
  for (int k = 0; k < g.n_azimuths; ++k)
    EXPECT_EQ(bf.taps(k), std::abs(g.azimuth_rad(k)) < p.processing.single_tap_max_abs_azimuth_rad ? 1 : 2) << k;
  const Beamformer two(p.array, 343.0, 450e3, ranges, dirs, 96, 41000.0, Steering::linear_baseband, 0.0);
  for (int k = 0; k < g.n_azimuths; ++k) EXPECT_EQ(two.taps(k), 2);
  ErtisParams bad = p;
  bad.processing.single_tap_max_abs_azimuth_rad = -0.1;
  EXPECT_ANY_THROW(bad.validate());
}

TEST(SonarSingleTap, ReflectorsAcrossTheSwitchAreFoundAndKeepTheirLevel) {
  ErtisSimulator& one = testing::default_sim();
  ErtisParams p2 = testing::default_params();
  p2.processing.single_tap_max_abs_azimuth_rad = 0.0;
  ErtisSimulator two(p2);
  const PolarGrid& g = one.grid();
  const double edge_deg = one.params().processing.single_tap_max_abs_azimuth_rad / testing::kDeg;
  std::vector<float> a(g.size()), b(g.size());
  double worst_az = 0.0, worst_level = 0.0;
  for (double r : {1.1, 3.3})
    for (double az = -edge_deg - 6.0; az <= edge_deg + 6.0; az += 1.3) {
      if (std::abs(std::abs(az) - edge_deg) > 6.0) continue;
      const PointReflector pr = testing::at_polar(r, az * testing::kDeg);
      one.energyscape(&pr, 1, 1, a.data(), SonarMode::full_chain);
      two.energyscape(&pr, 1, 1, b.data(), SonarMode::full_chain);
      const testing::Peak pa = testing::argmax(a, g), pb = testing::argmax(b, g);
      const double err = std::abs(g.azimuth_rad(pa.azimuth_index) / testing::kDeg - az);
      const double level = std::abs(pa.value / pb.value - 1.0);
      worst_az = std::max(worst_az, err);
      worst_level = std::max(worst_level, level);
      EXPECT_LE(err, 1.0) << r << " m, " << az << " deg";
      EXPECT_LE(std::abs(pa.range_index - pb.range_index), 1) << r << " m, " << az << " deg";
      EXPECT_LE(level, 0.03) << r << " m, " << az << " deg";  // 0.26 dB
    }
  std::printf("[measured] single tap within %.0f deg: worst azimuth error %.2f deg, peak within %.2f %% of two taps\n",
              edge_deg, worst_az, 100.0 * worst_level);
}

}  // namespace
}  // namespace afnav::sim
