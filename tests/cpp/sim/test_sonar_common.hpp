#pragma once
// Shared set-up for the sonar tests: one default eRTIS simulator (v3D1 array), built once.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "afnav/sim/scene.hpp"
#include "afnav/sim/sonar/ertis_simulator.hpp"

namespace afnav::sim::testing {

inline MicPositions v3d1() {
  return load_microphone_csv(std::string(AFNAV_SHARED_DATA_DIR) + "/ertis_v3d1_microphones_m.csv");
}

inline ErtisParams default_params(double noise_std = 0.0) {
  ErtisParams p;
  p.array.mic_positions_m = v3d1();
  p.noise_std = noise_std;
  return p;
}

// The default simulator without noise, shared by the tests of one executable.
inline ErtisSimulator& default_sim() {
  static std::unique_ptr<ErtisSimulator> sim = std::make_unique<ErtisSimulator>(default_params());
  return *sim;
}

inline PointReflector at_polar(double r_m, double az_rad, double strength = 1.0) {
  PointReflector p;
  p.position_m = Eigen::Vector3d(r_m * std::cos(az_rad), r_m * std::sin(az_rad), 0.0);
  p.strength = strength;
  return p;
}

struct Peak {
  int range_index = 0, azimuth_index = 0;
  float value = 0.0f;
};

inline Peak argmax(const std::vector<float>& img, const PolarGrid& g) {
  Peak p;
  for (int i = 0; i < g.n_ranges; ++i)
    for (int k = 0; k < g.n_azimuths; ++k)
      if (img[g.index(i, k)] > p.value) p = {i, k, img[g.index(i, k)]};
  return p;
}

inline double correlation(const std::vector<float>& a, const std::vector<float>& b) {
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
  ma /= a.size();
  mb /= b.size();
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

constexpr double kDeg = M_PI / 180.0;

inline WallSegment wall(double ax, double ay, double bx, double by) {
  WallSegment w;
  w.a_m = {ax, ay};
  w.b_m = {bx, by};
  return w;
}

// A 2 m wide corridor along x with a closed end at x = 4, a door-like gap on the left and a post.
inline Scene corridor() {
  Scene s;
  s.segments.push_back(wall(-3, -1, 4, -1));
  s.segments.push_back(wall(4, -1, 4, 1));
  s.segments.push_back(wall(4, 1, 1.8, 1));
  s.segments.push_back(wall(1.0, 1, -3, 1));
  CircleObstacle c;
  c.center_m = {2.5, -0.3};
  c.radius_m = 0.15;
  s.circles.push_back(c);
  return s;
}

}  // namespace afnav::sim::testing
