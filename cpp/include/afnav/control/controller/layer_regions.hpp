#pragma once
// The control regions of the layers (robot frame, x forward, y left) [m], and their defaults derived
// from the robot's radius and the sonar's blind range. See docs/controller.md.
#include "afnav/control/regions.hpp"

namespace afnav {

// The numbers the default regions are built from. The swept lane ahead, which CA, OA and the RCF
// bands' inner edges follow, reaches robot_radius_m + clearance_m each side of the centre line.
struct RegionGeometry {
  double robot_radius_m = 0.2;  // the robot's radius (paper: 20 cm) [m]
  double clearance_m = 0.15;    // the swept lane's clearance each side of the robot: half width 0.35 m [m]
  double ca_radius_m = 0.75;    // CA disc: radius 0.2 + the 0.5 m blind range + 0.05, a ring every sensor within 0.2 m of the centre sees [m]
  double oa_length_m = 1.5;     // OA lane reaches this far ahead of the centre: radius + about 4 s at 0.3 m/s [m]
  double rcf_length_m = 1.0;    // RCF bands reach this far ahead; they start at 2 x robot_radius_m, where side sensors see past their blind range [m]
  double rcf_outer_m = 0.7;     // RCF bands' outer edge, |y| [m]; beyond it walls are AFF's

  double half_width_m() const { return robot_radius_m + clearance_m; }  // the swept lane's half width [m]
  double rcf_x_min_m() const { return 2.0 * robot_radius_m; }          // where the RCF bands start [m]
  void validate() const;
};

struct ControllerRegions {
  Region ca;       // collision avoidance: the front part of the CA disc within the swept corridor
  Region ca_rear;  // the rear part of that disc (guards CA's reversing), may be checked by rear sensors
  Region oa;       // obstacle avoidance: the swept corridor ahead
  Region rcf;      // reactive corridor following: left and right peripheral bands
  void validate() const;
};

// With w = half_width_m():
// CA   = Disc(ca_radius) minus {x < 0} minus {|y| > w}
// rear = Disc(ca_radius) minus {x >= 0} minus {|y| > w}
// OA   = Rectangle x in [0, oa_length], |y| <= w
// RCF  = Rectangles x in [rcf_x_min, rcf_length], w <= |y| <= rcf_outer
// Throws InvalidArgument when the geometry is invalid (RegionGeometry::validate).
ControllerRegions default_regions(const RegionGeometry& geometry = {});

}  // namespace afnav
