#include "control/controller/arc_guard.hpp"

#include <algorithm>
#include <cmath>

namespace afnav {
namespace {
// V is tried at k / 10 of the layers' V, k = 10 .. 1 [steps]: 3 cm/s apart at 0.3 m/s, finer than
// a tick's change of speed matters, at most 10 arcs per tick.
constexpr int kSpeedSteps = 10;
}  // namespace

double free_arc_length_m(const Eigen::Vector2d& p, double curvature_per_m, double radius_m, double max_m) {
  const double rho2 = radius_m * radius_m;
  if (p.squaredNorm() <= rho2) return p.x() > 0.0 ? 0.0 : max_m;  // overlapping: approaching or leaving
  const double k = curvature_per_m;
  if (std::abs(k) * max_m < 1e-9) {  // straight (over the look-ahead, to 1e-9 rad)
    const double dy2 = rho2 - p.y() * p.y();
    if (dy2 < 0.0) return max_m;
    const double s = p.x() - std::sqrt(dy2);
    return s >= 0.0 ? std::min(s, max_m) : max_m;  // s < 0: behind
  }
  // The centre runs on the circle about C = (0, 1/k) of radius R = 1/|k|, from angle 0 (at the
  // origin) in the direction of travel. p at distance D from C, at travel angle tau_p from the
  // start, is within radius_m of the circle's point at tau where cos(tau - tau_p) >= c_phi.
  const double r = 1.0 / std::abs(k);
  const Eigen::Vector2d u(p.x(), p.y() - 1.0 / k);  // p - C
  const double d = u.norm();
  if (d < 1e-12) return max_m;  // at the centre of turn: never nearer than R > radius (p outside the disc)
  const double c_phi = (d * d + r * r - rho2) / (2.0 * d * r);
  if (c_phi > 1.0) return max_m;  // the circle never comes within radius_m
  // Start vector v0 = -C = (0, -1/k); the angle from v0 to u, positive in the direction of travel.
  const Eigen::Vector2d v0(0.0, -1.0 / k);
  const double cross = v0.x() * u.y() - v0.y() * u.x(), dot = v0.dot(u);
  double tau_p = std::atan2(cross, dot) * (k > 0.0 ? 1.0 : -1.0);
  if (tau_p < 0.0) tau_p += 2.0 * M_PI;
  const double phi = std::acos(std::max(-1.0, c_phi));
  double tau = tau_p - phi;  // first entry (the start is outside the band: p is outside the disc)
  if (tau < 0.0) tau += 2.0 * M_PI;
  return std::min(tau * r, max_m);
}

GuardedSpeed guard_speed(const std::vector<RememberedEcho>& echoes, double v_m_s, double omega_rad_s,
                         double robot_radius_m, const ArcGuardParams& params) {
  GuardedSpeed out{v_m_s, false};
  if (!(params.horizon_s > 0.0) || !(v_m_s > 0.0) || echoes.empty()) return out;
  const double radius_m = robot_radius_m + params.margin_m;
  const int n = kSpeedSteps;
  for (int step = n; step >= 1; --step) {
    const double v = v_m_s * step / n;
    const double need_m = v * params.horizon_s;
    const double k = omega_rad_s / v;
    double free_m = need_m;
    // Only points within reach of the look-ahead can block it.
    const double reach = need_m + radius_m;
    for (const RememberedEcho& e : echoes) {
      if (e.position_m.squaredNorm() > reach * reach) continue;
      free_m = std::min(free_m, free_arc_length_m(e.position_m, k, radius_m, need_m));
      if (free_m < need_m) break;
    }
    if (free_m >= need_m) {
      out.v_m_s = v;
      out.limited = step < n;
      return out;
    }
  }
  out.v_m_s = 0.0;
  out.limited = true;
  return out;
}

}  // namespace afnav
