#include "afnav/sim/sonar/ray_cast.hpp"

#include <cmath>
#include <limits>

namespace afnav::sim {

namespace {
double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

double ray_segment_hit(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  // o + t d = a + s (b - a): solve with 2D cross products.
  const Eigen::Vector2d e = b - a;
  const double den = cross(d, e);
  if (std::abs(den) < 1e-300) return kInf;
  const Eigen::Vector2d w = a - o;
  const double t = cross(w, e) / den;
  const double s = cross(w, d) / den;
  if (t <= 0.0 || s < 0.0 || s > 1.0) return kInf;
  return t;
}

double ray_circle_hit(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Eigen::Vector2d& center,
                      double radius) {
  // |o + t d - c|^2 = r^2  ->  (d.d) t^2 + 2 (d.w) t + (w.w - r^2) = 0, w = o - c.
  const Eigen::Vector2d w = o - center;
  const double qa = d.squaredNorm();
  if (qa <= 0.0) return kInf;
  const double qb = d.dot(w);
  const double qc = w.squaredNorm() - radius * radius;
  const double disc = qb * qb - qa * qc;
  if (disc < 0.0) return kInf;
  const double root = std::sqrt(disc);
  const double t0 = (-qb - root) / qa, t1 = (-qb + root) / qa;
  if (t0 > 0.0) return t0;
  if (t1 > 0.0) return t1;
  return kInf;
}

}  // namespace afnav::sim
