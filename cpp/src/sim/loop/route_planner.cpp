#include "afnav/sim/loop/route_planner.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <string>
#include <utility>

#include "afnav/control/error.hpp"

namespace afnav::sim {

void RouteGrid::validate() const {
  require_finite("RouteGrid", "x0_m", x0_m);
  require_finite("RouteGrid", "y0_m", y0_m);
  require_positive("RouteGrid", "cell_m", cell_m);
  if (nx < 1) fail_argument("RouteGrid", "nx", nx, "must be >= 1");
  if (ny < 1) fail_argument("RouteGrid", "ny", ny, "must be >= 1");
  if (costs.size() != static_cast<std::size_t>(nx) * ny)
    fail_argument("RouteGrid", "costs.size()", costs.size(), "must be nx * ny = " + std::to_string(nx * ny));
  for (std::size_t i = 0; i < costs.size(); ++i)
    if (!(costs[i] > 0.0)) fail_argument("RouteGrid", "costs[" + std::to_string(i) + "]", costs[i], "must be > 0");
}

RoutePlanner::RoutePlanner(RouteGrid grid) : g_(std::move(grid)) { g_.validate(); }

bool RoutePlanner::cell_of(const Eigen::Vector2d& p, int& row, int& col) const {
  if (!p.allFinite()) return false;
  col = static_cast<int>(std::floor((p.x() - g_.x0_m) / g_.cell_m));
  row = static_cast<int>(std::floor((p.y() - g_.y0_m) / g_.cell_m));
  return row >= 0 && row < g_.ny && col >= 0 && col < g_.nx;
}

std::vector<Eigen::Vector2d> RoutePlanner::plan(const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m) const {
  int ra, ca, rb, cb;
  if (!cell_of(a_m, ra, ca) || !cell_of(b_m, rb, cb)) return {};
  const int n = g_.nx * g_.ny, start = ra * g_.nx + ca, goal = rb * g_.nx + cb;
  if (!std::isfinite(g_.costs[goal])) return {};
  auto cost = [&](int i) { return i == start ? 1.0 : g_.costs[i]; };
  std::vector<double> dist(static_cast<std::size_t>(n), INFINITY);
  std::vector<int> from(static_cast<std::size_t>(n), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[start] = 0.0;
  open.push({0.0, start});
  static constexpr int kDr[8] = {-1, -1, -1, 0, 0, 1, 1, 1}, kDc[8] = {-1, 0, 1, -1, 1, -1, 0, 1};
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    if (i == goal) break;
    const int r = i / g_.nx, c = i % g_.nx;
    for (int k = 0; k < 8; ++k) {
      const int r2 = r + kDr[k], c2 = c + kDc[k];
      if (r2 < 0 || r2 >= g_.ny || c2 < 0 || c2 >= g_.nx) continue;
      const int j = r2 * g_.nx + c2;
      if (!std::isfinite(cost(j))) continue;
      const double step = (kDr[k] != 0 && kDc[k] != 0) ? std::sqrt(2.0) : 1.0;
      const double nd = d + 0.5 * (cost(i) + cost(j)) * step;
      if (nd < dist[j]) {
        dist[j] = nd;
        from[j] = i;
        open.push({nd, j});
      }
    }
  }
  if (!std::isfinite(dist[goal])) return {};
  std::vector<Eigen::Vector2d> route;
  for (int i = goal; i != -1; i = from[i])
    route.emplace_back(g_.x0_m + (i % g_.nx + 0.5) * g_.cell_m, g_.y0_m + (i / g_.nx + 0.5) * g_.cell_m);
  std::reverse(route.begin(), route.end());
  route.front() = a_m;
  route.push_back(b_m);
  if (route.size() > 2) route.erase(route.end() - 2);  // b replaces its cell's centre
  // Drop points that coincide with the one before (a or b at their cell's centre).
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : route)
    if (out.empty() || (p - out.back()).norm() > 1e-9) out.push_back(p);
  if (out.size() < 2) return {};  // a and b coincide: nothing to follow
  return out;
}

}  // namespace afnav::sim
