// Bad input raises clear errors; ray casts against exact geometry.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "afnav/control/error.hpp"
#include "afnav/sim/sonar/ray_cast.hpp"
#include "test_sonar_common.hpp"

namespace afnav::sim {
namespace {
using testing::default_params;

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "";
}

TEST(SonarInputs, NanMicrophonePositionNamesTheField) {
  ErtisParams p = default_params();
  p.array.mic_positions_m(3, 1) = std::nan("");
  const std::string msg = error_of([&] { ErtisSimulator sim(p); });
  EXPECT_NE(msg.find("mic_positions_m[3][1]"), std::string::npos) << msg;
}

TEST(SonarInputs, FewerThanTwoMicrophones) {
  ErtisParams p = default_params();
  p.array.mic_positions_m = p.array.mic_positions_m.topRows(1).eval();
  const std::string msg = error_of([&] { p.validate(); });
  EXPECT_NE(msg.find("mic_positions_m.rows = 1"), std::string::npos) << msg;
}

TEST(SonarInputs, SamplingRateBelowTwiceTheTopFrequency) {
  ErtisParams p = default_params();
  p.call.fs_hz = 150e3;  // < 2 x 80 kHz
  const std::string msg = error_of([&] { p.validate(); });
  EXPECT_NE(msg.find("fs_hz = 150000"), std::string::npos) << msg;
  EXPECT_NE(msg.find("twice"), std::string::npos) << msg;
}

TEST(SonarInputs, OtherFieldsAreChecked) {
  ErtisParams p = default_params();
  p.medium.speed_of_sound_m_s = -1.0;
  EXPECT_NE(error_of([&] { p.validate(); }).find("speed_of_sound_m_s"), std::string::npos);
  p = default_params();
  p.noise_std = std::numeric_limits<double>::infinity();
  EXPECT_NE(error_of([&] { p.validate(); }).find("noise_std"), std::string::npos);
  p = default_params();
  p.processing.grid.n_ranges = 1;
  EXPECT_NE(error_of([&] { p.validate(); }).find("n_ranges"), std::string::npos);
  p = default_params();
  p.call.taper_fraction = 0.7;
  EXPECT_NE(error_of([&] { p.validate(); }).find("taper_fraction"), std::string::npos);
}

TEST(SonarInputs, RecordingWithWrongChannelCount) {
  ErtisSimulator& sim = testing::default_sim();
  std::vector<float> rec(31 * 4000, 0.0f), out(sim.grid().size());
  const std::string msg = error_of([&] { sim.process(rec.data(), 31, 4000, out.data()); });
  EXPECT_NE(msg.find("channels = 31"), std::string::npos) << msg;
  EXPECT_NE(msg.find("32"), std::string::npos) << msg;
}

TEST(SonarInputs, MissingCsvIsAClearError) {
  const std::string msg = error_of([] { load_microphone_csv("/nonexistent/mics.csv"); });
  EXPECT_NE(msg.find("cannot open"), std::string::npos) << msg;
}

TEST(SonarInputs, ShippedLayoutIsTheV3D1Array) {
  const MicPositions mics = testing::v3d1();
  ASSERT_EQ(mics.rows(), 32);
  // Published aperture: 66.5 mm (y) x 37.6 mm (z), all microphones in the x = 0 plane.
  EXPECT_NEAR(mics.col(1).maxCoeff() - mics.col(1).minCoeff(), 0.0665, 0.001);
  EXPECT_NEAR(mics.col(2).maxCoeff() - mics.col(2).minCoeff(), 0.0376, 0.001);
  EXPECT_DOUBLE_EQ(mics.col(0).cwiseAbs().maxCoeff(), 0.0);
}

TEST(SonarRayCast, SegmentHitsAtTheIntersection) {
  const Eigen::Vector2d o(0, 0), d(2, 0), a(1, -1), b(1, 1);
  EXPECT_NEAR(ray_segment_hit(o, d, a, b), 0.5, 1e-12);  // x = 1 at t = 0.5 of |d| = 2
  EXPECT_TRUE(std::isinf(ray_segment_hit(o, d, Eigen::Vector2d(1, 0.5), Eigen::Vector2d(1, 1))));
  EXPECT_TRUE(std::isinf(ray_segment_hit(o, Eigen::Vector2d(-1, 0), a, b)));  // behind
  EXPECT_TRUE(std::isinf(ray_segment_hit(o, d, Eigen::Vector2d(0, 1), Eigen::Vector2d(3, 1))));  // parallel
}

// The extraction's inline occlusion test gives ray_segment_hit's answer in every case: random
// segments and targets, targets on the segment's line and at its ends, segments through the
// origin, parallel and zero-length segments, rays along the segment, tiny and huge coordinates.
TEST(SonarRayCast, InlineTestFromTheOriginAgreesWithTheRayCast) {
  const double t_max = 1.0 - 1e-9;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-6.0, 6.0), unit(0.0, 1.0);
  std::vector<std::array<Eigen::Vector2d, 3>> cases;  // d, a, b
  for (int q = 0; q < 200000; ++q) cases.push_back({Eigen::Vector2d(u(rng), u(rng)), Eigen::Vector2d(u(rng), u(rng)),
                                                    Eigen::Vector2d(u(rng), u(rng))});
  for (int q = 0; q < 20000; ++q) {  // targets on the segment (scatterers of another wall meeting it)
    const Eigen::Vector2d a(u(rng), u(rng)), b(u(rng), u(rng));
    const double s = q % 3 == 0 ? 0.0 : (q % 3 == 1 ? 1.0 : unit(rng));
    cases.push_back({a + s * (b - a), a, b});
    cases.push_back({(a + s * (b - a)) * (1.0 + 1e-12), a, b});
    cases.push_back({a + s * (b - a), b, a});
  }
  for (double scale : {1e-200, 1e-150, 1.0, 1e150}) {
    cases.push_back({Eigen::Vector2d(2, 0) * scale, Eigen::Vector2d(1, -1) * scale, Eigen::Vector2d(1, 1) * scale});
    cases.push_back({Eigen::Vector2d(2, 0) * scale, Eigen::Vector2d(1, 0) * scale, Eigen::Vector2d(3, 0) * scale});
  }
  cases.push_back({Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 0), Eigen::Vector2d(1, -1)});   // through the origin
  cases.push_back({Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(3, 1)});    // parallel
  cases.push_back({Eigen::Vector2d(1, 0), Eigen::Vector2d(0.5, 0), Eigen::Vector2d(0.5, 0)});  // zero length
  cases.push_back({Eigen::Vector2d(1, 0), Eigen::Vector2d(0.5, -0.0), Eigen::Vector2d(0.5, 0.0)});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  cases.push_back({Eigen::Vector2d(nan, 1), Eigen::Vector2d(1, -1), Eigen::Vector2d(1, 1)});
  cases.push_back({Eigen::Vector2d(2, 0), Eigen::Vector2d(1, nan), Eigen::Vector2d(1, 1)});
  int hits = 0;
  for (const auto& c : cases) {
    const bool expected = ray_segment_hit(Eigen::Vector2d(0, 0), c[0], c[1], c[2]) < t_max;
    ASSERT_EQ(ray_from_origin_hits_before(c[0], c[1], c[2], t_max), expected)
        << "d = " << c[0].transpose() << ", a = " << c[1].transpose() << ", b = " << c[2].transpose();
    hits += expected;
  }
  EXPECT_GT(hits, 1000);  // both answers are exercised
}

TEST(SonarRayCast, CircleHitsTheNearSide) {
  const Eigen::Vector2d o(0, 0), d(1, 0), c(3, 0);
  EXPECT_NEAR(ray_circle_hit(o, d, c, 0.5), 2.5, 1e-12);
  EXPECT_NEAR(ray_circle_hit(o, d, Eigen::Vector2d(3, 0.3), 0.5), 3.0 - 0.4, 1e-12);
  EXPECT_TRUE(std::isinf(ray_circle_hit(o, d, Eigen::Vector2d(3, 0.6), 0.5)));
  EXPECT_NEAR(ray_circle_hit(Eigen::Vector2d(3, 0), d, c, 0.5), 0.5, 1e-12);  // from inside
}

}  // namespace
}  // namespace afnav::sim
