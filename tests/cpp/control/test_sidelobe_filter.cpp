// The echo memory's sidelobe ghost test (sidelobe_filter.hpp) on hand-built images and a hand-built
// envelope: G = 0 inside the main lobe (|du| < 0.2), 0.1 for 0.2 <= |du| < 1, 0.3 beyond; the
// bounds follow from it by hand (margin x G x the strong cell), and the memory records a column's
// first cell above its bound instead of the sidelobe in front of it, and none of a main lobe's
// azimuth spread.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/control/controller/params.hpp"
#include "afnav/control/error.hpp"
#include "control/controller/echo_memory.hpp"
#include "control/controller/echo_recorder.hpp"
#include "control/controller/sidelobe_filter.hpp"
#include "test_controller_scene.hpp"
#include "test_run_masks.hpp"

namespace afnav {
namespace {

constexpr double kDu = 0.01;
static_assert(kDu == kSidelobeEnvelopeStep, "the controller's envelope step");

std::vector<float> step_envelope() {
  std::vector<float> g(401);
  for (int j = 0; j < 401; ++j) {
    const double du = std::abs((j - 200) * kDu);
    g[static_cast<std::size_t>(j)] = du < 0.2 - 1e-9 ? 0.f : (du < 1.0 - 1e-9 ? 0.1f : 0.3f);
  }
  return g;
}

// The default grid: 181 azimuths at 1 deg from -90 deg (column 90 = boresight, u = 0), range step
// 3.8 mm, so a 3 cm window is 8 rows (bands of 8 rows; a cell sees the strong cells of its band and
// the two next to it).
int column_at_deg(const PolarGrid& g, double deg) { return g.nearest_azimuth_index(deg * M_PI / 180.0); }

TEST(SidelobeFilter, BoundIsMarginTimesEnvelopeTimesTheStrongCellsNearItsRange) {
  const PolarGrid g;
  const int n_az = g.n_azimuths;
  std::vector<float> img(g.size(), 0.f);
  const int row = 40, centre = column_at_deg(g, 0.0);
  img[g.index(row, centre)] = 2.0f;
  SidelobeFilter f(step_envelope(), kDu, g, 0.03, 1.5);
  ASSERT_TRUE(f.enabled());
  const RunMask mask = testing::whole_rows(300, n_az);
  f.begin(mask, img.data(), 1000.f, 0.1f);
  // sin(30 deg) = 0.5: G = 0.1, so 1.5 x 0.1 x 2 = 0.3; sin(-90 deg) = -1: G = 0.3, 0.9.
  EXPECT_NEAR(f.bound(row, column_at_deg(g, 30.0)), 0.3f, 1e-6);
  EXPECT_NEAR(f.bound(row, column_at_deg(g, -90.0)), 0.9f, 1e-6);
  // The main lobe (sin 5 deg = 0.087 < 0.2) is the echo itself: no bound.
  EXPECT_EQ(f.bound(row, column_at_deg(g, 5.0)), 0.f);
  // Rows of the same and the next band see it; three bands away (24 rows, 9 cm) nothing does.
  EXPECT_NEAR(f.bound(row + 7, column_at_deg(g, 30.0)), 0.3f, 1e-6);
  EXPECT_EQ(f.bound(row + 24, column_at_deg(g, 30.0)), 0.f);
  EXPECT_EQ(f.bound(row - 24, column_at_deg(g, 30.0)), 0.f);

  // A cell below min_ghost / (margin x max G) = 0.1 / 0.45 = 0.22 is no source at all.
  std::vector<float> weak(g.size(), 0.f);
  weak[g.index(row, centre)] = 0.2f;
  f.begin(mask, weak.data(), 1000.f, 0.1f);
  EXPECT_EQ(f.bound(row, column_at_deg(g, -90.0)), 0.f);
  weak[g.index(row, centre)] = 0.25f;
  f.begin(mask, weak.data(), 1000.f, 0.1f);
  EXPECT_NEAR(f.bound(row, column_at_deg(g, -90.0)), 1.5f * 0.3f * 0.25f, 1e-6);

  // A second, weaker strong cell at 60 deg two rows on: at -90 deg the larger of 0.3 x 2 (du = -1)
  // and 0.3 x 1 (du = -1.87) decides.
  img[g.index(row + 2, column_at_deg(g, 60.0))] = 1.0f;
  f.begin(mask, img.data(), 1000.f, 0.1f);
  EXPECT_NEAR(f.bound(row, column_at_deg(g, -90.0)), 0.9f, 1e-6);
  // At 30 deg: 0.1 x 2 from the centre (du 0.5), 0.1 x 1 from 60 deg (du -0.37): 0.3.
  EXPECT_NEAR(f.bound(row, column_at_deg(g, 30.0)), 0.3f, 1e-6);
  // At 5 deg: inside the centre's main lobe, du = 0.087 - 0.866 from 60 deg: G 0.1 x 1 x 1.5.
  EXPECT_NEAR(f.bound(row, column_at_deg(g, 5.0)), 0.15f, 1e-6);

  // A new image forgets the last one's strong cells.
  std::fill(img.begin(), img.end(), 0.f);
  f.begin(mask, img.data(), 1000.f, 0.1f);
  EXPECT_EQ(f.bound(row, column_at_deg(g, -90.0)), 0.f);
  // NaN and +inf are sanitised as the regions read them (0 and the cap).
  img[g.index(row, centre)] = std::numeric_limits<float>::quiet_NaN();
  img[g.index(row, column_at_deg(g, 60.0))] = std::numeric_limits<float>::infinity();
  f.begin(mask, img.data(), 10.f, 0.1f);
  EXPECT_NEAR(f.bound(row, column_at_deg(g, -30.0)), 1.5f * 0.3f * 10.f, 1e-5);  // du = -1.37 from 60 deg

  // No envelope, or only zeros: off.
  EXPECT_FALSE(SidelobeFilter(std::vector<float>{}, kDu, g, 0.03, 1.5).enabled());
  EXPECT_FALSE(SidelobeFilter(std::vector<float>(401, 0.f), kDu, g, 0.03, 1.5).enabled());
}

using Cells = std::vector<std::pair<int, int>>;  // (column, row), sorted

// The cells the recorder takes from `img` (the first 300 rows of the default grid, a sensor at the
// robot's centre) with clutter floor 0, T_OA 0.05 and the ghost test at `margin` (0: off).
Cells recorded_cells(const std::vector<float>& img, double margin) {
  const PolarGrid g;
  ControllerParams params;
  params.clutter_floor = 0.0;
  params.oa.threshold = 0.05;
  params.memory.sidelobe_envelope = step_envelope();
  params.memory.ghost_margin = margin;
  EchoRecorder recorder(g, params);
  EchoMemory memory{EchoMemoryParams{}};
  recorder.record(testing::whole_rows(300, g.n_azimuths), SensorMount(0.0, 0.0, 0.0), img.data(), memory);
  Cells out;
  for (const RememberedEcho& e : memory.echoes()) {
    const int k = g.nearest_azimuth_index(std::atan2(e.position_m.y(), e.position_m.x()));
    out.emplace_back(k, g.nearest_range_index(e.position_m.norm()));
    EXPECT_EQ(recorder.first_rows()[k], out.back().second) << "first_rows() names the row recorded";
  }
  std::sort(out.begin(), out.end());
  return out;
}

// EchoRecorder with the ghost test: a strong echo (2.0) at boresight; in the column at 30 deg
// a sidelobe of it (0.25 < 0.3) one row on, and an echo of its own (0.2) 80 rows (30 cm) farther;
// at 60 deg an echo (0.35 > 0.3) in the strong echo's row. Off: column 30 deg is recorded at the
// sidelobe's range. On: at its own echo's range; 60 deg and the strong echo are kept.
TEST(SidelobeFilter, MemoryRecordsTheFirstCellAboveTheSidelobesInItsColumn) {
  const PolarGrid g;
  std::vector<float> img(g.size(), 0.f);
  const int row = 40, c0 = column_at_deg(g, 0.0), c30 = column_at_deg(g, 30.0), c60 = column_at_deg(g, 60.0);
  img[g.index(row, c0)] = 2.0f;
  img[g.index(row + 1, c30)] = 0.25f;
  img[g.index(row + 80, c30)] = 0.2f;
  img[g.index(row, c60)] = 0.35f;
  auto recorded = [&](double margin) { return recorded_cells(img, margin); };
  using V = Cells;
  EXPECT_EQ(recorded(0.0), (V{{c0, row}, {c30, row + 1}, {c60, row}}));
  EXPECT_EQ(recorded(1.5), (V{{c0, row}, {c30, row + 80}, {c60, row}}));
  // Margin 1: the sidelobe bound is 0.2 at 30 deg, so the 0.25 cell counts as an echo again.
  EXPECT_EQ(recorded(1.0), (V{{c0, row}, {c30, row + 1}, {c60, row}}));
}

// The main lobe (|du| < 0.2 here): a strong echo (2.0) at boresight, spread into its row as a lobe
// falling off linearly to 0 at 12 columns (12 deg) either side; the column at +5 deg has an echo of
// its own (0.3) 80 rows farther, and the column at 25 deg (du = 0.42 from boresight, its main lobe
// reaching in to 13.5 deg) an echo (0.5 > the sidelobe bound 1.5 x 0.1 x 2.0) in the strong echo's
// row. With the ghost test, the lobe's cells are the strong echo's azimuth spread, not echoes: of
// columns -11..11 deg only boresight and +5 deg (at its own echo's range) record, and 25 deg
// records its cell. Off, every column records its first cell.
TEST(SidelobeFilter, MemoryRecordsNoCellOfAMainLobesSpread) {
  const PolarGrid g;
  std::vector<float> img(g.size(), 0.f);
  const int row = 40, c0 = column_at_deg(g, 0.0), c5 = column_at_deg(g, 5.0), c25 = column_at_deg(g, 25.0);
  for (int k = -11; k <= 11; ++k) img[g.index(row, c0 + k)] = 2.0f * (1.0f - std::abs(k) / 12.0f);
  img[g.index(row + 80, c5)] = 0.3f;
  img[g.index(row, c25)] = 0.5f;
  auto recorded = [&](double margin) { return recorded_cells(img, margin); };
  using V = Cells;
  EXPECT_EQ(recorded(1.5), (V{{c0, row}, {c5, row + 80}, {c25, row}}));
  V every;
  for (int k = -11; k <= 11; ++k) every.emplace_back(c0 + k, row);
  every.emplace_back(c25, row);
  EXPECT_EQ(recorded(0.0), every);
}

TEST(SidelobeFilter, ParamsRejectAMalformedEnvelope) {
  EchoMemoryParams ok;
  ok.sidelobe_envelope = step_envelope();
  ok.ghost_margin = 1.5;
  EXPECT_NO_THROW(ok.validate());
  auto throws = [](auto edit) {
    EchoMemoryParams p;
    p.sidelobe_envelope = step_envelope();
    edit(p);
    EXPECT_THROW(p.validate(), InvalidArgument);
  };
  throws([](EchoMemoryParams& p) { p.sidelobe_envelope.push_back(0.1f); });  // even length
  throws([](EchoMemoryParams& p) { p.sidelobe_envelope[7] = std::numeric_limits<float>::quiet_NaN(); });
  throws([](EchoMemoryParams& p) { p.sidelobe_envelope[7] = 3.f; });
  throws([](EchoMemoryParams& p) { p.sidelobe_envelope[7] = -0.1f; });
  throws([](EchoMemoryParams& p) { p.ghost_margin = -1.0; });
  try {
    EchoMemoryParams p;
    p.sidelobe_envelope = step_envelope();
    p.sidelobe_envelope[7] = 3.f;
    p.validate();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("sidelobe_envelope[7]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace afnav
