#pragma once
// Hand-built truth for the controller tests: the paper's Table I layouts, and energyscapes made of
// Gaussian blobs at the (r, theta) of point reflectors placed in the robot frame (1/R^2 amplitude:
// a reflector of strength 1 at 1 m peaks at 1.0). Independent of the sonar simulator.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "afnav/control/polar_grid.hpp"
#include "afnav/control/sensor_mount.hpp"
#include "table1.hpp"

namespace afnav::test {

inline double deg(double d) { return d * M_PI / 180.0; }

// Table I of the paper, layouts 1..10 (table1.hpp).
inline std::vector<SensorMount> table1_layout(int n) { return table1_layouts().at(static_cast<std::size_t>(n - 1)); }

struct Reflector {
  double x_m = 0.0;       // robot frame [m]
  double y_m = 0.0;
  double strength = 1.0;  // amplitude at 1 m
};

struct BlobShape {
  double sigma_r_m = 0.015;          // range spread of a point's image [m]
  double sigma_theta_rad = deg(2.0);  // azimuth spread [rad]
};

// A wall y = d_m from x0 to x1, one reflector every spacing_m.
inline std::vector<Reflector> wall(double d_m, double strength, double x0_m = -3.0, double x1_m = 5.5,
                                   double spacing_m = 0.02) {
  std::vector<Reflector> w;
  for (double x = x0_m; x <= x1_m + 1e-9; x += spacing_m) w.push_back({x, d_m, strength});
  return w;
}

inline void append(std::vector<Reflector>& to, const std::vector<Reflector>& more) {
  to.insert(to.end(), more.begin(), more.end());
}

// One sensor's energyscape [range, azimuth]: the blobs of every reflector it sees (|theta| <= 90 deg)
// plus, if noise_floor > 0, uniform noise in [0, 2 noise_floor].
inline std::vector<float> render(const SensorMount& mount, const PolarGrid& grid,
                                 const std::vector<Reflector>& reflectors, const BlobShape& shape = {},
                                 double noise_floor = 0.0, std::uint32_t seed = 1) {
  std::vector<float> e(grid.size(), 0.f);
  if (noise_floor > 0.0) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.f, static_cast<float>(2.0 * noise_floor));
    for (float& v : e) v = u(rng);
  }
  const double dr = grid.range_step_m(), dth = grid.azimuth_step_rad();
  for (const Reflector& p : reflectors) {
    const Eigen::Vector2d s = mount.to_sensor(Eigen::Vector2d(p.x_m, p.y_m));
    const double r = s.norm(), th = std::atan2(s.y(), s.x());
    if (std::abs(th) > M_PI / 2 || r < 0.05) continue;
    const double amp = p.strength / (r * r);
    const int i0 = static_cast<int>(std::round((r - grid.r_min_m) / dr));
    const int k0 = static_cast<int>(std::round((th - grid.az_min_rad) / dth));
    const int hi = static_cast<int>(std::ceil(4 * shape.sigma_r_m / dr));
    const int hk = static_cast<int>(std::ceil(4 * shape.sigma_theta_rad / dth));
    for (int i = std::max(0, i0 - hi); i <= std::min(grid.n_ranges - 1, i0 + hi); ++i) {
      const double gr = (grid.range_m(i) - r) / shape.sigma_r_m;
      for (int k = std::max(0, k0 - hk); k <= std::min(grid.n_azimuths - 1, k0 + hk); ++k) {
        const double gt = (grid.azimuth_rad(k) - th) / shape.sigma_theta_rad;
        e[grid.index(i, k)] += static_cast<float>(amp * std::exp(-0.5 * (gr * gr + gt * gt)));
      }
    }
  }
  return e;
}

// Energyscapes of every sensor of a layout, and the pointer table step() takes.
struct Scene {
  std::vector<std::vector<float>> scapes;
  std::vector<const float*> pointers;
  const float* const* data() const { return pointers.data(); }
};

inline Scene render_scene(const std::vector<SensorMount>& layout, const PolarGrid& grid,
                          const std::vector<Reflector>& reflectors, double noise_floor = 0.0,
                          const BlobShape& shape = {}) {
  Scene s;
  for (std::size_t j = 0; j < layout.size(); ++j)
    s.scapes.push_back(render(layout[j], grid, reflectors, shape, noise_floor, static_cast<std::uint32_t>(j + 1)));
  for (const auto& v : s.scapes) s.pointers.push_back(v.data());
  return s;
}

}  // namespace afnav::test
