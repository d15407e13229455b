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

// The sensor faults of a run (sensor_fault.hpp): which frame the policy gets from each sensor at a
// tick, and where each sensor's render goes. Without faults every sensor renders into its image
// and the policy gets that image, exactly as before faults existed.
class FaultedSensors {
 public:
  FaultedSensors(const std::vector<SensorFault>& faults, int n_sensors, std::size_t grid_size, float* const* images,
                 EnergyscapeSource* source)
      : faults_(faults), grid_size_(grid_size), images_(images, images + n_sensors),
        ring_size_(static_cast<std::size_t>(n_sensors), 1), last_render_(static_cast<std::size_t>(n_sensors), -1) {
    bool noise = false;
    for (const SensorFault& f : faults_) {
      const std::size_t j = static_cast<std::size_t>(f.sensor);
      if (f.kind == FaultKind::delay) ring_size_[j] = std::max(ring_size_[j], f.delay_ticks + 1);
      if (f.kind == FaultKind::nan && nan_.empty())
        nan_.assign(grid_size_, std::numeric_limits<float>::quiet_NaN());
      if (f.kind == FaultKind::dead && zeros_.empty()) zeros_.assign(grid_size_, 0.0f);
      noise = noise || f.kind == FaultKind::noise;
    }
    if (noise && (source == nullptr || !source->set_noise_scale(1.0)))
      throw InvalidArgument("run_closed_loop: a noise fault needs an energyscape source that can scale its noise");
    rings_.resize(static_cast<std::size_t>(n_sensors));
    for (int j = 0; j < n_sensors; ++j)  // a delayed sensor renders into a ring of its last frames
      if (ring_size_[static_cast<std::size_t>(j)] > 1)
        rings_[static_cast<std::size_t>(j)].assign(static_cast<std::size_t>(ring_size_[static_cast<std::size_t>(j)]) * grid_size_, 0.0f);
  }

  // The fault of sensor j active at t_s, or null.
  const SensorFault* active(int j, double t_s) const {
    for (const SensorFault& f : faults_)
      if (f.sensor == j && f.active(t_s)) return &f;
    return nullptr;
  }
  // Whether sensor j renders at this tick (a dead, NaN or stale sensor does not).
  static bool renders(const SensorFault* f) {
    return f == nullptr || f->kind == FaultKind::noise || f->kind == FaultKind::delay;
  }
  // Where sensor j's render of `tick` goes (and, for render(), that it was rendered).
  float* target(int j, long tick) {
    const std::size_t q = static_cast<std::size_t>(j);
    if (ring_size_[q] == 1) return images_[q];
    return rings_[q].data() + static_cast<std::size_t>(tick % ring_size_[q]) * grid_size_;
  }
  float* render_target(int j, long tick) {
    last_render_[static_cast<std::size_t>(j)] = tick;
    return target(j, tick);
  }
  // The frame the policy gets from sensor j at `tick` (null: none).
  const float* delivered(int j, long tick, const SensorFault* f) {
    const std::size_t q = static_cast<std::size_t>(j);
    if (f != nullptr && f->kind == FaultKind::dead) return nullptr;
    if (f != nullptr && f->kind == FaultKind::nan) return nan_.data();
    if (f != nullptr && f->kind == FaultKind::delay) return target(j, std::max(0L, tick - f->delay_ticks));
    if (f != nullptr && f->kind == FaultKind::stale)  // the last frame rendered (none: the zeros it starts with)
      return last_render_[q] >= 0 ? target(j, last_render_[q]) : images_[q];
    return target(j, tick);
  }
  // What a recorded frame shows for a missing one.
  const float* zeros() const { return zeros_.data(); }

 private:
  const std::vector<SensorFault>& faults_;
  std::size_t grid_size_;
  std::vector<float*> images_;
  std::vector<int> ring_size_;
  std::vector<long> last_render_;  // the last tick sensor j rendered, -1: none yet
  std::vector<std::vector<float>> rings_;
  std::vector<float> nan_, zeros_;
};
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

  const PolarGrid grid = source ? source->grid() : PolarGrid{};
  // The sensors' images one after the other in one block on huge pages: the demand renders write
  // and the policy reads a few per cent of their cells, scattered over 2.6 MB (3 sonars) per tick.
  std::vector<float, HugePageAllocator<float>> image_block(static_cast<std::size_t>(n_sensors) * grid.size(), 0.0f);
  std::vector<float*> images(static_cast<std::size_t>(n_sensors));
  std::vector<const float*> image_ptrs(static_cast<std::size_t>(n_sensors));
  for (int j = 0; j < n_sensors; ++j)
    image_ptrs[j] = images[j] = image_block.data() + static_cast<std::size_t>(j) * grid.size();
  const SensorDemands demands(policy, n_sensors, grid, lp.render_only_read_cells);  // what the policy reads
  FaultedSensors faulted(setup.faults, n_sensors, grid.size(), images.data(), source);
  const bool faults = !setup.faults.empty();
  std::vector<const float*> recorded(static_cast<std::size_t>(n_sensors));
  Scene scene;
  r.n_agents = static_cast<int>(setup.world.agents.size());

  const long max_ticks = static_cast<long>(std::ceil(lp.timeout_s / lp.tick_s - 1e-9));
  double clearance_sum = 0.0;
  long clearance_count = 0;
  double min_clearance = world.clearance_m();
  int reached = 0;
  std::vector<Eigen::Vector2d> obstacles;
  obstacles.reserve(4096);
  std::vector<Eigen::Vector2d> known;  // the policy's points after its step, for agent_gaps
  std::vector<float> known_age_s;
  known.reserve(4096);
  known_age_s.reserve(4096);
  std::vector<AgentGaps> gaps(static_cast<std::size_t>(r.n_agents));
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
      if (!faults) {
        for (int j = 0; j < n_sensors; ++j)
          demands.render(*source, j, record, scene, sensor_pose_world(pose, setup.sensors[j]),
                         derive_seed(seed, tick, j), images[j]);
        if (record) record_frame(r, static_cast<int>(tick), image_ptrs, grid, lp.record_range_pool);
      } else {
        for (int j = 0; j < n_sensors; ++j) {
          const SensorFault* f = faulted.active(j, t);
          if (FaultedSensors::renders(f)) {
            const bool noisy = f != nullptr && f->kind == FaultKind::noise;
            if (noisy) source->set_noise_scale(f->factor);
            struct Restore {  // the source may be shared with later runs: back to its own noise, also on a throw
              EnergyscapeSource* s;
              bool on;
              ~Restore() {
                if (on) s->set_noise_scale(1.0);
              }
            } restore{source, noisy};
            demands.render(*source, j, record, scene, sensor_pose_world(pose, setup.sensors[j]),
                           derive_seed(seed, tick, j), faulted.render_target(j, tick));
          }
          image_ptrs[j] = faulted.delivered(j, tick, f);
          recorded[j] = image_ptrs[j] != nullptr ? image_ptrs[j] : faulted.zeros();
        }
        if (record) record_frame(r, static_cast<int>(tick), recorded, grid, lp.record_range_pool);
      }
    }
    if (tick > 0 && lp.odometry) {
      const Odometry odo = arc_odometry(previous_pose, pose, lp.tick_s);
      policy.set_odometry(odo.v_m_s, odo.omega_rad_s);
    }
    previous_pose = pose;
    const PolicyCommand cmd = policy.step(image_ptrs.data(), n_sensors, g.v_m_s, g.omega_rad_s);

    const DriveState drive = world.robot_drive();
    r.t_s.push_back(t);
    r.x_m.push_back(pose.x_m);
    r.y_m.push_back(pose.y_m);
    r.heading_rad.push_back(pose.heading_rad);
    r.v_m_s.push_back(drive.v_m_s);
    r.omega_rad_s.push_back(drive.omega_rad_s);
    r.v_cmd_m_s.push_back(cmd.v_m_s);
    r.omega_cmd_rad_s.push_back(cmd.omega_rad_s);
    r.v_in_m_s.push_back(g.v_m_s);
    r.omega_in_rad_s.push_back(g.omega_rad_s);
    r.layer.push_back(cmd.layer);
    r.waypoint_index.push_back(g.waypoint_index);
    r.detour_side.push_back(g.detour_side);
    r.slide_side.push_back(g.slide_side);
    r.stalled_turn.push_back(g.stalled_turn ? 1 : 0);
    r.arc_guarded.push_back(cmd.arc_guarded ? 1 : 0);
    r.sensors_used.push_back(static_cast<int>(cmd.sensors_used));
    if (lp.record_obstacle_points) {
      if (r.obstacle_point_offsets.empty()) r.obstacle_point_offsets.push_back(0);
      for (const Eigen::Vector2d& q : obstacles) {
        r.obstacle_points_x_m.push_back(q.x());
        r.obstacle_points_y_m.push_back(q.y());
      }
      r.obstacle_point_offsets.push_back(static_cast<std::int64_t>(r.obstacle_points_x_m.size()));
    }
    for (const Pose2D& a : world.agent_poses()) {
      r.agent_x_m.push_back(a.x_m);
      r.agent_y_m.push_back(a.y_m);
      r.agent_heading_rad.push_back(a.heading_rad);
    }
    if (r.n_agents > 0) {  // the policy's points are in the robot frame at `pose` after its step
      policy.obstacle_points(known);
      policy.obstacle_point_ages(known_age_s);
      agent_gaps(setup.world.agents, world.agent_poses(), pose, world.robot().radius_m, known, known_age_s,
                 gaps.data());
      for (const AgentGaps& g : gaps) {
        r.agent_memory_gap_m.push_back(g.memory_gap_m);
        r.agent_seen_gap_m.push_back(g.seen_gap_m);
        r.agent_memory_clearance_m.push_back(g.memory_clearance_m);
      }
    }

    double tick_min = std::numeric_limits<double>::infinity();
    Pose2D prev = pose;
    for (int s = 0; s < lp.physics_substeps; ++s) {
      world.step(DriveState{cmd.v_m_s, cmd.omega_rad_s});
      const double c = world.clearance_m();
      tick_min = std::min(tick_min, c);
      clearance_sum += c;
      ++clearance_count;
      const Pose2D now = world.robot_pose();
      r.path_length_m += std::hypot(now.x_m - prev.x_m, now.y_m - prev.y_m);
      prev = now;
    }
    min_clearance = std::min(min_clearance, tick_min);
    r.clearance_m.push_back(tick_min);
    if (lp.stop_on_collision && !world.collisions().empty()) {
      r.outcome = Outcome::kCollision;
      break;
    }
  }
  r.collisions = world.collisions();
  r.end = world.robot_pose();
  r.duration_s = world.time_s();
  r.route_plans = planned ? planned->plans() : 0;
  r.min_clearance_m = min_clearance;
  r.mean_clearance_m = clearance_count > 0 ? clearance_sum / static_cast<double>(clearance_count) : world.clearance_m();
  return r;
}

}  // namespace afnav::sim
