#pragma once
// The simulated world: Box2D bodies for the walls and circles (static), the agents (kinematic, on
// their waypoint loops) and the robot (a dynamic disc whose velocity is set every physics step, so
// that it really collides: see ARCHITECTURE.md). Every step counts new robot contacts as collision
// events and measures the clearance with FCL.
#include <memory>
#include <vector>

#include "afnav/sim/scene.hpp"
#include "afnav/sim/world/collision_event.hpp"
#include "afnav/sim/world/robot_params.hpp"
#include "afnav/sim/world/world_spec.hpp"

namespace afnav::sim {

struct WorldParams {
  double physics_dt_s = 0.01;    // one physics step [s], > 0
  int velocity_iterations = 8;   // Box2D solver iterations, >= 1
  int position_iterations = 3;   // >= 1
  void validate() const;
};

class World {
 public:
  // Validates every argument (afnav::InvalidArgument). The robot starts at rest at `start`.
  World(WorldSpec spec, RobotParams robot, const Pose2D& start, WorldParams params = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // One physics step: the robot's speeds move towards `command` within its limits, the agents
  // move along their loops, Box2D steps, new contacts become collision events, the clearance is
  // measured. Never throws.
  void step(const DriveState& command);

  double time_s() const;
  Pose2D robot_pose() const;
  DriveState robot_drive() const;        // the speeds after the limits (what the wheels do)
  double clearance_m() const;            // after the last step (or at the start)
  const std::vector<CollisionEvent>& collisions() const;
  bool robot_in_contact() const;         // touching anything right now
  const std::vector<Pose2D>& agent_poses() const;
  const WorldSpec& spec() const;
  const RobotParams& robot() const;
  const WorldParams& params() const;

  // The geometry the sonars see now: static walls and circles, agents (circles, or boxes as four
  // counter-clockwise segments). Reuses out's storage.
  void fill_scene(Scene& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace afnav::sim
