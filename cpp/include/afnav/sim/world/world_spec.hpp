#pragma once
// The geometry a World is built from, in the world frame [m]: static walls (segments; polygons,
// boxes and free-standing walls become their counter-clockwise edge segments, see builders.hpp),
// static circles (pillars, bins) and moving agents. Plain data; validate() names the bad element.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "afnav/sim/scene.hpp"

namespace afnav::sim {

struct StaticWall {
  WallSegment segment;        // a -> b; zero thickness; collides on both sides
  std::string label = "wall";  // what a collision event names ("corridor wall", "door 2", ...)
};

struct StaticCircle {
  CircleObstacle circle;
  std::string label = "circle";
};

enum class AgentShape { kCircle, kBox };

// A moving object (person, AGV) that follows its own waypoint loop at its own speed. It is a
// kinematic Box2D body: it pushes the robot (a contact, counted as a collision). It yields as a
// person does and as an AGV's protective field (ISO 3691-4) makes it: it holds still while the
// robot's body is in the strip ahead of it, yield_distance_m deep beyond its front and its own
// half width + the robot's radius + yield_side_margin_m to each side of its path (so it does not
// brush past a robot beside its path either); yield_distance_m = 0 never yields
// (walks into the robot blind). After yield_patience_s of holding still it steps round the robot:
// sideways (away from the robot, at half its speed) just far enough to pass it, on along its path
// past it, and back onto the path, if that lane is free of walls and circles on one side; else it
// keeps waiting. yield_patience_s = 0 waits for ever. See docs/world.md, "Agents".
struct AgentSpec {
  std::string label = "agent";
  AgentShape shape = AgentShape::kCircle;
  double radius_m = 0.25;              // circle radius [m] (kCircle)
  double length_m = 0.8;               // box extent along its direction of travel [m] (kBox)
  double width_m = 0.5;                // box extent across it [m] (kBox)
  double speed_m_s = 1.0;              // walking / driving speed [m/s], > 0
  double turn_rate_rad_s = 3.0;        // how fast a box turns onto its next leg [rad/s], > 0
  double start_delay_s = 0.0;          // stands still at waypoints_m[0] until then [s], >= 0
  bool loop = true;                    // after the last waypoint go back to the first; else stop
  double reflectivity = 1.0;           // in [0, 1]
  double yield_distance_m = 0.5;       // depth of the strip ahead in which the robot stops it [m], >= 0
  double yield_side_margin_m = 0.15;   // the strip's extra half width beyond touching distance [m], >= 0
  double yield_patience_s = 3.0;       // held still this long, it steps round the robot [s]; 0 = waits for ever
  double sidestep_max_m = 1.0;         // the farthest it steps off its path to pass [m], > 0
  std::vector<Eigen::Vector2d> waypoints_m;  // >= 2 points; the agent starts at the first
  void validate() const;  // throws afnav::InvalidArgument naming the field and value
};

struct WorldSpec {
  std::vector<StaticWall> walls;
  std::vector<StaticCircle> circles;
  std::vector<AgentSpec> agents;
  void validate() const;  // throws afnav::InvalidArgument("WorldSpec.walls[3]: ...")
};

}  // namespace afnav::sim
