// The simulated world, the waypoint guidance and the closed loop (submodule afnav._core.world).
// Scene/Pose2D are not bound here (the sonar binding may own them): geometry crosses as arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "afnav/control/error.hpp"
#include "afnav/control/guidance/waypoint_guidance.hpp"
#include "afnav/sim/fuzz/controller_fuzz.hpp"
#include "afnav/sim/loop/closed_loop.hpp"
#include "afnav/sim/world/builders.hpp"
#include "afnav/sim/world/world.hpp"
#include "bind.hpp"
#include "afnav/sim/loop/command_policy.hpp"
#include "afnav/sim/loop/energyscape_source.hpp"
#include "afnav/sim/loop/ertis_source.hpp"
#include "afnav/sim/loop/layered_policy.hpp"

namespace py = pybind11;

namespace afnav::bindings {
namespace {
using namespace afnav::sim;
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

Eigen::Vector2d xy(const std::pair<double, double>& p) { return {p.first, p.second}; }

std::vector<Eigen::Vector2d> points(const DoubleArray& a, const char* what) {
  if (a.ndim() != 2 || a.shape(1) != 2)
    throw InvalidArgument(std::string(what) + ": expected an array of shape (n, 2)");
  std::vector<Eigen::Vector2d> out;
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out.emplace_back(a.at(i, 0), a.at(i, 1));
  return out;
}

template <typename T>
DoubleArray to_array(const std::vector<T>& v) {
  DoubleArray a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::array_t<std::int32_t> to_int_array(const std::vector<int>& v) {
  py::array_t<std::int32_t> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::dict event_dict(const CollisionEvent& e) {
  py::dict d;
  d["t_s"] = e.t_s;
  d["x_m"] = e.x_m;
  d["y_m"] = e.y_m;
  d["robot_x_m"] = e.robot_x_m;
  d["robot_y_m"] = e.robot_y_m;
  d["kind"] = to_string(e.kind);
  d["index"] = e.index;
  d["what"] = e.what;
  return d;
}

py::list events(const std::vector<CollisionEvent>& v) {
  py::list l;
  for (const auto& e : v) l.append(event_dict(e));
  return l;
}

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

py::dict result_dict(const RunResult& r) {
  py::dict d;
  d["t_s"] = to_array(r.t_s);
  d["x_m"] = to_array(r.x_m);
  d["y_m"] = to_array(r.y_m);
  d["heading_rad"] = to_array(r.heading_rad);
  d["v_m_s"] = to_array(r.v_m_s);
  d["omega_rad_s"] = to_array(r.omega_rad_s);
  d["v_cmd_m_s"] = to_array(r.v_cmd_m_s);
  d["omega_cmd_rad_s"] = to_array(r.omega_cmd_rad_s);
  d["v_in_m_s"] = to_array(r.v_in_m_s);
  d["omega_in_rad_s"] = to_array(r.omega_in_rad_s);
  d["layer_id"] = to_int_array(r.layer);
  d["waypoint_index"] = to_int_array(r.waypoint_index);
  d["detour_side"] = to_int_array(r.detour_side);
  d["slide_side"] = to_int_array(r.slide_side);
  d["stalled_turn"] = to_int_array(r.stalled_turn);
  d["arc_guarded"] = to_int_array(r.arc_guarded);
  d["sensors_used"] = to_int_array(r.sensors_used);
  d["clearance_m"] = to_array(r.clearance_m);
  const py::ssize_t n_t = static_cast<py::ssize_t>(r.t_s.size()), n_a = r.n_agents;
  auto agents = [&](const std::vector<double>& v) {
    py::array_t<double> a({n_t, n_a});
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
  };
  d["agent_x_m"] = agents(r.agent_x_m);
  d["agent_y_m"] = agents(r.agent_y_m);
  d["agent_heading_rad"] = agents(r.agent_heading_rad);
  d["agent_memory_gap_m"] = agents(r.agent_memory_gap_m);  // outline to the nearest obstacle point [m]; inf: none
  d["agent_seen_gap_m"] = agents(r.agent_seen_gap_m);      // to the nearest seen this tick [m]; inf: none
  d["agent_memory_clearance_m"] = agents(r.agent_memory_clearance_m);  // robot body to the nearest point on it [m]
  // Obstacle points the guidance got at tick k: rows offsets[k]..offsets[k + 1] of (n, 2), robot frame
  // of tick k - 1 [m]; empty when not recorded.
  py::array_t<std::int64_t> offsets(static_cast<py::ssize_t>(r.obstacle_point_offsets.size()));
  std::copy(r.obstacle_point_offsets.begin(), r.obstacle_point_offsets.end(), offsets.mutable_data());
  d["obstacle_point_offsets"] = offsets;
  const py::ssize_t n_points = static_cast<py::ssize_t>(r.obstacle_points_x_m.size());
  py::array_t<double> points({n_points, static_cast<py::ssize_t>(2)});
  for (py::ssize_t i = 0; i < n_points; ++i) {
    points.mutable_at(i, 0) = r.obstacle_points_x_m[static_cast<std::size_t>(i)];
    points.mutable_at(i, 1) = r.obstacle_points_y_m[static_cast<std::size_t>(i)];
  }
  d["obstacle_points_m"] = points;
  d["collisions"] = events(r.collisions);
  py::list reached;
  for (const auto& w : r.waypoints_reached) {
    py::dict e;
    e["index"] = w.index;
    e["t_s"] = w.t_s;
    reached.append(e);
  }
  d["reached_waypoints"] = reached;
  d["outcome"] = to_string(r.outcome);
  d["start"] = py::make_tuple(r.start.x_m, r.start.y_m, r.start.heading_rad);
  d["end"] = py::make_tuple(r.end.x_m, r.end.y_m, r.end.heading_rad);
  d["duration_s"] = r.duration_s;
  d["route_plans"] = r.route_plans;
  d["min_clearance_m"] = r.min_clearance_m;
  d["mean_clearance_m"] = r.mean_clearance_m;
  d["path_length_m"] = r.path_length_m;
  py::array_t<float> frames({static_cast<py::ssize_t>(r.frame_ticks.size()), py::ssize_t{r.frame_sensors},
                             py::ssize_t{r.frame_ranges}, py::ssize_t{r.frame_azimuths}});
  std::copy(r.frames.begin(), r.frames.end(), frames.mutable_data());
  d["frames"] = frames;
  d["frame_ticks"] = to_int_array(r.frame_ticks);
  return d;
}
// The sonar simulator, controller, and their closed-loop adapters of one run. Bound objects of the
// sonar and controller bindings are used when given; otherwise the defaults are built here.
struct ReactiveParts {
  std::unique_ptr<ErtisSimulator> own_sim;
  std::unique_ptr<LayeredController> own_ctrl;
  std::unique_ptr<ErtisSource> source;
  std::unique_ptr<CommandPolicy> policy;
};

ReactiveParts make_parts(bool reactive, const std::vector<SensorMount>& sensors, const std::string& sonar_mode,
                         const std::string& mic_csv, const py::object& sonar, const py::object& controller) {
  ReactiveParts parts;
  if (!reactive || sensors.empty()) {
    parts.policy = std::make_unique<InputPolicy>();
    return parts;
  }
  SonarMode mode;
  if (sonar_mode == "full") mode = SonarMode::full_chain;
  else if (sonar_mode == "fast") mode = SonarMode::fast_path;
  else throw InvalidArgument("run_closed_loop: sonar_mode = " + sonar_mode + " must be 'full' or 'fast'");
  ErtisSimulator* sim = nullptr;
  if (!sonar.is_none()) {
    sim = sonar.cast<ErtisSimulator*>();
  } else {
    ErtisParams p;
    p.array.mic_positions_m = load_microphone_csv(mic_csv);
    parts.own_sim = std::make_unique<ErtisSimulator>(p);
    sim = parts.own_sim.get();
  }
  LayeredController* ctrl = nullptr;
  if (!controller.is_none()) {
    ctrl = controller.cast<LayeredController*>();
    if (ctrl->sensor_count() != static_cast<int>(sensors.size()))
      throw InvalidArgument("run_closed_loop: controller has " + std::to_string(ctrl->sensor_count()) +
                            " sensors, the run " + std::to_string(sensors.size()));
    // Its masks index cells of its grid: over another grid they would read the wrong cells.
    if (ctrl->grid() != sim->grid())
      throw InvalidArgument("run_closed_loop: the controller's grid (" + ctrl->grid().text() +
                            ") is not the sonar's (" + sim->grid().text() + ")");
  } else {
    parts.own_ctrl = std::make_unique<LayeredController>(sensors, sim->grid(), ControllerParams{});
    ctrl = parts.own_ctrl.get();
  }
  parts.source = std::make_unique<ErtisSource>(*sim, mode);
  parts.policy = std::make_unique<LayeredPolicy>(*ctrl);
  return parts;
}

}  // namespace

void bind_world(py::module_& parent) {
  py::module_ m = parent.def_submodule("world", "Simulated world, waypoint guidance and closed loop (use afnav.world).");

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

  py::class_<GuidanceParams>(m, "GuidanceParams", "Waypoint guidance (Aicardi et al. 1995, h = 0) and its limits.")
      .def(py::init<>())
      .def_readwrite("v_max_m_s", &GuidanceParams::v_max_m_s)
      .def_readwrite("omega_max_rad_s", &GuidanceParams::omega_max_rad_s)
      .def_readwrite("accel_max_m_s2", &GuidanceParams::accel_max_m_s2)
      .def_readwrite("angular_accel_max_rad_s2", &GuidanceParams::angular_accel_max_rad_s2)
      .def_readwrite("acceptance_radius_m", &GuidanceParams::acceptance_radius_m)
      .def_readwrite("gamma_1_s", &GuidanceParams::gamma_1_s)
      .def_readwrite("k_1_s", &GuidanceParams::k_1_s)
      .def_readwrite("detour_after_s", &GuidanceParams::detour_after_s)
      .def_readwrite("detour_progress_m", &GuidanceParams::detour_progress_m)
      .def_readwrite("detour_angle_rad", &GuidanceParams::detour_angle_rad)
      .def_readwrite("detour_max_s", &GuidanceParams::detour_max_s)
      .def_readwrite("detour_follows_slide", &GuidanceParams::detour_follows_slide)
      .def_readwrite("turn_in_place_rad", &GuidanceParams::turn_in_place_rad)
      .def_readwrite("slide_look_ahead_m", &GuidanceParams::slide_look_ahead_m)
      .def_readwrite("slide_half_width_m", &GuidanceParams::slide_half_width_m)
      .def_readwrite("slide_step_rad", &GuidanceParams::slide_step_rad)
      .def_readwrite("slide_switch_margin_rad", &GuidanceParams::slide_switch_margin_rad)
      .def_readwrite("turn_stall_s", &GuidanceParams::turn_stall_s)
      .def_readwrite("turn_stall_rate_rad_s", &GuidanceParams::turn_stall_rate_rad_s)
      .def_readwrite("turn_stall_speed_m_s", &GuidanceParams::turn_stall_speed_m_s)
      .def_readwrite("turn_stall_exit_rad", &GuidanceParams::turn_stall_exit_rad)
      .def_readwrite("turn_stall_max_s", &GuidanceParams::turn_stall_max_s)
      .def("validate", &GuidanceParams::validate);

  py::class_<WaypointGuidance>(m, "WaypointGuidance")
      .def(py::init([](const DoubleArray& waypoints_m, const GuidanceParams& params) {
             return WaypointGuidance(points(waypoints_m, "waypoints_m"), params);
           }),
           py::arg("waypoints_m"), py::arg("params") = GuidanceParams{})
      .def("step", [](WaypointGuidance& g, double x, double y, double h, double dt, std::optional<DoubleArray> obstacles) {
             const std::vector<Eigen::Vector2d> pts = obstacles ? points(*obstacles, "obstacles_m") : std::vector<Eigen::Vector2d>{};
             const GuidanceOutput o = obstacles ? g.step(x, y, h, dt, pts.data(), pts.size()) : g.step(x, y, h, dt);
             return py::make_tuple(o.v_m_s, o.omega_rad_s, o.waypoint_index, o.finished, o.detour_side, o.slide_side);
           }, py::arg("x_m"), py::arg("y_m"), py::arg("heading_rad"), py::arg("dt_s"), py::arg("obstacles_m") = py::none(),
           "One tick: (V_i [m/s], omega_i [rad/s], waypoint index, finished, detour side, slide side; sides 0 none, "
           "+1 left, -1 right). obstacles_m: (n, 2) robot-frame obstacle points [m] to slide round (slide_look_ahead_m > 0).")
      .def("reset", &WaypointGuidance::reset)
      .def_property_readonly("finished", &WaypointGuidance::finished);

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

  py::class_<LoopParams>(m, "LoopParams", "Tick, physics substeps, timeout, stop on collision, energyscape recording.")
      .def(py::init<>())
      .def_readwrite("tick_s", &LoopParams::tick_s)
      .def_readwrite("physics_substeps", &LoopParams::physics_substeps)
      .def_readwrite("timeout_s", &LoopParams::timeout_s)
      .def_readwrite("stop_on_collision", &LoopParams::stop_on_collision)
      .def_readwrite("record_every_ticks", &LoopParams::record_every_ticks)
      .def_readwrite("record_range_pool", &LoopParams::record_range_pool)
      .def_readwrite("render_only_read_cells", &LoopParams::render_only_read_cells,
                     "Render only the cells the controller reads (recorded ticks in full); same run either way.")
      .def_readwrite("odometry", &LoopParams::odometry,
                     "Hand the policy the robot's measured motion each tick (the echo memory follows it).")
      .def_readwrite("record_obstacle_points", &LoopParams::record_obstacle_points,
                     "Keep every tick's obstacle points the guidance slides on (the echo memory).")
      .def("validate", &LoopParams::validate);

  py::class_<SensorFault>(m, "SensorFault",
                          "A sensor fault from from_s to to_s: dead, nan, stale, noise (x factor) or delay (delay_ticks).")
      .def(py::init([](int sensor, const std::string& kind, double from_s, double to_s, double factor, int delay_ticks) {
             SensorFault f;
             f.sensor = sensor;
             f.kind = fault_kind_from_string(kind);
             f.from_s = from_s;
             f.to_s = to_s;
             f.factor = factor;
             f.delay_ticks = delay_ticks;
             f.validate();
             return f;
           }),
           py::arg("sensor"), py::arg("kind"), py::arg("from_s") = 0.0,
           py::arg("to_s") = std::numeric_limits<double>::infinity(), py::arg("factor") = 1.0, py::arg("delay_ticks") = 1)
      .def_readonly("sensor", &SensorFault::sensor)
      .def_property_readonly("kind", [](const SensorFault& f) { return std::string(to_string(f.kind)); })
      .def_readonly("from_s", &SensorFault::from_s)
      .def_readonly("to_s", &SensorFault::to_s)
      .def_readonly("factor", &SensorFault::factor)
      .def_readonly("delay_ticks", &SensorFault::delay_ticks)
      .def("active", &SensorFault::active, py::arg("t_s"), "Active at the tick that starts at t_s.")
      .def("__repr__", [](const SensorFault& f) {
            return "SensorFault(sensor=" + std::to_string(f.sensor) + ", kind='" + to_string(f.kind) + "', from_s=" +
                   afnav::detail::to_text(f.from_s) + ", to_s=" + afnav::detail::to_text(f.to_s) + ", factor=" + afnav::detail::to_text(f.factor) +
                   ", delay_ticks=" + std::to_string(f.delay_ticks) + ")";
          });
  m.attr("SensorFault").attr("MAX_DELAY_TICKS") = SensorFault::kMaxDelayTicks;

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
           py::arg("start_delay_s") = 0.0, py::arg("loop") = true, py::arg("reflectivity") = 1.0,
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

  m.attr("AgentSpec").attr("DEFAULT_YIELD_DISTANCE_M") = AgentSpec{}.yield_distance_m;
  m.attr("AgentSpec").attr("DEFAULT_YIELD_SIDE_MARGIN_M") = AgentSpec{}.yield_side_margin_m;
  m.attr("AgentSpec").attr("DEFAULT_YIELD_PATIENCE_S") = AgentSpec{}.yield_patience_s;
  m.attr("AgentSpec").attr("DEFAULT_SIDESTEP_MAX_M") = AgentSpec{}.sidestep_max_m;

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
           }, py::arg("a_m"), py::arg("b_m"), py::arg("label") = "wall", py::arg("reflectivity") = 1.0,
           py::arg("roughness") = 1.0)
      .def("add_polygon", [](WorldSpec& s, const DoubleArray& v, const std::string& label, double refl, double rough) {
             append_polygon(s, points(v, "vertices_m"), label, SurfaceProps{refl, rough});
           }, py::arg("vertices_m"), py::arg("label") = "polygon", py::arg("reflectivity") = 1.0, py::arg("roughness") = 1.0)
      .def("add_box", [](WorldSpec& s, std::pair<double, double> c, double l, double w, double h, const std::string& label,
                         double refl, double rough) { append_box(s, xy(c), l, w, h, label, SurfaceProps{refl, rough}); },
           py::arg("center_m"), py::arg("length_m"), py::arg("width_m"), py::arg("heading_rad") = 0.0,
           py::arg("label") = "box", py::arg("reflectivity") = 1.0, py::arg("roughness") = 1.0)
      .def("add_thick_wall", [](WorldSpec& s, std::pair<double, double> a, std::pair<double, double> b, double t,
                                const std::string& label, double refl, double rough) {
             append_thick_wall(s, xy(a), xy(b), t, label, SurfaceProps{refl, rough});
           }, py::arg("a_m"), py::arg("b_m"), py::arg("thickness_m"), py::arg("label") = "single wall",
           py::arg("reflectivity") = 1.0, py::arg("roughness") = 1.0)
      .def("add_circle", [](WorldSpec& s, std::pair<double, double> c, double r, const std::string& label, double refl) {
             StaticCircle k;
             k.circle.center_m = xy(c);
             k.circle.radius_m = r;
             k.circle.reflectivity = refl;
             k.label = label;
             s.circles.push_back(k);
           }, py::arg("center_m"), py::arg("radius_m"), py::arg("label") = "circle", py::arg("reflectivity") = 1.0)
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

  m.def("_fuzz_controller", [](std::uint64_t seed, long ticks, int ticks_per_config) {
          ControllerFuzzStats st;
          {
            py::gil_scoped_release release;
            st = fuzz_controller(seed, ticks, ticks_per_config);
          }
          py::dict d;
          d["ticks"] = st.ticks;
          d["configs"] = st.configs;
          d["configs_rejected"] = st.configs_rejected;
          d["frames"] = st.frames;
          d["invalid_frames"] = st.invalid_frames;
          d["missing_frames"] = st.missing_frames;
          d["stale_sensors"] = st.stale_sensors;
          d["blind_ticks"] = st.blind_ticks;
          d["bad_commands"] = st.bad_commands;
          d["first_bad"] = st.first_bad;
          return d;
        }, py::arg("seed"), py::arg("ticks"), py::arg("ticks_per_config") = 200,
        "afnav bench fuzz: a randomised run of LayeredController.step (sim/fuzz/controller_fuzz.hpp); counts.");

  m.def("draw_start_pose", [](const StartZone& z, const WorldSpec& w, double r, std::uint64_t seed) {
          const Pose2D p = draw_start_pose(z, w, r, seed);
          return py::make_tuple(p.x_m, p.y_m, p.heading_rad);
        }, py::arg("zone"), py::arg("world"), py::arg("robot_radius_m"), py::arg("seed"));

  m.def("run_closed_loop",
        [](const WorldSpec& world, const RobotParams& robot, const StartZone& zone, const DoubleArray& waypoints_m,
           const GuidanceParams& guidance, const std::vector<SensorMount>& sensors, const LoopParams& loop,
           std::uint64_t seed, bool reactive, const std::string& sonar_mode, const std::string& mic_csv,
           py::object sonar, py::object controller, const std::vector<SensorFault>& faults, py::object route_costs,
           const std::vector<double>& route_origin_m, double route_cell_m) {
          LoopSetup setup;
          if (!route_costs.is_none()) {
            const auto c = py::cast<DoubleArray>(route_costs);
            if (c.ndim() != 2) throw InvalidArgument("run_closed_loop: route_costs must be 2-D [row = y, column = x]");
            if (route_origin_m.size() != 2) throw InvalidArgument("run_closed_loop: route_origin_m must be (x0_m, y0_m)");
            setup.route_grid.ny = static_cast<int>(c.shape(0));
            setup.route_grid.nx = static_cast<int>(c.shape(1));
            setup.route_grid.x0_m = route_origin_m[0];
            setup.route_grid.y0_m = route_origin_m[1];
            setup.route_grid.cell_m = route_cell_m;
            setup.route_grid.costs.assign(c.data(), c.data() + c.size());
          }
          setup.world = world;
          setup.robot = robot;
          setup.start_zone = zone;
          setup.waypoints_m = points(waypoints_m, "waypoints_m");
          setup.guidance = guidance;
          setup.sensors = sensors;
          setup.loop = loop;
          setup.faults = faults;
          if (!reactive) setup.sensors.clear(), setup.faults.clear();  // the guidance law alone: no sonar is rendered
          ReactiveParts parts = make_parts(reactive, setup.sensors, sonar_mode, mic_csv, sonar, controller);
          RunResult r;
          {
            py::gil_scoped_release release;
            r = run_closed_loop(setup, seed, parts.source.get(), *parts.policy);
          }
          return result_dict(r);
        },
        py::arg("world"), py::arg("robot"), py::arg("start_zone"), py::arg("waypoints_m"), py::arg("guidance"),
        py::arg("sensors"), py::arg("loop"), py::arg("seed"), py::arg("reactive") = true,
        py::arg("sonar_mode") = "full", py::arg("mic_csv") = "", py::arg("sonar") = py::none(),
        py::arg("controller") = py::none(), py::arg("faults") = std::vector<SensorFault>{},
        py::arg("route_costs") = py::none(), py::arg("route_origin_m") = std::vector<double>{},
        py::arg("route_cell_m") = 0.05,
        "One closed-loop run in C++ (the GIL is released). route_costs: the static map's route cost grid "
        "(afnav.floors.grid.Grid.costs, cells of route_cell_m [m] from route_origin_m) for planned "
        "guidance; None: the waypoint guidance alone. faults: SensorFaults of the sensors (ignored with "
        "reactive=False). reactive=False: the guidance input alone (no "
        "sonar). Otherwise every sensor's energyscape comes from the eRTIS simulator (sonar_mode 'full' or "
        "'fast'; `sonar` a bound ErtisSimulator, or None to build the default one with the microphone file "
        "mic_csv) and the layered controller (`controller`, or None for default parameters) commands the "
        "robot. Returns a dict of per-tick arrays, collisions, reached waypoints and the outcome.");
}

}  // namespace afnav::bindings
