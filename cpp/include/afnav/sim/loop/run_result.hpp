#pragma once
// What a closed-loop run returns: one row per control tick, the collision events, the waypoints
// reached, the outcome; optionally the energyscapes of some ticks.
#include <cstdint>
#include <vector>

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
  // One row per tick, at its start (the command then holds for the tick).
  std::vector<double> t_s, x_m, y_m, heading_rad;
  std::vector<double> v_m_s, omega_rad_s;            // what the wheels did at the tick's start
  std::vector<double> v_cmd_m_s, omega_cmd_rad_s;    // the policy's command
  std::vector<double> v_in_m_s, omega_in_rad_s;      // the guidance input
  std::vector<int> layer;                            // the layer that acted (0 = input)
  std::vector<int> waypoint_index;                   // the waypoint steered to
  std::vector<int> detour_side;                      // guidance detour: 0 none, +1 left, -1 right
  std::vector<int> slide_side;                       // guidance sliding round an obstacle: 0 none, +1 left, -1 right
  std::vector<int> stalled_turn;                     // guidance turning on the spot through a stalled turn: 1, else 0
  std::vector<int> arc_guarded;                      // the controller's arc guard lowered V: 1, else 0
  std::vector<int> sensors_used;                     // bit j: the policy used sensor j's frame (PolicyCommand)
  std::vector<double> clearance_m;                   // smallest over the tick's physics steps
  std::vector<double> agent_x_m, agent_y_m, agent_heading_rad;  // [tick * n_agents + i]
  // What the policy knew of agent i after its step (AgentGaps, agent_perception.hpp): the distance
  // [m] from the agent's outline to the nearest of its obstacle points, to the nearest seen this
  // tick, and from the robot's body to the nearest point on the agent; +infinity: none.
  // [tick * n_agents + i]
  std::vector<double> agent_memory_gap_m, agent_seen_gap_m, agent_memory_clearance_m;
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
