#include "agent_motion.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace afnav::sim::detail {
namespace {

// Moves m.target on to the next waypoint (the first after the last if the path loops); false, and
// m.stopped, when a non-looping path has no next one.
bool advance_target(const AgentSpec& spec, AgentMotion& m) {
  if (m.target + 1 < static_cast<int>(spec.waypoints_m.size())) {
    ++m.target;
  } else if (spec.loop) {
    m.target = 0;
  } else {
    m.stopped = true;
    return false;
  }
  return true;
}

// The velocity [m/s] that carries the agent speed_m_s * dt_s along its path in one step of dt_s
// from position p_m at time t_s, turning at waypoints within the step (their corners are cut by
// the straight step). Advances m.target past the waypoints the step reaches.
Eigen::Vector2d agent_velocity(const AgentSpec& spec, AgentMotion& m, const Eigen::Vector2d& p_m, double t_s,
                               double dt_s) {
  if (m.stopped || t_s < spec.start_delay_s) return Eigen::Vector2d::Zero();
  const int n = static_cast<int>(spec.waypoints_m.size());
  double left_m = spec.speed_m_s * dt_s;
  Eigen::Vector2d q = p_m;
  for (int guard = 0; guard < n + 1; ++guard) {
    const Eigen::Vector2d to_target = spec.waypoints_m[m.target] - q;
    const double dist = to_target.norm();
    if (dist > left_m) {
      q += (left_m / dist) * to_target;
      break;
    }
    q = spec.waypoints_m[m.target];
    left_m -= dist;
    if (!advance_target(spec, m)) break;
  }
  return (q - p_m) / dt_s;
}

double agent_front_m(const AgentSpec& spec) {
  return spec.shape == AgentShape::kCircle ? spec.radius_m : 0.5 * spec.length_m;
}
double agent_half_width_m(const AgentSpec& spec) {
  return spec.shape == AgentShape::kCircle ? spec.radius_m : 0.5 * spec.width_m;
}

// True when a circle at robot_m of robot_radius_m reaches into the strip ahead of a body at p_m
// moving along unit direction u: from its centre to depth_m beyond its front (front_m ahead of the
// centre), and half_width_m + the robot's radius + margin_m to each side.
bool robot_in_strip(const Eigen::Vector2d& p_m, const Eigen::Vector2d& u, double front_m, double half_width_m,
                    double depth_m, double margin_m, const Eigen::Vector2d& robot_m, double robot_radius_m) {
  const Eigen::Vector2d d = robot_m - p_m;
  const double ahead_m = d.dot(u);
  const double across_m = std::abs(u.x() * d.y() - u.y() * d.x());
  return ahead_m > 0.0 && ahead_m <= front_m + depth_m + robot_radius_m &&
         across_m <= half_width_m + robot_radius_m + margin_m;
}

// True when the robot's body is in the strip ahead of an agent at p_m moving along unit direction
// u: from the agent's centre to yield_distance_m beyond its front (its radius, or half its box
// length), and the agent's half width + the robot's radius + yield_side_margin_m to each side.
// The agent then yields (holds still this step).
bool robot_in_path(const AgentSpec& spec, const Eigen::Vector2d& p_m, const Eigen::Vector2d& u,
                   const Eigen::Vector2d& robot_m, double robot_radius_m) {
  if (!(spec.yield_distance_m > 0.0)) return false;
  return robot_in_strip(p_m, u, agent_front_m(spec), agent_half_width_m(spec), spec.yield_distance_m,
                        spec.yield_side_margin_m, robot_m, robot_radius_m);
}

// Moving sideways along unit d (a box crabs: it keeps its heading, so its front is its half width).
bool robot_in_sideways_path(const AgentSpec& spec, const Eigen::Vector2d& p_m, const Eigen::Vector2d& d,
                            const Eigen::Vector2d& robot_m, double robot_radius_m) {
  const bool circle = spec.shape == AgentShape::kCircle;
  return robot_in_strip(p_m, d, circle ? spec.radius_m : 0.5 * spec.width_m,
                        circle ? spec.radius_m : 0.5 * spec.length_m, spec.yield_distance_m,
                        spec.yield_side_margin_m, robot_m, robot_radius_m);
}

// True while the robot still blocks the agent's path near the point q_m of it (the path runs along
// u): it is within touching distance + yield_side_margin_m of the path, and between the agent's
// back (plus the same margin and kSidestepLaneMargin) and the far end of the strip ahead. Once it is not, the agent can go
// back onto its path (it has passed the robot, or the robot has gone).
bool robot_blocks_path(const AgentSpec& spec, const Eigen::Vector2d& q_m, const Eigen::Vector2d& u,
                       const Eigen::Vector2d& robot_m, double robot_radius_m) {
  const Eigen::Vector2d d = robot_m - q_m;
  const double ahead_m = d.dot(u);
  const double across_m = std::abs(u.x() * d.y() - u.y() * d.x());
  const double front_m = agent_front_m(spec);
  return across_m <= agent_half_width_m(spec) + robot_radius_m + spec.yield_side_margin_m &&
         ahead_m > -(front_m + robot_radius_m + spec.yield_side_margin_m + kSidestepLaneMargin) &&
         ahead_m <= front_m + spec.yield_distance_m + robot_radius_m;
}

// Plans a side step round the robot for an agent at p_m whose path runs along unit u to the
// waypoint target_m: the lane is just far enough to the side that the robot is outside the strip
// ahead of the agent, on the side away from the robot first (left when it is dead ahead), and runs
// until the agent's back has passed the robot by yield_side_margin_m + kSidestepLaneMargin (at most to the
// waypoint's level). The lane is checked kSidestepLaneExtra longer if that is free (room to walk
// on when the robot blocks the way back), else just as long as needed. Returns false (keep waiting)
// when neither side is within sidestep_max_m or free(plan) clears neither.
bool plan_sidestep(const AgentSpec& spec, const Eigen::Vector2d& p_m, const Eigen::Vector2d& u,
                   const Eigen::Vector2d& target_m, const Eigen::Vector2d& robot_m, double robot_radius_m,
                   const SidestepFree& free, SidestepPlan& out) {
  const Eigen::Vector2d n(-u.y(), u.x());
  const Eigen::Vector2d d = robot_m - p_m;
  const double across_m = d.dot(n);  // robot's signed distance from the path, left > 0
  const double lane_m = agent_half_width_m(spec) + robot_radius_m + spec.yield_side_margin_m + kSidestepLaneMargin;
  const double to_target_m = std::max(0.0, (target_m - p_m).dot(u));
  const double pass_m = std::min(d.dot(u) + robot_radius_m + agent_front_m(spec) + spec.yield_side_margin_m +
                                     kSidestepLaneMargin,
                                 to_target_m);
  const double long_m = std::min(pass_m + kSidestepLaneExtra, to_target_m);
  const int first = across_m > 0.0 ? -1 : 1;
  for (const int side : {first, -first}) {
    const double offset_m = lane_m + side * across_m;  // the lane is lane_m from the robot's centre
    if (!(offset_m <= spec.sidestep_max_m)) continue;
    for (const double lane_m : {long_m, pass_m}) {
      const SidestepPlan plan{p_m, u, side, offset_m, pass_m, lane_m};
      if (free(plan)) {
        out = plan;
        return true;
      }
      if (!(long_m > pass_m)) break;
    }
  }
  return false;
}

// One physics step of an agent: what agent_step's phases share. along_m, on_path and lateral_m
// place the agent relative to the path of its side step (phases kOut .. kBack).
struct AgentStep {
  const AgentSpec& spec;
  AgentMotion& m;
  const Eigen::Vector2d& p_m;
  double t_s, dt_s;
  const Eigen::Vector2d& robot_m;
  double robot_radius_m;
  const SidestepFree& free;
  double side_speed;           // the sideways moves' speed [m/s]
  Eigen::Vector2d n;           // the path's left normal
  double along_m;              // along the path from its origin [m]
  Eigen::Vector2d on_path;     // the agent's foot point on the path [m]
  double lateral_m;            // off the path towards the lane [m], >= 0 on the lane's side

  Eigen::Vector2d hold() {
    m.held_s += dt_s;
    return Eigen::Vector2d::Zero();
  }
  bool waited_enough() const { return m.held_s >= spec.yield_patience_s - 0.5 * dt_s; }
  bool blocks_path() const { return robot_blocks_path(spec, on_path, m.u, robot_m, robot_radius_m); }
  bool in_path(const Eigen::Vector2d& u) const { return robot_in_path(spec, p_m, u, robot_m, robot_radius_m); }
  bool in_sideways_path(const Eigen::Vector2d& d) const {
    return robot_in_sideways_path(spec, p_m, d, robot_m, robot_radius_m);
  }
};

// Each phase's step: a velocity [m/s] for this step, or none when the phase has ended and the next
// one (kOut -> kPass -> kBack -> kWalk) takes this step.
using PhaseStep = std::optional<Eigen::Vector2d>;

// kOut: sideways to the lane, holding for a robot in the way; back once the robot no longer
// blocks the path, or after yield_patience_s of holding.
PhaseStep step_out(AgentStep& a) {
  AgentMotion& m = a.m;
  if (!a.blocks_path()) {
    m.phase = AgentPhase::kBack;
    return std::nullopt;
  }
  if (a.lateral_m >= m.offset_m - kSidestepTolerance) {
    m.phase = AgentPhase::kPass;
    return std::nullopt;
  }
  const Eigen::Vector2d dir = m.side * a.n;
  if (a.in_sideways_path(dir)) {
    if (a.waited_enough()) m.phase = AgentPhase::kBack;
    return a.hold();
  }
  m.held_s = 0.0;
  return std::min(a.side_speed, (m.offset_m - a.lateral_m) / a.dt_s) * dir;
}

// kPass: along the lane past the robot, holding for one ahead; back at the lane's planned end, once
// the robot no longer blocks the path, or after yield_patience_s of holding.
PhaseStep step_pass(AgentStep& a) {
  AgentMotion& m = a.m;
  if (a.along_m >= m.pass_m - kSidestepTolerance || !a.blocks_path()) {
    m.phase = AgentPhase::kBack;
    return std::nullopt;
  }
  if (a.in_path(m.u)) {
    if (a.waited_enough()) m.phase = AgentPhase::kBack;
    return a.hold();
  }
  m.held_s = 0.0;
  return std::min(a.spec.speed_m_s, (m.pass_m - a.along_m) / a.dt_s) * m.u;
}

// kBack, the robot in the way back: walk on, parallel to the path (inside the rectangle the static
// world was checked for), if the robot is not ahead there either, else wait; blocked for
// yield_patience_s, give up stepping back and walk on from here, straight to the waypoint, or,
// level with it (a turning point the robot stands at), to the next.
Eigen::Vector2d step_back_blocked(AgentStep& a) {
  AgentMotion& m = a.m;
  if (a.along_m < m.lane_m - kSidestepTolerance && !a.in_path(m.u)) {
    m.held_s = 0.0;
    return std::min(a.spec.speed_m_s, (m.lane_m - a.along_m) / a.dt_s) * m.u;
  }
  if (!a.waited_enough()) return a.hold();
  const double target_along_m = (a.spec.waypoints_m[m.target] - m.origin).dot(m.u);
  if (a.along_m >= target_along_m - kSidestepTolerance) advance_target(a.spec, m);
  m.phase = AgentPhase::kWalk;
  m.held_s = 0.0;
  return Eigen::Vector2d::Zero();
}

// kBack: sideways onto the path; there, walks on.
PhaseStep step_back(AgentStep& a) {
  AgentMotion& m = a.m;
  if (a.lateral_m > kSidestepTolerance) {
    const Eigen::Vector2d dir = -m.side * a.n;
    if (a.in_sideways_path(dir)) return step_back_blocked(a);
    m.held_s = 0.0;
    return std::min(a.side_speed, a.lateral_m / a.dt_s) * dir;
  }
  m.phase = AgentPhase::kWalk;  // back on its path: walks on (and yields again if need be)
  m.held_s = 0.0;
  return std::nullopt;
}

// Yielding on its path (the robot in the strip ahead, the agent moving along u), after
// yield_patience_s: plans a side step round the robot; with no room and the robot level with or
// beyond the waypoint it walks to (a turning point), it turns round there and then, to the next
// waypoint, as a person would, instead of waiting for ever (an AGV turning at a hall's corner, the
// robot in the corner). Returns whether it did either (it then stands still this step).
bool give_way(AgentStep& a, const Eigen::Vector2d& u_walk) {
  AgentMotion& m = a.m;
  const AgentSpec& spec = a.spec;
  const Eigen::Vector2d to_target = spec.waypoints_m[m.target] - a.p_m;
  const Eigen::Vector2d u = to_target.norm() > 0.0 ? Eigen::Vector2d(to_target.normalized()) : u_walk;
  SidestepPlan plan;
  if (plan_sidestep(spec, a.p_m, u, spec.waypoints_m[m.target], a.robot_m, a.robot_radius_m, a.free, plan)) {
    m.phase = AgentPhase::kOut;
    m.origin = plan.origin;
    m.u = plan.u;
    m.side = plan.side;
    m.offset_m = plan.offset_m;
    m.pass_m = plan.pass_m;
    m.lane_m = plan.lane_m;
    m.held_s = 0.0;
    return true;  // starts stepping out on the next step
  }
  if ((spec.waypoints_m[m.target] - a.p_m).dot(u) <= (a.robot_m - a.p_m).dot(u) &&
      (m.target + 1 < static_cast<int>(spec.waypoints_m.size()) || spec.loop)) {
    m.target = m.target + 1 < static_cast<int>(spec.waypoints_m.size()) ? m.target + 1 : 0;
    m.held_s = 0.0;
    return true;
  }
  return false;
}

// kWalk: along its path; yields (holds still, its path state unchanged) while the robot is in the
// strip ahead, and after yield_patience_s gives way.
Eigen::Vector2d step_walk(AgentStep& a) {
  AgentMotion next = a.m;
  const Eigen::Vector2d v = agent_velocity(a.spec, next, a.p_m, a.t_s, a.dt_s);
  const double speed = v.norm();
  if (speed > 0.0 && a.in_path(v / speed)) {
    const bool patient = a.spec.yield_patience_s > 0.0 && a.spec.yield_distance_m > 0.0;
    if (patient && a.waited_enough() && give_way(a, Eigen::Vector2d(v / speed))) return Eigen::Vector2d::Zero();
    return a.hold();
  }
  next.held_s = 0.0;
  a.m = next;
  return v;
}

}  // namespace

Eigen::Vector2d agent_step(const AgentSpec& spec, AgentMotion& m, const Eigen::Vector2d& p_m, double t_s, double dt_s,
                           const Eigen::Vector2d& robot_m, double robot_radius_m, const SidestepFree& free) {
  const Eigen::Vector2d n(-m.u.y(), m.u.x());
  const double along_m = (p_m - m.origin).dot(m.u);
  const Eigen::Vector2d on_path = m.origin + along_m * m.u;
  AgentStep a{spec, m, p_m, t_s, dt_s, robot_m, robot_radius_m, free, kSidestepSpeedShare * spec.speed_m_s,
              n, along_m, on_path, (p_m - on_path).dot(n) * m.side};
  if (m.phase == AgentPhase::kOut)
    if (const PhaseStep v = step_out(a)) return *v;
  if (m.phase == AgentPhase::kPass)
    if (const PhaseStep v = step_pass(a)) return *v;
  if (m.phase == AgentPhase::kBack)
    if (const PhaseStep v = step_back(a)) return *v;
  return step_walk(a);
}

}  // namespace afnav::sim::detail
