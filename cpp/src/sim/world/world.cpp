#include "afnav/sim/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include <box2d/b2_distance.h>
#include <box2d/box2d.h>

#include "afnav/control/error.hpp"
#include "afnav/sim/world/builders.hpp"
#include "afnav/sim/world/clearance.hpp"
#include "agent_motion.hpp"

namespace afnav::sim {

void WorldParams::validate() const {
  require_positive("WorldParams", "physics_dt_s", physics_dt_s);
  if (velocity_iterations < 1) fail_argument("WorldParams", "velocity_iterations", velocity_iterations, "must be >= 1");
  if (position_iterations < 1) fail_argument("WorldParams", "position_iterations", position_iterations, "must be >= 1");
}

namespace {
constexpr double kPi = 3.14159265358979323846;

double wrap_angle(double a) {
  while (a > kPi) a -= 2.0 * kPi;
  while (a < -kPi) a += 2.0 * kPi;
  return a;
}

b2Vec2 to_b2(const Eigen::Vector2d& p) { return b2Vec2(static_cast<float>(p.x()), static_cast<float>(p.y())); }

// One object of the world as the contact listener sees it.
struct ObjectRef {
  ObjectKind kind;
  int index;   // in walls / circles / agents
  int group;   // objects with the same kind and label are one thing for collision counting
};

// Counts the robot's contacts; a collision event is the robot beginning to touch a group it was not
// touching (so scraping along one wall made of many segments is one event).
class RobotContactListener : public b2ContactListener {
 public:
  b2Fixture* robot = nullptr;
  const std::vector<ObjectRef>* objects = nullptr;
  const WorldSpec* spec = nullptr;
  std::vector<int> touching_per_group;
  int touching_total = 0;
  double t_s = 0.0;
  std::vector<CollisionEvent> events;

  void BeginContact(b2Contact* contact) override {
    const ObjectRef* other = other_of(contact);
    if (other == nullptr) return;
    ++touching_total;
    if (touching_per_group[other->group]++ > 0) return;
    b2WorldManifold wm;
    contact->GetWorldManifold(&wm);
    const b2Vec2 c = robot->GetBody()->GetPosition();
    CollisionEvent e;
    e.t_s = t_s;
    const bool has_point = contact->GetManifold()->pointCount > 0;
    e.x_m = has_point ? wm.points[0].x : c.x;
    e.y_m = has_point ? wm.points[0].y : c.y;
    e.robot_x_m = c.x;
    e.robot_y_m = c.y;
    e.kind = other->kind;
    e.index = other->index;
    e.what = label_of(*other);
    events.push_back(std::move(e));
  }

  void EndContact(b2Contact* contact) override {
    const ObjectRef* other = other_of(contact);
    if (other == nullptr) return;
    --touching_total;
    --touching_per_group[other->group];
  }

 private:
  const ObjectRef* other_of(b2Contact* contact) const {
    b2Fixture* a = contact->GetFixtureA();
    b2Fixture* b = contact->GetFixtureB();
    b2Fixture* other = a == robot ? b : (b == robot ? a : nullptr);
    if (other == nullptr) return nullptr;
    const uintptr_t id = other->GetUserData().pointer;
    if (id == 0) return nullptr;
    return &(*objects)[id - 1];
  }
  std::string label_of(const ObjectRef& o) const {
    switch (o.kind) {
      case ObjectKind::kWall: return spec->walls[o.index].label;
      case ObjectKind::kCircle: return spec->circles[o.index].label;
      case ObjectKind::kAgent: return spec->agents[o.index].label;
    }
    return {};
  }
};
}  // namespace

struct World::Impl {
  WorldSpec spec;
  RobotParams robot;
  WorldParams params;
  b2World world{b2Vec2(0.0f, 0.0f)};
  b2Body* ground = nullptr;
  b2Body* robot_body = nullptr;
  std::vector<b2Body*> agent_bodies;
  std::vector<detail::AgentMotion> agent_motion;
  std::vector<Pose2D> agent_poses;
  std::vector<ObjectRef> objects;
  RobotContactListener listener;
  Clearance clearance;
  DriveState drive;
  double t_s = 0.0;
  long steps = 0;
  double clearance_m = 0.0;

  Impl(WorldSpec s, RobotParams r, WorldParams p)
      : spec(std::move(s)), robot(r), params(p), clearance(spec) {}

  void build(const Pose2D& start);
  void update_agent_poses();
  bool sidestep_free(const AgentSpec& a, const detail::SidestepPlan& plan) const;
};

// True when the agent's body, swept over the whole side-step rectangle (from its path to its lane,
// from where it stands to plan.lane_m along it), stays kSidestepWallClearance clear of every static
// wall and circle: Box2D's GJK distance (b2Distance) between that rounded rectangle and each static
// fixture whose bounding box comes near it. Other agents are not checked.
bool World::Impl::sidestep_free(const AgentSpec& a, const detail::SidestepPlan& plan) const {
  const Eigen::Vector2d n = plan.side * Eigen::Vector2d(-plan.u.y(), plan.u.x());
  const bool circle = a.shape == AgentShape::kCircle;
  const double pass_m = std::max(plan.lane_m, 1e-3), lane_m = std::max(plan.offset_m, 1e-3);
  const double back_m = circle ? 0.0 : 0.5 * a.length_m, half_w = circle ? 0.0 : 0.5 * a.width_m;
  const Eigen::Vector2d corner[4] = {
      plan.origin - back_m * plan.u - half_w * n, plan.origin + (pass_m + back_m) * plan.u - half_w * n,
      plan.origin + (pass_m + back_m) * plan.u + (lane_m + half_w) * n, plan.origin - back_m * plan.u + (lane_m + half_w) * n};
  b2Vec2 v[4];
  b2AABB box;
  box.lowerBound = box.upperBound = to_b2(corner[0]);
  for (int k = 0; k < 4; ++k) {
    v[k] = to_b2(corner[k]);
    box.lowerBound = b2Min(box.lowerBound, v[k]);
    box.upperBound = b2Max(box.upperBound, v[k]);
  }
  const float radius = circle ? static_cast<float>(a.radius_m) : 0.0f;
  const float reach = radius + static_cast<float>(detail::kSidestepWallClearance) + 0.05f;
  box.lowerBound -= b2Vec2(reach, reach);
  box.upperBound += b2Vec2(reach, reach);
  b2DistanceInput in;
  in.proxyA.Set(v, 4, radius);
  in.transformA.SetIdentity();
  in.transformB.SetIdentity();
  in.useRadii = true;
  for (const b2Fixture* f = ground->GetFixtureList(); f != nullptr; f = f->GetNext()) {
    if (!b2TestOverlap(box, f->GetAABB(0))) continue;
    in.proxyB.Set(f->GetShape(), 0);
    b2SimplexCache cache;
    cache.count = 0;
    b2DistanceOutput out;
    b2Distance(&out, &cache, &in);
    if (out.distance < detail::kSidestepWallClearance) return false;
  }
  return true;
}

void World::Impl::build(const Pose2D& start) {
  std::map<std::pair<int, std::string>, int> groups;
  auto add_object = [&](ObjectKind kind, int index, const std::string& label) -> uintptr_t {
    const auto key = std::make_pair(static_cast<int>(kind), label);
    auto it = groups.find(key);
    if (it == groups.end()) it = groups.emplace(key, static_cast<int>(groups.size())).first;
    objects.push_back(ObjectRef{kind, index, it->second});
    return objects.size();  // user data: object index + 1 (0 = not an object)
  };

  b2BodyDef ground_def;
  ground = world.CreateBody(&ground_def);
  for (std::size_t i = 0; i < spec.walls.size(); ++i) {
    b2EdgeShape edge;
    edge.SetTwoSided(to_b2(spec.walls[i].segment.a_m), to_b2(spec.walls[i].segment.b_m));
    b2FixtureDef fd;
    fd.shape = &edge;
    fd.friction = 0.0f;
    fd.userData.pointer = add_object(ObjectKind::kWall, static_cast<int>(i), spec.walls[i].label);
    ground->CreateFixture(&fd);
  }
  for (std::size_t i = 0; i < spec.circles.size(); ++i) {
    b2CircleShape circle;
    circle.m_p = to_b2(spec.circles[i].circle.center_m);
    circle.m_radius = static_cast<float>(spec.circles[i].circle.radius_m);
    b2FixtureDef fd;
    fd.shape = &circle;
    fd.friction = 0.0f;
    fd.userData.pointer = add_object(ObjectKind::kCircle, static_cast<int>(i), spec.circles[i].label);
    ground->CreateFixture(&fd);
  }
  for (std::size_t i = 0; i < spec.agents.size(); ++i) {
    const AgentSpec& a = spec.agents[i];
    b2BodyDef bd;
    bd.type = b2_kinematicBody;
    bd.position = to_b2(a.waypoints_m[0]);
    const Eigen::Vector2d d = a.waypoints_m[1] - a.waypoints_m[0];
    bd.angle = static_cast<float>(std::atan2(d.y(), d.x()));
    bd.allowSleep = false;
    b2Body* body = world.CreateBody(&bd);
    b2FixtureDef fd;
    fd.friction = 0.0f;
    fd.userData.pointer = add_object(ObjectKind::kAgent, static_cast<int>(i), a.label);
    b2CircleShape circle;
    b2PolygonShape box;
    if (a.shape == AgentShape::kCircle) {
      circle.m_radius = static_cast<float>(a.radius_m);
      fd.shape = &circle;
    } else {
      box.SetAsBox(static_cast<float>(0.5 * a.length_m), static_cast<float>(0.5 * a.width_m));
      fd.shape = &box;
    }
    body->CreateFixture(&fd);
    agent_bodies.push_back(body);
    agent_motion.emplace_back();
  }
  agent_poses.resize(spec.agents.size());
  update_agent_poses();

  // The robot: a dynamic disc (a kinematic body would never touch the static walls).
  b2BodyDef rd;
  rd.type = b2_dynamicBody;
  rd.position = b2Vec2(static_cast<float>(start.x_m), static_cast<float>(start.y_m));
  rd.angle = static_cast<float>(start.heading_rad);
  rd.bullet = true;
  rd.allowSleep = false;
  robot_body = world.CreateBody(&rd);
  b2CircleShape disc;
  disc.m_radius = static_cast<float>(robot.radius_m);
  b2FixtureDef fd;
  fd.shape = &disc;
  fd.density = static_cast<float>(robot.mass_kg / (kPi * robot.radius_m * robot.radius_m));
  fd.friction = 0.0f;
  fd.restitution = 0.0f;
  listener.robot = robot_body->CreateFixture(&fd);
  listener.objects = &objects;
  listener.spec = &spec;
  listener.touching_per_group.assign(groups.size(), 0);
  world.SetContactListener(&listener);
  clearance_m = clearance.distance_m({start.x_m, start.y_m}, robot.radius_m, agent_poses);
}

void World::Impl::update_agent_poses() {
  for (std::size_t i = 0; i < agent_bodies.size(); ++i) {
    const b2Vec2 p = agent_bodies[i]->GetPosition();
    agent_poses[i] = Pose2D{p.x, p.y, agent_bodies[i]->GetAngle()};
  }
}

World::World(WorldSpec spec, RobotParams robot, const Pose2D& start, WorldParams params) {
  spec.validate();
  robot.validate();
  params.validate();
  require_finite("World", "start.x_m", start.x_m);
  require_finite("World", "start.y_m", start.y_m);
  require_finite("World", "start.heading_rad", start.heading_rad);
  impl_ = std::make_unique<Impl>(std::move(spec), robot, params);
  impl_->build(start);
}

World::~World() = default;

void World::step(const DriveState& command) {
  Impl& m = *impl_;
  const double dt = m.params.physics_dt_s;
  m.drive = limit_drive(m.robot, m.drive, command, dt);
  const double heading = m.robot_body->GetAngle();
  m.robot_body->SetLinearVelocity(b2Vec2(static_cast<float>(m.drive.v_m_s * std::cos(heading)),
                                         static_cast<float>(m.drive.v_m_s * std::sin(heading))));
  m.robot_body->SetAngularVelocity(static_cast<float>(m.drive.omega_rad_s));
  for (std::size_t i = 0; i < m.agent_bodies.size(); ++i) {
    const AgentSpec& a = m.spec.agents[i];
    b2Body* body = m.agent_bodies[i];
    const b2Vec2 p = body->GetPosition();
    const b2Vec2 rc = m.robot_body->GetPosition();
    detail::AgentMotion& motion = m.agent_motion[i];
    const Eigen::Vector2d v = detail::agent_step(
        a, motion, {p.x, p.y}, m.t_s, dt, {rc.x, rc.y}, m.robot.radius_m,
        [&](const detail::SidestepPlan& plan) { return m.sidestep_free(a, plan); });
    body->SetLinearVelocity(b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())));
    double w = 0.0;
    if (v.squaredNorm() > 0.0) {
      // Turns onto its direction of travel; stepping round the robot it keeps facing along its path
      // (a person side-steps, an AGV crabs).
      const double along = motion.phase == detail::AgentPhase::kWalk ? std::atan2(v.y(), v.x())
                                                                     : std::atan2(motion.u.y(), motion.u.x());
      const double err = wrap_angle(along - body->GetAngle());
      w = std::clamp(err / dt, -a.turn_rate_rad_s, a.turn_rate_rad_s);
    }
    body->SetAngularVelocity(static_cast<float>(w));
  }
  m.listener.t_s = m.t_s;
  m.world.Step(static_cast<float>(dt), m.params.velocity_iterations, m.params.position_iterations);
  ++m.steps;
  m.t_s = static_cast<double>(m.steps) * dt;
  m.update_agent_poses();
  const b2Vec2 c = m.robot_body->GetPosition();
  m.clearance_m = m.clearance.distance_m({c.x, c.y}, m.robot.radius_m, m.agent_poses);
}

double World::time_s() const { return impl_->t_s; }

Pose2D World::robot_pose() const {
  const b2Vec2 c = impl_->robot_body->GetPosition();
  return Pose2D{c.x, c.y, impl_->robot_body->GetAngle()};
}

DriveState World::robot_drive() const { return impl_->drive; }
double World::clearance_m() const { return impl_->clearance_m; }
const std::vector<CollisionEvent>& World::collisions() const { return impl_->listener.events; }
bool World::robot_in_contact() const { return impl_->listener.touching_total > 0; }
const std::vector<Pose2D>& World::agent_poses() const { return impl_->agent_poses; }
const WorldSpec& World::spec() const { return impl_->spec; }
const RobotParams& World::robot() const { return impl_->robot; }
const WorldParams& World::params() const { return impl_->params; }

void World::fill_scene(Scene& out) const {
  const Impl& m = *impl_;
  out.segments.clear();
  out.circles.clear();
  for (const StaticWall& w : m.spec.walls) out.segments.push_back(w.segment);
  for (const StaticCircle& c : m.spec.circles) out.circles.push_back(c.circle);
  for (std::size_t i = 0; i < m.spec.agents.size(); ++i) {
    const AgentSpec& a = m.spec.agents[i];
    const Pose2D& p = m.agent_poses[i];
    if (a.shape == AgentShape::kCircle) {
      CircleObstacle c;
      c.center_m = {p.x_m, p.y_m};
      c.radius_m = a.radius_m;
      c.reflectivity = a.reflectivity;
      out.circles.push_back(c);
    } else {
      const Eigen::Vector2d center(p.x_m, p.y_m);
      const Eigen::Vector2d u(std::cos(p.heading_rad), std::sin(p.heading_rad));
      const Eigen::Vector2d n(-u.y(), u.x());
      const Eigen::Vector2d hl = 0.5 * a.length_m * u, hw = 0.5 * a.width_m * n;
      const Eigen::Vector2d corners[4] = {center - hl - hw, center + hl - hw, center + hl + hw, center - hl + hw};
      for (int k = 0; k < 4; ++k) {
        WallSegment s;
        s.a_m = corners[k];
        s.b_m = corners[(k + 1) % 4];
        s.reflectivity = a.reflectivity;
        s.roughness = 1.0;
        out.segments.push_back(s);
      }
    }
  }
}

}  // namespace afnav::sim
