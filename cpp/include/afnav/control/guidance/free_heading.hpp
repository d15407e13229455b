#pragma once
// Free headings: the guidance's way round an obstacle that lies between the robot and its waypoint
// (an afnav addition, docs/world.md "Sliding round obstacles").
//
// The layered controller keeps the robot-frame points of the nearest echoes round it (its echo
// memory, echo_memory.hpp). A relative heading phi is free when no point lies in the strip the
// robot would sweep along phi: along-track distance in [0, look_ahead_m], lateral distance at most
// half_width_m (the robot's radius plus a margin). When the waypoint's heading is not free, the
// guidance steers to the free heading nearest to it, searched in steps of step_rad, and keeps
// searching on the side it chose while the waypoint's heading stays blocked (no dithering between
// two ways round). The robot then slides along the obstacle instead of pressing into it, which the
// reactive layers would answer by stopping and turning it round (a local minimum).
//
// Only what the sonars see (or the memory still holds) counts: a place no sensor covers looks free.
//
// afnav::control: Eigen and the standard library only; allocation free.
#include <cstddef>
#include <limits>

#include <Eigen/Core>

namespace afnav {

struct FreeHeadingParams {
  double look_ahead_m = 0.9;   // strip length from the robot's centre [m], > 0
  double half_width_m = 0.35;  // strip half width [m] (robot radius 0.2 + 0.15), > 0
  double step_rad = 0.0872664625997164868;  // search step (5 deg) [rad], in (0, pi/2]
  // With a preferred side: the other side is taken instead when its nearest free heading is closer
  // to the desired one by more than this [rad], >= 0; +inf (default): the preferred side always.
  double switch_margin_rad = std::numeric_limits<double>::infinity();
  void validate() const;  // throws afnav::InvalidArgument naming the field and value
};

// True when no point (robot frame, x forward, y left [m]) lies in the strip along relative heading
// heading_rad (0 = straight ahead, > 0 left).
bool heading_free(const Eigen::Vector2d* points_m, std::size_t n, double heading_rad, const FreeHeadingParams& p);

struct FreeHeading {
  double heading_rad = 0.0;  // the heading to steer to (relative, wrapped to [-pi, pi))
  int side = 0;              // 0: the desired heading is free; +1 / -1: the free heading found left / right of it
  bool found = true;         // false: every heading searched is blocked (heading_rad is the desired one)
};

// The free heading nearest to desired_rad (relative). preferred_side +1 / -1 searches that side
// first (the full half turn), then the other, and keeps the preferred side's unless the other's is
// nearer by more than p.switch_margin_rad; 0 searches both outwards, the nearer first (at equal
// distance: left).
FreeHeading nearest_free_heading(const Eigen::Vector2d* points_m, std::size_t n, double desired_rad,
                                 int preferred_side, const FreeHeadingParams& p);

}  // namespace afnav
