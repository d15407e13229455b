// ControllerParams: defaults, validation naming field and value, default regions.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/control/controller/params.hpp"
#include "afnav/control/error.hpp"
#include "validation_error.hpp"

namespace afnav {
namespace {

std::string message_of(const ControllerParams& p) { return test::validation_error(p); }

TEST(ControllerParams, DefaultsAreValidAndThePapersWhereItGivesThem) {
  const ControllerParams p;
  EXPECT_NO_THROW(p.validate());
  EXPECT_DOUBLE_EQ(p.ca.omega_rad_s, 0.5);
  EXPECT_DOUBLE_EQ(p.limits.v_min_m_s, -0.1);  // CA's reversing speed
  EXPECT_EQ(p.ca.reverse_after_ticks, 4);
  EXPECT_DOUBLE_EQ(p.oa.lambda_rad_m2_s, 1.0);
  EXPECT_DOUBLE_EQ(p.rcf.lambda_rad_m2_s, 1.0);
  EXPECT_DOUBLE_EQ(p.aff.lambda_rad_per_m_s, 1.0);
  EXPECT_DOUBLE_EQ(p.limits.v_max_m_s, 0.3);
  EXPECT_DOUBLE_EQ(p.geometry.robot_radius_m, 0.2);
  EXPECT_EQ(p.aff.lateral_distance_count(), 70);
}

TEST(ControllerParams, ValidateNamesFieldAndValue) {
  ControllerParams p;
  p.oa.threshold = -1.0;
  EXPECT_NE(message_of(p).find("threshold = -1"), std::string::npos) << message_of(p);
  p = ControllerParams{};
  p.ca.omega_rad_s = 2.0;  // above omega_max 1.0
  EXPECT_NE(message_of(p).find("ca.omega_rad_s = 2"), std::string::npos) << message_of(p);
  p = ControllerParams{};
  p.aff.d_step_m = 0.001;  // too many lateral distances
  EXPECT_NE(message_of(p).find("d_step_m"), std::string::npos);
  p = ControllerParams{};
  p.limits.v_min_m_s = 0.1;  // the value as written, not 0.10000000000000001
  EXPECT_NE(message_of(p).find("v_min_m_s = 0.1 must"), std::string::npos) << message_of(p);
  p = ControllerParams{};
  p.clutter_floor = 1000.0;  // at the energy cap: no cell could ever count
  EXPECT_NE(message_of(p).find("clutter_floor = 1000 must be < 1000"), std::string::npos) << message_of(p);
  p = ControllerParams{};
  p.custom_regions = ControllerRegions{};  // empty regions
  EXPECT_NE(message_of(p).find("ControllerRegions.ca"), std::string::npos) << message_of(p);
}

TEST(ErrorText, NumbersReadAsWritten) {
  EXPECT_EQ(detail::to_text(0.15), "0.15");
  EXPECT_EQ(detail::to_text(-0.1), "-0.1");
  EXPECT_EQ(detail::to_text(100000.0), "100000");
  EXPECT_EQ(detail::to_text(0.0), "0");
  EXPECT_EQ(detail::to_text(1e-12), "1e-12");
  EXPECT_EQ(detail::to_text(2.5e20), "2.5e+20");
  EXPECT_EQ(detail::to_text(std::nan("")), "nan");
  EXPECT_EQ(detail::to_text(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(detail::to_text(0.1f), "0.1");  // a float's own shortest text, not its double's
  EXPECT_EQ(detail::to_text(3), "3");
}

TEST(ControllerParams, DefaultRegionsFollowTheGeometry) {
  const ControllerRegions r = default_regions();
  // Swept corridor half width 0.35 m; CA disc 0.75 m.
  EXPECT_TRUE(r.ca.contains({0.6, 0.1}));
  EXPECT_FALSE(r.ca.contains({0.6, 0.4}));    // beside the swept corridor
  EXPECT_FALSE(r.ca.contains({-0.6, 0.0}));   // behind: the rear guard's
  EXPECT_TRUE(r.ca_rear.contains({-0.6, 0.0}));
  EXPECT_FALSE(r.ca_rear.contains({0.6, 0.0}));
  EXPECT_TRUE(r.oa.contains({1.4, -0.3}));
  EXPECT_FALSE(r.oa.contains({1.6, 0.0}));
  EXPECT_TRUE(r.rcf.contains({0.5, 0.5}));
  EXPECT_FALSE(r.rcf.contains({0.2, 0.5}));  // beside a side sensor: its blind range
  EXPECT_TRUE(r.rcf.contains({0.5, -0.5}));
  EXPECT_FALSE(r.rcf.contains({0.5, 0.8}));
  RegionGeometry g;
  g.robot_radius_m = 0.3;  // lane half width 0.3 + 0.15; the RCF bands start at 2 x 0.3
  EXPECT_TRUE(default_regions(g).oa.contains({1.0, 0.44}));
  EXPECT_FALSE(default_regions(g).oa.contains({1.0, 0.46}));
  EXPECT_FALSE(default_regions(g).rcf.contains({0.58, 0.6}));
  EXPECT_TRUE(default_regions(g).rcf.contains({0.62, 0.6}));
  g.clearance_m = 0.05;  // lane half width 0.35
  EXPECT_FALSE(default_regions(g).ca.contains({0.5, 0.37}));
  EXPECT_TRUE(default_regions(g).rcf.contains({0.7, 0.37}));
  g.rcf_outer_m = 0.3;  // inside the corridor
  EXPECT_THROW(default_regions(g), InvalidArgument);
}

TEST(LayeredControllerConstruction, RejectsBadLayouts) {
  EXPECT_THROW(LayeredController({}, PolarGrid{}, ControllerParams{}), InvalidArgument);
  std::vector<SensorMount> nine(9, SensorMount(0, 0, 0.1));
  EXPECT_THROW(LayeredController(nine, PolarGrid{}, ControllerParams{}), InvalidArgument);
  try {
    LayeredController({SensorMount(0, 0, 0.1), SensorMount(0, 0, -1.0)});
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("layout[1]"), std::string::npos) << e.what();
  }
}

TEST(LayeredControllerConstruction, LateralDistancesAreSortedAndSymmetric) {
  const LayeredController c({SensorMount(0, 0, 0.1)});
  const int n = c.lateral_distance_count();
  ASSERT_EQ(n, 70);
  for (int i = 1; i < n; ++i) EXPECT_LT(c.lateral_distance_m(i - 1), c.lateral_distance_m(i));
  for (int i = 0; i < n; ++i) EXPECT_NEAR(c.lateral_distance_m(i), -c.lateral_distance_m(n - 1 - i), 1e-12);
  EXPECT_NEAR(c.lateral_distance_m(n / 2), 0.3, 1e-12);
  EXPECT_NEAR(c.lateral_distance_m(n - 1), 2.0, 1e-9);
}

}  // namespace
}  // namespace afnav
