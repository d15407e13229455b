#include "control/controller/echo_memory.hpp"

#include <algorithm>
#include <cmath>

namespace afnav {
namespace {
// An echo's place is observable from the grid's first range + this [m] and this far inside the
// grid's azimuth edges [rad] (2 deg): a small margin so that an echo at the very edge of what the
// sensor sees is not dropped on one cell's evidence (raising the range margin to 0.15 m was measured
// worse: docs/experiment_log.md).
constexpr double kVisibleMargin_m = 0.02;
constexpr double kVisibleMargin_rad = 0.035;
// The approach gain's largest factor [dimensionless]: keeps a remembered echo's weight finite as its
// range goes to 0 (with the wall's n = 1: an echo seen at 0.9 m counts at most 8x once within 0.11 m).
constexpr double kApproachGainMax = 8.0;
}  // namespace

EchoMemory::EchoMemory(const EchoMemoryParams& params) : params_(params) {
  echoes_.reserve(kEchoMemoryCapacity);
}

void EchoMemory::predict(double v_m_s, double omega_rad_s, double dt_s) {
  if (echoes_.empty()) return;
  const double dtheta = omega_rad_s * dt_s;
  // Displacement of the robot over dt, in the frame it started from (exact for constant v, omega).
  Eigen::Vector2d t;
  if (std::abs(omega_rad_s) < 1e-9) {
    t = {v_m_s * dt_s, 0.0};
  } else {
    const double radius = v_m_s / omega_rad_s;
    t = {radius * std::sin(dtheta), radius * (1.0 - std::cos(dtheta))};
  }
  const double c = std::cos(dtheta), s = std::sin(dtheta);
  const double max_d2 = params_.max_distance_m * params_.max_distance_m;
  const float dt = static_cast<float>(dt_s);
  const float horizon = static_cast<float>(params_.horizon_s);
  auto keep = echoes_.begin();
  for (RememberedEcho& e : echoes_) {
    const Eigen::Vector2d q = e.position_m - t;
    e.position_m = {c * q.x() + s * q.y(), -s * q.x() + c * q.y()};  // R(-dtheta) q
    e.age_s += dt;
    const double r2 = e.position_m.squaredNorm();
    if (r2 <= max_d2 && e.age_s <= horizon) *keep++ = e;
  }
  echoes_.erase(keep, echoes_.end());
}

void EchoMemory::forget_observable(const std::vector<SensorMount>& layout, const bool* used, const PolarGrid& grid) {
  for (std::size_t j = 0; j < layout.size(); ++j)
    if (used[j]) forget_observable_by(layout[j], grid);
}

void EchoMemory::forget_observable_by(const SensorMount& mount, const PolarGrid& grid) {
  if (echoes_.empty()) return;
  const double r_lo = grid.r_min_m + kVisibleMargin_m, r_hi = grid.r_max_m;
  const double r2_lo = r_lo * r_lo, r2_hi = r_hi * r_hi;
  const double az_lo = grid.az_min_rad + kVisibleMargin_rad;
  const double az_hi = grid.az_max_rad - kVisibleMargin_rad;
  // A field of view narrower than pi is the set of directions counter-clockwise of az_lo and
  // clockwise of az_hi: two cross products instead of an atan2 per echo.
  const bool narrow = az_hi - az_lo < M_PI;
  const Eigen::Vector2d lo(std::cos(az_lo), std::sin(az_lo)), hi(std::cos(az_hi), std::sin(az_hi));
  auto observable = [&](const RememberedEcho& e) {
    if (e.age_s <= 0.f) return false;  // seen this tick
    const Eigen::Vector2d q = mount.to_sensor(e.position_m);
    const double r2 = q.squaredNorm();
    if (r2 < r2_lo || r2 > r2_hi) return false;
    return narrow ? (lo.x() * q.y() - lo.y() * q.x() >= 0.0 && q.x() * hi.y() - q.y() * hi.x() >= 0.0)
                  : [&] { const double az = std::atan2(q.y(), q.x()); return az >= az_lo && az <= az_hi; }();
  };
  auto keep = echoes_.begin();
  for (const RememberedEcho& e : echoes_)
    if (!observable(e)) *keep++ = e;
  echoes_.erase(keep, echoes_.end());
}

void EchoMemory::add(const Eigen::Vector2d& position_m, float amplitude, float seen_range_m,
                     const Eigen::Vector2d& sensor_m) {
  RememberedEcho e;
  e.position_m = position_m;
  e.amplitude = amplitude;
  e.seen_range_m = seen_range_m;
  e.sensor_m = sensor_m;
  if (echoes_.size() < kEchoMemoryCapacity) {
    echoes_.push_back(e);
    return;
  }
  auto oldest = std::max_element(echoes_.begin(), echoes_.end(),
                                 [](const RememberedEcho& a, const RememberedEcho& b) { return a.age_s < b.age_s; });
  *oldest = e;
}

double EchoMemory::approach_gain(const RememberedEcho& e) const {
  const double n = params_.approach_gain_exponent;
  if (n <= 0.0 || !(e.seen_range_m > 0.f)) return 1.0;
  const double range_now_m = std::max((e.position_m - e.sensor_m).norm(), 0.05);
  return std::min(std::pow(static_cast<double>(e.seen_range_m) / range_now_m, n), kApproachGainMax);
}

void EchoMemory::add_to(const Region& region, RegionSums& sums) const {
  for (const RememberedEcho& e : echoes_) {
    if (e.age_s <= 0.f || !region.contains(e.position_m)) continue;  // age 0: in this tick's image
    const double a = e.amplitude * approach_gain(e);
    const double r = std::max(e.position_m.norm(), 0.1);
    const int side = side_of(e.position_m);
    sums.peak = std::max(sums.peak, a);
    sums.sum += a;
    sums.signed_sum += side * a;
    sums.signed_inv_r2 += side * a / (r * r);
    ++sums.remembered;
  }
}

}  // namespace afnav
