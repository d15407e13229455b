#pragma once
// The ten sensor layouts of the paper's Table I (degrees and centimetres converted), for tests.
#include <cmath>
#include <vector>

#include "afnav/control/sensor_mount.hpp"

namespace afnav::test {

inline SensorMount mount_deg(double alpha_deg, double beta_deg, double l_m) {
  const double k = M_PI / 180.0;
  return SensorMount(alpha_deg * k, beta_deg * k, l_m);
}

inline std::vector<std::vector<SensorMount>> table1_layouts() {
  return {
      {mount_deg(0, 0, 0.18)},
      {mount_deg(0, -20, 0.14), mount_deg(90, -10, 0.10), mount_deg(-90, -5, 0.08)},
      {mount_deg(90, -20, 0.10), mount_deg(-90, 20, 0.10)},
      {mount_deg(0, 0, 0.12), mount_deg(90, 0, 0.12), mount_deg(-90, 0, 0.12)},
      {mount_deg(45, 0, 0.04), mount_deg(-135, 0, 0.04)},
      {mount_deg(0, 0, 0.10), mount_deg(-180, 0, 0.0)},
      {mount_deg(0, 20, 0.06), mount_deg(90, 10, 0.0), mount_deg(-90, 20, 0.14)},
      {mount_deg(0, 0, 0.0), mount_deg(120, -120, 0.14), mount_deg(-120, 120, 0.14)},
      {mount_deg(180, -180, 0.06)},
      {mount_deg(45, -10, 0.06), mount_deg(-45, 10, 0.06), mount_deg(-180, 0, 0.0)},
  };
}

// Every sensor of every Table I layout, flattened.
inline std::vector<SensorMount> table1_sensors() {
  std::vector<SensorMount> all;
  for (const auto& layout : table1_layouts()) all.insert(all.end(), layout.begin(), layout.end());
  return all;
}

}  // namespace afnav::test
