#pragma once
// The per-tick series of a closed-loop run, listed once. RunResult declares one vector per entry;
// the Python binding fills the run's dict from these lists and exposes their names as
// afnav._core.world.RUN_SERIES and AGENT_SERIES; RunResult.series() (Python) and the parquet
// exports take their columns from those names. Adding a series: one line here, and the line of
// closed_loop.cpp that records its value every tick.
//
// X(type, name, meaning): one value per tick, at the tick's start (the command then holds for the
// tick); the name carries the unit.
#define AFNAV_RUN_SERIES(X)                                                                             \
  X(double, t_s, "simulated time at the tick's start [s]")                                              \
  X(double, x_m, "robot centre, world x [m]")                                                           \
  X(double, y_m, "robot centre, world y [m]")                                                           \
  X(double, heading_rad, "robot heading, world frame [rad]")                                            \
  X(double, v_m_s, "forward speed the wheels drove at the tick's start [m/s]")                          \
  X(double, omega_rad_s, "turn rate the wheels drove at the tick's start [rad/s]")                      \
  X(double, v_cmd_m_s, "the policy's speed command [m/s]")                                              \
  X(double, omega_cmd_rad_s, "the policy's turn-rate command [rad/s]")                                  \
  X(double, v_in_m_s, "the guidance input's speed [m/s]")                                               \
  X(double, omega_in_rad_s, "the guidance input's turn rate [rad/s]")                                   \
  X(int, layer_id, "the layer that acted (afnav::ActiveLayer; 0 = input)")                              \
  X(int, waypoint_index, "the waypoint steered to")                                                     \
  X(int, detour_side, "guidance detour: 0 none, +1 left, -1 right")                                     \
  X(int, slide_side, "guidance sliding round an obstacle: 0 none, +1 left, -1 right")                   \
  X(int, stalled_turn, "guidance turning on the spot through a stalled turn: 1, else 0")                \
  X(int, arc_guarded, "the controller's arc guard lowered V: 1, else 0")                                \
  X(int, sensors_used, "bit j: the policy used sensor j's frame (PolicyCommand)")                       \
  X(double, clearance_m, "smallest robot clearance over the tick's physics steps [m]")

// X(type, name, meaning): per tick and agent, at [tick * n_agents + i]. The gaps are what the
// policy knew of agent i after its step (AgentGaps, agent_perception.hpp); +infinity: none.
#define AFNAV_AGENT_SERIES(X)                                                                           \
  X(double, agent_x_m, "agent centre, world x [m]")                                                     \
  X(double, agent_y_m, "agent centre, world y [m]")                                                     \
  X(double, agent_heading_rad, "agent heading, world frame [rad]")                                      \
  X(double, agent_memory_gap_m, "agent outline to the nearest of the policy's obstacle points [m]")     \
  X(double, agent_seen_gap_m, "agent outline to the nearest obstacle point seen this tick [m]")         \
  X(double, agent_memory_clearance_m, "robot body to the nearest obstacle point on the agent [m]")
