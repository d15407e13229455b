#pragma once
// The control regions of the layers (robot frame, x forward, y left) [m], and their defaults derived
// from the robot's radius, its top speed and the sonar's blind range. See docs/controller.md.
#include "afnav/control/regions.hpp"

namespace afnav {

// The numbers the default regions are built from.
struct RegionGeometry {
  double robot_radius_m = 0.2;     // paper: a 20 cm radius robot
  // Half width of the swept corridor ahead = robot_radius_m + lateral_margin_m (0.35 m).
  double lateral_margin_m = 0.15;
  // CA disc radius: robot radius 0.2 m + the sonar's 0.5 m blind range + 0.05 m, so every sensor
  // mounted up to 0.2 m from the centre sees a ring of the disc (the grid starts at 0.5 m).
  double ca_radius_m = 0.75;
  // OA reaches this far ahead of the centre: 0.2 m radius + about 4 s of travel at 0.3 m/s.
  double oa_length_m = 1.5;
  // RCF: the two peripheral bands beside the swept corridor, from the corridor's edge out to
  // rcf_outer_m, from x = rcf_x_min_m to x = rcf_length_m. They start 0.4 m ahead so that side
  // sensors see them beyond their 0.5 m blind range (a wall beside a side sensor is invisible).
  double rcf_x_min_m = 0.4;
  double rcf_length_m = 1.0;
  double rcf_outer_m = 0.7;

  double half_width_m() const { return robot_radius_m + lateral_margin_m; }
  void validate() const;
};

struct ControllerRegions {
  Region ca;       // collision avoidance: the front part of the CA disc within the swept corridor
  Region ca_rear;  // the rear part of that disc (guards CA's reversing), may be checked by rear sensors
  Region oa;       // obstacle avoidance: the swept corridor ahead
  Region rcf;      // reactive corridor following: left and right peripheral bands
  void validate() const;
};

// CA   = Disc(ca_radius) minus {x < 0} minus {|y| > half_width}
// rear = Disc(ca_radius) minus {x >= 0} minus {|y| > half_width}
// OA   = Rectangle x in [0, oa_length], |y| <= half_width
// RCF  = Rectangles x in [rcf_x_min, rcf_length], half_width <= |y| <= rcf_outer
ControllerRegions default_regions(const RegionGeometry& geometry = {});

}  // namespace afnav
