#pragma once
// Parameters of the layered controller: plain structs with in-class defaults (the paper's values
// where it gives them) and validate(), which throws afnav::InvalidArgument naming field and value.
// The same defaults are shipped as data in python/afnav/presets/controller.toml (tested equal).
//
// Energy scale (every threshold): energyscape amplitude units in which an ideal point reflector of
// strength 1 at 1 m on boresight peaks at 1.0 (1/R^2 spreading: ~4 at 0.5 m, 0.25 at 2 m); wall
// scatterers are ~0.02-0.3 per cell, the noise floor ~1e-3. Why each value: docs/controller.md.
#include <limits>
#include <optional>
#include <vector>

#include "afnav/control/controller/layer_regions.hpp"

namespace afnav {

// What the robot may be commanded. Every output is clamped into these limits.
struct RobotLimits {
  double v_min_m_s = -0.1;       // most negative linear velocity, CA's reversing speed [m/s] (paper: -0.1)
  double v_max_m_s = 0.3;        // top linear velocity [m/s] (paper's robot)
  double omega_max_rad_s = 1.0;  // |omega| limit [rad/s]
  void validate() const;
};

// Collision avoidance (paper Eq. 12 and text). CA turns the way the input turns (when it turns by
// at least 0.05 rad/s) with turn_toward_input, else away from the nearer side (the paper's rule).
// After reverse_after_ticks consecutive CA ticks it reverses at RobotLimits::v_min_m_s.
struct CollisionAvoidanceParams {
  double threshold = 0.1;          // T_CA: peak cell amplitude above the clutter floor [amplitude]
  double omega_rad_s = 0.5;        // fixed rotation rate away from the closest side [rad/s] (paper)
  int reverse_after_ticks = 4;     // consecutive CA ticks before reversing [ticks] (paper: four or more)
  bool rear_guard = true;          // do not reverse while the rear CA region is occupied [on/off]
  bool turn_toward_input = true;   // turn the way a turning input turns, not away from the nearer side [on/off]
  void validate() const;
};

// Obstacle avoidance (Eq. 13): omega = omega_i - lambda sum(E M / r^2) / sum(E |M|),
// V = V_i clamp(1 - mu sum(E |M|), 0, 1).
struct ObstacleAvoidanceParams {
  double threshold = 0.05;          // T_OA: peak cell amplitude above the clutter floor [amplitude]
  double lambda_rad_m2_s = 1.0;     // lambda_OA [rad m^2 / s] (paper: 1)
  double mu_per_amplitude = 0.005;  // mu_OA [1 / (amplitude x cell)] (paper: 1 on its own scale)
  void validate() const;
};

// Reactive corridor following (Eq. 14): omega = omega_i - lambda sum(E M / r^2) / sum(E |M|), V = V_i.
struct ReactiveCorridorParams {
  double threshold = 0.05;        // T_RCF: peak cell amplitude above the clutter floor [amplitude]
  double lambda_rad_m2_s = 1.0;   // lambda_RCF [rad m^2 / s] (paper: 1)
  void validate() const;
};

// Acoustic flow following (Eqs. 15-17): Gamma(d) over lateral distances d = +-(d_min, d_min + d_step,
// ..., d_max), the flow line of each d one grid cell wide at every azimuth (the paper's F_{d,j}); a
// sensor that sees fewer than 10 cells of a line ignores that line.
struct FlowFollowingParams {
  double threshold_single = 0.02;     // T_AF,single on Gamma [amplitude sqrt(m)]
  double threshold_corridor = 0.015;  // T_AF,corr on Gamma, both walls [amplitude sqrt(m)]
  double lambda_rad_per_m_s = 1.0;    // lambda_AFF [rad / (m s)] (paper: 1)
  double d_min_m = 0.3;               // nearest lateral distance [m]
  double d_max_m = 2.0;               // farthest lateral distance [m]
  double d_step_m = 0.05;             // spacing of lateral distances [m]
  double max_wall_jump_m = 0.2;       // the single-wall law uses d_p only on d_s's side and this near it [m]
  void validate() const;
  int lateral_distance_count() const;  // 2 x the number of d in [d_min, d_max]
};

// Echo memory (an afnav addition, docs/controller.md "Echo memory"): the nearest echo of every
// azimuth within record_radius_m and above T_OA, moved with the robot's motion, counts in CA and OA
// while no sensor observes its place: it is forgotten when a used sensor can observe its place
// again, or after horizon_s. The sidelobe ghost test (docs/controller.md "Sidelobe
// ghosts") needs the sonar's envelope G(du), sampled at kSidelobeEnvelopeStep in u = sin(azimuth):
// ErtisSimulator::sidelobe_envelope() for the simulated eRTIS (the closed loop fills it in when it
// is empty); empty: the test is off. A remembered echo counts with its amplitude x (range when
// seen / range now)^approach_gain_exponent (docs/controller.md "The approach gain").
inline constexpr double kSidelobeEnvelopeStep = 0.01;  // the envelope's step in u = sin(azimuth) [dimensionless]

struct EchoMemoryParams {
  double horizon_s = 6.0;                // an unobservable echo is kept at most this long [s]; 0: no memory (the paper)
  double tick_period_s = 0.1;            // time between ticks, how long the last command moved the robot [s]
  double record_radius_m = 0.9;          // echoes this close to the robot's centre are remembered [m]
  double max_distance_m = 1.6;           // echoes farther than this from the robot's centre are dropped [m]
  std::vector<float> sidelobe_envelope;  // the sonar's G(du), odd length, du = 0 in the middle [relative amplitude]
  double ghost_margin = 1.5;             // an echo at most this x the sidelobes there is a ghost [dimensionless]; 0: off
  double approach_gain_exponent = 1.0;   // in [0, 2]; 1: a wall's 1/r growth, 0: off [dimensionless]
  void validate() const;
};

// The arc guard on the final command (docs/controller.md "The arc guard"): V is tried at k / 10 of
// the layers' V, k = 10 .. 1, then 0.
struct ArcGuardParams {
  double horizon_s = 1.0;  // V may be at most (free arc length) / this [s]; 0: the guard is off
  double margin_m = 0.03;  // clearance added to the robot's radius [m], >= 0
  void validate() const;
};

// Cells read are clamped into [0, 1000] amplitude (NaN: 0, +inf: 1000) before any sum. OA, RCF and
// the AFF corridor law fade their steering correction (the lambda term) below steering_full_speed_m_s
// of input speed, to none for a turn on the spot (docs/controller.md "Steering at low speed"). AFF
// reads the flow lines unfloored.
struct ControllerParams {
  RobotLimits limits;
  CollisionAvoidanceParams ca;
  ObstacleAvoidanceParams oa;
  ReactiveCorridorParams rcf;
  FlowFollowingParams aff;
  EchoMemoryParams memory;
  ArcGuardParams guard;
  RegionGeometry geometry;                          // builds the default regions
  std::optional<ControllerRegions> custom_regions;  // replaces them when set
  double clutter_floor = 0.05;            // CA, OA and RCF count amplitude above this (sidelobes, noise) [amplitude]
  bool stop_when_blind = true;            // no usable sensor: stop (false: pass the input through) [on/off]
  double steering_full_speed_m_s = 0.05;  // lambda terms x clamp(V_i / this, 0, 1) [m/s]; 0: the paper's law

  ControllerRegions regions() const { return custom_regions ? *custom_regions : default_regions(geometry); }
  void validate() const;  // every sub-struct, the regions, and CA's rates within the limits
};

}  // namespace afnav
