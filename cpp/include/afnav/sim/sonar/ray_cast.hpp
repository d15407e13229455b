#pragma once
// 2D ray casts for occlusion: where the ray o + t d (t > 0) first meets a segment or a circle.
#include <cmath>

#include <Eigen/Core>

namespace afnav::sim {

// Smallest t > 0 with o + t d on the segment [a, b], or +infinity when the ray misses it
// (parallel rays never hit). d need not be unit length: t is in units of |d|.
double ray_segment_hit(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b);

// Smallest t > 0 with |o + t d - center| = radius, or +infinity. A ray starting inside the circle
// hits it on the way out.
double ray_circle_hit(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Eigen::Vector2d& center,
                      double radius);

// ray_segment_hit(0, d, a, b) < t_max, decided with the same floating-point operations (so the
// same answer in every case, NaN included) but inline and without its divisions where a cheap
// exact test already says the ray misses: |cross(a, d)| > 2 |cross(d, b - a)| means |s| > 2.
inline bool ray_from_origin_hits_before(const Eigen::Vector2d& d, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                        double t_max) {
  const double ex = b.x() - a.x(), ey = b.y() - a.y();
  const double den = d.x() * ey - d.y() * ex;
  if (std::abs(den) < 1e-300) return false;
  const double cwd = a.x() * d.y() - a.y() * d.x();  // cross(w, d), w = a - 0 = a
  if (std::abs(cwd) > 2.0 * std::abs(den)) return false;  // |s| >= 2: s < 0 or s > 1
  const double s = cwd / den;
  if (s < 0.0 || s > 1.0) return false;
  const double t = (a.x() * ey - a.y() * ex) / den;  // cross(w, e) / den
  if (t <= 0.0) return false;
  return t < t_max;
}

}  // namespace afnav::sim
