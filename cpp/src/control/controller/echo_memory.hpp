#pragma once
// Echo memory: the controller's short-term memory of obstacles it saw and can no longer see.
//
// eRTIS is blind within 0.5 m (the emitter's ring-down) and outside its 180 deg field of view, so an
// obstacle that the CA, OA or RCF regions saw vanishes from every image once it comes closer than
// that, or slips beside the robot; the guidance then steers into it (docs/controller.md, "Echo
// memory"). The memory keeps the robot-frame position of the nearest echo of every azimuth within
// record_radius_m of the robot's centre and above T_OA (EchoRecorder), moves it with the robot's own motion as the
// acoustic-flow model moves a stationary reflector, and hands it to the CA and OA regions while no
// used sensor can observe its place. An echo is forgotten on evidence: as soon as a used sensor
// can observe its place again (the live image is then the truth, and an echo still there is
// recorded anew that tick); else only when it is older than the horizon (a fallback for reflectors
// that moved away unseen), or farther from the robot's centre than max_distance_m.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "afnav/control/controller/controller_output.hpp"
#include "afnav/control/controller/params.hpp"
#include "afnav/control/controller/remembered_echo.hpp"
#include "afnav/control/polar_grid.hpp"
#include "afnav/control/regions.hpp"
#include "afnav/control/sensor_mount.hpp"

namespace afnav {

// Most echoes held [echoes]: room for one echo per azimuth column (181) of 3 sensors over 7 ticks;
// when full, a new echo replaces the oldest. Reserved once, so a tick never allocates.
inline constexpr std::size_t kEchoMemoryCapacity = 4096;

class EchoMemory {
 public:
  explicit EchoMemory(const EchoMemoryParams& params);

  // The robot moved with (v, omega) for dt: every echo moves the opposite way in the robot frame
  // (exact unicycle arc) and ages by dt; echoes past the horizon or beyond max_distance_m are
  // dropped.
  void predict(double v_m_s, double omega_rad_s, double dt_s);
  // Drops the echoes older than this tick (age > 0) that the sensor at `mount` can observe: range
  // in the grid from its first range + 2 cm, azimuth 2 deg inside its edges; the live image speaks
  // for those places.
  void forget_observable_by(const SensorMount& mount, const PolarGrid& grid);
  // forget_observable_by() for every sensor flagged in `used`.
  void forget_observable(const std::vector<SensorMount>& layout, const bool* used, const PolarGrid& grid);
  // Remembers an echo seen now, at seen_range_m from a sensor at sensor_m (robot frame; 0: unknown,
  // no approach gain); when full, it replaces the oldest.
  void add(const Eigen::Vector2d& position_m, float amplitude, float seen_range_m = 0.f,
           const Eigen::Vector2d& sensor_m = Eigen::Vector2d::Zero());
  // The factor an echo's amplitude counts with now: (seen range / range now from the same sensor,
  // at least 0.05 m)^approach_gain_exponent, at most 8; 1 when off or unknown.
  double approach_gain(const RememberedEcho& e) const;
  // Adds the echoes inside `region` to `sums` as cells of their amplitude x approach_gain (side by
  // y, 1/r^2 by the distance from the robot's centre, at least 0.1 m), and counts them in
  // sums.remembered. Echoes added since the last predict() (age 0, so in the live image) are left out.
  void add_to(const Region& region, RegionSums& sums) const;

  void clear() { echoes_.clear(); }
  std::size_t size() const { return echoes_.size(); }
  const std::vector<RememberedEcho>& echoes() const { return echoes_; }

 private:
  EchoMemoryParams params_;
  std::vector<RememberedEcho> echoes_;  // capacity reserved once: no allocation per tick
};

}  // namespace afnav
