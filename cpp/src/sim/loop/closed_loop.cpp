#include "afnav/sim/loop/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "afnav/control/error.hpp"
#include "afnav/control/guidance/waypoint_guidance.hpp"
#include "afnav/sim/loop/planned_route.hpp"
#include "afnav/sim/loop/agent_perception.hpp"
#include "afnav/sim/loop/odometry.hpp"
#include "afnav/sim/loop/seeding.hpp"
#include "afnav/sim/loop/sensor_demands.hpp"
#include "afnav/sim/sonar/huge_pages.hpp"
#include "afnav/sim/world/clearance.hpp"
#include "afnav/sim/world/world.hpp"
#include "faulted_sensors.hpp"

namespace afnav::sim {

const char* to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::kReached: return "reached";
    case Outcome::kTimeout: return "timeout";
    case Outcome::kCollision: return "collision";
  }
  return "unknown";
}

Pose2D draw_start_pose(const StartZone& zone, const WorldSpec& world, double robot_radius_m, std::uint64_t seed) {
  zone.validate();
  const Clearance clearance(world);
  std::vector<Pose2D> agent_starts;
  for (const AgentSpec& a : world.agents) {
    const Eigen::Vector2d d = a.waypoints_m[1] - a.waypoints_m[0];
    agent_starts.push_back(Pose2D{a.waypoints_m[0].x(), a.waypoints_m[0].y(), std::atan2(d.y(), d.x())});
  }
  for (std::uint64_t attempt = 0; attempt < 1000; ++attempt) {
    const std::uint64_t base = derive_seed(seed, 0x5354415254ull, attempt);  // "START"
    const double ux = unit_interval(splitmix64(base ^ 1)), uy = unit_interval(splitmix64(base ^ 2)),
                 uh = unit_interval(splitmix64(base ^ 3));
    Pose2D p{zone.x_min_m + ux * (zone.x_max_m - zone.x_min_m), zone.y_min_m + uy * (zone.y_max_m - zone.y_min_m),
             zone.heading_min_rad + uh * (zone.heading_max_rad - zone.heading_min_rad)};
    if (clearance.distance_m({p.x_m, p.y_m}, robot_radius_m, agent_starts) >= zone.min_clearance_m) return p;
  }
  fail_argument("StartZone", "x_min_m..y_max_m", zone.x_min_m,
                "leaves no pose with min_clearance_m to the obstacles in 1000 draws");
}

Pose2D sensor_pose_world(const Pose2D& robot_pose, const SensorMount& mount) {
  const Eigen::Vector2d m = mount.position_m();
  const double c = std::cos(robot_pose.heading_rad), s = std::sin(robot_pose.heading_rad);
  return Pose2D{robot_pose.x_m + c * m.x() - s * m.y(), robot_pose.y_m + s * m.x() + c * m.y(),
                robot_pose.heading_rad + mount.delta_rad()};
}

namespace {
void record_frame(RunResult& r, int tick, const std::vector<const float*>& images, const PolarGrid& grid,
                  int pool) {
  const int n_r = (grid.n_ranges + pool - 1) / pool, n_a = grid.n_azimuths;
  r.frame_sensors = static_cast<int>(images.size());
  r.frame_ranges = n_r;
  r.frame_azimuths = n_a;
  r.frame_ticks.push_back(tick);
  for (const float* img : images) {
    for (int i = 0; i < n_r; ++i) {
      for (int k = 0; k < n_a; ++k) {
        float best = 0.0f;
        for (int q = i * pool; q < std::min(grid.n_ranges, (i + 1) * pool); ++q)
          best = std::max(best, img[grid.index(q, k)]);
        r.frames.push_back(best);
      }
    }
  }
}

// The sensors' images of a run one after the other in one block on huge pages (the demand renders
// write and the policy reads a few per cent of their cells, scattered over 2.6 MB for 3 sonars per
// tick), what renders into them (the cell demands, the faults) and the frames the policy gets.
class SensorFrames {
 public:
  SensorFrames(const LoopSetup& setup, EnergyscapeSource* source, const CommandPolicy& policy)
      : setup_(setup), source_(source), n_(static_cast<int>(setup.sensors.size())),
        grid_(source ? source->grid() : PolarGrid{}),
        block_(static_cast<std::size_t>(n_) * grid_.size(), 0.0f),
        images_(carve(block_, n_, grid_.size())),
        frames_(images_.begin(), images_.end()),
        demands_(policy, n_, grid_, setup.loop.render_only_read_cells),  // what the policy reads
        faulted_(setup.faults, n_, grid_.size(), images_.data(), source),
        recorded_(static_cast<std::size_t>(n_)) {}

  // Renders every sensor's image of `tick` (time t_s) of `scene` from the robot's `pose` and points
  // frames() at what the policy gets; `record`: rendered in full and kept in r.
  void render(const Scene& scene, const Pose2D& pose, long tick, double t_s, std::uint64_t seed, bool record,
              RunResult& r) {
    const int pool = setup_.loop.record_range_pool;
    if (setup_.faults.empty()) {
      for (int j = 0; j < n_; ++j)
        demands_.render(*source_, j, record, scene, sensor_pose_world(pose, setup_.sensors[j]),
                        derive_seed(seed, tick, j), images_[j]);
      if (record) record_frame(r, static_cast<int>(tick), frames_, grid_, pool);
      return;
    }
    for (int j = 0; j < n_; ++j) {
      const SensorFault* f = faulted_.active(j, t_s);
      if (detail::FaultedSensors::renders(f)) render_faulted(scene, pose, tick, seed, record, j, f);
      frames_[j] = faulted_.delivered(j, tick, f);
      recorded_[j] = frames_[j] != nullptr ? frames_[j] : faulted_.zeros();
    }
    if (record) record_frame(r, static_cast<int>(tick), recorded_, grid_, pool);
  }

  const float* const* frames() const { return frames_.data(); }

 private:
  static std::vector<float*> carve(std::vector<float, HugePageAllocator<float>>& block, int n, std::size_t size) {
    std::vector<float*> out(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) out[j] = block.data() + static_cast<std::size_t>(j) * size;
    return out;
  }

  // Sensor j's render under its active fault f (none, noise or delay).
  void render_faulted(const Scene& scene, const Pose2D& pose, long tick, std::uint64_t seed, bool record, int j,
                      const SensorFault* f) {
    const bool noisy = f != nullptr && f->kind == FaultKind::noise;
    if (noisy) source_->set_noise_scale(f->factor);
    struct Restore {  // the source may be shared with later runs: back to its own noise, also on a throw
      EnergyscapeSource* s;
      bool on;
      ~Restore() {
        if (on) s->set_noise_scale(1.0);
      }
    } restore{source_, noisy};
    demands_.render(*source_, j, record, scene, sensor_pose_world(pose, setup_.sensors[j]), derive_seed(seed, tick, j),
                    faulted_.render_target(j, tick));
  }

  const LoopSetup& setup_;
  EnergyscapeSource* source_;
  int n_;
  PolarGrid grid_;
  std::vector<float, HugePageAllocator<float>> block_;
  std::vector<float*> images_;
  std::vector<const float*> frames_;
  const SensorDemands demands_;
  detail::FaultedSensors faulted_;
  std::vector<const float*> recorded_;
};

// The tick's row of the series (all but clearance_m, known after the physics steps).
void record_row(RunResult& r, double t_s, const Pose2D& pose, const DriveState& drive, const GuidanceOutput& g,
                const PolicyCommand& cmd) {
  r.t_s.push_back(t_s);
  r.x_m.push_back(pose.x_m);
  r.y_m.push_back(pose.y_m);
  r.heading_rad.push_back(pose.heading_rad);
  r.v_m_s.push_back(drive.v_m_s);
  r.omega_rad_s.push_back(drive.omega_rad_s);
  r.v_cmd_m_s.push_back(cmd.v_m_s);
  r.omega_cmd_rad_s.push_back(cmd.omega_rad_s);
  r.v_in_m_s.push_back(g.v_m_s);
  r.omega_in_rad_s.push_back(g.omega_rad_s);
  r.layer_id.push_back(cmd.layer);
  r.waypoint_index.push_back(g.waypoint_index);
  r.detour_side.push_back(g.detour_side);
  r.slide_side.push_back(g.slide_side);
  r.stalled_turn.push_back(g.stalled_turn ? 1 : 0);
  r.arc_guarded.push_back(cmd.arc_guarded ? 1 : 0);
  r.sensors_used.push_back(static_cast<int>(cmd.sensors_used));
}

// The obstacle points the guidance got this tick (LoopParams::record_obstacle_points).
void record_obstacle_points(RunResult& r, const std::vector<Eigen::Vector2d>& obstacles) {
  if (r.obstacle_point_offsets.empty()) r.obstacle_point_offsets.push_back(0);
  for (const Eigen::Vector2d& q : obstacles) {
    r.obstacle_points_x_m.push_back(q.x());
    r.obstacle_points_y_m.push_back(q.y());
  }
  r.obstacle_point_offsets.push_back(static_cast<std::int64_t>(r.obstacle_points_x_m.size()));
}

// The agents' series of the tick: their poses, and what the policy knew of each after its step
// (its points are in the robot frame at `pose`).
class AgentRecorder {
 public:
  explicit AgentRecorder(int n_agents) : gaps_(static_cast<std::size_t>(n_agents)) {
    known_.reserve(4096);
    known_age_s_.reserve(4096);
  }
  void record(RunResult& r, const World& world, const std::vector<AgentSpec>& agents, const Pose2D& pose,
              CommandPolicy& policy) {
    for (const Pose2D& a : world.agent_poses()) {
      r.agent_x_m.push_back(a.x_m);
      r.agent_y_m.push_back(a.y_m);
      r.agent_heading_rad.push_back(a.heading_rad);
    }
    if (r.n_agents == 0) return;
    policy.obstacle_points(known_);
    policy.obstacle_point_ages(known_age_s_);
    agent_gaps(agents, world.agent_poses(), pose, world.robot().radius_m, known_, known_age_s_, gaps_.data());
    for (const AgentGaps& g : gaps_) {
      r.agent_memory_gap_m.push_back(g.memory_gap_m);
      r.agent_seen_gap_m.push_back(g.seen_gap_m);
      r.agent_memory_clearance_m.push_back(g.memory_clearance_m);
    }
  }

 private:
  std::vector<Eigen::Vector2d> known_;
  std::vector<float> known_age_s_;
  std::vector<AgentGaps> gaps_;
};

// Clearance over every physics step of a run.
struct ClearanceTally {
  double sum_m = 0.0;
  long count = 0;
  double min_m = 0.0;
};

// The tick's physics steps driving cmd from `pose`; returns the tick's smallest clearance [m] and
// adds to the tally and the path length [m].
double drive_tick(World& world, const Pose2D& pose, const PolicyCommand& cmd, int substeps, ClearanceTally& tally,
                  double& path_length_m) {
  double tick_min = std::numeric_limits<double>::infinity();
  Pose2D prev = pose;
  for (int s = 0; s < substeps; ++s) {
    world.step(DriveState{cmd.v_m_s, cmd.omega_rad_s});
    const double c = world.clearance_m();
    tick_min = std::min(tick_min, c);
    tally.sum_m += c;
    ++tally.count;
    const Pose2D now = world.robot_pose();
    path_length_m += std::hypot(now.x_m - prev.x_m, now.y_m - prev.y_m);
    prev = now;
  }
  tally.min_m = std::min(tally.min_m, tick_min);
  return tick_min;
}
}  // namespace

RunResult run_closed_loop(const LoopSetup& setup, std::uint64_t seed, EnergyscapeSource* source,
                          CommandPolicy& policy) {
  setup.validate();
  const int n_sensors = static_cast<int>(setup.sensors.size());
  if (n_sensors > 0 && source == nullptr)
    fail_argument("run_closed_loop", "source", "null", "is needed for " + std::to_string(n_sensors) + " sensors");
  const LoopParams& lp = setup.loop;
  WorldParams wp;
  wp.physics_dt_s = lp.tick_s / lp.physics_substeps;

  RunResult r;
  r.start = draw_start_pose(setup.start_zone, setup.world, setup.robot.radius_m, seed);
  World world(setup.world, setup.robot, r.start, wp);
  WaypointGuidance guidance(setup.waypoints_m, setup.guidance);
  std::optional<PlannedRoute> planned;
  if (!setup.route_grid.empty()) planned.emplace(setup.route_grid, setup.guidance);
  policy.reset();
  SensorFrames sensors(setup, source, policy);
  Scene scene;
  r.n_agents = static_cast<int>(setup.world.agents.size());
  AgentRecorder agents(r.n_agents);

  const long max_ticks = static_cast<long>(std::ceil(lp.timeout_s / lp.tick_s - 1e-9));
  ClearanceTally clearance;
  clearance.min_m = world.clearance_m();
  int reached = 0;
  std::vector<Eigen::Vector2d> obstacles;
  obstacles.reserve(4096);
  Pose2D previous_pose = world.robot_pose();
  r.outcome = Outcome::kTimeout;
  for (long tick = 0; tick < max_ticks; ++tick) {
    const double t = static_cast<double>(tick) * lp.tick_s;
    const Pose2D pose = world.robot_pose();
    // The policy's obstacle points after the last tick (the robot has moved one tick since).
    policy.obstacle_points(obstacles);
    GuidanceOutput g =
        guidance.step(pose.x_m, pose.y_m, pose.heading_rad, lp.tick_s, obstacles.data(), obstacles.size());
    if (planned) planned->apply(pose.x_m, pose.y_m, pose.heading_rad, setup.waypoints_m, tick, g);
    for (; reached < g.reached_count; ++reached) r.waypoints_reached.push_back(WaypointReached{reached, t});
    if (g.finished) {
      r.outcome = Outcome::kReached;
      break;
    }
    if (n_sensors > 0) {
      world.fill_scene(scene);
      const bool record = lp.record_every_ticks > 0 && tick % lp.record_every_ticks == 0;  // in full
      sensors.render(scene, pose, tick, t, seed, record, r);
    }
    if (tick > 0 && lp.odometry) {
      const Odometry odo = arc_odometry(previous_pose, pose, lp.tick_s);
      policy.set_odometry(odo.v_m_s, odo.omega_rad_s);
    }
    previous_pose = pose;
    const PolicyCommand cmd = policy.step(sensors.frames(), n_sensors, g.v_m_s, g.omega_rad_s);

    record_row(r, t, pose, world.robot_drive(), g, cmd);
    if (lp.record_obstacle_points) record_obstacle_points(r, obstacles);
    agents.record(r, world, setup.world.agents, pose, policy);
    r.clearance_m.push_back(drive_tick(world, pose, cmd, lp.physics_substeps, clearance, r.path_length_m));
    if (lp.stop_on_collision && !world.collisions().empty()) {
      r.outcome = Outcome::kCollision;
      break;
    }
  }
  r.collisions = world.collisions();
  r.end = world.robot_pose();
  r.duration_s = world.time_s();
  r.route_plans = planned ? planned->plans() : 0;
  r.min_clearance_m = clearance.min_m;
  r.mean_clearance_m = clearance.count > 0 ? clearance.sum_m / static_cast<double>(clearance.count) : world.clearance_m();
  return r;
}

}  // namespace afnav::sim
