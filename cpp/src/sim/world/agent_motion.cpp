#include "agent_motion.hpp"

#include <algorithm>
#include <cmath>

namespace afnav::sim::detail {
namespace {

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
    if (m.target + 1 < n) {
      ++m.target;
    } else if (spec.loop) {
      m.target = 0;
    } else {
      m.stopped = true;
      break;
    }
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

}  // namespace

Eigen::Vector2d agent_step(const AgentSpec& spec, AgentMotion& m, const Eigen::Vector2d& p_m, double t_s, double dt_s,
                           const Eigen::Vector2d& robot_m, double robot_radius_m, const SidestepFree& free) {
  const double side_speed = kSidestepSpeedShare * spec.speed_m_s;
  const double patience_s = spec.yield_patience_s;
  const bool patient = patience_s > 0.0 && spec.yield_distance_m > 0.0;
  auto hold = [&]() -> Eigen::Vector2d {
    m.held_s += dt_s;
    return Eigen::Vector2d::Zero();
  };
  auto waited_enough = [&] { return m.held_s >= patience_s - 0.5 * dt_s; };
  const Eigen::Vector2d n(-m.u.y(), m.u.x());
  // Where the agent is relative to its path (phases kOut .. kBack).
  const double along_m = (p_m - m.origin).dot(m.u);
  const Eigen::Vector2d on_path = m.origin + along_m * m.u;
  const double lateral_m = (p_m - on_path).dot(n) * m.side;  // >= 0 towards the lane

  if (m.phase == AgentPhase::kOut) {
    if (!robot_blocks_path(spec, on_path, m.u, robot_m, robot_radius_m)) {
      m.phase = AgentPhase::kBack;
    } else if (lateral_m >= m.offset_m - kSidestepTolerance) {
      m.phase = AgentPhase::kPass;
    } else {
      const Eigen::Vector2d dir = m.side * n;
      if (robot_in_sideways_path(spec, p_m, dir, robot_m, robot_radius_m)) {
        if (waited_enough()) m.phase = AgentPhase::kBack;
        return hold();
      }
      m.held_s = 0.0;
      return std::min(side_speed, (m.offset_m - lateral_m) / dt_s) * dir;
    }
  }
  if (m.phase == AgentPhase::kPass) {
    if (along_m >= m.pass_m - kSidestepTolerance || !robot_blocks_path(spec, on_path, m.u, robot_m, robot_radius_m)) {
      m.phase = AgentPhase::kBack;
    } else {
      if (robot_in_path(spec, p_m, m.u, robot_m, robot_radius_m)) {
        if (waited_enough()) m.phase = AgentPhase::kBack;
        return hold();
      }
      m.held_s = 0.0;
      return std::min(spec.speed_m_s, (m.pass_m - along_m) / dt_s) * m.u;
    }
  }
  if (m.phase == AgentPhase::kBack) {
    if (lateral_m > kSidestepTolerance) {
      const Eigen::Vector2d dir = -m.side * n;
      if (robot_in_sideways_path(spec, p_m, dir, robot_m, robot_radius_m)) {
        // The robot is in the way back: walk on, parallel to its path (inside the rectangle the
        // static world was checked for), if the robot is not ahead there either, else wait.
        if (along_m < m.lane_m - kSidestepTolerance && !robot_in_path(spec, p_m, m.u, robot_m, robot_radius_m)) {
          m.held_s = 0.0;
          return std::min(spec.speed_m_s, (m.lane_m - along_m) / dt_s) * m.u;
        }
        if (waited_enough()) {
          // Blocked for yield_patience_s: it gives up stepping back and walks on from here, straight
          // to its waypoint, or, level with it (a turning point the robot stands at), to the next.
          const double target_along_m = (spec.waypoints_m[m.target] - m.origin).dot(m.u);
          if (along_m >= target_along_m - kSidestepTolerance) {
            if (m.target + 1 < static_cast<int>(spec.waypoints_m.size())) {
              ++m.target;
            } else if (spec.loop) {
              m.target = 0;
            } else {
              m.stopped = true;
            }
          }
          m.phase = AgentPhase::kWalk;
          m.held_s = 0.0;
          return Eigen::Vector2d::Zero();
        }
        return hold();
      }
      m.held_s = 0.0;
      return std::min(side_speed, lateral_m / dt_s) * dir;
    }
    m.phase = AgentPhase::kWalk;  // back on its path: walks on (and yields again if need be)
    m.held_s = 0.0;
  }

  AgentMotion next = m;
  const Eigen::Vector2d v = agent_velocity(spec, next, p_m, t_s, dt_s);
  const double speed = v.norm();
  if (speed > 0.0 && robot_in_path(spec, p_m, v / speed, robot_m, robot_radius_m)) {
    // Yields: holds still, its path state unchanged; after yield_patience_s, steps round the robot.
    if (patient && waited_enough()) {
      const Eigen::Vector2d to_target = spec.waypoints_m[m.target] - p_m;
      const Eigen::Vector2d u = to_target.norm() > 0.0 ? Eigen::Vector2d(to_target.normalized()) : Eigen::Vector2d(v / speed);
      SidestepPlan plan;
      if (plan_sidestep(spec, p_m, u, spec.waypoints_m[m.target], robot_m, robot_radius_m, free, plan)) {
        m.phase = AgentPhase::kOut;
        m.origin = plan.origin;
        m.u = plan.u;
        m.side = plan.side;
        m.offset_m = plan.offset_m;
        m.pass_m = plan.pass_m;
        m.lane_m = plan.lane_m;
        m.held_s = 0.0;
        return Eigen::Vector2d::Zero();  // starts stepping out on the next step
      }
      // No room to step round, and the robot stands level with or beyond the waypoint it walks to
      // (a turning point): it turns round there and then, to the next waypoint, as a person would,
      // instead of waiting for ever (an AGV turning at a hall's corner, the robot in the corner).
      if ((spec.waypoints_m[m.target] - p_m).dot(u) <= (robot_m - p_m).dot(u) &&
          (m.target + 1 < static_cast<int>(spec.waypoints_m.size()) || spec.loop)) {
        m.target = m.target + 1 < static_cast<int>(spec.waypoints_m.size()) ? m.target + 1 : 0;
        m.held_s = 0.0;
        return Eigen::Vector2d::Zero();
      }
    }
    return hold();
  }
  next.held_s = 0.0;
  m = next;
  return v;
}

}  // namespace afnav::sim::detail
