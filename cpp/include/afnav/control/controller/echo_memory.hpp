#pragma once
// Echo memory: the controller's short-term memory of obstacles it saw and can no longer see.
//
// eRTIS is blind within 0.5 m (the emitter's ring-down) and outside its 180 deg field of view, so an
// obstacle that the CA, OA or RCF regions saw vanishes from every image once it comes closer than
// that, or slips beside the robot; the guidance then steers into it (docs/controller.md, "Echo
// memory"). The memory keeps the robot-frame position of the nearest echo of every azimuth within
// record_radius_m of the robot's centre and above T_OA, moves it with the robot's own motion as the
// acoustic-flow model moves a stationary reflector, and hands it to the CA and OA regions while no
// used sensor can observe its place. An echo is forgotten as soon
// as a sensor can observe its place again (the live image is then the truth; at the blind range's
// edge only if the image shows an echo there, as a reflector that moved may be just inside), when it is older
// than the horizon (near_horizon_s within near_radius_m of the centre, inside every sensor's blind
// range, where nothing can be seen to leave), or when it is farther from the robot's centre than
// max_distance_m.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "afnav/control/controller/params.hpp"
#include "afnav/control/controller/region_sums.hpp"
#include "afnav/control/controller/sidelobe_filter.hpp"
#include "afnav/control/polar_grid.hpp"
#include "afnav/control/regions.hpp"
#include "afnav/control/sensor_mount.hpp"

namespace afnav {

struct RememberedEcho {
  Eigen::Vector2d position_m{0.0, 0.0};  // robot frame (x forward, y left) [m]
  float amplitude = 0.f;                 // above its row's clutter floor when seen [amplitude]
  float age_s = 0.f;                     // time since it was last seen [s]
  float seen_range_m = 0.f;              // its range from the sensor that saw it, then [m]; 0: unknown
  Eigen::Vector2d sensor_m{0.0, 0.0};    // that sensor's position, robot frame [m]
  // Unit direction from that sensor to the echo when it was seen, robot frame (turned with the robot
  // by predict(), so fixed in the world); zero when seen_range_m is unknown. The reflector lies
  // along it beyond the echo (ArcGuardParams::object_radius_m).
  Eigen::Vector2d look{0.0, 0.0};
  float approached_at_age_s = -1.f;      // its age when the edge band last moved it (edge_approach_m_s)
  // How fast its reflector closed on the sensor when seen (EchoMemoryParams::edge_approach_measured):
  // the mean of the last two ticks' range drops in its column [m/s], over closing_ticks ticks in a row.
  float closing_m_s = 0.f;
  int closing_ticks = 0;
  bool walked = false;                   // moved by the measured approach (edge_approach_measured)
  bool band_kept = false;                // the edge band kept it once: its column was empty there
  bool weak = false;                     // below T_OA when seen (EchoMemoryParams::guard_record_threshold): for the arc guard alone
  // Parallax confirmation (EchoMemoryParams::confirmed_horizon_s): where its reflector was first
  // heard (robot frame, moved by predict() as a fixed reflector), the memory's motion then, and
  // whether an echo was heard there again after the robot had moved confirm_motion_m since.
  Eigen::Vector2d anchor_m{0.0, 0.0};
  double anchor_motion_m = 0.0;
  bool confirmed = false;
};

class EchoMemory {
 public:
  // measure_closing: each new echo's closing speed is measured (RememberedEcho::closing_m_s) also
  // without edge_approach_measured (for MoverHoldParams).
  explicit EchoMemory(const EchoMemoryParams& params, bool measure_closing = false);

  // The robot moved with (v, omega) for dt: every echo moves the opposite way in the robot frame
  // (exact unicycle arc) and ages by dt; echoes past the horizon (the near horizon within
  // near_radius_m) or beyond max_distance_m are dropped.
  void predict(double v_m_s, double omega_rad_s, double dt_s);
  // Drops the echoes older than this tick (age > 0) that the sensor at `mount` can observe: range
  // in the grid and azimuth within it, both with the params' margins; the live image speaks for
  // those places. Within edge_band_m of the blind range's edge an echo is dropped only if the
  // sensor's image shows an echo in its column (+-1 azimuth bin) no farther than its range +
  // edge_tolerance_m: first_row[k] is the first row of column k with an echo this tick (-1: none;
  // remember_region_echoes fills it). first_row == nullptr: no image, the band's echoes are kept.
  void forget_observable_by(const SensorMount& mount, const PolarGrid& grid, const int* first_row);
  // forget_observable_by() for every sensor flagged in `used`, without their images.
  void forget_observable(const std::vector<SensorMount>& layout, const bool* used, const PolarGrid& grid);
  // Remembers an echo seen now, at seen_range_m from a sensor at sensor_m (robot frame; 0: unknown,
  // no approach gain); when full, it replaces the oldest. With confirmed_horizon_s > 0 it takes the
  // anchor of the oldest remembered chain whose anchor lies within confirm_radius_m of it, and is
  // confirmed once the robot moved confirm_motion_m since that anchor was heard.
  void add(const Eigen::Vector2d& position_m, float amplitude, float seen_range_m = 0.f,
           const Eigen::Vector2d& sensor_m = Eigen::Vector2d::Zero(), bool weak = false);
  // The factor an echo's amplitude counts with now: (seen range / range now from the same sensor,
  // at least 0.05 m)^approach_gain_exponent, at most approach_gain_max; 1 when off or unknown.
  double approach_gain(const RememberedEcho& e) const;
  // Adds the echoes inside `region` to `sums` as cells of their amplitude x approach_gain (side by
  // y, 1/r^2 by the distance from the robot's centre, at least 0.1 m), and counts them in
  // sums.remembered. Echoes added since the last predict() (age 0, so in the live image) are left out.
  void add_to(const Region& region, RegionSums& sums) const;
  // Kept only for the arc guard: a weak echo (EchoMemoryParams::guard_record_threshold), or one older
  // than both horizons (guard_near_horizon_s). add_to() leaves it out, and so should every other
  // reader but the guard.
  bool guard_only(const RememberedEcho& e) const;

  void clear() { echoes_.clear(); }
  std::size_t size() const { return echoes_.size(); }
  const std::vector<RememberedEcho>& echoes() const { return echoes_; }

 private:
  // edge_approach_measured: how fast each column's new echo closed on the sensor since last tick.
  void measure_closing(const SensorMount& mount, const PolarGrid& grid, const int* first_row);

  EchoMemoryParams params_;
  bool measure_closing_ = false;  // params_.edge_approach_measured, or asked for by the constructor
  std::vector<RememberedEcho> echoes_;  // capacity reserved once: no allocation per tick
  double motion_m_ = 0.0;  // path length + 0.5 m x |turn| driven so far (confirmed_horizon_s) [m]
  struct ColumnMatch {
    float drop_m = 0.f;      // last tick's echo's range now - this tick's first echo's range [m]
    float closing_m_s = 0.f;  // that echo's closing speed, and its ticks
    int closing_ticks = 0;
    float range_m = -1.f;    // its range; < 0: no echo of last tick in the column
  };
  std::vector<ColumnMatch> columns_;  // scratch of measure_closing, grid.n_azimuths (sized once)
};

// The nearest cell of every azimuth column of a run mask (the sensor's record region) whose amplitude is above its row's
// floor by more than `threshold`, as robot-frame points with that above-floor amplitude, into
// memory. first_row is scratch of grid.n_azimuths ints. With row_fraction > 0 a cell also has to
// reach row_fraction x the largest amplitude of the mask's cells in its range rows +-2
// (EchoMemoryParams::record_row_fraction); row_peak is then scratch of grid.n_ranges floats.
// With peak_rows > 0 the amplitude kept is the largest of the column's cells from its first to
// peak_rows beyond (EchoMemoryParams::record_peak_m): the echo's peak rather than its rising edge.
// With an enabled `ghosts` filter, a cell the array's sidelobes can explain (at most
// ghosts->bound()) is no echo: the column's first cell above it is recorded instead.
// With 0 < weak_threshold < threshold (and weak_row: scratch of grid.n_azimuths ints), a column's
// first cell above floor + weak_threshold (the ghost test applies to it too) is also remembered,
// flagged weak, when the column has no echo above `threshold` or that echo lies more than
// weak_separation_m farther: a weak echo, for the arc guard alone.
// raw_first_row (scratch of grid.n_azimuths ints, or null): each column's first row above floor +
// threshold before the ghost test (-1: none), for EchoMemoryParams::edge_band_any_cell.
void remember_region_echoes(const RunMask& mask, const float* energyscape, float cap, const float* row_floor,
                            float threshold, const SensorMount& mount, const PolarGrid& grid, int* first_row,
                            float* first_amplitude, EchoMemory& memory, float row_fraction = 0.f,
                            float* row_peak = nullptr, int peak_rows = 0, SidelobeFilter* ghosts = nullptr,
                            float weak_threshold = 0.f, int* weak_row = nullptr, double weak_separation_m = 0.03,
                            int* raw_first_row = nullptr);

}  // namespace afnav
