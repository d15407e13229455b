// Regions become ternary masks in every Table I sensor's grid: cells land with the right value, and
// a lateral line's mask is the set of cells on its flow line.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "afnav/control/error.hpp"
#include "afnav/control/flow.hpp"
#include "afnav/control/ternary_mask.hpp"
#include "table1.hpp"

namespace afnav {
namespace {

// Robot-frame point of a sensor polar coordinate, written out independently of SensorMount.
Eigen::Vector2d robot_point(const SensorMount& m, double r, double theta) {
  const double a = m.alpha_rad + m.beta_rad + theta;
  return {m.l_m * std::cos(m.alpha_rad) + r * std::cos(a), m.l_m * std::sin(m.alpha_rad) + r * std::sin(a)};
}

int expected_side(double y) { return y >= 0.0 ? 1 : -1; }

// A coarse grid keeps the suite quick; the mask code does not depend on the grid's size.
PolarGrid test_grid() {
  PolarGrid g;
  g.n_ranges = 226;  // 2 cm bins
  g.n_azimuths = 91;  // 2 degree bins
  return g;
}

struct Case {
  const char* name;
  Region region;
  // Independent truth of membership, in plain formulas.
  bool (*inside)(double x, double y);
};

std::vector<Case> cases() {
  std::vector<Case> c;
  c.push_back({"disc", Region{{Disc{0.8, 0.0, 0.0}}, {}}, [](double x, double y) { return x * x + y * y <= 0.64; }});
  c.push_back({"offset disc", Region{{Disc{0.5, 1.0, -0.3}}, {}},
               [](double x, double y) { return (x - 1.0) * (x - 1.0) + (y + 0.3) * (y + 0.3) <= 0.25; }});
  c.push_back({"rectangle", Region{{Rectangle{0.2, 2.5, 0.3, 1.2}}, {}},
               [](double x, double y) { return x >= 0.2 && x <= 2.5 && y >= 0.3 && y <= 1.2; }});
  c.push_back({"trapezoid", Region{{Trapezoid{0.2, 1.5, 0.25, 0.6, 0.0}}, {}}, [](double x, double y) {
                 if (x < 0.2 || x > 1.5) return false;
                 return std::abs(y) <= 0.25 + (x - 0.2) / 1.3 * 0.35;
               }});
  c.push_back({"sector", Region{{Sector{-0.4, 0.9, 0.5, 2.0}}, {}}, [](double x, double y) {
                 const double rho = std::hypot(x, y), b = std::atan2(y, x);
                 return rho >= 0.5 && rho <= 2.0 && b >= -0.4 && b <= 0.9;
               }});
  c.push_back({"rear sector", Region{{Sector{2.5, M_PI, 0.0, 1.5}}, {}}, [](double x, double y) {
                 const double rho = std::hypot(x, y), b = std::atan2(y, x);
                 return rho <= 1.5 && b >= 2.5;
               }});
  c.push_back({"trapezoid minus disc", Region{{Trapezoid{0.0, 1.6, 0.3, 0.3, 0.0}}, {Disc{0.6, 0.0, 0.0}}},
               [](double x, double y) { return x >= 0.0 && x <= 1.6 && std::abs(y) <= 0.3 && x * x + y * y > 0.36; }});
  c.push_back({"band line", Region{{LateralLine{-0.7, 0.1}}, {}},
               [](double, double y) { return std::abs(y + 0.7) <= 0.05; }});
  return c;
}

TEST(TernaryMask, EveryCellMatchesIndependentGeometryForEveryTable1Sensor) {
  const PolarGrid grid = test_grid();
  for (const SensorMount& m : test::table1_sensors()) {
    for (const Case& c : cases()) {
      const TernaryMask mask = ternary_mask(c.region, m, grid);
      int inside = 0;
      for (int i = 0; i < grid.n_ranges; ++i) {
        for (int k = 0; k < grid.n_azimuths; ++k) {
          const Eigen::Vector2d p = robot_point(m, grid.r_min_m + i * (grid.r_max_m - grid.r_min_m) / (grid.n_ranges - 1),
                                                grid.az_min_rad + k * M_PI / (grid.n_azimuths - 1));
          // Skip cells within 1e-9 m of a boundary, where rounding may decide either way.
          bool near_boundary = false;
          for (double dx : {-1e-9, 1e-9})
            for (double dy : {-1e-9, 1e-9})
              near_boundary |= c.inside(p.x() + dx, p.y() + dy) != c.inside(p.x(), p.y());
          if (near_boundary) continue;
          const bool in = c.inside(p.x(), p.y());
          const int want = in ? expected_side(p.y()) : 0;
          // Band lines also own the nearest cell of the exact line, checked in the next test.
          if (std::string(c.name) == "band line" && !in) continue;
          ASSERT_EQ(mask.at(i, k), want) << c.name << " cell (" << i << "," << k << ") at (" << p.x() << ", "
                                         << p.y() << ") sensor alpha " << m.alpha_rad << " beta " << m.beta_rad;
          inside += in;
        }
      }
      (void)inside;
    }
  }
}

TEST(TernaryMask, PointsPlacedInsideOrOutsideLandInTheRightCell) {
  const PolarGrid grid;  // the full 1181 x 181 grid
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-3.0, 3.0), uy(-3.0, 3.0);
  const Region disc{{Disc{1.2}}, {}};
  const Region rect{{Rectangle{0.3, 2.0, -1.0, -0.2}}, {}};
  for (const SensorMount& m : test::table1_sensors()) {
    const TernaryMask dm = ternary_mask(disc, m, grid);
    const TernaryMask rm = ternary_mask(rect, m, grid);
    int tested = 0;
    while (tested < 200) {
      const Eigen::Vector2d p(ux(rng), uy(rng));
      const Eigen::Vector2d s = m.to_sensor(p);
      const double r = s.norm(), th = std::atan2(s.y(), s.x());
      const int i = grid.nearest_range_index(r), k = grid.nearest_azimuth_index(th);
      if (i < 0 || k < 0) continue;  // not in this sensor's image
      // Keep a margin larger than half a cell (<= 5 m * 0.5 deg = 4.4 cm) from every boundary.
      const double rho = p.norm();
      if (std::abs(rho - 1.2) < 0.05) continue;
      const bool in_rect = p.x() > 0.35 && p.x() < 1.95 && p.y() > -0.95 && p.y() < -0.25;
      const bool out_rect = p.x() < 0.25 || p.x() > 2.05 || p.y() < -1.05 || p.y() > -0.15;
      if (std::abs(p.y()) < 0.05) continue;
      EXPECT_EQ(dm.at(i, k), rho < 1.2 ? expected_side(p.y()) : 0) << p.transpose();
      if (in_rect) {
        EXPECT_EQ(rm.at(i, k), -1) << p.transpose();
      }
      if (out_rect) {
        EXPECT_EQ(rm.at(i, k), 0) << p.transpose();
      }
      ++tested;
    }
  }
}

TEST(TernaryMask, LateralLineMaskIsTheSetOfCellsOnItsFlowLine) {
  const PolarGrid grid;
  for (const SensorMount& m : test::table1_sensors()) {
    for (double d : {-1.5, -0.6, 0.45, 1.0}) {
      const TernaryMask mask = ternary_mask(Region{{LateralLine{d, 0.0}}, {}}, m, grid);
      const double c = d - m.l_m * std::sin(m.alpha_rad);  // invariant of the line y = d
      std::size_t expected = 0;
      for (int k = 0; k < grid.n_azimuths; ++k) {
        const double th = grid.azimuth_rad(k);
        const double s = std::sin(th + m.alpha_rad + m.beta_rad);
        const double r = std::abs(s) > 1e-12 ? c / s : -1.0;
        const int want_i = (r >= grid.r_min_m && r <= grid.r_max_m) ? grid.nearest_range_index(r) : -1;
        for (int i = 0; i < grid.n_ranges; ++i) {
          const int want = (i == want_i) ? (d >= 0 ? 1 : -1) : 0;
          ASSERT_EQ(mask.at(i, k), want) << "d " << d << " az " << k << " range " << i;
        }
        expected += want_i >= 0;
      }
      EXPECT_EQ(mask.count_nonzero(), expected);
    }
  }
}

TEST(TernaryMask, RejectsBadInput) {
  const SensorMount m(0.0, 0.0, 0.1);
  EXPECT_THROW(ternary_mask(Region{}, m, PolarGrid{}), InvalidArgument);
  EXPECT_THROW(ternary_mask(Region{{Disc{-1.0}}, {}}, m, PolarGrid{}), InvalidArgument);
  PolarGrid g;
  g.r_min_m = 5.0;
  g.r_max_m = 0.5;
  try {
    g.validate();
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("r_max_m = 0.5"), std::string::npos) << e.what();
  }
  g = PolarGrid{};
  g.n_azimuths = 0;
  EXPECT_THROW(g.validate(), InvalidArgument);
  EXPECT_THROW(ternary_mask(Region{{Disc{1.0}}, {}}, m, g), InvalidArgument);
}

}  // namespace
}  // namespace afnav
