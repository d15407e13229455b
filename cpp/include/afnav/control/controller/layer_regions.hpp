#pragma once
// The control regions of the layers (robot frame, x forward, y left) [m], and their defaults derived
// from the robot's radius, its top speed and the sonar's blind range. See docs/controller.md.
#include "afnav/control/regions.hpp"

namespace afnav {

// The default regions are built for kSpeedLevels speeds, V = v_max x k / (kSpeedLevels - 1), k = 0 ..
// kSpeedLevels - 1; a tick uses those of the smallest level at or above the robot's current speed.
inline constexpr int kSpeedLevels = 4;  // [levels]

// The numbers the default regions are built from. The swept lane ahead, which CA, OA and the RCF
// bands' inner edges follow, reaches robot_radius_m + a clearance each side of the centre line; the
// clearance grows linearly with the speed from clearance_m standing to top_speed_clearance_m at the
// robot's top speed, as a protective field grows with the speed: 0.25 m standing (a 0.8 m doorway
// leaves 0.15 m to spare each side), 0.35 m at 0.3 m/s.
struct RegionGeometry {
  double robot_radius_m = 0.2;        // the robot's radius (paper: 20 cm) [m]
  double clearance_m = 0.05;            // the lane's clearance each side of the robot at standstill [m]
  double top_speed_clearance_m = 0.15;  // the lane's clearance each side at the robot's top speed [m]
  double ca_radius_m = 0.75;          // CA disc: radius 0.2 + the 0.5 m blind range + 0.05, a ring every sensor within 0.2 m of the centre sees [m]
  double oa_length_m = 1.5;           // OA lane reaches this far ahead of the centre: radius + about 4 s at 0.3 m/s [m]
  double rcf_length_m = 1.0;          // RCF bands reach this far ahead; they start at 2 x robot_radius_m, where side sensors see past their blind range [m]
  double rcf_outer_m = 0.7;           // RCF bands' outer edge, |y| [m]; beyond it walls are AFF's

  // The lane's half width at speed v of a robot whose top speed is v_max [m]; v is clamped into [0, v_max].
  double half_width_m(double v_m_s, double v_max_m_s) const;
  double rcf_x_min_m() const { return 2.0 * robot_radius_m; }  // [m]
  void validate() const;
};

struct ControllerRegions {
  Region ca;       // collision avoidance: the front part of the CA disc within the swept corridor
  Region ca_rear;  // the rear part of that disc (guards CA's reversing), may be checked by rear sensors
  Region oa;       // obstacle avoidance: the swept corridor ahead
  Region rcf;      // reactive corridor following: left and right peripheral bands
  void validate() const;
};

// At speed v (top speed v_max), with w = half_width_m(v, v_max):
// CA   = Disc(ca_radius) minus {x < 0} minus {|y| > w}
// rear = Disc(ca_radius) minus {x >= 0} minus {|y| > w}
// OA   = Rectangle x in [0, oa_length], |y| <= w
// RCF  = Rectangles x in [rcf_x_min, rcf_length], w <= |y| <= rcf_outer
// Throws InvalidArgument when rcf_outer_m is not beyond w.
ControllerRegions default_regions(const RegionGeometry& geometry = {}, double v_m_s = 0.3, double v_max_m_s = 0.3);

}  // namespace afnav
