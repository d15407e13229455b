#pragma once
// Everything one closed-loop run needs besides its seed, its energyscape source and its policy.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "afnav/control/guidance/guidance_params.hpp"
#include "afnav/control/sensor_mount.hpp"
#include "afnav/sim/loop/route_planner.hpp"
#include "afnav/sim/loop/sensor_fault.hpp"
#include "afnav/sim/world/robot_params.hpp"
#include "afnav/sim/world/world_spec.hpp"

namespace afnav::sim {

// The rectangle the start pose is drawn from (uniformly, from the run's seed), and the headings.
struct StartZone {
  double x_min_m = 0.0, x_max_m = 0.0;  // x_min <= x_max [m]
  double y_min_m = 0.0, y_max_m = 0.0;  // y_min <= y_max [m]
  double heading_min_rad = 0.0, heading_max_rad = 0.0;  // heading_min <= heading_max [rad]
  double min_clearance_m = 0.05;  // a drawn pose closer than this to an obstacle is drawn again [m], >= 0
  void validate() const;
};

struct LoopParams {
  double tick_s = 0.1;             // sensor and control period [s] (paper: 10 Hz), > 0
  int physics_substeps = 10;       // physics steps per tick, >= 1
  double timeout_s = 300.0;        // the run ends unfinished after this much simulated time [s], > 0
  bool stop_on_collision = false;  // end the run at its first collision
  int record_every_ticks = 0;      // keep every n-th tick's energyscapes (for videos); 0 = none
  int record_range_pool = 8;       // ... max-pooled over this many range bins, >= 1
  // Render only the cells the policy reads (CommandPolicy::cells_read; recorded ticks in full). The
  // run is the same either way: the policy sees the same values at the cells it reads.
  bool render_only_read_cells = true;
  // Hand the policy the robot's measured motion over each tick (odometry.hpp), as a robot's wheel
  // odometry would; false: the policy knows only its own commands (the echo memory moves by them).
  bool odometry = true;
  // Keep, every tick, the obstacle points the guidance slides on (CommandPolicy::obstacle_points;
  // for the layered controller, its echo memory): RunResult::obstacle_points_*. Off: none kept.
  bool record_obstacle_points = false;
  void validate() const;
};

struct LoopSetup {
  WorldSpec world;
  RobotParams robot;
  StartZone start_zone;
  std::vector<Eigen::Vector2d> waypoints_m;  // >= 1, in order
  GuidanceParams guidance;
  std::vector<SensorMount> sensors;          // may be empty (guidance alone)
  LoopParams loop;
  // Sensor faults (sensor_fault.hpp): each sensor < sensors.size(); two faults of one sensor must
  // not overlap in time.
  std::vector<SensorFault> faults;
  // guidance.route = "planned": the static map's route costs (planned_route.hpp); empty: the
  // waypoint guidance alone (the paper's sparse waypoints).
  RouteGrid route_grid;
  void validate() const;  // throws afnav::InvalidArgument("LoopSetup.<field>...")
};

}  // namespace afnav::sim
