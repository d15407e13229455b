// Demand-driven rendering: an energyscape computed only at a CellDemand's cells equals the full
// render there (full chain and fast path, noise on, several scenes, layouts and demands, grid
// edges included), is 0 elsewhere, and allocates nothing per call. This translation unit replaces
// the global operator new (for the whole test executable) with one that counts while a flag is set.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <new>
#include <random>

#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/control/error.hpp"
#include "afnav/sim/sonar/cell_demand.hpp"
#include "afnav/sim/sonar/fast_path.hpp"
#include "test_sonar_common.hpp"

#include "../counting_new.hpp"  // this file is the executable's one includer

namespace afnav::sim {
namespace {
using testing::corridor;
using testing::wall;
using testing::at_polar;
using testing::kDeg;

// Random values of either sign over 12 decades (1e-6 .. 1e6): a noise tile row for the kernel tests.
void fill_twelve_decades(std::mt19937& rng, std::vector<float>& values) {
  std::uniform_real_distribution<float> v(-1.0f, 1.0f);
  std::uniform_int_distribution<int> e(-6, 6);
  for (float& f : values) f = v(rng) * std::pow(10.0f, static_cast<float>(e(rng)));
}

// The kernel tests' inputs: two noise tile rows of 181 complex values, for n = 0..40 fresh ones.
constexpr int kTileColumns = 181;
template <typename Body>
void for_random_tile_rows(unsigned seed, Body body) {
  std::mt19937 rng(seed);
  std::vector<float> x(2 * kTileColumns), y(2 * kTileColumns);
  for (int n = 0; n <= 40; ++n) {
    fill_twelve_decades(rng, x);
    fill_twelve_decades(rng, y);
    body(n, x, y, rng);
  }
}

// The definition of a cell's noise from column k of the two tile rows (x, y), into out[0], out[1].
void noise_definition(const std::vector<float>& x, const std::vector<float>& y, std::size_t k, float a1r, float a1i,
                      float a2r, float a2i, float* out) {
  const float xr = x[2 * k], xi = x[2 * k + 1], yr = y[2 * k], yi = y[2 * k + 1];
  out[0] = a1r * xr - a1i * xi + a2r * yr - a2i * yi;
  out[1] = a1r * xi + a1i * xr + a2r * yi + a2i * yr;
}

ErtisSimulator& noisy_sim() {
  static std::unique_ptr<ErtisSimulator> sim = std::make_unique<ErtisSimulator>(testing::default_params(0.01));
  return *sim;
}

SensorMount mount_deg(double alpha_deg, double beta_deg, double l_m) {
  return SensorMount(alpha_deg * kDeg, beta_deg * kDeg, l_m);
}
// Table I layout 2 (front and two sides) and layout 10 (two front corners and a rear sonar).
std::vector<SensorMount> layout2() { return {mount_deg(0, -20, 0.14), mount_deg(90, -10, 0.10), mount_deg(-90, -5, 0.08)}; }
std::vector<SensorMount> layout10() { return {mount_deg(45, -10, 0.06), mount_deg(-45, 10, 0.06), mount_deg(-180, 0, 0.0)}; }

// Reflectors everywhere, including the grid's edges: 0.5 m and 5 m, +-90 deg, and just beyond.
std::vector<PointReflector> edge_and_random_reflectors(std::uint32_t seed) {
  std::vector<PointReflector> r;
  for (double range : {0.49, 0.5, 0.52, 2.0, 4.98, 5.0, 5.02})
    for (double az_deg : {-90.0, -89.0, -45.0, 0.0, 30.0, 89.0, 90.0}) r.push_back(at_polar(range, az_deg * kDeg, 0.8));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ur(0.5, 5.0), ua(-90 * kDeg, 90 * kDeg), us(0.05, 1.0);
  for (int q = 0; q < 60; ++q) r.push_back(at_polar(ur(rng), ua(rng), us(rng)));
  return r;
}

// Cells on every edge of the grid (first and last range row, first and last azimuth column) plus
// random cells and a few short runs.
std::vector<std::uint32_t> edge_cells(const PolarGrid& g, std::uint32_t seed) {
  std::vector<std::uint32_t> c;
  for (int k = 0; k < g.n_azimuths; ++k) {
    c.push_back(static_cast<std::uint32_t>(g.index(0, k)));
    c.push_back(static_cast<std::uint32_t>(g.index(g.n_ranges - 1, k)));
  }
  for (int i = 0; i < g.n_ranges; i += 3) {
    c.push_back(static_cast<std::uint32_t>(g.index(i, 0)));
    c.push_back(static_cast<std::uint32_t>(g.index(i, g.n_azimuths - 1)));
  }
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::uint32_t> cell(0, static_cast<std::uint32_t>(g.size() - 1));
  for (int q = 0; q < 3000; ++q) c.push_back(cell(rng));
  for (int q = 0; q < 40; ++q) {
    const std::uint32_t start = cell(rng);
    for (std::uint32_t t = 0; t < 37 && start + t * g.n_azimuths < g.size(); ++t) c.push_back(start + t * g.n_azimuths);
  }
  return c;
}

struct Comparison {
  double max_diff = 0.0, peak = 0.0;
  std::size_t nonzero_outside = 0;
};

Comparison compare(const std::vector<float>& full, const std::vector<float>& part, const CellDemand& d,
                   const PolarGrid& g) {
  Comparison c;
  for (std::size_t q = 0; q < full.size(); ++q) c.peak = std::max(c.peak, static_cast<double>(full[q]));
  for (int i = 0; i < g.n_ranges; ++i)
    for (int k = 0; k < g.n_azimuths; ++k) {
      const std::size_t q = g.index(i, k);
      if (d.contains(i, k)) c.max_diff = std::max(c.max_diff, std::abs(static_cast<double>(full[q]) - part[q]));
      else c.nonzero_outside += part[q] != 0.0f;
    }
  return c;
}

const char* name(SonarMode m) { return m == SonarMode::full_chain ? "full chain" : "fast path"; }

TEST(CellDemand, IntervalsSpansAndCells) {
  PolarGrid g;
  g.n_ranges = 100;
  g.n_azimuths = 5;
  std::vector<std::uint32_t> cells;
  auto at = [&](int i, int k) { return static_cast<std::uint32_t>(g.index(i, k)); };
  for (int i : {0, 1, 2, 4, 40, 41, 99}) cells.push_back(at(i, 3));
  cells.push_back(at(2, 3));  // a repeat
  cells.push_back(at(50, 0));
  const CellDemand d(g, cells);
  EXPECT_EQ(d.cell_count(), 8u);
  EXPECT_TRUE(d.fits(g));
  EXPECT_EQ(d.intervals_end(1) - d.intervals_begin(1), 0);
  ASSERT_EQ(d.intervals_end(3) - d.intervals_begin(3), 4);
  EXPECT_EQ(d.intervals_begin(3)[0].begin, 0);
  EXPECT_EQ(d.intervals_begin(3)[0].end, 3);
  EXPECT_EQ(d.intervals_begin(3)[1].begin, 4);
  EXPECT_EQ(d.intervals_begin(3)[2].begin, 40);
  EXPECT_EQ(d.intervals_begin(3)[2].end, 42);
  EXPECT_EQ(d.intervals_begin(3)[3].begin, 99);
  // Spans (chunks of CellDemand::kSpanChunkBins = 4 bins): 0..3 and 4 cost no more as one span
  // (2 chunks) than apart; 40..42 and 99 stay apart.
  ASSERT_EQ(d.spans_end(3) - d.spans_begin(3), 3);
  EXPECT_EQ(d.spans_begin(3)[0].end, 5);
  EXPECT_EQ(d.spans_begin(3)[1].begin, 40);
  EXPECT_TRUE(d.contains(41, 3));
  EXPECT_FALSE(d.contains(42, 3));
  EXPECT_TRUE(d.contains(50, 0));
  EXPECT_FALSE(d.contains(50, 4));
  std::vector<std::uint32_t> expected = cells;
  std::sort(expected.begin(), expected.end());
  expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
  EXPECT_EQ(d.cells(), expected);
}

TEST(CellDemand, ColumnsMeetingHoldsEveryColumnWithADemandedCellInTheRange) {
  const PolarGrid g;
  const LayeredController ctrl(layout2(), g);
  const CellDemand d(g, ctrl.cells_read(0));
  std::vector<std::uint64_t> mask(static_cast<std::size_t>(d.mask_words()));
  std::mt19937 rng(12);
  std::uniform_int_distribution<int> first(-5, g.n_ranges), width(0, 20);
  std::size_t set = 0, needed = 0;
  for (int q = 0; q < 300; ++q) {
    const int i0 = first(rng), i1 = i0 + width(rng);
    d.columns_meeting(i0, i1, mask.data());
    for (int k = 0; k < g.n_azimuths; ++k) {
      const bool bit = (mask[static_cast<std::size_t>(k / 64)] >> (k % 64)) & 1u;
      bool has = false;  // truth: a demanded cell of column k in [i0, i1)
      for (int i = std::max(i0, 0); i < std::min(i1, g.n_ranges) && !has; ++i) has = d.contains(i, k);
      if (has) {
        ASSERT_TRUE(bit) << "column " << k << " bins [" << i0 << ", " << i1 << ")";
      }
      set += bit;
      needed += has;
    }
    for (int k = g.n_azimuths; k < 64 * d.mask_words(); ++k)
      ASSERT_FALSE((mask[static_cast<std::size_t>(k / 64)] >> (k % 64)) & 1u) << "bit beyond the grid " << k;
  }
  std::cout << "[measured] columns_meeting: " << set << " columns visited for " << needed << " with demanded cells\n";
  EXPECT_LT(set, 300u * g.n_azimuths);  // a filter, not every column
}

// The compact order the fast path's demand render relies on, against the cells themselves: the
// bin-major order is the sorted flat indices (range * n_azimuths + azimuth).
TEST(CellDemand, BinMajorOrderIsTheSortedCells) {
  const PolarGrid g;
  const LayeredController ctrl(layout2(), g);
  std::vector<CellDemand> demands;
  demands.emplace_back(g, ctrl.cells_read(0));
  demands.emplace_back(g, edge_cells(g, 11));
  demands.emplace_back(g, std::vector<std::uint32_t>{});
  for (const CellDemand& d : demands) {
    const std::vector<std::uint32_t> sorted = d.cells();
    ASSERT_EQ(d.bin_cells_begin(g.n_ranges), sorted.size());
    ASSERT_EQ(d.bin_cells_begin(0), 0u);
    std::vector<std::uint32_t> bin_major;
    for (int i = 0; i < g.n_ranges; ++i) {
      ASSERT_LE(d.bin_cells_begin(i), d.bin_cells_begin(i + 1));
      for (std::uint32_t c = d.bin_cells_begin(i); c < d.bin_cells_begin(i + 1); ++c)
        bin_major.push_back(static_cast<std::uint32_t>(g.index(i, static_cast<int>(d.bin_cell_columns()[c]))));
    }
    EXPECT_EQ(bin_major, sorted);
  }
}

// The runs of consecutive columns (fastpath6: noise and magnitudes by runs) against the bin-major
// order: every cell once, in order, each run maximal and inside one range bin.
TEST(CellDemand, BinRunsAreTheBinMajorCellsInMaximalRuns) {
  const PolarGrid g;
  const LayeredController ctrl(layout2(), g);
  std::vector<CellDemand> demands;
  for (int j = 0; j < 3; ++j) demands.emplace_back(g, ctrl.cells_read(j));
  demands.emplace_back(g, edge_cells(g, 11));
  demands.emplace_back(g, std::vector<std::uint32_t>{});
  std::vector<std::uint32_t> every(g.size());
  for (std::size_t c = 0; c < every.size(); ++c) every[c] = static_cast<std::uint32_t>(c);
  demands.emplace_back(g, every);
  for (const CellDemand& d : demands) {
    ASSERT_EQ(d.bin_runs_begin(0), 0u);
    ASSERT_EQ(d.bin_runs_begin(g.n_ranges), d.run_count());
    std::uint32_t next = 0;
    for (int i = 0; i < g.n_ranges; ++i) {
      ASSERT_LE(d.bin_runs_begin(i), d.bin_runs_begin(i + 1));
      for (std::uint32_t r = d.bin_runs_begin(i); r < d.bin_runs_begin(i + 1); ++r) {
        const CellRun& run = d.bin_runs()[r];
        ASSERT_EQ(run.cell, next);
        ASSERT_GE(run.length, 1u);
        ASSERT_LE(run.cell + run.length, d.bin_cells_begin(i + 1));
        for (std::uint32_t t = 0; t < run.length; ++t) ASSERT_EQ(d.bin_cell_columns()[run.cell + t], run.column + t);
        if (r > d.bin_runs_begin(i)) {  // maximal: the previous run of the bin does not continue into it
          const CellRun& prev = d.bin_runs()[r - 1];
          ASSERT_NE(prev.column + prev.length, run.column);
        }
        next += run.length;
      }
      ASSERT_EQ(next, d.bin_cells_begin(i + 1));
    }
    ASSERT_EQ(next, d.cell_count());
  }
  EXPECT_EQ(demands.back().run_count(), static_cast<std::size_t>(g.n_ranges));  // every cell: one run per bin
}

// The run kernels (AVX2 where the CPU has it) against the scalar definitions, bit for bit: runs of
// 0..40 columns at every start in a row of 181, values over 12 decades.
TEST(DemandRendering, NoiseAndMagnitudeRunKernelsEqualTheirDefinitions) {
  const int na = kTileColumns;
  for_random_tile_rows(9, [&](int n, const std::vector<float>& x, const std::vector<float>& y, std::mt19937& rng) {
    std::uniform_real_distribution<float> v(-1.0f, 1.0f);
    std::vector<CellRun> runs;
    std::uint32_t cells = 5;  // the first run starts at cell 5
    for (int k0 = 0; k0 + n <= na; k0 += n + 1 + (n % 3)) {
      runs.push_back(CellRun{cells, static_cast<std::uint32_t>(k0), static_cast<std::uint32_t>(n)});
      cells += static_cast<std::uint32_t>(n);
    }
    const float a1r = v(rng), a1i = v(rng), a2r = v(rng) * 1e-3f, a2i = v(rng), scale = 3.7f;
    std::vector<float> got(2 * cells + 8, 7.0f), want(got);
    fast_path_noise_runs(runs.data(), runs.data() + runs.size(), x.data(), y.data(), a1r, a1i, a2r, a2i, got.data());
    for (const CellRun& r : runs)
      for (std::uint32_t t = 0; t < r.length; ++t)
        noise_definition(x, y, r.column + t, a1r, a1i, a2r, a2i, &want[2 * (r.cell + t)]);
    ASSERT_EQ(0, std::memcmp(got.data(), want.data(), got.size() * sizeof(float))) << n << " columns per run";
    std::vector<float> row(na, -1.0f), row_want(na, -1.0f);
    fast_path_magnitude_runs(runs.data(), runs.data() + runs.size(), want.data(), scale, row.data());
    for (const CellRun& r : runs)
      for (std::uint32_t t = 0; t < r.length; ++t) {
        const std::size_t c = r.cell + t;
        row_want[r.column + t] = scale * std::sqrt(want[2 * c] * want[2 * c] + want[2 * c + 1] * want[2 * c + 1]);
      }
    ASSERT_EQ(0, std::memcmp(row.data(), row_want.data(), row.size() * sizeof(float))) << n << " columns per run";
  });
}

// The demand render's noise kernel (AVX2 gathers where the CPU has them) against the scalar
// definition, bit for bit: 0..40 cells of random columns (repeats, the row's ends), 12 decades.
TEST(DemandRendering, NoiseCellsKernelEqualsItsDefinition) {
  const int na = kTileColumns;
  for_random_tile_rows(3, [&](int n, const std::vector<float>& x, const std::vector<float>& y, std::mt19937& rng) {
    std::uniform_real_distribution<float> v(-1.0f, 1.0f);
    std::vector<std::uint32_t> col(static_cast<std::size_t>(n) + 3);
    std::uniform_int_distribution<std::uint32_t> k(0, na - 1);
    for (auto& c : col) c = k(rng);
    if (n > 1) col[1] = 0, col[2] = na - 1;
    const float a1r = v(rng), a1i = v(rng), a2r = v(rng) * 1e-3f, a2i = v(rng);
    std::vector<float> got(2 * col.size(), 7.0f), want(got);
    fast_path_noise_cells(col.data(), 3, static_cast<std::uint32_t>(col.size()), x.data(), y.data(), a1r, a1i, a2r,
                          a2i, got.data());
    for (std::size_t c = 3; c < col.size(); ++c) noise_definition(x, y, col[c], a1r, a1i, a2r, a2i, &want[2 * c]);
    for (std::size_t t = 0; t < got.size(); ++t) ASSERT_EQ(got[t], want[t]) << n << " cells, float " << t;
  });
}

TEST(CellDemand, CellOutsideTheGridAndWrongShapeThrowNamingThem) {
  PolarGrid g;
  const std::vector<std::uint32_t> cells = {0, 5, static_cast<std::uint32_t>(g.size())};
  try {
    CellDemand d(g, cells);
    FAIL() << "no throw";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("cells[2] = " + std::to_string(g.size())), std::string::npos) << e.what();
  }
  PolarGrid small = g;
  small.n_ranges = 200;
  const CellDemand d(small, std::vector<std::uint32_t>{1, 2});
  std::vector<float> out(g.size());
  try {
    testing::default_sim().energyscape(nullptr, 0, 0, out.data(), SonarMode::fast_path, &d);
    FAIL() << "no throw";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("200 x 181"), std::string::npos) << e.what();
  }
}

TEST(DemandRendering, EqualsTheFullRenderAtTheDemandedCellsAndIsZeroElsewhere) {
  ErtisSimulator& sim = noisy_sim();
  const PolarGrid& g = sim.grid();
  std::vector<CellDemand> demands;
  std::vector<std::string> what;
  for (int layout = 0; layout < 2; ++layout) {
    const LayeredController ctrl(layout == 0 ? layout2() : layout10(), g);
    for (int j = 0; j < ctrl.sensor_count(); ++j) {
      demands.emplace_back(g, ctrl.cells_read(j));
      what.push_back("controller layout " + std::to_string(layout == 0 ? 2 : 10) + " sensor " + std::to_string(j));
    }
  }
  demands.emplace_back(g, edge_cells(g, 7));
  what.push_back("grid edges and random cells");
  std::vector<std::uint32_t> all(g.size());
  for (std::size_t q = 0; q < all.size(); ++q) all[q] = static_cast<std::uint32_t>(q);
  demands.emplace_back(g, all);
  what.push_back("every cell");
  demands.emplace_back(g, std::vector<std::uint32_t>{});
  what.push_back("no cell");

  const Scene corr = corridor();
  const Pose2D poses[] = {{-0.5, -0.2, 10 * kDeg}, {1.0, 0.6, -35 * kDeg}, {3.2, 0.0, 80 * kDeg}};
  std::vector<float> full(g.size()), part(g.size(), 7.0f);
  double worst_rel = 0.0;
  for (SonarMode mode : {SonarMode::full_chain, SonarMode::fast_path}) {
    for (int scene = 0; scene < 5; ++scene) {
      const std::uint64_t seed = 100 + scene;
      const std::vector<PointReflector> points = edge_and_random_reflectors(static_cast<std::uint32_t>(scene));
      auto render = [&](float* out, const CellDemand* d) {
        if (scene < 3) sim.energyscape(corr, poses[scene], seed, out, mode, d);
        else sim.energyscape(points.data(), points.size(), seed, out, mode, d);
      };
      render(full.data(), nullptr);
      for (std::size_t t = 0; t < demands.size(); ++t) {
        std::fill(part.begin(), part.end(), 7.0f);  // stale content must be overwritten
        render(part.data(), &demands[t]);
        const Comparison c = compare(full, part, demands[t], g);
        ASSERT_GT(c.peak, 0.0);
        EXPECT_LE(c.max_diff, 1e-6 * c.peak) << name(mode) << ", scene " << scene << ", " << what[t];
        EXPECT_EQ(c.nonzero_outside, 0u) << name(mode) << ", scene " << scene << ", " << what[t];
        worst_rel = std::max(worst_rel, c.max_diff / c.peak);
      }
    }
  }
  std::cout << "[measured] demand vs full render: worst max|diff| / peak = " << worst_rel << "\n";
}

TEST(DemandRendering, ControllerDemandIsASmallPartOfTheGrid) {
  const PolarGrid g = noisy_sim().grid();
  const LayeredController ctrl(layout2(), g);
  for (int j = 0; j < ctrl.sensor_count(); ++j) {
    const CellDemand d(g, ctrl.cells_read(j));
    std::cout << "[measured] layout 2 sensor " << j << ": " << d.cell_count() << " cells (" << 100.0 * d.fraction()
              << " %), " << d.interval_count() << " intervals, " << d.span_count() << " spans\n";
    EXPECT_LT(d.fraction(), 0.3);
    EXPECT_GT(d.cell_count(), 0u);
  }
}

TEST(DemandRendering, AllocatesNothingPerCall) {
  ErtisSimulator& sim = noisy_sim();
  const PolarGrid& g = sim.grid();
  const LayeredController ctrl(layout2(), g);
  const CellDemand d(g, ctrl.cells_read(0));
  const Scene corr = corridor();
  const std::vector<PointReflector> points = edge_and_random_reflectors(3);
  std::vector<float> out(g.size());
  for (SonarMode mode : {SonarMode::full_chain, SonarMode::fast_path}) {
    sim.energyscape(corr, Pose2D{-0.5, -0.2, 0.1}, 1, out.data(), mode, &d);  // warm-up
    g_allocations = 0;
    g_counting = true;
    for (int t = 0; t < 3; ++t) {
      sim.energyscape(corr, Pose2D{-0.5 + 0.1 * t, -0.2, 0.1}, 2 + t, out.data(), mode, &d);
      sim.energyscape(points.data(), points.size(), 9 + t, out.data(), mode, &d);
    }
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << name(mode);
  }
}

}  // namespace
}  // namespace afnav::sim
