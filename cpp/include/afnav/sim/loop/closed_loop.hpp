#pragma once
// The closed loop. Each tick of LoopParams::tick_s: the guidance law gives (V_i, omega_i); every
// sonar renders the world's Scene (moving agents included) from its world pose; the policy turns the
// images and the input into a command; the robot drives it for physics_substeps physics steps, with
// collision and clearance bookkeeping. The run ends when the last waypoint is reached, at the
// timeout, or (if asked) at the first collision. The same setup, seed, source and policy give
// bit-identical results.
#include <cstdint>

#include "afnav/sim/loop/command_policy.hpp"
#include "afnav/sim/loop/energyscape_source.hpp"
#include "afnav/sim/loop/loop_setup.hpp"
#include "afnav/sim/loop/run_result.hpp"

namespace afnav::sim {

// The start pose for `seed`: uniform in the start zone, drawn again (up to 1000 times) while the
// robot's disc would be closer than min_clearance_m to a static obstacle or an agent's start.
// Throws afnav::InvalidArgument if no free pose is found.
Pose2D draw_start_pose(const StartZone& zone, const WorldSpec& world, double robot_radius_m, std::uint64_t seed);

// The world pose of a sensor on a robot at robot_pose (heading = the sensor's boresight).
Pose2D sensor_pose_world(const Pose2D& robot_pose, const SensorMount& mount);

// Validates the setup (afnav::InvalidArgument). `source` may be null only without sensors; its grid
// must be the one the policy expects.
RunResult run_closed_loop(const LoopSetup& setup, std::uint64_t seed, EnergyscapeSource* source,
                          CommandPolicy& policy);

}  // namespace afnav::sim
