// The waypoint guidance (afnav::control) in the afnav._core.world submodule: GuidanceParams and
// WaypointGuidance.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>

#include "afnav/control/guidance/waypoint_guidance.hpp"
#include "bind.hpp"
#include "world_convert.hpp"

namespace py = pybind11;

namespace afnav::bindings {
using DoubleArray = WorldDoubleArray;

void bind_guidance(py::module_& m) {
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
}

}  // namespace afnav::bindings
