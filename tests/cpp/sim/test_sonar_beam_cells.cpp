// The demand render's delay-and-sum batches one-bin spans (isolated cells) through sum_beam_cells.
// Truth: the definition (four fma chains per cell, the same as the range-chunked kernel's sums
// for that bin) and the beamformer's whole-grid run, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "afnav/sim/sonar/beam_cells.hpp"
#include "afnav/sim/sonar/beamformer.hpp"
#include "test_sonar_common.hpp"

namespace afnav::sim {
namespace {

TEST(SonarBeamCells, EqualsFourFmaChainsPerCell) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> z(2 * 5000);
  for (float& v : z) v = u(rng) * std::pow(10.0f, 3.0f * u(rng));  // six decades: rounding matters
  const int max_runs = 70;
  std::vector<std::int32_t> off(kBeamCellBatch * max_runs);
  std::vector<float> wdup(kBeamCellBatch * max_runs * 4);
  std::uniform_int_distribution<int> pick(0, 4000);
  for (std::int32_t& o : off) o = pick(rng);
  for (int j = 0; j < kBeamCellBatch * max_runs; ++j) {
    const float wr = u(rng), wi = u(rng);
    wdup[4 * j] = wdup[4 * j + 1] = wr;
    wdup[4 * j + 2] = wdup[4 * j + 3] = wi;
  }
  int checked = 0;
  for (int n_runs : {1, 2, 31, 32, 33, 64, 70})
    for (int count = 1; count <= kBeamCellBatch; ++count) {
      BeamCell cells[kBeamCellBatch];
      for (int k = 0; k < count; ++k)
        cells[k] = {z.data() + 2 * (17 * k), off.data() + k * max_runs, wdup.data() + 4 * k * max_runs};
      float sums[4 * kBeamCellBatch];
      sum_beam_cells(cells, count, n_runs, sums);
      for (int k = 0; k < count; ++k) {
        float ar = 0.0f, ai = 0.0f, br = 0.0f, bi = 0.0f;
        for (int j = 0; j < n_runs; ++j) {
          const float* s = cells[k].z + 2 * cells[k].off[j];
          const float wr = cells[k].wdup[4 * j], wi = cells[k].wdup[4 * j + 2];
          ar = std::fma(wr, s[0], ar);
          ai = std::fma(wr, s[1], ai);
          br = std::fma(wi, s[0], br);
          bi = std::fma(wi, s[1], bi);
        }
        ASSERT_EQ(sums[4 * k], ar) << "runs " << n_runs << " count " << count << " cell " << k;
        ASSERT_EQ(sums[4 * k + 1], ai);
        ASSERT_EQ(sums[4 * k + 2], br);
        ASSERT_EQ(sums[4 * k + 3], bi);
        ++checked;
      }
    }
  EXPECT_EQ(checked, 7 * 10);
}

// Isolated cells everywhere (one-tap and two-tap directions, range-block edges, blocks with 1-9
// of them), next to longer spans: the demand render equals the whole-grid run at every one.
TEST(SonarBeamCells, IsolatedCellsOfADemandEqualTheWholeGridRun) {
  const ErtisParams p = testing::default_params(0.0);
  const PolarGrid& g = p.processing.grid;
  std::vector<double> ranges;
  std::vector<Eigen::Vector3d> dirs;
  for (int i = 0; i < g.n_ranges; ++i) ranges.push_back(g.range_m(i));
  for (int k = 0; k < g.n_azimuths; ++k) dirs.push_back(steering_vector(g.azimuth_rad(k), 0.0));
  Beamformer bf(p.array, p.medium.speed_of_sound_m_s, p.call.fs_hz, ranges, dirs, p.processing.range_block_bins,
                41000.0, p.processing.steering, p.processing.single_tap_max_abs_azimuth_rad);
  ASSERT_LT(bf.taps(g.n_azimuths / 2), bf.taps(0));  // both kinds of direction are met
  std::mt19937 rng(5);
  std::normal_distribution<float> n01(0.0f, 1.0f);
  for (int m = 0; m < bf.n_mics(); ++m)
    for (int t = 0; t < bf.window_length(); ++t) bf.channel(m)[t] = {n01(rng), n01(rng)};
  std::vector<float> whole(g.size());
  bf.run(1.5f, whole.data());

  std::vector<std::uint32_t> cells;
  const int block = p.processing.range_block_bins;
  std::uniform_int_distribution<int> bin(0, g.n_ranges - 1);
  for (int k = 0; k < g.n_azimuths; ++k) {
    const int isolated = k % 10;  // 0 .. 9 per column, spread over the range
    for (int q = 0; q < isolated; ++q) cells.push_back(static_cast<std::uint32_t>(bin(rng) / 3 * 3) * g.n_azimuths + k);
    for (int e : {block - 1, block, 2 * block - 1, g.n_ranges - 1})  // range-block edges
      if (k % 3 == 0) cells.push_back(static_cast<std::uint32_t>(e) * g.n_azimuths + k);
    if (k % 4 == 0)  // a longer span too
      for (int i = 400; i < 420; ++i) cells.push_back(static_cast<std::uint32_t>(i) * g.n_azimuths + k);
  }
  const CellDemand demand(g, cells);
  std::vector<float> part(g.size(), -1.0f);
  bf.run(1.5f, part.data(), demand);
  int equal = 0;
  for (int i = 0; i < g.n_ranges; ++i)
    for (int k = 0; k < g.n_azimuths; ++k) {
      const std::size_t idx = g.index(i, k);
      if (demand.contains(i, k)) {
        ASSERT_EQ(part[idx], whole[idx]) << "range " << i << " azimuth " << k;
        ++equal;
      } else {
        ASSERT_EQ(part[idx], 0.0f) << "range " << i << " azimuth " << k;
      }
    }
  EXPECT_EQ(static_cast<std::size_t>(equal), demand.cell_count());
}

}  // namespace
}  // namespace afnav::sim
