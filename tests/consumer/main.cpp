// Links only the installed afnav::control: builds a mask for a forward sensor and checks one cell,
// then runs the layered controller as firmware does (its public headers only).
#include <afnav/control/controller/layered_controller.hpp>
#include <afnav/control/flow.hpp>
#include <afnav/control/ternary_mask.hpp>

#include <cstdio>
#include <vector>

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
  // An empty image passes the input through; one echo 0.55 m ahead of the sensor (0.73 m from the
  // centre, inside the 0.75 m CA disc) stops the robot and turns it.
  afnav::LayeredController controller({mount}, grid, afnav::ControllerParams{});
  std::vector<float> image(grid.size(), 0.f);
  const float* frames[1] = {image.data()};
  const afnav::ControllerOutput free = controller.step(frames, 0.2, 0.0);
  image[grid.index(grid.nearest_range_index(0.55), grid.nearest_azimuth_index(0.0))] = 1.f;
  const afnav::ControllerOutput blocked = controller.step(frames, 0.2, 0.0);
  if (free.layer != afnav::ActiveLayer::input || free.v_m_s != 0.2 ||
      blocked.layer != afnav::ActiveLayer::collision_avoidance || blocked.v_m_s != 0.0) {
    std::printf("afnav consumer FAILED: layers %s, %s\n", afnav::to_string(free.layer), afnav::to_string(blocked.layer));
    return 1;
  }
  std::printf("afnav consumer ok: %zu cells in the CA mask, CA at %s\n", mask.count_nonzero(),
              afnav::to_string(blocked.layer));
  return 0;
}
