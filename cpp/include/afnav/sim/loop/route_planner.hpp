#pragma once
// Routes on the floor plan for the closed loop's planned guidance: a minimum-cost search
// (Dijkstra, 8-connected) on a cost grid of the static map that Python makes
// (afnav.floors.grid.Grid.costs: infinite where the robot's disc does not fit, rising near
// obstacles so a route keeps to the middle of a passage). A step between neighbouring cells costs
// their mean cost times the step's length [cells], as scikit-image's MCP_Geometric counts it.
#include <vector>

#include <Eigen/Core>

namespace afnav::sim {

struct RouteGrid {
  double x0_m = 0.0, y0_m = 0.0;  // the corner of cell (0, 0) [m]
  double cell_m = 0.05;           // cell size [m], > 0
  int nx = 0, ny = 0;             // columns (x) and rows (y)
  std::vector<double> costs;      // [row * nx + column], > 0, +infinity = blocked; empty = no planning
  bool empty() const { return costs.empty(); }
  void validate() const;          // throws afnav::InvalidArgument naming the field
};

class RoutePlanner {
 public:
  explicit RoutePlanner(RouteGrid grid);  // throws for an invalid grid
  // The route from a to b [m] as cell centres (a and b replace the first and last), or empty when
  // b's cell is blocked, outside the grid, or unreachable. The start cell counts as free (a robot
  // pushed into the inflated margin can still leave it).
  std::vector<Eigen::Vector2d> plan(const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m) const;
  const RouteGrid& grid() const { return g_; }

 private:
  RouteGrid g_;
  bool cell_of(const Eigen::Vector2d& p, int& row, int& col) const;
};

}  // namespace afnav::sim
