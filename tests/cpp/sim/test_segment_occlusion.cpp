// first_blocking_segment (the reflector extraction's occlusion test, four segments at a time)
// against the one-segment test it replaces: the same lowest blocking index for every point, skips
// honoured, on random walls, targets on the walls and their ends, degenerate and NaN segments.
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "afnav/sim/sonar/ray_cast.hpp"
#include "afnav/sim/sonar/segment_occlusion.hpp"

namespace afnav::sim {
namespace {

int first_blocking_one_by_one(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b,
                              const Eigen::Vector2d& p, int skip_a, int skip_b, double t_max) {
  for (int i = 0; i < static_cast<int>(a.size()); ++i)
    if (i != skip_a && i != skip_b && ray_from_origin_hits_before(p, a[i], b[i], t_max)) return i;
  return -1;
}

TEST(SegmentOcclusion, SameLowestBlockerAsTheOneSegmentTest) {
  const double t_max = 1.0 - 1e-9, nan = std::numeric_limits<double>::quiet_NaN();
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-6.0, 6.0), unit(0.0, 1.0);
  long checked = 0, blocked = 0;
  for (int scene = 0; scene < 400; ++scene) {
    const int n = scene % 23;  // 0..22 segments: every remainder of the lanes
    std::vector<Eigen::Vector2d> a(n), b(n);
    for (int i = 0; i < n; ++i) a[i] = {u(rng), u(rng)}, b[i] = {u(rng), u(rng)};
    if (n > 3) {
      b[1] = a[1];                                      // zero length
      a[2] = {1.0, 0.0}, b[2] = {3.0, 0.0};             // along the x axis (parallel to targets on it)
      if (scene % 5 == 0) a[3] = {nan, 1.0};            // NaN
    }
    std::vector<double> ax, ay, ex, ey;
    const std::size_t padded = static_cast<std::size_t>((n + kSegmentLanes - 1) / kSegmentLanes * kSegmentLanes);
    ax.assign(padded, 0.0), ay.assign(padded, 0.0), ex.assign(padded, 0.0), ey.assign(padded, 0.0);
    for (int i = 0; i < n; ++i)
      ax[i] = a[i].x(), ay[i] = a[i].y(), ex[i] = b[i].x() - a[i].x(), ey[i] = b[i].y() - a[i].y();
    std::vector<Eigen::Vector2d> targets;
    for (int q = 0; q < 300; ++q) targets.push_back({u(rng), u(rng)});
    for (int i = 0; i < n; ++i) {  // on the segments, their ends, just beyond
      const double s = unit(rng);
      targets.push_back(a[i] + s * (b[i] - a[i]));
      targets.push_back((a[i] + s * (b[i] - a[i])) * (1.0 + 1e-12));
      targets.push_back(a[i]);
      targets.push_back(b[i]);
    }
    targets.push_back({2.0, 0.0});
    targets.push_back({0.0, 0.0});
    targets.push_back({nan, 1.0});
    for (const Eigen::Vector2d& p : targets) {
      const int skip_a = n > 0 ? static_cast<int>(rng() % (n + 1)) - 1 : -1;
      const int skip_b = n > 0 ? static_cast<int>(rng() % (n + 1)) - 1 : -1;
      const int want = first_blocking_one_by_one(a, b, p, skip_a, skip_b, t_max);
      ASSERT_EQ(first_blocking_segment(ax.data(), ay.data(), ex.data(), ey.data(), n, p.x(), p.y(), skip_a, skip_b,
                                       t_max),
                want)
          << "scene " << scene << ", p = " << p.transpose();
      ++checked;
      blocked += want >= 0;
    }
  }
  EXPECT_GT(blocked, 10000);  // both answers are exercised
  EXPECT_GT(checked - blocked, 10000);
}

}  // namespace
}  // namespace afnav::sim
