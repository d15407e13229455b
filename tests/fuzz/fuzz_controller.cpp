// libFuzzer target (make fuzz; Clang): bytes -> ticks of a fixed three-sensor controller (Table I
// layout 2) on a small grid. Each tick takes 4 bytes of flags and inputs and then the three frames'
// cells as float32, the bytes read cyclically, so coverage guidance can place NaN, inf, huge and
// negative values in the cells the masks read. A non-finite or out-of-limit command traps.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "afnav/control/controller/layered_controller.hpp"

namespace {
afnav::LayeredController& controller() {
  static afnav::LayeredController c(
      {afnav::SensorMount(0.0, -20.0 * M_PI / 180, 0.14), afnav::SensorMount(M_PI / 2, -10.0 * M_PI / 180, 0.10),
       afnav::SensorMount(-M_PI / 2, -5.0 * M_PI / 180, 0.08)},
      afnav::PolarGrid{0.5, 2.0, 60, -M_PI / 2, M_PI / 2, 31});
  return c;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 8) return 0;
  afnav::LayeredController& c = controller();
  c.reset();
  for (int j = 0; j < c.sensor_count(); ++j) c.set_stale(j, false);
  const std::size_t cells = c.grid().size();
  static std::vector<float> frames(3 * cells);
  std::size_t at = 0;
  auto byte = [&]() { return data[at++ % size]; };
  const int ticks = 1 + byte() % 8;
  for (int t = 0; t < ticks; ++t) {
    const std::uint8_t flags = byte();
    const double v = (static_cast<int>(byte()) - 100) / 200.0, w = (static_cast<int>(byte()) - 128) / 64.0;
    for (float& x : frames) {
      std::uint8_t b[4] = {byte(), byte(), byte(), byte()};
      std::memcpy(&x, b, 4);
    }
    const float* ptr[3];
    for (int j = 0; j < 3; ++j) ptr[j] = (flags >> j) & 1u ? nullptr : frames.data() + j * cells;
    if (flags & 8u) c.set_stale(flags >> 4 & 3u, true);
    if (flags & 64u) c.set_odometry(v, flags & 128u ? NAN : w);
    const afnav::ControllerOutput o = c.step(ptr, v, w);
    const afnav::RobotLimits& l = c.params().limits;
    if (!std::isfinite(o.v_m_s) || !std::isfinite(o.omega_rad_s) || o.v_m_s < l.v_min_m_s || o.v_m_s > l.v_max_m_s ||
        std::abs(o.omega_rad_s) > l.omega_max_rad_s || o.n_sensors_used + o.n_sensors_missing != 3)
      __builtin_trap();
  }
  return 0;
}
