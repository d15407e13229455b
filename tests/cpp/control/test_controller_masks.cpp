// The precomputed sparse masks: runs reproduce the ternary masks exactly, flow lines have one cell
// per azimuth on the exact line, and the weights are 1/r^2 and sqrt(r).
#include <gtest/gtest.h>

#include <cmath>

#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/control/flow.hpp"
#include "afnav/control/ternary_mask.hpp"
#include "control/controller/controller_state.hpp"
#include "test_controller_scene.hpp"

namespace afnav {
namespace {

std::vector<std::int8_t> expand(const RunMask& m, const PolarGrid& g) {
  std::vector<std::int8_t> v(g.size(), 0);
  for (const MaskRun& run : m.runs) {
    for (int q = 0; q < run.length; ++q) v[run.start + q] = run.sign;
    const int row = static_cast<int>(run.start / g.n_azimuths);
    EXPECT_EQ(static_cast<int>((run.start + run.length - 1) / g.n_azimuths), row) << "a run stays in its row";
    EXPECT_FLOAT_EQ(run.inv_r2_per_m2, static_cast<float>(1.0 / (g.range_m(row) * g.range_m(row))));
  }
  return v;
}

TEST(ControllerMasks, RunsReproduceTheTernaryMasksExactly) {
  const ControllerRegions regions = default_regions();
  for (int layout : {2, 9, 10}) {
    const LayeredController c(test::table1_layout(layout));
    for (int j = 0; j < c.sensor_count(); ++j) {
      const SensorMount& mount = c.layout()[static_cast<std::size_t>(j)];
      const SensorMasks& m = c.state().masks[static_cast<std::size_t>(j)];
      EXPECT_EQ(expand(m.ca, c.grid()), ternary_mask(regions.ca, mount, c.grid()).values);
      EXPECT_EQ(expand(m.ca_rear, c.grid()), ternary_mask(regions.ca_rear, mount, c.grid()).values);
      EXPECT_EQ(expand(m.oa, c.grid()), ternary_mask(regions.oa, mount, c.grid()).values);
      EXPECT_EQ(expand(m.rcf, c.grid()), ternary_mask(regions.rcf, mount, c.grid()).values);
    }
  }
}

TEST(ControllerMasks, CustomRegionsWithLateralLinesUseTheTernaryMaskRule) {
  ControllerParams p;
  ControllerRegions r = default_regions();
  r.rcf = Region{{LateralLine{0.6, 0.0}, LateralLine{-0.6, 0.0}}, {}};
  p.custom_regions = r;
  const SensorMount mount(0.0, 0.0, 0.1);
  const LayeredController c({mount}, PolarGrid{}, p);
  EXPECT_EQ(expand(c.state().masks[0].rcf, c.grid()), ternary_mask(r.rcf, mount, c.grid()).values);
  EXPECT_GT(c.state().masks[0].rcf.cells, 100u);
}

TEST(ControllerMasks, FlowLinesHaveOneCellPerAzimuthOnTheExactLine) {
  const SensorMount mount = test::table1_layout(7)[2];  // asymmetric, l = 0.14
  const LayeredController c({mount});
  const PolarGrid& g = c.grid();
  const LineMasks& lines = c.state().masks[0].aff;
  ASSERT_EQ(lines.lines(), c.lateral_distance_count());
  int seen = 0;
  for (int n = 0; n < lines.lines(); ++n) {
    const double d = c.lateral_distance_m(n);
    const std::vector<double> exact = flow::lateral_flowline(mount, d, g);
    if (lines.count(n) == 0) continue;
    ++seen;
    std::vector<int> per_azimuth(static_cast<std::size_t>(g.n_azimuths), 0);
    for (std::uint32_t q = lines.begin[n]; q < lines.begin[n + 1]; ++q) {
      const int i = static_cast<int>(lines.cell[q] / g.n_azimuths), k = static_cast<int>(lines.cell[q] % g.n_azimuths);
      ++per_azimuth[static_cast<std::size_t>(k)];
      EXPECT_NEAR(g.range_m(i), exact[static_cast<std::size_t>(k)], 0.5 * g.range_step_m() + 1e-12);
      EXPECT_FLOAT_EQ(lines.sqrt_r[q], static_cast<float>(std::sqrt(g.range_m(i))));
      // The cell's point lies on the lateral line y = d (to within half a range bin).
      EXPECT_NEAR(mount.to_robot(g.range_m(i), g.azimuth_rad(k)).y(), d, g.range_step_m());
    }
    for (int v : per_azimuth) EXPECT_LE(v, 1);
  }
  EXPECT_GT(seen, 10);
  // A right-looking sensor (delta = -70 deg) sees the right-hand lines, not the far left ones.
  EXPECT_GT(lines.count(0), 0u);
  EXPECT_EQ(lines.count(lines.lines() - 1), 0u);
}

}  // namespace
}  // namespace afnav
