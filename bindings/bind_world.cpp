// The simulated world (submodule afnav._core.world): robot, start zone, agents, the world's spec
// and the Box2D world; bind_guidance and bind_loop add the waypoint guidance and the closed loop to
// the same submodule. Scene/Pose2D are not bound here (the sonar binding may own them): geometry
// crosses as arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "afnav/control/error.hpp"
#include "afnav/sim/loop/closed_loop.hpp"
#include "afnav/sim/world/builders.hpp"
#include "afnav/sim/world/world.hpp"
#include "bind.hpp"
#include "world_convert.hpp"

namespace py = pybind11;

namespace afnav::bindings {
namespace {
using namespace afnav::sim;
using DoubleArray = WorldDoubleArray;

py::dict scene_arrays(const World& w) {
  Scene s;
  w.fill_scene(s);
  py::array_t<double> seg({static_cast<py::ssize_t>(s.segments.size()), py::ssize_t{4}});
  for (std::size_t i = 0; i < s.segments.size(); ++i) {
    const auto& g = s.segments[i];
    double* row = seg.mutable_data(static_cast<py::ssize_t>(i), 0);
    row[0] = g.a_m.x(), row[1] = g.a_m.y(), row[2] = g.b_m.x(), row[3] = g.b_m.y();
  }
  py::array_t<double> circ({static_cast<py::ssize_t>(s.circles.size()), py::ssize_t{3}});
  for (std::size_t i = 0; i < s.circles.size(); ++i) {
    double* row = circ.mutable_data(static_cast<py::ssize_t>(i), 0);
    row[0] = s.circles[i].center_m.x(), row[1] = s.circles[i].center_m.y(), row[2] = s.circles[i].radius_m;
  }
  py::dict d;
  d["segments_m"] = seg;
  d["circles_m"] = circ;
  return d;
}

// RobotParams, StartZone and the start pose drawn from a seed.
void bind_robot_and_start(py::module_& m) {
  py::class_<RobotParams>(m, "RobotParams", "Differential-drive robot: a disc with speed, turn-rate and acceleration limits.")
      .def(py::init<>())
      .def_readwrite("radius_m", &RobotParams::radius_m)
      .def_readwrite("v_max_m_s", &RobotParams::v_max_m_s)
      .def_readwrite("v_min_m_s", &RobotParams::v_min_m_s)
      .def_readwrite("omega_max_rad_s", &RobotParams::omega_max_rad_s)
      .def_readwrite("accel_max_m_s2", &RobotParams::accel_max_m_s2)
      .def_readwrite("angular_accel_max_rad_s2", &RobotParams::angular_accel_max_rad_s2)
      .def_readwrite("mass_kg", &RobotParams::mass_kg)
      .def("validate", &RobotParams::validate);

  py::class_<StartZone>(m, "StartZone", "Rectangle [m] and heading range [rad] the start pose is drawn from.")
      .def(py::init<>())
      .def_readwrite("x_min_m", &StartZone::x_min_m)
      .def_readwrite("x_max_m", &StartZone::x_max_m)
      .def_readwrite("y_min_m", &StartZone::y_min_m)
      .def_readwrite("y_max_m", &StartZone::y_max_m)
      .def_readwrite("heading_min_rad", &StartZone::heading_min_rad)
      .def_readwrite("heading_max_rad", &StartZone::heading_max_rad)
      .def_readwrite("min_clearance_m", &StartZone::min_clearance_m)
      .def("validate", &StartZone::validate);

  m.def("draw_start_pose", [](const StartZone& z, const WorldSpec& w, double r, std::uint64_t seed) {
          const Pose2D p = draw_start_pose(z, w, r, seed);
          return py::make_tuple(p.x_m, p.y_m, p.heading_rad);
        }, py::arg("zone"), py::arg("world"), py::arg("robot_radius_m"), py::arg("seed"));
}

// AgentSpec: a person or an AGV on its own waypoint loop.
void bind_agents(py::module_& m) {
  py::class_<AgentSpec>(m, "AgentSpec", "A person (circle) or AGV (box) walking its own waypoint loop.")
      .def(py::init([](const std::string& label, const std::string& shape, const DoubleArray& waypoints_m,
                       double speed_m_s, double radius_m, double length_m, double width_m, double turn_rate_rad_s,
                       double start_delay_s, bool loop, double reflectivity, double yield_distance_m,
                       double yield_side_margin_m, double yield_patience_s, double sidestep_max_m) {
             AgentSpec a;
             a.label = label;
             if (shape == "circle") a.shape = AgentShape::kCircle;
             else if (shape == "box") a.shape = AgentShape::kBox;
             else throw InvalidArgument("AgentSpec(" + label + "): shape = " + shape + " must be 'circle' or 'box'");
             a.waypoints_m = points(waypoints_m, "waypoints_m");
             a.speed_m_s = speed_m_s;
             a.radius_m = radius_m;
             a.length_m = length_m;
             a.width_m = width_m;
             a.turn_rate_rad_s = turn_rate_rad_s;
             a.start_delay_s = start_delay_s;
             a.loop = loop;
             a.reflectivity = reflectivity;
             a.yield_distance_m = yield_distance_m;
             a.yield_side_margin_m = yield_side_margin_m;
             a.yield_patience_s = yield_patience_s;
             a.sidestep_max_m = sidestep_max_m;
             a.validate();
             return a;
           }),
           py::arg("label"), py::arg("shape"), py::arg("waypoints_m"), py::arg("speed_m_s") = AgentSpec{}.speed_m_s,
           py::arg("radius_m") = AgentSpec{}.radius_m, py::arg("length_m") = AgentSpec{}.length_m,
           py::arg("width_m") = AgentSpec{}.width_m, py::arg("turn_rate_rad_s") = AgentSpec{}.turn_rate_rad_s,
           py::arg("start_delay_s") = AgentSpec{}.start_delay_s, py::arg("loop") = AgentSpec{}.loop,
           py::arg("reflectivity") = AgentSpec{}.reflectivity,
           py::arg("yield_distance_m") = AgentSpec{}.yield_distance_m,
           py::arg("yield_side_margin_m") = AgentSpec{}.yield_side_margin_m,
           py::arg("yield_patience_s") = AgentSpec{}.yield_patience_s,
           py::arg("sidestep_max_m") = AgentSpec{}.sidestep_max_m)
      .def_readonly("label", &AgentSpec::label)
      .def_property_readonly("shape", [](const AgentSpec& a) { return a.shape == AgentShape::kCircle ? "circle" : "box"; })
      .def_readonly("radius_m", &AgentSpec::radius_m)
      .def_readonly("length_m", &AgentSpec::length_m)
      .def_readonly("width_m", &AgentSpec::width_m)
      .def_readonly("speed_m_s", &AgentSpec::speed_m_s)
      .def_readonly("turn_rate_rad_s", &AgentSpec::turn_rate_rad_s)
      .def_readonly("start_delay_s", &AgentSpec::start_delay_s)
      .def_readonly("loop", &AgentSpec::loop)
      .def_readonly("reflectivity", &AgentSpec::reflectivity)
      .def_readonly("yield_distance_m", &AgentSpec::yield_distance_m)
      .def_readonly("yield_side_margin_m", &AgentSpec::yield_side_margin_m)
      .def_readonly("yield_patience_s", &AgentSpec::yield_patience_s)
      .def_readonly("sidestep_max_m", &AgentSpec::sidestep_max_m)
      .def_property_readonly("waypoints_m", [](const AgentSpec& a) {
            py::array_t<double> w({static_cast<py::ssize_t>(a.waypoints_m.size()), py::ssize_t{2}});
            for (std::size_t i = 0; i < a.waypoints_m.size(); ++i)
              w.mutable_at(i, 0) = a.waypoints_m[i].x(), w.mutable_at(i, 1) = a.waypoints_m[i].y();
            return w;
          });

  // The C++ defaults of every field but label, shape and waypoints_m (the scenario reader's defaults).
  const AgentSpec d;
  py::dict defaults;
  defaults["speed_m_s"] = d.speed_m_s;
  defaults["radius_m"] = d.radius_m;
  defaults["length_m"] = d.length_m;
  defaults["width_m"] = d.width_m;
  defaults["turn_rate_rad_s"] = d.turn_rate_rad_s;
  defaults["start_delay_s"] = d.start_delay_s;
  defaults["loop"] = d.loop;
  defaults["reflectivity"] = d.reflectivity;
  defaults["yield_distance_m"] = d.yield_distance_m;
  defaults["yield_side_margin_m"] = d.yield_side_margin_m;
  defaults["yield_patience_s"] = d.yield_patience_s;
  defaults["sidestep_max_m"] = d.sidestep_max_m;
  m.attr("AgentSpec").attr("DEFAULTS") = defaults;
}

// WorldSpec: the static map and the agents.
void bind_world_spec(py::module_& m) {
  const WallSegment wall;  // the defaults of a wall's and a circle's surface
  const CircleObstacle circle;
  py::class_<WorldSpec>(m, "WorldSpec", "Static walls (segments), circles and moving agents, world frame [m].")
      .def(py::init<>())
      .def("add_wall", [](WorldSpec& s, std::pair<double, double> a, std::pair<double, double> b, const std::string& label,
                          double reflectivity, double roughness) {
             StaticWall w;
             w.segment.a_m = xy(a);
             w.segment.b_m = xy(b);
             w.segment.reflectivity = reflectivity;
             w.segment.roughness = roughness;
             w.label = label;
             s.walls.push_back(w);
           }, py::arg("a_m"), py::arg("b_m"), py::arg("label") = "wall", py::arg("reflectivity") = wall.reflectivity,
           py::arg("roughness") = wall.roughness)
      .def("add_polygon", [](WorldSpec& s, const DoubleArray& v, const std::string& label, double refl, double rough) {
             append_polygon(s, points(v, "vertices_m"), label, SurfaceProps{refl, rough});
           }, py::arg("vertices_m"), py::arg("label") = "polygon", py::arg("reflectivity") = wall.reflectivity, py::arg("roughness") = wall.roughness)
      .def("add_box", [](WorldSpec& s, std::pair<double, double> c, double l, double w, double h, const std::string& label,
                         double refl, double rough) { append_box(s, xy(c), l, w, h, label, SurfaceProps{refl, rough}); },
           py::arg("center_m"), py::arg("length_m"), py::arg("width_m"), py::arg("heading_rad") = 0.0,
           py::arg("label") = "box", py::arg("reflectivity") = wall.reflectivity, py::arg("roughness") = wall.roughness)
      .def("add_thick_wall", [](WorldSpec& s, std::pair<double, double> a, std::pair<double, double> b, double t,
                                const std::string& label, double refl, double rough) {
             append_thick_wall(s, xy(a), xy(b), t, label, SurfaceProps{refl, rough});
           }, py::arg("a_m"), py::arg("b_m"), py::arg("thickness_m"), py::arg("label") = "single wall",
           py::arg("reflectivity") = wall.reflectivity, py::arg("roughness") = wall.roughness)
      .def("add_circle", [](WorldSpec& s, std::pair<double, double> c, double r, const std::string& label, double refl) {
             StaticCircle k;
             k.circle.center_m = xy(c);
             k.circle.radius_m = r;
             k.circle.reflectivity = refl;
             k.label = label;
             s.circles.push_back(k);
           }, py::arg("center_m"), py::arg("radius_m"), py::arg("label") = "circle", py::arg("reflectivity") = circle.reflectivity)
      .def("add_agent", [](WorldSpec& s, const AgentSpec& a) { s.agents.push_back(a); }, py::arg("agent"))
      .def("validate", &WorldSpec::validate)
      .def_property_readonly("walls_m", [](const WorldSpec& s) {
            py::array_t<double> a({static_cast<py::ssize_t>(s.walls.size()), py::ssize_t{4}});
            for (std::size_t i = 0; i < s.walls.size(); ++i) {
              const auto& g = s.walls[i].segment;
              a.mutable_at(i, 0) = g.a_m.x(), a.mutable_at(i, 1) = g.a_m.y();
              a.mutable_at(i, 2) = g.b_m.x(), a.mutable_at(i, 3) = g.b_m.y();
            }
            return a;
          }, "Walls as rows (ax, ay, bx, by) [m].")
      .def_property_readonly("wall_labels", [](const WorldSpec& s) {
            std::vector<std::string> l;
            for (const auto& w : s.walls) l.push_back(w.label);
            return l;
          })
      .def_property_readonly("circles_m", [](const WorldSpec& s) {
            py::array_t<double> a({static_cast<py::ssize_t>(s.circles.size()), py::ssize_t{3}});
            for (std::size_t i = 0; i < s.circles.size(); ++i)
              a.mutable_at(i, 0) = s.circles[i].circle.center_m.x(), a.mutable_at(i, 1) = s.circles[i].circle.center_m.y(),
                       a.mutable_at(i, 2) = s.circles[i].circle.radius_m;
            return a;
          }, "Circles as rows (cx, cy, r) [m].")
      .def_property_readonly("circle_labels", [](const WorldSpec& s) {
            std::vector<std::string> l;
            for (const auto& c : s.circles) l.push_back(c.label);
            return l;
          })
      .def_readonly("agents", &WorldSpec::agents);
  py::dict wall_defaults, circle_defaults;  // the scenario reader's defaults
  wall_defaults["reflectivity"] = wall.reflectivity;
  wall_defaults["roughness"] = wall.roughness;
  circle_defaults["reflectivity"] = circle.reflectivity;
  m.attr("WorldSpec").attr("WALL_DEFAULTS") = wall_defaults;
  m.attr("WorldSpec").attr("CIRCLE_DEFAULTS") = circle_defaults;
}

// World: Box2D with the robot, the agents, collisions and clearance.
void bind_world_object(py::module_& m) {
  py::class_<World>(m, "World", "Box2D world with a dynamic robot disc, kinematic agents, collisions and clearance.")
      .def(py::init([](const WorldSpec& spec, const RobotParams& robot, double x, double y, double h, double dt) {
             WorldParams p;
             p.physics_dt_s = dt;
             return std::make_unique<World>(spec, robot, Pose2D{x, y, h}, p);
           }),
           py::arg("spec"), py::arg("robot") = RobotParams{}, py::arg("x_m") = 0.0, py::arg("y_m") = 0.0,
           py::arg("heading_rad") = 0.0, py::arg("physics_dt_s") = WorldParams{}.physics_dt_s)
      .def("step", [](World& w, double v, double omega, int n) {
             for (int i = 0; i < n; ++i) w.step(DriveState{v, omega});
           }, py::arg("v_m_s"), py::arg("omega_rad_s"), py::arg("steps") = 1,
           "Drive the command (within the robot's limits) for `steps` physics steps.")
      .def_property_readonly("time_s", &World::time_s)
      .def_property_readonly("pose", [](const World& w) {
            const Pose2D p = w.robot_pose();
            return py::make_tuple(p.x_m, p.y_m, p.heading_rad);
          }, "(x [m], y [m], heading [rad]) of the robot.")
      .def_property_readonly("drive", [](const World& w) {
            return py::make_tuple(w.robot_drive().v_m_s, w.robot_drive().omega_rad_s);
          }, "(V [m/s], omega [rad/s]) after the limits.")
      .def_property_readonly("clearance_m", &World::clearance_m)
      .def_property_readonly("in_contact", &World::robot_in_contact)
      .def_property_readonly("collisions", [](const World& w) { return events(w.collisions()); })
      .def_property_readonly("agent_poses", [](const World& w) {
            const auto& a = w.agent_poses();
            py::array_t<double> out({static_cast<py::ssize_t>(a.size()), py::ssize_t{3}});
            for (std::size_t i = 0; i < a.size(); ++i)
              out.mutable_at(i, 0) = a[i].x_m, out.mutable_at(i, 1) = a[i].y_m, out.mutable_at(i, 2) = a[i].heading_rad;
            return out;
          }, "Rows (x, y, heading) of every agent.")
      .def("scene_arrays", &scene_arrays, "What the sonars see now: segments (n, 4) and circles (n, 3) [m].");
}

}  // namespace

void bind_world(py::module_& parent) {
  py::module_ m = parent.def_submodule("world", "Simulated world, waypoint guidance and closed loop (use afnav.world).");
  bind_robot_and_start(m);
  bind_guidance(m);
  bind_loop_params(m);
  bind_agents(m);
  bind_world_spec(m);
  bind_world_object(m);
  bind_loop_runs(m);
}

}  // namespace afnav::bindings
