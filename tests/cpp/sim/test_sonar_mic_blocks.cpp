// The full chain's demand render by microphone blocks (ErtisSimulator::set_mic_blocks, the
// default) against the 32-microphone path it replaces: bit for bit on every cell (demanded cells
// and the zeros elsewhere), with and without noise, for corridor poses, point reflectors at the
// window's ends and the grid's edges, and demands of the layered controller (layouts 2 and 10),
// random and edge cells, every cell and no cell.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <random>

#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/sim/sonar/cell_demand.hpp"
#include "test_sonar_common.hpp"

namespace afnav::sim {
namespace {
using testing::at_polar;
using testing::corridor;
using testing::kDeg;

SensorMount mount_deg(double alpha_deg, double beta_deg, double l_m) {
  return SensorMount(alpha_deg * kDeg, beta_deg * kDeg, l_m);
}

std::vector<PointReflector> points(std::uint32_t seed) {
  std::vector<PointReflector> r;
  for (double range : {0.3, 0.49, 0.5, 2.0, 4.98, 5.0, 5.02, 5.3})
    for (double az_deg : {-90.0, -60.0, -59.0, 0.0, 60.0, 61.0, 90.0}) r.push_back(at_polar(range, az_deg * kDeg, 0.8));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ur(0.4, 5.1), ua(-95 * kDeg, 95 * kDeg), ls(-6.0, 0.0);
  for (int q = 0; q < 300; ++q) r.push_back(at_polar(ur(rng), ua(rng), std::pow(10.0, ls(rng))));
  return r;
}

std::vector<CellDemand> demands(const PolarGrid& g) {
  std::vector<CellDemand> d;
  for (const auto& layout : {std::vector<SensorMount>{mount_deg(0, -20, 0.14), mount_deg(90, -10, 0.10),
                                                      mount_deg(-90, -5, 0.08)},
                             std::vector<SensorMount>{mount_deg(45, -10, 0.06), mount_deg(-45, 10, 0.06),
                                                      mount_deg(-180, 0, 0.0)}}) {
    const LayeredController ctrl(layout, g);
    for (int j = 0; j < ctrl.sensor_count(); ++j) d.emplace_back(g, ctrl.cells_read(j));
  }
  std::vector<std::uint32_t> edge, all;
  for (int k = 0; k < g.n_azimuths; ++k) {
    edge.push_back(static_cast<std::uint32_t>(g.index(0, k)));
    edge.push_back(static_cast<std::uint32_t>(g.index(g.n_ranges - 1, k)));
  }
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::uint32_t> cell(0, static_cast<std::uint32_t>(g.size() - 1));
  for (int q = 0; q < 5000; ++q) edge.push_back(cell(rng));
  for (int q = 0; q < 60; ++q) {  // runs of 1-40 bins in one column
    const std::uint32_t start = cell(rng), len = 1 + cell(rng) % 40;
    for (std::uint32_t t = 0; t < len && start + t * g.n_azimuths < g.size(); ++t) edge.push_back(start + t * g.n_azimuths);
  }
  d.emplace_back(g, edge);
  for (std::uint32_t q = 0; q < g.size(); ++q) all.push_back(q);
  d.emplace_back(g, all);
  d.emplace_back(g, std::vector<std::uint32_t>{});
  return d;
}

// Renders with and without microphone blocks; returns the number of differing bits patterns.
std::size_t differing(ErtisSimulator& sim, const PointReflector* r, std::size_t n, std::uint64_t seed,
                      const CellDemand& d, std::size_t* demanded_nonzero) {
  const std::size_t cells = sim.grid().size();
  std::vector<float> a(cells, 5.0f), b(cells, 5.0f);
  sim.set_mic_blocks(false);
  sim.energyscape(r, n, seed, a.data(), SonarMode::full_chain, &d);
  sim.set_mic_blocks(true);
  EXPECT_TRUE(sim.mic_blocks_used());
  sim.energyscape(r, n, seed, b.data(), SonarMode::full_chain, &d);
  std::size_t diff = 0;
  for (std::size_t q = 0; q < cells; ++q) {
    diff += std::memcmp(&a[q], &b[q], sizeof(float)) != 0;
    *demanded_nonzero += b[q] != 0.0f;
  }
  return diff;
}

void check_all(ErtisSimulator& sim, const char* what) {
  const PolarGrid& g = sim.grid();
  const std::vector<CellDemand> ds = demands(g);
  const Scene corr = corridor();
  std::size_t nonzero = 0, renders = 0;
  for (std::size_t k = 0; k < ds.size(); ++k) {
    for (const Pose2D& pose : {Pose2D{-0.5, -0.2, 0.1}, Pose2D{0.3, 0.1, -0.4}, Pose2D{1.0, 0.0, 1.5}}) {
      const std::vector<PointReflector> r = sim.reflectors(corr, pose);
      EXPECT_EQ(differing(sim, r.data(), r.size(), 11 + k, ds[k], &nonzero), 0u) << what << " corridor, demand " << k;
      ++renders;
    }
    const std::vector<PointReflector> p = points(static_cast<std::uint32_t>(k));
    EXPECT_EQ(differing(sim, p.data(), p.size(), 3 + k, ds[k], &nonzero), 0u) << what << " points, demand " << k;
    EXPECT_EQ(differing(sim, p.data(), 0, 5 + k, ds[k], &nonzero), 0u) << what << " no reflector, demand " << k;
    renders += 2;
  }
  EXPECT_GT(nonzero, 0u);
  std::cout << "[measured] mic blocks (" << what << "): " << renders << " renders bit-identical, " << nonzero
            << " non-zero cells\n";
}

TEST(SonarMicBlocks, BitIdenticalWithNoise) {
  ErtisSimulator sim(testing::default_params(0.01));
  ASSERT_TRUE(sim.mic_blocks_used());
  check_all(sim, "noise 0.01");
}

TEST(SonarMicBlocks, BitIdenticalWithoutNoise) {
  ErtisSimulator sim(testing::default_params(0.0));
  ASSERT_TRUE(sim.mic_blocks_used());
  check_all(sim, "no noise");
}

TEST(SonarMicBlocks, LeavesCellsOutsideTheDemandWhenAsked) {
  ErtisSimulator sim(testing::default_params(0.01));
  const PolarGrid& g = sim.grid();
  const CellDemand d = demands(g).front();
  const std::vector<PointReflector> p = points(1);
  std::vector<float> a(g.size(), 7.0f), b(g.size(), 7.0f);
  sim.set_mic_blocks(false);
  sim.energyscape(p.data(), p.size(), 2, a.data(), SonarMode::full_chain, &d, false);
  sim.set_mic_blocks(true);
  sim.energyscape(p.data(), p.size(), 2, b.data(), SonarMode::full_chain, &d, false);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
  std::size_t kept = 0;
  for (float v : b) kept += v == 7.0f;
  EXPECT_EQ(kept, g.size() - d.cell_count());
}

}  // namespace
}  // namespace afnav::sim

namespace afnav::sim {
namespace {
TEST(SonarMicBlocks, MeasuredTime) {
  // Best of many short batches, the two paths alternated (robust to a neighbour's load).
  ErtisSimulator sim(testing::default_params(0.01));
  const PolarGrid& g = sim.grid();
  const std::vector<CellDemand> ds = demands(g);
  const Scene corr = corridor();
  const std::vector<PointReflector> r = sim.reflectors(corr, Pose2D{-0.5, -0.2, 0.1});
  std::vector<float> out(g.size());
  const char* env = std::getenv("AFNAV_MIC_BLOCKS_REPS");
  const int batches = env ? std::atoi(env) : 5;
  const char* only = std::getenv("AFNAV_MIC_BLOCKS_ONLY");  // "0" or "1": that path only (for a profiler)
  double best[2] = {1e9, 1e9};
  for (int q = 0; q < batches; ++q)
    for (int on = 0; on < 2; ++on) {
      if (only && only[0] - '0' != on) continue;
      sim.set_mic_blocks(on == 1);
      const auto t0 = std::chrono::steady_clock::now();
      for (int k = 0; k < 10; ++k)
        for (int j = 0; j < 3; ++j) sim.energyscape(r.data(), r.size(), k, out.data(), SonarMode::full_chain, &ds[j], false);
      best[on] = std::min(best[on], std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / 30.0);
    }
  std::cout << "[measured] per render, best of " << batches << " x 30 (" << r.size()
            << " reflectors, layout 2 demands): mic blocks off " << best[0] << " ms, on " << best[1] << " ms\n";
}
}  // namespace
}  // namespace afnav::sim
