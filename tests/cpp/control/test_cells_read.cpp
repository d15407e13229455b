// LayeredController::cells_read: exactly the union of the region masks (ternary_mask of each
// region) and the flow-line cells (flow_line_masks), sorted and unique; a tick on an image that
// keeps only those cells (zero elsewhere) decides exactly as on the full image.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/control/error.hpp"
#include "afnav/control/ternary_mask.hpp"
#include "control/controller/sparse_mask.hpp"
#include "test_controller_scene.hpp"

namespace afnav {
namespace {

// The independent recomputation: a bitmap over the grid from the masks module.
std::vector<std::uint32_t> expected_cells(const LayeredController& c, int j) {
  const PolarGrid& g = c.grid();
  const SensorMount& mount = c.layout()[static_cast<std::size_t>(j)];
  const ControllerRegions regions = c.params().regions();
  Region record;  // the echo memory's: a disc round the robot's centre (when the memory is on)
  record.include = {Disc{c.params().memory.record_radius_m, 0.0, 0.0}};
  const Region* none = &regions.ca;
  const Region* memory = c.params().memory.horizon_s > 0.0 ? &record : none;
  std::vector<char> read(g.size(), 0);
  for (const Region* r : {&regions.ca, &regions.ca_rear, &regions.oa, &regions.rcf, memory}) {
    const TernaryMask m = ternary_mask(*r, mount, g);
    for (std::size_t q = 0; q < g.size(); ++q) read[q] |= m.values[q] != 0;
  }
  std::vector<double> d(static_cast<std::size_t>(c.lateral_distance_count()));
  for (int n = 0; n < c.lateral_distance_count(); ++n) d[static_cast<std::size_t>(n)] = c.lateral_distance_m(n);
  const LineMasks lines = flow_line_masks(mount, g, d.data(), static_cast<int>(d.size()));
  for (std::uint32_t q : lines.cell) read[q] = 1;
  std::vector<std::uint32_t> cells;
  for (std::size_t q = 0; q < g.size(); ++q)
    if (read[q]) cells.push_back(static_cast<std::uint32_t>(q));
  return cells;
}

TEST(CellsRead, EqualsTheUnionOfRegionMasksAndFlowLines) {
  for (int layout : {1, 2, 7, 9, 10}) {
    const LayeredController c(test::table1_layout(layout));
    for (int j = 0; j < c.sensor_count(); ++j) {
      const std::vector<std::uint32_t> cells = c.cells_read(j);
      EXPECT_TRUE(std::is_sorted(cells.begin(), cells.end()));
      EXPECT_TRUE(std::adjacent_find(cells.begin(), cells.end()) == cells.end()) << "unique";
      EXPECT_EQ(cells, expected_cells(c, j)) << "layout " << layout << " sensor " << j;
      EXPECT_LT(cells.size(), c.grid().size() / 4) << "a small part of the image";
      EXPECT_GT(cells.size(), 1000u);
    }
  }
}

TEST(CellsRead, CustomGrid) {
  PolarGrid g;
  g.n_ranges = 401;
  g.n_azimuths = 91;
  const LayeredController c(test::table1_layout(2), g);
  for (int j = 0; j < c.sensor_count(); ++j) {
    const std::vector<std::uint32_t> cells = c.cells_read(j);
    EXPECT_EQ(cells, expected_cells(c, j));
    EXPECT_LT(cells.back(), g.size());
  }
}

TEST(CellsRead, SensorOutOfRangeThrowsNamingIt) {
  const LayeredController c(test::table1_layout(2));
  for (int bad : {-1, 3}) {
    try {
      (void)c.cells_read(bad);
      FAIL() << "no throw for sensor " << bad;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("sensor = " + std::to_string(bad)), std::string::npos) << e.what();
    }
  }
}

TEST(CellsRead, ATickOnlyNeedsThoseCells) {
  const std::vector<SensorMount> layout = test::table1_layout(2);
  std::vector<test::Reflector> scene = test::wall(0.6, 1.0);
  test::append(scene, test::wall(-0.9, 1.0));
  test::append(scene, {{0.7, 0.1, 2.0}, {1.6, -0.3, 1.0}});
  for (double noise : {0.0, 0.002}) {
    const test::Scene full = test::render_scene(layout, PolarGrid{}, scene, noise);
    LayeredController a(layout), b(layout);
    test::Scene kept = full;
    for (int j = 0; j < a.sensor_count(); ++j) {
      std::vector<float> only(kept.scapes[static_cast<std::size_t>(j)].size(), 0.f);
      for (std::uint32_t q : a.cells_read(j)) only[q] = full.scapes[static_cast<std::size_t>(j)][q];
      kept.scapes[static_cast<std::size_t>(j)] = only;
      kept.pointers[static_cast<std::size_t>(j)] = kept.scapes[static_cast<std::size_t>(j)].data();
    }
    for (int tick = 0; tick < 3; ++tick) {
      const ControllerOutput x = a.step(full.data(), 0.3, 0.05), y = b.step(kept.data(), 0.3, 0.05);
      EXPECT_EQ(x.layer, y.layer);
      EXPECT_EQ(x.v_m_s, y.v_m_s);
      EXPECT_EQ(x.omega_rad_s, y.omega_rad_s);
      EXPECT_EQ(x.gamma, y.gamma);
      EXPECT_EQ(x.ca.sums.sum, y.ca.sums.sum);
      EXPECT_EQ(x.oa.sums.sum, y.oa.sums.sum);
      EXPECT_EQ(x.rcf.sums.sum, y.rcf.sums.sum);
    }
  }
}

}  // namespace
}  // namespace afnav
