#pragma once
// Reflectors of a Scene seen from one sonar pose, in the sensor frame (x = boresight, y = left):
//  - specular point of every segment (closest point; Gaussian lobe when it is an endpoint),
//  - diffuse rough-surface scatterers spaced along every segment, fixed in the segment's own
//    coordinate (arc length from a), so they move rigidly with it and stay put for a moving sensor,
//  - edges at free segment endpoints and at convex joints (weak diffraction),
//  - concave corners where two segments meet and the sensor sees the inside of the wedge (strong),
//  - the specular point of every circle (convex cylinder).
// Each is kept only if a ray from the sensor reaches it unoccluded by the other segments and circles.
// Amplitudes follow geometric optics in a 2D world of infinitely tall walls: a wall's mirror image
// gives an echo 1 / (2 d), so its strength is s = d / 2; a cylinder of radius a gives
// s = (d / 2) sqrt(a / (a + d)).
#include <cstddef>
#include <vector>

#include "afnav/sim/scene.hpp"
#include "afnav/sim/sonar/reflector.hpp"

namespace afnav::sim {

struct ReflectorModelParams {
  double specular_gain = 1.0;             // factor on the mirror amplitude (x reflectivity)
  double specular_lobe_rad = 0.1745329;   // b of the lobe exp(-a^2 / (2 b^2)) off the normal [rad] (10 deg)
  double diffuse_spacing_m = 0.05;        // spacing of rough-surface scatterers along a segment [m]
  // Strength of one scatterer at the default spacing (x roughness x cos(incidence) x a fixed random
  // factor of mean square 1); scaled by sqrt(spacing / 0.05 m) so the diffuse energy per metre of
  // wall does not depend on the spacing.
  double diffuse_strength = 0.05;
  double edge_strength = 0.02;            // strength of a free endpoint or convex joint (x reflectivity)
  double corner_gain = 1.0;               // factor on a concave corner's mirror amplitude d / 2
  double circle_gain = 1.0;               // factor on a cylinder's specular amplitude
  double joint_tolerance_m = 1e-6;        // endpoints closer than this are one joint [m]
  double min_range_m = 0.05;              // reflectors nearer than this are dropped [m]
  double max_range_m = 5.6;               // reflectors farther than this are dropped [m]
  double max_abs_azimuth_rad = 1.9198622;  // reflectors beyond +-110 deg off boresight are dropped [rad]

  void validate() const;
};

class SceneReflectors {
 public:
  // capacity: most reflectors kept per call; more are dropped (counted in dropped()).
  SceneReflectors(const ReflectorModelParams& params, std::size_t capacity);

  // Reflectors of scene_world seen from a sonar at sensor_pose_world (position and boresight
  // heading). No allocation while the scene has at most as many segments as seen before.
  const std::vector<PointReflector>& extract(const Scene& scene_world, const Pose2D& sensor_pose_world);

  std::size_t dropped() const { return dropped_; }
  const std::vector<PointReflector>& reflectors() const { return out_; }
  const ReflectorModelParams& params() const { return params_; }

 private:
  bool visible(const Eigen::Vector2d& p, int skip_segment_a, int skip_segment_b, int skip_circle) const;
  void add(const Eigen::Vector2d& p, double strength, ReflectorKind kind);
  // The steps of extract(), in order: the scene in the sensor frame (a_, b_, seg_*, centers_,
  // radii_), the segments' joints, then per segment i (its sensor-frame start a, direction e = b - a
  // of length len, unit normal n, nearest point q at parameter t and distance d [m]) its
  // reflectors, then the circles'.
  void to_sensor_frame(const Scene& scene_world, const Pose2D& sensor_pose_world);
  void find_joints();
  void add_specular(int i, const WallSegment& seg, const Eigen::Vector2d& n, const Eigen::Vector2d& q, double t,
                    double d);
  void add_diffuse(int i, const WallSegment& seg, const Eigen::Vector2d& a, const Eigen::Vector2d& e,
                   const Eigen::Vector2d& n, double len);
  void add_endpoints(int i, const Scene& scene_world);  // free ends: edges; joints: corners or edges
  void add_circles(const Scene& scene_world);

  ReflectorModelParams params_;
  std::size_t capacity_;
  std::size_t dropped_ = 0;
  std::vector<PointReflector> out_;
  // Scratch, in the sensor frame: segment endpoints, circle centres, joint partners.
  std::vector<Eigen::Vector2d> a_, b_, centers_;
  std::vector<double> radii_;
  // The same segments as arrays (a's coordinates, e = b - a), zero-padded to whole lanes.
  std::vector<double> seg_ax_, seg_ay_, seg_ex_, seg_ey_;
  std::vector<int> joint_a_, joint_b_;  // index of the segment sharing endpoint a / b, or -1
  mutable int last_blocker_ = -1;       // the segment that hid the last hidden point (a hint only)
};

}  // namespace afnav::sim
