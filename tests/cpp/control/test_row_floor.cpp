// The row-relative clutter floor (row_floor.hpp): a cell counts above max(clutter_floor,
// fraction x its range row's peak). Checked on hand-built images: the floor values themselves, a
// sidelobe-like cell in the OA region beside a strong echo outside it (ignored), and a weak echo in a
// row with nothing stronger (seen), against the absolute floor alone.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/control/controller/row_floor.hpp"
#include "afnav/control/error.hpp"
#include "test_controller_scene.hpp"

namespace afnav {
namespace {
using test::table1_layout;
}  // namespace

TEST(RowFloor, IsTheLargerOfTheAbsoluteFloorAndTheFractionOfTheSanitisedRowPeak) {
  const int n_az = 7;
  std::vector<float> e(3 * n_az, 0.f);
  e[2] = 2.0f;                                             // row 0 peak 2
  e[n_az + 1] = std::numeric_limits<float>::quiet_NaN();   // row 1: NaN counts as 0, -1 as 0
  e[n_az + 2] = -1.f;
  e[n_az + 3] = 0.01f;
  e[2 * n_az + 6] = std::numeric_limits<float>::infinity();  // row 2: +inf counts as the cap
  float floor[3];
  row_clutter_floors(e.data(), 3, n_az, 100.f, 0.005f, 0.15f, floor);
  EXPECT_FLOAT_EQ(floor[0], 0.3f);
  EXPECT_FLOAT_EQ(floor[1], 0.005f);  // 0.15 x 0.01 < 0.005
  EXPECT_FLOAT_EQ(floor[2], 15.f);
}

TEST(RowFloor, IgnoresSidelobesOfAStrongEchoInItsRowAndKeepsAWeakEchoElsewhere) {
  const std::vector<SensorMount> layout = table1_layout(1);
  const PolarGrid grid;
  ControllerParams relative;
  relative.clutter_floor = 0.005;
  relative.clutter_floor_row_fraction = 0.15;
  relative.oa.threshold = 0.01;
  ControllerParams absolute = relative;
  absolute.clutter_floor_row_fraction = 0.0;
  LayeredController rel(layout, grid, relative), abs_only(layout, grid, absolute);
  const int row = grid.nearest_range_index(1.0);
  const int ahead = grid.nearest_azimuth_index(0.0), side = grid.nearest_azimuth_index(1.3);
  // A strong echo far to the side (outside OA) and a cell at 10 % of it dead ahead (inside OA).
  std::vector<float> sidelobe(grid.size(), 0.f);
  sidelobe[grid.index(row, side)] = 1.0f;
  sidelobe[grid.index(row, ahead)] = 0.1f;
  // The same weak cell, alone in its row.
  std::vector<float> weak(grid.size(), 0.f);
  weak[grid.index(row, ahead)] = 0.03f;
  const float* s[1] = {sidelobe.data()};
  const float* w[1] = {weak.data()};
  EXPECT_FALSE(rel.step(s, 0.3, 0.0).oa.active) << "10 % of the row's peak is below 15 %";
  EXPECT_TRUE(abs_only.step(s, 0.3, 0.0).oa.active) << "the absolute floor alone takes the sidelobe";
  const ControllerOutput o = rel.step(w, 0.3, 0.0);
  EXPECT_TRUE(o.oa.active) << "a weak echo alone in its row stays above the floor";
  EXPECT_NEAR(o.oa.sums.peak, 0.03 - 0.005, 1e-6);
}

TEST(RowFloor, CellsReadCoverTheWholeRowsTheRegionsSpan) {
  ControllerParams p;
  p.clutter_floor_row_fraction = 0.15;
  LayeredController c(table1_layout(1), PolarGrid{}, p);
  const std::vector<std::uint32_t> cells = c.cells_read(0);
  const int rows = c.masks(0).region_rows;
  ASSERT_GT(rows, 0);
  const std::uint32_t n = static_cast<std::uint32_t>(rows) * static_cast<std::uint32_t>(c.grid().n_azimuths);
  for (std::uint32_t k = 0; k < n; ++k) ASSERT_TRUE(std::binary_search(cells.begin(), cells.end(), k)) << k;
  ControllerParams bad;
  bad.clutter_floor_row_fraction = 1.0;
  EXPECT_THROW(bad.validate(), InvalidArgument);
}

}  // namespace afnav
