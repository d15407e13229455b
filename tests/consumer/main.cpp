// Links only the installed afnav::control: builds a mask for a forward sensor and checks one cell.
#include <afnav/control/flow.hpp>
#include <afnav/control/ternary_mask.hpp>

#include <cstdio>

int main() {
  const afnav::SensorMount mount(0.0, 0.0, 0.18);
  const afnav::PolarGrid grid;
  afnav::Region ca;
  ca.include.push_back(afnav::Disc{0.8});
  const afnav::TernaryMask mask = afnav::ternary_mask(ca, mount, grid);
  // 0.5 m straight ahead of the sensor is 0.68 m from the centre: inside, and dead ahead counts left.
  const int cell = mask.at(grid.nearest_range_index(0.5), grid.nearest_azimuth_index(0.0));
  const afnav::flow::PolarRate rate = afnav::flow::velocity(mount, 1.0, 0.0, 0.3, 0.0);
  if (cell != 1 || rate.dr_m_s > -0.29) {
    std::printf("afnav consumer FAILED: cell %d dr %g\n", cell, rate.dr_m_s);
    return 1;
  }
  std::printf("afnav consumer ok: %zu cells in the CA mask\n", mask.count_nonzero());
  return 0;
}
