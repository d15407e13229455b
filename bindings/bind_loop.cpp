// The closed loop (afnav._core.world): LoopParams, SensorFault, run_closed_loop and its result,
// the controller fuzzer's entry point.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "afnav/control/error.hpp"
#include "afnav/sim/fuzz/controller_fuzz.hpp"
#include "afnav/sim/loop/closed_loop.hpp"
#include "afnav/sim/loop/command_policy.hpp"
#include "afnav/sim/loop/energyscape_source.hpp"
#include "afnav/sim/loop/ertis_source.hpp"
#include "afnav/sim/loop/layered_policy.hpp"
#include "bind.hpp"
#include "world_convert.hpp"

namespace py = pybind11;

namespace afnav::bindings {
namespace {
using namespace afnav::sim;
using DoubleArray = WorldDoubleArray;

template <typename T>
py::array series_array(const std::vector<T>& v) {
  if constexpr (std::is_same_v<T, int>) return to_int_array(v);
  else return to_array(v);
}

// The per-tick series (run_series.hpp) into d: one array per tick, the agents' as (ticks, agents).
void series_into(py::dict& d, const RunResult& r) {
  const py::ssize_t n_t = static_cast<py::ssize_t>(r.t_s.size()), n_a = r.n_agents;
  auto agents = [&](const std::vector<double>& v) {
    py::array_t<double> a({n_t, n_a});
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
  };
#define AFNAV_SERIES_INTO(type, name, meaning) d[#name] = series_array(r.name);
#define AFNAV_AGENT_SERIES_INTO(type, name, meaning) d[#name] = agents(r.name);
  AFNAV_RUN_SERIES(AFNAV_SERIES_INTO)
  AFNAV_AGENT_SERIES(AFNAV_AGENT_SERIES_INTO)
#undef AFNAV_SERIES_INTO
#undef AFNAV_AGENT_SERIES_INTO
}

// The series' names, in run_series.hpp's order.
py::tuple series_names(bool agents) {
  py::list names;
#define AFNAV_SERIES_NAME(type, name, meaning) names.append(#name);
  if (agents) {
    AFNAV_AGENT_SERIES(AFNAV_SERIES_NAME)
  } else {
    AFNAV_RUN_SERIES(AFNAV_SERIES_NAME)
  }
#undef AFNAV_SERIES_NAME
  return py::tuple(names);
}

py::dict result_dict(const RunResult& r) {
  py::dict d;
  series_into(d, r);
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

// run_closed_loop: one run, its result as a dict of arrays.
void bind_run_closed_loop(py::module_& m) {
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

}  // namespace

// LoopParams and SensorFault (bound before the run that takes them).
void bind_loop_params(py::module_& m) {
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
}

// The closed loop's entry points: the controller fuzzer and run_closed_loop.
void bind_loop_runs(py::module_& m) {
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
  bind_run_closed_loop(m);
  // The run's per-tick series (run_series.hpp): run_closed_loop's arrays of one value per tick, and
  // of one per tick and agent.
  m.attr("RUN_SERIES") = series_names(false);
  m.attr("AGENT_SERIES") = series_names(true);
}

}  // namespace afnav::bindings
