// Replays a recorded sequence of energyscapes (an AFES file, see energyscape_file.hpp) through the
// layered controller and prints one command per tick, as robot firmware would compute them.
//
//   afnav_firmware_replay FILE.afes            replay and print the commands
//   afnav_firmware_replay --generate FILE.afes write a small synthetic sample to replay
//
// The firmware pattern: build the controller once (this validates and precomputes every mask; it
// may throw afnav::InvalidArgument), keep one energyscape buffer per sensor, and call step() every
// tick: it never throws and never allocates.
#include <afnav/control/controller/layered_controller.hpp>
#include <afnav/control/error.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "energyscape_file.hpp"

namespace {

// The sample: layout 6 of the paper (forward sensor, backward sensor at the centre) on a coarse
// grid, driving at 0.3 m/s along a wall 1 m to the left towards a post ahead; the rear sensor drops
// out for one tick. Point reflectors as Gaussian blobs, amplitude strength / R^2, noise ~1e-3.
int generate(const std::string& path) {
  replay::Header h;
  h.grid.n_ranges = 591;     // 0.5..5 m, 7.6 mm bins
  h.grid.n_azimuths = 91;    // -90..90 deg, 2 deg bins
  h.layout = {afnav::SensorMount(0.0, 0.0, 0.10), afnav::SensorMount(-M_PI, 0.0, 0.0)};
  const int n_ticks = 14;
  h.n_ticks = n_ticks;
  replay::Writer w(path, h);
  if (!w.ok()) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    return 2;
  }
  const afnav::PolarGrid& g = h.grid;
  std::vector<std::vector<float>> scapes(h.layout.size(), std::vector<float>(g.size()));
  std::uint32_t noise = 12345;
  for (int t = 0; t < n_ticks; ++t) {
    // The post ahead comes 0.15 m closer every tick: 2.6 m ... 0.65 m.
    const double post_x = 2.6 - 0.15 * t;
    struct P { double x, y, s; };
    std::vector<P> points = {{post_x, 0.12, 1.0}};
    for (double x = -3.0; x <= 5.5; x += 0.02) points.push_back({x, 1.0, 0.05});
    for (std::size_t j = 0; j < h.layout.size(); ++j) {
      std::vector<float>& e = scapes[j];
      for (float& v : e) {
        noise = noise * 1664525u + 1013904223u;
        v = 2e-3f * static_cast<float>(noise >> 8) / 16777216.f;
      }
      for (const P& p : points) {
        const Eigen::Vector2d s = h.layout[j].to_sensor(Eigen::Vector2d(p.x, p.y));
        const double r = s.norm(), th = std::atan2(s.y(), s.x());
        if (std::abs(th) > M_PI / 2) continue;
        for (int i = 0; i < g.n_ranges; ++i) {
          const double dr = (g.range_m(i) - r) / 0.015;
          if (std::abs(dr) > 4) continue;
          for (int k = 0; k < g.n_azimuths; ++k) {
            const double dt = (g.azimuth_rad(k) - th) / (2.0 * M_PI / 180.0);
            if (std::abs(dt) > 4) continue;
            e[g.index(i, k)] += static_cast<float>(p.s / (r * r) * std::exp(-0.5 * (dr * dr + dt * dt)));
          }
        }
      }
    }
    const float* ptr[2] = {scapes[0].data(), t == 3 ? nullptr : scapes[1].data()};
    w.write_tick({0.1 * t, 0.3, 0.0, 0}, ptr);
  }
  std::printf("wrote %s: %d ticks, %zu sensors, %d x %d grid\n", path.c_str(), n_ticks, h.layout.size(),
              g.n_ranges, g.n_azimuths);
  return 0;
}

int replay_file(const std::string& path) {
  replay::Reader reader(path);
  if (!reader.ok()) {
    std::fprintf(stderr, "%s\n", reader.error().c_str());
    return 2;
  }
  const replay::Header& h = reader.header();
  // Construction validates the layout, grid and parameters and precomputes every mask.
  afnav::ControllerParams params;  // the defaults (= python/afnav/presets/controller.toml)
  std::vector<afnav::SensorMount> layout = h.layout;
  afnav::LayeredController controller(layout, h.grid, params);
  std::vector<std::vector<float>> buffers(h.layout.size(), std::vector<float>(h.grid.size()));
  const float* pointers[afnav::kMaxSensors] = {};

  std::printf("%zu sensors, grid %d x %d, %u ticks\n", h.layout.size(), h.grid.n_ranges, h.grid.n_azimuths,
              h.n_ticks);
  std::printf("%6s %7s %7s -> %7s %8s  %-20s %-8s %s\n", "t_s", "v_in", "w_in", "v_m_s", "w_rad_s", "layer",
              "status", "details");
  replay::TickHeader tick;
  unsigned ticks = 0;
  bool seen[7] = {};
  while (reader.next(tick, buffers, pointers)) {
    const afnav::ControllerOutput o = controller.step(pointers, tick.v_in_m_s, tick.omega_in_rad_s);
    seen[static_cast<int>(o.layer)] = true;
    char details[96] = "";
    if (o.layer == afnav::ActiveLayer::collision_avoidance)
      std::snprintf(details, sizeof details, "ca_consecutive=%d", o.ca_consecutive);
    else if (o.has_d_s)
      std::snprintf(details, sizeof details, "d_s=%+.3f m", o.d_s_m);
    else if (o.has_corridor)
      std::snprintf(details, sizeof details, "d_l=%.3f d_r=%.3f m", o.d_l_m, o.d_r_m);
    else if (o.layer == afnav::ActiveLayer::obstacle_avoidance)
      std::snprintf(details, sizeof details, "oa_peak=%.3f", o.oa.sums.peak);
    std::printf("%6.2f %7.3f %7.3f -> %7.3f %8.3f  %-20s %-8s %s\n", tick.t_s, tick.v_in_m_s, tick.omega_in_rad_s,
                o.v_m_s, o.omega_rad_s, afnav::to_string(o.layer), afnav::to_string(o.status), details);
    ++ticks;
  }
  if (!reader.ok()) {
    std::fprintf(stderr, "%s\n", reader.error().c_str());
    return 2;
  }
  std::printf("afnav firmware_replay ok: %u ticks; layers seen:", ticks);
  for (int l = 0; l < 7; ++l)
    if (seen[l]) std::printf(" %s", afnav::to_string(static_cast<afnav::ActiveLayer>(l)));
  std::printf("\n");
  return ticks == h.n_ticks ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc == 3 && std::strcmp(argv[1], "--generate") == 0) return generate(argv[2]);
    if (argc == 2 && argv[1][0] != '-') return replay_file(argv[1]);
  } catch (const afnav::InvalidArgument& e) {
    std::fprintf(stderr, "invalid setup: %s\n", e.what());
    return 2;
  }
  std::fprintf(stderr, "usage: %s FILE.afes | --generate FILE.afes\n", argv[0]);
  return 2;
}
