#pragma once
// What a sonar can see: the world's geometry at one instant, in the world frame [m]. The world
// (Box2D) fills it every tick, moving agents included; the sonar simulator reads it. Polygons and
// boxes are given as their edge segments (counter-clockwise for a solid, so the outward normal is
// on the right of a -> b).
#include <vector>

#include <Eigen/Core>

namespace afnav::sim {

// A planar pose in the world frame.
struct Pose2D {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;  // from the world x axis, counter-clockwise
};

struct WallSegment {
  Eigen::Vector2d a_m{0.0, 0.0};
  Eigen::Vector2d b_m{1.0, 0.0};
  double reflectivity = 1.0;  // amplitude factor of its specular and corner echoes, in [0, 1]
  double roughness = 1.0;     // density factor of its diffuse scatterers (0 = mirror-smooth), >= 0
  void validate() const;
};

struct CircleObstacle {
  Eigen::Vector2d center_m{0.0, 0.0};
  double radius_m = 0.1;
  double reflectivity = 1.0;  // in [0, 1]
  void validate() const;
};

struct Scene {
  std::vector<WallSegment> segments;
  std::vector<CircleObstacle> circles;
  void validate() const;  // throws afnav::InvalidArgument naming the element and value
};

}  // namespace afnav::sim
