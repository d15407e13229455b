// The layered controller: parameters, output and LayeredController (use afnav.control).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <string>
#include <vector>

#include "afnav/control/controller/layered_controller.hpp"
#include "afnav/control/error.hpp"
#include "control/controller/arc_guard.hpp"
#include "bind.hpp"

namespace py = pybind11;

namespace afnav::bindings {
namespace {
using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

// Energyscapes from Python: a sequence with one entry per sensor, each None or a [range, azimuth]
// array (converted to C-contiguous float32). Keeps the converted arrays alive in `keep`.
std::vector<const float*> energyscape_pointers(const LayeredController& c, const py::sequence& scapes,
                                               std::vector<FloatArray>& keep) {
  const auto n = static_cast<std::size_t>(py::len(scapes));
  if (static_cast<int>(n) != c.sensor_count())
    throw InvalidArgument("LayeredController.step: energyscapes has " + std::to_string(n) +
                          " entries, the layout has " + std::to_string(c.sensor_count()) + " sensors");
  std::vector<const float*> ptr(n, nullptr);
  keep.reserve(n);
  for (std::size_t j = 0; j < n; ++j) {
    py::object item = scapes[j];
    if (item.is_none()) continue;
    FloatArray a = FloatArray::ensure(item);
    if (!a) throw InvalidArgument("LayeredController.step: energyscapes[" + std::to_string(j) + "] is not an array");
    const PolarGrid& g = c.grid();
    if (a.ndim() != 2 || a.shape(0) != g.n_ranges || a.shape(1) != g.n_azimuths) {
      std::string shape = "(";
      for (py::ssize_t d = 0; d < a.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(a.shape(d));
      throw InvalidArgument("LayeredController.step: energyscapes[" + std::to_string(j) + "] has shape " + shape +
                            "), expected (" + std::to_string(g.n_ranges) + ", " + std::to_string(g.n_azimuths) +
                            ") = (n_ranges, n_azimuths)");
    }
    keep.push_back(a);
    ptr[j] = keep.back().data();
  }
  return ptr;
}

py::dict mask_statistics_dict(const MaskStatistics& s) {
  py::dict d;
  d["ca_cells"] = s.ca_cells;
  d["ca_rear_cells"] = s.ca_rear_cells;
  d["oa_cells"] = s.oa_cells;
  d["rcf_cells"] = s.rcf_cells;
  d["aff_cells"] = s.aff_cells;
  d["region_runs"] = s.region_runs;
  d["aff_lines_seen"] = s.aff_lines_seen;
  return d;
}

// n ticks on the same energyscapes: per-tick wall time [us] and the profile of the parts [us].
py::dict bench_ticks(LayeredController& c, const py::sequence& scapes, double v, double w, int n) {
  if (n < 1) fail_argument("LayeredController._bench", "n_ticks", n, "must be >= 1");
  std::vector<FloatArray> keep;
  const std::vector<const float*> ptr = energyscape_pointers(c, scapes, keep);
  py::array_t<double> tick_us(n);
  TickProfile profile;
  double* out = tick_us.mutable_data();
  {
    py::gil_scoped_release release;
    for (int i = 0; i < n; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const ControllerOutput o = c.step(ptr.data(), v, w);
      const auto t1 = std::chrono::steady_clock::now();
      out[i] = std::chrono::duration<double, std::micro>(t1 - t0).count() + 0.0 * o.v_m_s;
    }
    for (int i = 0; i < n; ++i) c.step_profiled(ptr.data(), v, w, profile);
  }
  py::dict d;
  d["tick_us"] = tick_us;
  d["regions_us"] = profile.regions_us / n;
  d["lines_us"] = profile.lines_us / n;
  d["decide_us"] = profile.decide_us / n;
  return d;
}

template <typename T>
py::class_<T> params_class(py::module_& m, const char* name, const char* doc) {
  return py::class_<T>(m, name, doc)
      .def(py::init<>())
      .def("validate", &T::validate, "Throws ValueError naming the field and value.")
      .def(py::pickle([](const T& t) { return py::bytes(reinterpret_cast<const char*>(&t), sizeof(T)); },
                      [](const py::bytes& b) {
                        T t;
                        const std::string s = b;
                        std::memcpy(&t, s.data(), sizeof(T));
                        return t;
                      }));
}
// The layers' and the echo memory's parameter structs.
void bind_layer_params(py::module_& m) {
  params_class<RobotLimits>(m, "RobotLimits", "Command limits; every output is clamped into them.")
      .def_readwrite("v_min_m_s", &RobotLimits::v_min_m_s, "most negative linear velocity, CA's reversing speed [m/s]")
      .def_readwrite("v_max_m_s", &RobotLimits::v_max_m_s, "top linear velocity [m/s]")
      .def_readwrite("omega_max_rad_s", &RobotLimits::omega_max_rad_s, "|omega| limit [rad/s]");
  params_class<CollisionAvoidanceParams>(m, "CollisionAvoidanceParams", "CA layer (paper Eq. 12).")
      .def_readwrite("threshold", &CollisionAvoidanceParams::threshold, "T_CA: peak cell amplitude above the clutter floor [amplitude]")
      .def_readwrite("omega_rad_s", &CollisionAvoidanceParams::omega_rad_s, "fixed rotation rate [rad/s]")
      .def_readwrite("reverse_after_ticks", &CollisionAvoidanceParams::reverse_after_ticks,
                     "consecutive CA ticks before reversing [ticks]")
      .def_readwrite("rear_guard", &CollisionAvoidanceParams::rear_guard,
                     "no reversing while the rear CA region is occupied [on/off]")
      .def_readwrite("turn_toward_input", &CollisionAvoidanceParams::turn_toward_input,
                     "CA turns the way the input turns (when |omega_i| >= 0.05 rad/s) [on/off]");
  params_class<ObstacleAvoidanceParams>(m, "ObstacleAvoidanceParams", "OA layer (paper Eq. 13).")
      .def_readwrite("threshold", &ObstacleAvoidanceParams::threshold, "T_OA: peak cell amplitude above the clutter floor [amplitude]")
      .def_readwrite("lambda_rad_m2_s", &ObstacleAvoidanceParams::lambda_rad_m2_s, "lambda_OA [rad m^2/s]")
      .def_readwrite("mu_per_amplitude", &ObstacleAvoidanceParams::mu_per_amplitude,
                     "mu_OA [1/(amplitude x cell)]");
  params_class<EchoMemoryParams>(m, "EchoMemoryParams",
                                 "Echo memory: obstacles seen, moved with the robot's motion, kept while unobservable.")
      .def_readwrite("horizon_s", &EchoMemoryParams::horizon_s, "an unobservable echo is kept at most this long [s]; 0: off")
      .def_readwrite("tick_period_s", &EchoMemoryParams::tick_period_s, "time between ticks [s]")
      .def_readwrite("record_radius_m", &EchoMemoryParams::record_radius_m, "echoes this close to the centre and above T_OA are remembered [m]")
      .def_readwrite("max_distance_m", &EchoMemoryParams::max_distance_m, "dropped beyond this distance from the centre [m]")
      .def_readwrite("sidelobe_envelope", &EchoMemoryParams::sidelobe_envelope,
                     "the sonar's sidelobe envelope G(du) (odd length, step SIDELOBE_ENVELOPE_STEP in u; empty: no ghost test)")
      .def_readwrite("ghost_margin", &EchoMemoryParams::ghost_margin,
                     "> 0: an echo at most this x the sidelobes there is a ghost and not recorded [dimensionless]; 0: off")
      .def_readwrite("approach_gain_exponent", &EchoMemoryParams::approach_gain_exponent,
                     "a remembered echo counts with its amplitude x (range seen / range now)^this [dimensionless]; 0: off");
  params_class<ReactiveCorridorParams>(m, "ReactiveCorridorParams", "RCF layer (paper Eq. 14).")
      .def_readwrite("threshold", &ReactiveCorridorParams::threshold, "T_RCF: peak cell amplitude above the clutter floor [amplitude]")
      .def_readwrite("lambda_rad_m2_s", &ReactiveCorridorParams::lambda_rad_m2_s, "lambda_RCF [rad m^2/s]");
  params_class<FlowFollowingParams>(m, "FlowFollowingParams", "AFF layer (paper Eqs. 15-17).")
      .def_readwrite("threshold_single", &FlowFollowingParams::threshold_single, "T_AF,single [amplitude sqrt(m)]")
      .def_readwrite("threshold_corridor", &FlowFollowingParams::threshold_corridor, "T_AF,corr [amplitude sqrt(m)]")
      .def_readwrite("lambda_rad_per_m_s", &FlowFollowingParams::lambda_rad_per_m_s, "lambda_AFF [rad/(m s)]")
      .def_readwrite("d_min_m", &FlowFollowingParams::d_min_m, "nearest lateral distance [m]")
      .def_readwrite("d_max_m", &FlowFollowingParams::d_max_m, "farthest lateral distance [m]")
      .def_readwrite("d_step_m", &FlowFollowingParams::d_step_m, "spacing of lateral distances [m]")
      .def_readwrite("max_wall_jump_m", &FlowFollowingParams::max_wall_jump_m,
                     "largest |d_s - d_p| the single-wall law uses [m]")
      .def_property_readonly("lateral_distance_count", &FlowFollowingParams::lateral_distance_count);
  params_class<RegionGeometry>(m, "RegionGeometry", "The numbers the default control regions are built from [m].")
      .def_readwrite("robot_radius_m", &RegionGeometry::robot_radius_m, "the robot's radius [m]")
      .def_readwrite("clearance_m", &RegionGeometry::clearance_m, "the swept lane's clearance each side of the robot [m]")
      .def_readwrite("ca_radius_m", &RegionGeometry::ca_radius_m, "CA disc radius [m]")
      .def_readwrite("oa_length_m", &RegionGeometry::oa_length_m, "OA lane's reach ahead of the centre [m]")
      .def_readwrite("rcf_length_m", &RegionGeometry::rcf_length_m, "RCF bands' reach ahead [m]")
      .def_readwrite("rcf_outer_m", &RegionGeometry::rcf_outer_m, "RCF bands' outer edge |y| [m]")
      .def_property_readonly("half_width_m", &RegionGeometry::half_width_m, "the swept lane's half width [m]")
      .def_property_readonly("rcf_x_min_m", &RegionGeometry::rcf_x_min_m, "where the RCF bands start, 2 x radius [m]");
}

// The control regions, their defaults, and ControllerParams.
void bind_regions_and_params(py::module_& m) {
  py::class_<ControllerRegions>(m, "ControllerRegions", "The control regions of CA, the CA rear guard, OA and RCF.")
      .def(py::init([](Region ca, Region ca_rear, Region oa, Region rcf) {
             ControllerRegions r{std::move(ca), std::move(ca_rear), std::move(oa), std::move(rcf)};
             r.validate();
             return r;
           }),
           py::arg("ca"), py::arg("ca_rear"), py::arg("oa"), py::arg("rcf"))
      .def_readwrite("ca", &ControllerRegions::ca)
      .def_readwrite("ca_rear", &ControllerRegions::ca_rear)
      .def_readwrite("oa", &ControllerRegions::oa)
      .def_readwrite("rcf", &ControllerRegions::rcf)
      .def("validate", &ControllerRegions::validate);
  m.def("default_regions", &default_regions, py::arg("geometry") = RegionGeometry{},
        "The default control regions built from a RegionGeometry.");

  params_class<ArcGuardParams>(m, "ArcGuardParams",
                               "Arc guard: V no larger than leaves horizon_s of the commanded arc free of obstacle points.")
      .def_readwrite("horizon_s", &ArcGuardParams::horizon_s, "V <= free arc length / this [s]; 0: off")
      .def_readwrite("margin_m", &ArcGuardParams::margin_m, "clearance added to the robot's radius [m]");
  m.def(
      "free_arc_length",
      [](double x_m, double y_m, double curvature_per_m, double radius_m, double max_m) {
        return free_arc_length_m(Eigen::Vector2d(x_m, y_m), curvature_per_m, radius_m, max_m);
      },
      py::arg("x_m"), py::arg("y_m"), py::arg("curvature_per_m"), py::arg("radius_m"), py::arg("max_m"),
      "How far [m] a disc of radius_m starting at the origin heading +x travels along the arc of this curvature "
      "(+ left, 1/m) before it touches the point (x_m, y_m) (robot frame), at most max_m.");

  py::class_<ControllerParams>(m, "ControllerParams", "All parameters of the layered controller.")
      .def(py::init<>())
      .def_readwrite("limits", &ControllerParams::limits)
      .def_readwrite("ca", &ControllerParams::ca)
      .def_readwrite("oa", &ControllerParams::oa)
      .def_readwrite("rcf", &ControllerParams::rcf)
      .def_readwrite("aff", &ControllerParams::aff)
      .def_readwrite("memory", &ControllerParams::memory)
      .def_readwrite("guard", &ControllerParams::guard)
      .def_readwrite("geometry", &ControllerParams::geometry)
      .def_readwrite("custom_regions", &ControllerParams::custom_regions, "replaces the default regions when set")
      .def_readwrite("clutter_floor", &ControllerParams::clutter_floor,
                     "CA, OA and RCF count each cell's amplitude above this floor [amplitude]")
      .def_readwrite("stop_when_blind", &ControllerParams::stop_when_blind,
                     "no usable sensor: stop (else pass the input through) [on/off]")
      .def_readwrite("steering_full_speed_m_s", &ControllerParams::steering_full_speed_m_s,
                     "OA, RCF, AFF-corridor steering x clamp(V_i / this, 0, 1): none when turning on the spot [m/s]; 0: always full")
      .def("regions", &ControllerParams::regions, "The regions in effect.")
      .def("validate", &ControllerParams::validate, "Throws ValueError naming the field and value.");
}

// What a tick reports: the active layer, the step's status, each sensor's state, the sums.
void bind_reports(py::module_& m) {
  py::enum_<ActiveLayer>(m, "ActiveLayer")
      .value("input", ActiveLayer::input)
      .value("collision_avoidance", ActiveLayer::collision_avoidance)
      .value("obstacle_avoidance", ActiveLayer::obstacle_avoidance)
      .value("reactive_corridor", ActiveLayer::reactive_corridor)
      .value("flow_single_wall", ActiveLayer::flow_single_wall)
      .value("flow_corridor", ActiveLayer::flow_corridor)
      .value("blind", ActiveLayer::blind);
  py::enum_<StepStatus>(m, "StepStatus")
      .value("ok", StepStatus::ok)
      .value("degraded", StepStatus::degraded)
      .value("blind", StepStatus::blind);
  py::enum_<SensorState>(m, "SensorState", "What became of one sensor's frame in a tick.")
      .value("used", SensorState::used)
      .value("missing", SensorState::missing)
      .value("stale", SensorState::stale)
      .value("invalid", SensorState::invalid);

  py::class_<RegionSums>(m, "RegionSums", "A region layer's sums, fused over the sensors used.")
      .def_readonly("peak", &RegionSums::peak, "largest cell amplitude")
      .def_readonly("sum", &RegionSums::sum, "sum E |M|")
      .def_readonly("signed_sum", &RegionSums::signed_sum, "sum E M (+ left)")
      .def_readonly("signed_inv_r2", &RegionSums::signed_inv_r2, "sum E M / r^2 [1/m^2]")
      .def_readonly("cells", &RegionSums::cells)
      .def_readonly("sanitised", &RegionSums::sanitised)
      .def_readonly("remembered", &RegionSums::remembered, "echoes from the echo memory counted in")
      .def_property_readonly("steering_ratio_per_m2", &RegionSums::steering_ratio_per_m2);
  py::class_<LayerReport>(m, "LayerReport")
      .def_readonly("active", &LayerReport::active)
      .def_readonly("sums", &LayerReport::sums);
  py::class_<WallPeak>(m, "WallPeak")
      .def_readonly("found", &WallPeak::found)
      .def_readonly("index", &WallPeak::index)
      .def_readonly("d_m", &WallPeak::d_m)
      .def_readonly("gamma", &WallPeak::gamma);
}

// ControllerOutput: one tick's command and diagnostics.
void bind_output(py::module_& m) {
  py::class_<ControllerOutput>(m, "ControllerOutput", "One tick's command and diagnostics.")
      .def_readonly("v_m_s", &ControllerOutput::v_m_s)
      .def_readonly("omega_rad_s", &ControllerOutput::omega_rad_s)
      .def_readonly("layer", &ControllerOutput::layer)
      .def_readonly("status", &ControllerOutput::status)
      .def_readonly("v_in_m_s", &ControllerOutput::v_in_m_s)
      .def_readonly("omega_in_rad_s", &ControllerOutput::omega_in_rad_s)
      .def_readonly("input_sanitised", &ControllerOutput::input_sanitised)
      .def_readonly("v_limited", &ControllerOutput::v_limited)
      .def_readonly("omega_limited", &ControllerOutput::omega_limited)
      .def_readonly("ca", &ControllerOutput::ca)
      .def_readonly("ca_rear", &ControllerOutput::ca_rear)
      .def_readonly("oa", &ControllerOutput::oa)
      .def_readonly("rcf", &ControllerOutput::rcf)
      .def_readonly("ca_consecutive", &ControllerOutput::ca_consecutive)
      .def_readonly("ca_turn_sign", &ControllerOutput::ca_turn_sign)
      .def_property_readonly("gamma", [](const ControllerOutput& o) {
            py::array_t<double> a(o.n_lateral);
            std::copy(o.gamma.begin(), o.gamma.begin() + o.n_lateral, a.mutable_data());
            return a;
          }, "fused Gamma(d) at the lateral distances [amplitude sqrt(m)]")
      .def_property_readonly("peak_left", [](const ControllerOutput& o) { return o.peaks.left; })
      .def_property_readonly("peak_right", [](const ControllerOutput& o) { return o.peaks.right; })
      .def_readonly("has_d_s", &ControllerOutput::has_d_s)
      .def_readonly("d_s_m", &ControllerOutput::d_s_m)
      .def_readonly("has_d_p", &ControllerOutput::has_d_p)
      .def_readonly("d_p_m", &ControllerOutput::d_p_m)
      .def_readonly("has_corridor", &ControllerOutput::has_corridor)
      .def_readonly("d_l_m", &ControllerOutput::d_l_m)
      .def_readonly("d_r_m", &ControllerOutput::d_r_m)
      .def_readonly("sensors_used", &ControllerOutput::sensors_used)
      .def_readonly("n_sensors_used", &ControllerOutput::n_sensors_used)
      .def_readonly("n_sensors_missing", &ControllerOutput::n_sensors_missing)
      .def_readonly("sanitised_cells", &ControllerOutput::sanitised_cells)
      .def_property_readonly("sensor_state", [](const ControllerOutput& o) {
            // one per sensor used or not this tick (the layout's sensor count: n_sensors_used + n_sensors_missing)
            std::vector<SensorState> v(o.sensor_state.begin(), o.sensor_state.begin() + (o.n_sensors_used + o.n_sensors_missing));
            return v;
          }, "per sensor: used, missing, stale or invalid (a NaN or inf in a cell the tick reads)")
      .def_readonly("sensors_invalid", &ControllerOutput::sensors_invalid, "bit j: sensor j's frame was invalid")
      .def_readonly("n_sensors_invalid", &ControllerOutput::n_sensors_invalid)
      .def_readonly("non_finite_cells", &ControllerOutput::non_finite_cells,
                    "NaN or infinite cells among those read, over the invalid frames")
      .def_readonly("negative_cells", &ControllerOutput::negative_cells,
                    "negative cells among those read of the used frames (read as 0)")
      .def_readonly("remembered_echoes", &ControllerOutput::remembered_echoes, "echoes the echo memory holds")
      .def_readonly("arc_guarded", &ControllerOutput::arc_guarded, "the arc guard lowered V")
      .def_readonly("v_unguarded_m_s", &ControllerOutput::v_unguarded_m_s, "V before the arc guard [m/s]");
}

// LayeredController: the controller over a sensor layout.
void bind_layered_controller(py::module_& m) {
  py::class_<LayeredController>(m, "LayeredController", "The paper's layered controller over a sensor layout.")
      .def(py::init<std::vector<SensorMount>, PolarGrid, ControllerParams>(), py::arg("layout"),
           py::arg("grid") = PolarGrid{}, py::arg("params") = ControllerParams{})
      .def("step",
           [](LayeredController& c, const py::sequence& energyscapes, double v_in_m_s, double omega_in_rad_s) {
             std::vector<FloatArray> keep;
             const std::vector<const float*> ptr = energyscape_pointers(c, energyscapes, keep);
             py::gil_scoped_release release;
             return c.step(ptr.data(), v_in_m_s, omega_in_rad_s);
           },
           py::arg("energyscapes"), py::arg("v_in_m_s"), py::arg("omega_in_rad_s"))
      .def("set_stale", &LayeredController::set_stale, py::arg("sensor"), py::arg("stale"))
      .def("set_odometry", &LayeredController::set_odometry, py::arg("v_m_s"), py::arg("omega_rad_s"),
           "Measured motion since the last step; the next step moves the echo memory by it (once).")
      .def("stale", &LayeredController::stale, py::arg("sensor"))
      .def("reset", &LayeredController::reset)
      .def("__copy__", [](const LayeredController& c) { return LayeredController(c); },
           "An independent controller in the same state (masks, parameters, echo memory, layer state).")
      .def("__deepcopy__", [](const LayeredController& c, py::dict) { return LayeredController(c); }, py::arg("memo"))
      .def_property_readonly("sensor_count", &LayeredController::sensor_count)
      .def_property_readonly("layout", &LayeredController::layout)
      .def_property_readonly("grid", &LayeredController::grid)
      .def_property_readonly("params", &LayeredController::params)
      .def_property_readonly("lateral_distances_m", [](const LayeredController& c) {
            py::array_t<double> a(c.lateral_distance_count());
            for (int i = 0; i < c.lateral_distance_count(); ++i) a.mutable_data()[i] = c.lateral_distance_m(i);
            return a;
          })
      .def("mask_statistics", [](const LayeredController& c, int sensor) {
            if (sensor < 0 || sensor >= c.sensor_count()) fail_argument("LayeredController.mask_statistics", "sensor", sensor, "out of range");
            return mask_statistics_dict(c.mask_statistics(sensor));
          }, py::arg("sensor"))
      .def("cells_read", [](const LayeredController& c, int sensor) {
            const std::vector<std::uint32_t> cells = c.cells_read(sensor);
            py::array_t<std::uint32_t> a(static_cast<py::ssize_t>(cells.size()));
            std::copy(cells.begin(), cells.end(), a.mutable_data());
            return a;
          }, py::arg("sensor"),
          "Flat indices (range * n_azimuths + azimuth, sorted, unique) of every cell a tick reads from "
          "sensor j's energyscape: the CA, CA-rear, OA, RCF regions and the AFF flow lines.")
      .def("remembered_echoes", [](const LayeredController& c) {
            const auto& echoes = c.remembered_echoes();
            py::array_t<double> a({static_cast<py::ssize_t>(echoes.size()), static_cast<py::ssize_t>(4)});
            auto v = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < echoes.size(); ++i) {
              const auto k = static_cast<py::ssize_t>(i);
              v(k, 0) = echoes[i].position_m.x();
              v(k, 1) = echoes[i].position_m.y();
              v(k, 2) = echoes[i].amplitude;
              v(k, 3) = echoes[i].age_s;
            }
            return a;
          },
          "The echo memory after the last tick: (n, 4) rows x_m, y_m (robot frame), amplitude, age_s.")
      .def_property_readonly("ca_consecutive", &LayeredController::ca_consecutive)
      .def_property_readonly("has_previous_wall", &LayeredController::has_previous_wall)
      .def_property_readonly("previous_wall_m", &LayeredController::previous_wall_m)
      .def("_bench", &bench_ticks, py::arg("energyscapes"), py::arg("v_in_m_s"), py::arg("omega_in_rad_s"),
           py::arg("n_ticks"));
}

}  // namespace

void bind_control(py::module_& parent) {
  py::module_ m = parent.def_submodule("control", "Layered controller (C++ core; use afnav.control).");
  m.attr("MAX_SENSORS") = kMaxSensors;
  m.attr("MAX_LATERAL_DISTANCES") = kMaxLateralDistances;
  m.attr("SIDELOBE_ENVELOPE_STEP") = kSidelobeEnvelopeStep;

  bind_layer_params(m);
  bind_regions_and_params(m);
  bind_reports(m);
  bind_output(m);
  bind_layered_controller(m);
}

}  // namespace afnav::bindings
