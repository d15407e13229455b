#pragma once
// What a closed-loop run returns: one row per control tick, the collision events, the waypoints
// reached, the outcome; optionally the energyscapes of some ticks.
#include <cstdint>
#include <vector>

#include "afnav/sim/loop/run_series.hpp"
#include "afnav/sim/scene.hpp"
#include "afnav/sim/world/collision_event.hpp"

namespace afnav::sim {

enum class Outcome { kReached, kTimeout, kCollision };
const char* to_string(Outcome outcome);

struct WaypointReached {
  int index = 0;
  double t_s = 0.0;
};

struct RunResult {
  // One vector per series of run_series.hpp (one row per tick, at its start).
#define AFNAV_DECLARE_SERIES(type, name, meaning) std::vector<type> name;
  AFNAV_RUN_SERIES(AFNAV_DECLARE_SERIES)
  AFNAV_AGENT_SERIES(AFNAV_DECLARE_SERIES)  // [tick * n_agents + i]
#undef AFNAV_DECLARE_SERIES
  int n_agents = 0;

  std::vector<CollisionEvent> collisions;
  std::vector<WaypointReached> waypoints_reached;
  Outcome outcome = Outcome::kTimeout;
  Pose2D start;
  Pose2D end;
  double duration_s = 0.0;           // simulated time at the end [s]
  int route_plans = 0;               // routes planned (guidance.route = "planned"; 0 otherwise)
  double min_clearance_m = 0.0;      // over every physics step
  double mean_clearance_m = 0.0;     // over every physics step
  double path_length_m = 0.0;        // robot centre, summed over physics steps

  // Recorded obstacle points (LoopParams::record_obstacle_points): those the guidance got at tick k
  // are obstacle_points_[xy]_m[obstacle_point_offsets[k] .. obstacle_point_offsets[k + 1]), in the
  // robot frame of tick k - 1 (x forward, y left [m]: the policy's points after its last step; at
  // tick 0, none). Empty when not recorded.
  std::vector<std::int64_t> obstacle_point_offsets;
  std::vector<double> obstacle_points_x_m, obstacle_points_y_m;

  // Recorded energyscapes: frames[((f * n_sensors + j) * frame_ranges + i) * frame_azimuths + k].
  std::vector<int> frame_ticks;
  std::vector<float> frames;
  int frame_sensors = 0, frame_ranges = 0, frame_azimuths = 0;
};

}  // namespace afnav::sim
