#pragma once
// Helpers that turn solids into the counter-clockwise edge segments a WorldSpec holds (outward
// normal on the right of a -> b, as the Scene expects).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "afnav/sim/world/world_spec.hpp"

namespace afnav::sim {

struct SurfaceProps {
  double reflectivity = WallSegment{}.reflectivity;  // in [0, 1]
  double roughness = WallSegment{}.roughness;        // >= 0
};

// A closed polygon (>= 3 vertices, either winding; stored counter-clockwise) as one wall per edge,
// all with `label`. Throws InvalidArgument for fewer than 3 vertices or zero area.
void append_polygon(WorldSpec& spec, std::vector<Eigen::Vector2d> vertices_m, const std::string& label,
                    const SurfaceProps& surface = {});

// A rectangle of size (length_m x width_m) centred at center_m, its length along heading_rad.
void append_box(WorldSpec& spec, const Eigen::Vector2d& center_m, double length_m, double width_m,
                double heading_rad, const std::string& label, const SurfaceProps& surface = {});

// A free-standing wall from a to b with a thickness [m] (> 0): a thin box whose long sides run
// parallel to a -> b.
void append_thick_wall(WorldSpec& spec, const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m,
                       double thickness_m, const std::string& label, const SurfaceProps& surface = {});

// The corners of a box, counter-clockwise.
std::vector<Eigen::Vector2d> box_corners(const Eigen::Vector2d& center_m, double length_m, double width_m,
                                         double heading_rad);

}  // namespace afnav::sim
