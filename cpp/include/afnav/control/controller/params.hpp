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

#include "afnav/control/controller/capacity.hpp"
#include "afnav/control/controller/layer_regions.hpp"

namespace afnav {

// What the robot may be commanded. Every output is clamped into these limits.
struct RobotLimits {
  double v_min_m_s = -0.1;       // most negative linear velocity [m/s] (CA reverses at -0.1 m/s)
  double v_max_m_s = 0.3;        // top linear velocity [m/s] (paper's robot)
  double omega_max_rad_s = 1.0;  // |omega| limit [rad/s]
  void validate() const;
};

// Collision avoidance (paper Eq. 12 and text).
struct CollisionAvoidanceParams {
  double threshold = 0.1;          // T_CA: peak amplitude of one cell in the CA region
  double omega_rad_s = 0.5;        // fixed rotation rate away from the closest side [rad/s] (paper)
  double reverse_v_m_s = -0.1;     // linear velocity once CA has acted reverse_after_ticks times [m/s] (paper)
  int reverse_after_ticks = 4;     // consecutive CA ticks before reversing (paper: four or more)
  bool rear_guard = true;          // do not reverse while the rear CA region is occupied (> threshold)
  // CA turns the way the input turns (when |omega_i| >= turn_toward_input_min_rad_s) instead of away
  // from the nearer side: a guidance that steers to free headings (GuidanceParams::slide_look_ahead_m)
  // knows which way round is open; the robot is round, so either turn on the spot is safe. Smaller
  // input turns keep the paper's rule. false: the paper's rule always. Default true (measured:
  // docs/controller.md "CA's turn direction").
  bool turn_toward_input = true;
  double turn_toward_input_min_rad_s = 0.05;  // [rad/s], >= 0
  void validate() const;
};

// Obstacle avoidance (Eq. 13): omega = omega_i - lambda sum(E M / r^2) / sum(E |M|),
// V = V_i clamp(1 - mu sum(E |M|), 0, 1).
struct ObstacleAvoidanceParams {
  double threshold = 0.05;         // T_OA: peak amplitude of one cell in the OA region
  double lambda_rad_m2_s = 1.0;    // lambda_OA [rad m^2 / s] (paper: 1)
  double mu_per_amplitude = 0.005;  // mu_OA [1 / (amplitude x cell)] (paper: 1 on its own scale)
  void validate() const;
};

// Reactive corridor following (Eq. 14): omega = omega_i - lambda sum(E M / r^2) / sum(E |M|), V = V_i.
struct ReactiveCorridorParams {
  double threshold = 0.05;        // T_RCF: peak amplitude of one cell in the RCF region
  double lambda_rad_m2_s = 1.0;   // lambda_RCF [rad m^2 / s] (paper: 1)
  void validate() const;
};

// Acoustic flow following (Eqs. 15-17): Gamma(d) over lateral distances d = +-(d_min, d_min + d_step,
// ..., d_max), the flow line of each d one grid cell wide at every azimuth (the paper's F_{d,j}).
struct FlowFollowingParams {
  double threshold_single = 0.02;      // T_AF,single on Gamma [amplitude sqrt(m)]
  double threshold_corridor = 0.015;  // T_AF,corr on Gamma, both walls [amplitude sqrt(m)]
  double lambda_rad_per_m_s = 1.0;     // lambda_AFF [rad / (m s)] (paper: 1)
  double d_min_m = 0.3;                // nearest lateral distance [m]
  double d_max_m = 2.0;                // farthest lateral distance [m]
  double d_step_m = 0.05;              // spacing of lateral distances [m]
  int min_line_cells = 10;             // a sensor that sees fewer cells of a line ignores that line
  // The single-wall law uses d_p only if it is on the same side and within this distance of d_s [m].
  double max_wall_jump_m = 0.2;
  void validate() const;
  int lateral_distance_count() const;  // 2 x the number of d in [d_min, d_max]
};

// Echo memory (echo_memory.hpp; an afnav addition, docs/controller.md "Echo memory").
struct EchoMemoryParams {
  double horizon_s = 3.0;           // an unobservable echo is kept this long [s]; 0: no memory (the paper)
  double tick_period_s = 0.1;       // time between ticks: the previous command moved the robot this long [s]
  double record_radius_m = 0.9;     // echoes this close to the robot's centre and above T_OA are remembered [m]
  double max_distance_m = 1.6;      // echoes farther than this from the robot's centre are dropped [m]
  double visible_margin_m = 0.02;   // observable needs range >= the grid's first range + this [m]
  double visible_margin_rad = 0.035;  // and azimuth this far inside the grid's edges [rad] (2 deg)
  // The blind range's edge band: an echo observable at a range below the grid's first range +
  // visible_margin_m + edge_band_m is forgotten only if the live image shows an echo in its column
  // (+-1 azimuth bin) no farther than its range + edge_tolerance_m. An echo's place at the edge of
  // the blind range is empty in the image also when its reflector moved (a person walking up to
  // the robot) or the memory lagged it by up to a tick into the blind range, where no echo can
  // show it (docs/controller.md "The blind range's edge"). 0: off (observable = forgotten).
  double edge_band_m = 0.12;        // [m], >= 0: closing speeds up to 1.2 m/s over one 0.1 s tick
  double edge_tolerance_m = 0.05;   // [m], >= 0
  int capacity = 4096;              // most echoes held (the oldest is replaced)
  // The sidelobe ghost test (sidelobe_filter.hpp, docs/controller.md "Sidelobe ghosts"): with the
  // sonar's sidelobe envelope G(du) and ghost_margin > 0, a column's echo is recorded only if it
  // is above ghost_margin x the largest sidelobe that the strong cells within ghost_window_m of its
  // range put into its column. The envelope belongs to the sonar (microphone layout and call):
  // ErtisSimulator::sidelobe_envelope() for the simulated eRTIS; the closed loop fills it in from
  // the simulator when it is empty. Empty: the test is off, whatever the margin.
  std::vector<float> sidelobe_envelope;  // G at du = (j - (n - 1) / 2) x sidelobe_du, n odd; each in [0, 2]
  double sidelobe_du = 0.01;             // its step in u = sin(azimuth), > 0
  double ghost_window_m = 0.03;          // range over which a strong echo's sidelobes spread, each side [m], in (0, 0.5]
  double ghost_margin = 1.5;             // >= 0; 0: off (1.5: docs/experiment.md "Deadlocks: the ghost test, the approach gain, the detour side")
  // The approach gain (docs/controller.md "The approach gain"): a remembered echo counts in CA and
  // OA with its amplitude when seen x (range when seen / range now)^approach_gain_exponent, both
  // from the sensor that saw it, at most approach_gain_max: the amplitude the sensor would read if
  // it were not blind (a wall's echo grows as 1/r, a point's as 1/r^2). Without it an obstacle
  // recorded at the edge of the record radius, just above T_OA, never reaches T_CA however close the
  // robot comes. 0: off (the amplitude as seen).
  double approach_gain_exponent = 1.0;  // in [0, 2]; 1: a wall's 1/r, the weakest growth of any reflector
  double approach_gain_max = 8.0;       // >= 1
  void validate() const;
};

// The arc guard on the final command (arc_guard.hpp, docs/controller.md "The arc guard").
struct ArcGuardParams {
  double horizon_s = 1.0;  // V may be at most (free arc length) / this [s]; 0: the guard is off
  double margin_m = 0.03;  // clearance added to the robot's radius [m], >= 0
  int speed_steps = 10;    // V is tried at k / speed_steps of the layers' V, k = speed_steps .. 1; >= 1
  void validate() const;
};

struct ControllerParams {
  RobotLimits limits;
  CollisionAvoidanceParams ca;
  ObstacleAvoidanceParams oa;
  ReactiveCorridorParams rcf;
  FlowFollowingParams aff;
  EchoMemoryParams memory;
  ArcGuardParams guard;  // the arc guard on the final command (arc_guard.hpp); horizon_s = 0: off
  RegionGeometry geometry;                         // builds the default regions
  std::optional<ControllerRegions> custom_regions;  // replaces them when set
  double energy_cap = 1000.0;  // cells above this (and +inf) count as this amplitude
  // CA, OA and RCF count each cell's amplitude above the clutter floor: the sidelobes of the
  // array's point-spread function (about -20 dB of a strong echo) and noise. AFF reads the flow
  // lines unfloored.
  double clutter_floor = 0.05;  // absolute floor [amplitude], >= 0
  bool stop_when_blind = true;  // no usable sensor: V = 0, omega = 0 (else pass the input through)
  // OA, RCF and the AFF corridor law scale their steering correction (the lambda term) by
  // clamp(V_i / steering_full_speed_m_s, 0, 1): the paper's law whenever the input drives forward
  // at this speed or more, and no correction when the input turns on the spot (V_i <= 0). A turn in
  // place needs none (the robot is round), and an uncorrected law cancels it and holds the robot
  // still facing the obstacle (seen with sparse waypoints). 0: the paper's law at every speed.
  double steering_full_speed_m_s = 0.05;  // [m/s], >= 0 (0: off, the paper's law; 0.05 fades below 5 cm/s)

  ControllerRegions regions() const { return custom_regions ? *custom_regions : default_regions(geometry); }
  void validate() const;  // every sub-struct, the regions, and CA's rates within the limits
};

}  // namespace afnav
