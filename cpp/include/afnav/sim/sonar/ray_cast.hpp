#pragma once
// 2D ray casts for occlusion: where the ray o + t d (t > 0) first meets a segment or a circle.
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

}  // namespace afnav::sim
