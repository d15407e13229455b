#pragma once
// Control regions in the robot frame (x forward, y left) [m], built from the paper's primitive
// shapes, and the union-minus-union Region that a control layer uses.
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

namespace afnav {

// Disc around a centre (default: the robot's centre).
struct Disc {
  double radius_m = 0.4;
  double center_x_m = 0.0;
  double center_y_m = 0.0;
  void validate() const;
  bool contains(const Eigen::Vector2d& p_m) const;
};

// Axis-aligned rectangle: between the lateral lines y = y_min and y = y_max, from x_min to x_max.
struct Rectangle {
  double x_min_m = 0.0;
  double x_max_m = 1.0;
  double y_min_m = -0.5;
  double y_max_m = 0.5;
  void validate() const;
  bool contains(const Eigen::Vector2d& p_m) const;
};

// Trapezoid symmetric about y = center_y: from x_near to x_far, its half width changes linearly from
// half_width_near to half_width_far.
struct Trapezoid {
  double x_near_m = 0.0;
  double x_far_m = 1.0;
  double half_width_near_m = 0.3;
  double half_width_far_m = 0.5;
  double center_y_m = 0.0;
  void validate() const;
  bool contains(const Eigen::Vector2d& p_m) const;
};

// Angular sector seen from the robot's centre: bearing in [angle_min, angle_max] (from the x axis,
// + left, within [-pi, pi]), distance from the centre in [r_min, r_max].
struct Sector {
  double angle_min_rad = -0.5;
  double angle_max_rad = 0.5;
  double r_min_m = 0.0;
  double r_max_m = 1.0;
  void validate() const;
  bool contains(const Eigen::Vector2d& p_m) const;
};

// The lateral line y = d with a width, between x_min and x_max. Its mask is the set of grid cells on
// the linear-motion flow line of d (plus the cells within width / 2 of the line).
struct LateralLine {
  double d_m = 0.5;
  double width_m = 0.0;
  double x_min_m = -std::numeric_limits<double>::infinity();
  double x_max_m = std::numeric_limits<double>::infinity();
  void validate() const;
  bool contains(const Eigen::Vector2d& p_m) const;
};

using Primitive = std::variant<Disc, Rectangle, Trapezoid, Sector, LateralLine>;

void validate_primitive(const Primitive& primitive);
bool primitive_contains(const Primitive& primitive, const Eigen::Vector2d& p_m);

// A control region: points in any `include` primitive and in no `exclude` primitive.
struct Region {
  std::vector<Primitive> include;
  std::vector<Primitive> exclude;
  void validate() const;  // throws when include is empty or a primitive is invalid
  bool contains(const Eigen::Vector2d& p_m) const;
};

// The side of the robot a point lies on: +1 left (y >= 0; a point dead ahead counts as left),
// -1 right (y < 0).
inline int side_of(const Eigen::Vector2d& p_m) { return p_m.y() >= 0.0 ? 1 : -1; }

}  // namespace afnav
