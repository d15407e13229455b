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
  // Turn commitment (afnav additions, docs/controller.md "CA turn commitment"; 0: the paper's CA).
  // A CA episode that begins at most turn_memory_ticks ticks after the previous one ended turns the
  // same way (no left-right dithering in front of a wall, or in a corner).
  int turn_memory_ticks = 0;       // [ticks], >= 0
  // After CA has acted, while the input turns on the spot (V_i <= follow_through_max_v_m_s) against
  // CA's last turn, the input's turn is mirrored: the robot goes on turning CA's way, round to the
  // heading the input wants, instead of turning straight back into what CA turned it away from.
  // At most follow_through_ticks ticks; it ends as soon as the input drives or turns CA's way.
  int follow_through_ticks = 0;    // [ticks], >= 0
  double follow_through_max_v_m_s = 0.05;  // [m/s], >= 0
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
  double line_x_min_m = -std::numeric_limits<double>::infinity();  // flow lines from this x [m]
  double line_x_max_m = std::numeric_limits<double>::infinity();   // to this x [m]
  int line_halfwidth_bins = 0;         // extra range cells each side of the line's nearest cell
  int min_line_cells = 10;             // a sensor that sees fewer cells of a line ignores that line
  // The single-wall law uses d_p only if it is on the same side and within this distance of d_s [m].
  double max_wall_jump_m = 0.2;
  void validate() const;
  int lateral_distance_count() const;  // 2 x the number of d in [d_min, d_max]
};

// Echo memory (echo_memory.hpp; an afnav addition, docs/controller.md "Echo memory").
struct EchoMemoryParams {
  double horizon_s = 3.0;           // an unobservable echo is kept this long [s]; 0: no memory (the paper)
  // An unobservable echo within near_radius_m of the robot's centre is kept up to near_horizon_s
  // instead (if longer): an obstacle that came inside every sensor's 0.5 m blind range cannot be
  // seen to leave, and one that stays (a person yielding beside the robot) must not be forgotten
  // while it is within reach. It goes once a sensor can observe its place, e.g. after CA backs off.
  // Off by default: at 10 s it cut the paper runs' collisions but kept sidelobe ghosts beside the
  // robot, and deadlocks rose more (docs/controller.md, "The near horizon").
  double near_radius_m = 0.7;       // robot radius 0.2 + the sonar's 0.5 m blind range [m]
  double near_horizon_s = 0.0;      // [s], >= 0; <= horizon_s: no effect (the default)
  // An unobservable echo within near_radius_m is kept up to guard_near_horizon_s (if longer than
  // both horizons) for the arc guard alone: past max(horizon_s, near_horizon_s) CA, OA and the
  // guidance's slide no longer read it (EchoMemory::guard_only), so it can only keep the robot from
  // driving into its place, not turn or hold it (a person standing in the blind range beside the
  // robot, whose points age out while the robot turns on the spot; docs/controller.md).
  double guard_near_horizon_s = 0.0;  // [s], >= 0; 0: off
  // Parallax-confirmed echoes: an echo heard again within confirm_radius_m of where its reflector
  // was first heard (that place moved as a fixed reflector moves) while the robot moved at least
  // confirm_motion_m (path length + 0.5 m x |turn| [rad] since then) is confirmed
  // (RememberedEcho::confirmed). A fixed reflector stays where it was heard from every pose; a
  // sidelobe ghost (at one range from its sonar, beside a strong echo) and a walking reflector do
  // not. A confirmed echo within near_radius_m is kept up to confirmed_horizon_s (if longer than
  // the other horizons) for every reader: a person standing in the blind range beside the robot,
  // heard from two poses before it went out of sight, without the near horizon's ghosts
  // (docs/controller.md, "Parallax-confirmed echoes"). confirmed_horizon_s = 0: off.
  double confirmed_horizon_s = 0.0;   // [s], >= 0
  double confirm_radius_m = 0.05;     // [m], > 0
  double confirm_motion_m = 0.1;      // [m], > 0
  double tick_period_s = 0.1;       // time between ticks: the previous command moved the robot this long [s]
  double record_radius_m = 0.9;     // echoes this close to the robot's centre and above T_OA are remembered [m]
  // In (0, T_OA): a column's first cell this far above its floor is remembered too, flagged weak
  // (RememberedEcho::weak), when the column has no echo above T_OA or that echo lies more than
  // ghost_window_m farther: for the arc guard alone (EchoMemory::guard_only), so that the robot does
  // not drive into a face it saw only faintly (an AGV's side at grazing incidence). CA, OA and the
  // guidance's slide do not read it. 0: off.
  double guard_record_threshold = 0.0;  // [amplitude above the floor], >= 0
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
  // true: the band's test counts any cell of the column above floor + T_OA, also one the ghost test
  // (ghost_margin) takes for a sidelobe of a stronger echo. A sidelobe ghost remembered in the band
  // is then forgotten where the image shows its ghost again; with false (only recorded echoes
  // count) the ghost test empties its column and the band keeps it up to horizon_s.
  bool edge_band_any_cell = false;
  // > 0: an echo the band keeps (its column empty) is also moved towards the sensor by this x
  // tick_period_s per tick: where its reflector would be if it came at this speed (a person
  // walking up to the robot, whose echoes lag it). 0: off (kept where it was).
  double edge_approach_m_s = 0.0;   // [m/s], >= 0
  // true: instead of edge_approach_m_s, each such echo moves at the speed its reflector was
  // measured closing on the sensor before it went out of sight (RememberedEcho::closing_m_s): a
  // column's echo nearer by 3-15 cm than last tick's echo there (turned and moved with the robot,
  // so a fixed reflector measures 0) on at least two ticks in a row. Fixed reflectors (walls,
  // pillars, a person standing) stay where they were; the echo stops edge_approach_stop_m from the
  // robot's centre (a reflector does not walk into the robot). false: off.
  bool edge_approach_measured = false;
  double edge_approach_stop_m = 0.25;  // [m], >= 0
  // true: an echo so moved is for the arc guard alone (EchoMemory::guard_only): the guard keeps the
  // commanded arc off where the reflector has walked to, CA, OA and the slide no longer count it.
  bool edge_approach_guard_only = false;
  int capacity = 4096;              // most echoes held (the oldest is replaced)
  // > 0: a column's echo is recorded only if it reaches this fraction of the largest amplitude
  // in its range rows (+-2) within the sensor's record region. The array's far azimuth sidelobes
  // (-19..-21 dB of an echo in every column, docs/sonar.md) then no longer put a ring of phantom
  // echoes at the nearest strong echo's range. 0: off (every column's first cell above T_OA).
  double record_row_fraction = 0.0;  // in [0, 1)
  // > 0: an echo is remembered with the largest amplitude of its column's cells from the first
  // one above T_OA to this far beyond (its peak; CA's T_CA is twice T_OA, so a remembered echo
  // kept at its rising edge's amplitude mostly reached OA only). 0: the first cell's amplitude.
  double record_peak_m = 0.0;  // [m], in [0, 0.5]
  // The sidelobe ghost test (sidelobe_filter.hpp, docs/controller.md "Sidelobe ghosts"): with the
  // sonar's sidelobe envelope G(du) and ghost_margin > 0, a column's echo is recorded only if it
  // is above ghost_margin x the largest sidelobe that the strong cells within ghost_window_m of its
  // range put into its column. The envelope belongs to the sonar (microphone layout and call):
  // ErtisSimulator::sidelobe_envelope() for the simulated eRTIS; the closed loop fills it in from
  // the simulator when it is empty. Empty: the test is off, whatever the margin.
  std::vector<float> sidelobe_envelope;  // G at du = (j - (n - 1) / 2) x sidelobe_du, n odd; each in [0, 2]
  double sidelobe_du = 0.01;             // its step in u = sin(azimuth), > 0
  double ghost_window_m = 0.03;          // range over which a strong echo's sidelobes spread, each side [m], in (0, 0.5]
  // true: the ghost test's bound is also at least the root-sum-square of the distinct strong
  // echoes' sidelobes (SidelobeFilter power_sum), not only the largest: several echoes at one
  // range (a wall's specular echo and a corner's) put more into a column than any one of them.
  bool ghost_power_sum = false;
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
  // > 0: a remembered echo seen age_s ago keeps the robot min(age_s x this, age_margin_max_m) farther
  // off: its reflector may have walked that far towards the robot since (a person walking up to a
  // robot whose sonar is blind within 0.5 m; docs/controller.md "The arc guard"). 0: off.
  double age_speed_m_s = 0.0;     // [m/s], >= 0
  double age_margin_max_m = 0.3;  // [m], >= 0
  // true: only for the echoes the memory's edge band kept (RememberedEcho::band_kept: at the blind
  // range's edge with no echo in their column, where a reflector coming closer goes out of sight).
  bool age_band_kept_only = true;
  // > 0: every echo is taken for the near side of a round reflector of this radius, lying beyond the
  // echo along the line from the sensor that saw it (RememberedEcho::look), and the robot is kept off
  // that disc instead of the point. A sonar hears a round reflector at its point nearest the sensor;
  // once the robot has moved past it, the reflector's side now nearest the robot may be one the
  // memory never held (a person, the AGV's corner). A wall seen face-on is unchanged (the disc lies
  // behind it); one seen at incidence i stands out by radius x (1 - cos i). 0: off (the point alone).
  double object_radius_m = 0.0;  // [m], in [0, 1]
  void validate() const;
};

// Holding still for an approaching mover (docs/controller.md "Holding for a mover"; an afnav
// addition, off by default). A reflector whose echo came nearer by 3-15 cm per tick on min_ticks
// ticks in a row, after the robot's own motion is taken out (EchoMemory's closing speed: a wall or
// a standing person measures 0), walks towards the robot. Once one is seen within radius_m of the
// robot's centre closing at min_closing_m_s or more, V is held at most 0 for hold_s: a person or an
// AGV walking up to a robot stops just outside, or inside, the sonar's 0.5 m blind range, and a
// robot that drives on then touches what it can no longer see. Turning on the spot, and CA's
// reversing, stay allowed. Needs the echo memory (memory.horizon_s > 0).
struct MoverHoldParams {
  double hold_s = 0.0;            // [s], >= 0, rounded to whole ticks (memory.tick_period_s), at least 1; 0: off
  double radius_m = 0.9;          // [m], > 0; echoes are remembered within memory.record_radius_m only
  double min_closing_m_s = 0.3;   // [m/s], >= 0
  int min_ticks = 2;              // closing on this many ticks in a row, in [1, 100]
  // Backing away instead of standing ([m/s], in [limits.v_min_m_s, 0]; 0: stand): while the hold lasts and the echo
  // that last started it lay ahead of the robot's centre (x > 0), V is at most this, unless CA's
  // rear guard sees something behind. Made so that the mover comes out of the blind range again.
  double reverse_v_m_s = 0.0;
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
  MoverHoldParams mover_hold;  // V held at most 0 after an approaching mover (hold_s = 0: off)
  RegionGeometry geometry;                         // builds the default regions
  std::optional<ControllerRegions> custom_regions;  // replaces them when set
  double energy_cap = 1000.0;  // cells above this (and +inf) count as this amplitude
  // CA, OA and RCF count each cell's amplitude above its range row's clutter floor,
  // max(clutter_floor, clutter_floor_row_fraction x the row's largest amplitude) (row_floor.hpp):
  // the sidelobes of the array's point-spread function (about -20 dB of a strong echo, over the
  // echo's whole range row) and noise. AFF reads the flow lines unfloored.
  double clutter_floor = 0.05;               // absolute floor [amplitude], >= 0
  double clutter_floor_row_fraction = 0.0;   // in [0, 1); 0: the absolute floor alone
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
