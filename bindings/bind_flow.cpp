// SensorMount, PolarGrid and the acoustic flow model.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "afnav/control/flow.hpp"
#include "afnav/control/polar_grid.hpp"
#include "afnav/control/sensor_mount.hpp"
#include "bind.hpp"

namespace py = pybind11;

namespace afnav::bindings {
namespace {
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Element-wise over equally shaped, contiguous arrays (Python broadcasts them first).
py::tuple velocity_arrays(const SensorMount& mount, const DoubleArray& r, const DoubleArray& theta,
                          const DoubleArray& v, const DoubleArray& omega) {
  const py::ssize_t n = r.size();
  if (theta.size() != n || v.size() != n || omega.size() != n)
    throw std::invalid_argument("flow.velocity: arrays must have one size after broadcasting");
  mount.validate();
  DoubleArray dr(n), dth(n);
  const double *pr = r.data(), *pt = theta.data(), *pv = v.data(), *pw = omega.data();
  double *out_r = dr.mutable_data(), *out_t = dth.mutable_data();
  for (py::ssize_t i = 0; i < n; ++i) {
    const flow::PolarRate rate = flow::velocity(mount, pr[i], pt[i], pv[i], pw[i]);
    out_r[i] = rate.dr_m_s;
    out_t[i] = rate.dtheta_rad_s;
  }
  return py::make_tuple(dr, dth);
}

DoubleArray invariant_arrays(const SensorMount& mount, const DoubleArray& r, const DoubleArray& theta) {
  const py::ssize_t n = r.size();
  if (theta.size() != n) throw std::invalid_argument("flow.linear_invariant: r_m and theta_rad differ in size");
  DoubleArray c(n);
  for (py::ssize_t i = 0; i < n; ++i) c.mutable_data()[i] = flow::linear_invariant(mount, r.data()[i], theta.data()[i]);
  return c;
}

DoubleArray linear_range_arrays(const SensorMount& mount, double c_m, const DoubleArray& theta) {
  DoubleArray r(theta.size());
  for (py::ssize_t i = 0; i < theta.size(); ++i)
    r.mutable_data()[i] = flow::linear_flowline_range(mount, c_m, theta.data()[i]);
  return r;
}

py::tuple integrate(const SensorMount& mount, double r0, double theta0, double v, double omega,
                    double duration, double dt, double r_stop_min, double r_stop_max, double theta_stop) {
  flow::IntegrationOptions opt;
  opt.duration_s = duration;
  opt.dt_s = dt;
  opt.r_stop_min_m = r_stop_min;
  opt.r_stop_max_m = r_stop_max;
  opt.theta_stop_rad = theta_stop;
  const auto line = flow::integrate_flowline(mount, r0, theta0, v, omega, opt);
  DoubleArray t(line.size()), r(line.size()), th(line.size());
  for (std::size_t i = 0; i < line.size(); ++i) {
    t.mutable_data()[i] = line[i].t_s;
    r.mutable_data()[i] = line[i].r_m;
    th.mutable_data()[i] = line[i].theta_rad;
  }
  return py::make_tuple(t, r, th);
}
// SensorMount and PolarGrid: the frames the flow model, the masks and the controller share.
void bind_frames(py::module_& m) {
  py::class_<SensorMount>(m, "SensorMount",
                          "Where a sonar sits on the robot (robot frame: x forward, y left). It sits at "
                          "l (cos alpha, sin alpha) and looks along delta = alpha + beta.")
      .def(py::init([](double alpha, double beta, double l) {
             SensorMount s(alpha, beta, l);
             s.validate();
             return s;
           }),
           py::arg("alpha"), py::arg("beta"), py::arg("l"),
           "alpha: bearing of the mounting point [rad]; beta: rotation about its pivot [rad]; "
           "l: distance from the robot's centre [m], >= 0.")
      .def_property_readonly("alpha_rad", [](const SensorMount& s) { return s.alpha_rad; })
      .def_property_readonly("beta_rad", [](const SensorMount& s) { return s.beta_rad; })
      .def_property_readonly("l_m", [](const SensorMount& s) { return s.l_m; })
      .def_property_readonly("delta_rad", &SensorMount::delta_rad, "Boresight heading alpha + beta [rad].")
      .def_property_readonly("position_m", [](const SensorMount& s) {
            const auto p = s.position_m();
            return py::make_tuple(p.x(), p.y());
          }, "Mounting point (x, y) in the robot frame [m].")
      .def("__repr__", [](const SensorMount& s) {
        return "SensorMount(alpha=" + std::to_string(s.alpha_rad) + ", beta=" + std::to_string(s.beta_rad) +
               ", l=" + std::to_string(s.l_m) + ")";
      })
      .def(py::pickle([](const SensorMount& s) { return py::make_tuple(s.alpha_rad, s.beta_rad, s.l_m); },
                      [](const py::tuple& t) {
                        return SensorMount(t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>());
                      }));

  py::class_<PolarGrid>(m, "PolarGrid",
                        "Range x azimuth grid of an energyscape; arrays over it are [range, azimuth], "
                        "both ascending; azimuth from boresight, + left.")
      .def(py::init([](double r_min_m, double r_max_m, int n_ranges, double az_min_rad, double az_max_rad,
                       int n_azimuths) {
             PolarGrid g{r_min_m, r_max_m, n_ranges, az_min_rad, az_max_rad, n_azimuths};
             g.validate();
             return g;
           }),
           py::arg("r_min_m") = PolarGrid{}.r_min_m, py::arg("r_max_m") = PolarGrid{}.r_max_m,
           py::arg("n_ranges") = PolarGrid{}.n_ranges, py::arg("az_min_rad") = PolarGrid{}.az_min_rad,
           py::arg("az_max_rad") = PolarGrid{}.az_max_rad, py::arg("n_azimuths") = PolarGrid{}.n_azimuths)
      .def_readonly("r_min_m", &PolarGrid::r_min_m)
      .def_readonly("r_max_m", &PolarGrid::r_max_m)
      .def_readonly("n_ranges", &PolarGrid::n_ranges)
      .def_readonly("az_min_rad", &PolarGrid::az_min_rad)
      .def_readonly("az_max_rad", &PolarGrid::az_max_rad)
      .def_readonly("n_azimuths", &PolarGrid::n_azimuths)
      .def_property_readonly("range_step_m", &PolarGrid::range_step_m)
      .def_property_readonly("azimuth_step_rad", &PolarGrid::azimuth_step_rad)
      .def_property_readonly("shape", [](const PolarGrid& g) { return py::make_tuple(g.n_ranges, g.n_azimuths); })
      .def_property_readonly("ranges_m", [](const PolarGrid& g) {
            DoubleArray a(g.n_ranges);
            for (int i = 0; i < g.n_ranges; ++i) a.mutable_data()[i] = g.range_m(i);
            return a;
          }, "Range of every bin [m], ascending.")
      .def_property_readonly("azimuths_rad", [](const PolarGrid& g) {
            DoubleArray a(g.n_azimuths);
            for (int k = 0; k < g.n_azimuths; ++k) a.mutable_data()[k] = g.azimuth_rad(k);
            return a;
          }, "Azimuth of every bin [rad], ascending.")
      .def("nearest_range_index", &PolarGrid::nearest_range_index, py::arg("r_m"))
      .def("nearest_azimuth_index", &PolarGrid::nearest_azimuth_index, py::arg("theta_rad"))
      .def("__eq__", [](const PolarGrid& a, const PolarGrid& b) { return a == b; }, py::is_operator())
      .def("__ne__", [](const PolarGrid& a, const PolarGrid& b) { return a != b; }, py::is_operator())
      .def("__repr__", [](const PolarGrid& g) {
        return "PolarGrid(r_min_m=" + std::to_string(g.r_min_m) + ", r_max_m=" + std::to_string(g.r_max_m) +
               ", n_ranges=" + std::to_string(g.n_ranges) + ", az_min_rad=" + std::to_string(g.az_min_rad) +
               ", az_max_rad=" + std::to_string(g.az_max_rad) + ", n_azimuths=" + std::to_string(g.n_azimuths) + ")";
      })
      .def(py::pickle([](const PolarGrid& g) {
                        return py::make_tuple(g.r_min_m, g.r_max_m, g.n_ranges, g.az_min_rad, g.az_max_rad, g.n_azimuths);
                      },
                      [](const py::tuple& t) {
                        return PolarGrid{t[0].cast<double>(), t[1].cast<double>(), t[2].cast<int>(),
                                         t[3].cast<double>(), t[4].cast<double>(), t[5].cast<int>()};
                      }));
}

// The flow model's kernels (submodule afnav._core.flow).
void bind_flow_kernels(py::module_& m) {
  py::module_ f = m.def_submodule("flow", "Acoustic flow model (C++ kernels; use afnav.flow).");
  f.def("velocity_arrays", &velocity_arrays, py::arg("mount"), py::arg("r_m"), py::arg("theta_rad"),
        py::arg("v_m_s"), py::arg("omega_rad_s"));
  f.def("invariant_arrays", &invariant_arrays, py::arg("mount"), py::arg("r_m"), py::arg("theta_rad"));
  f.def("linear_range_arrays", &linear_range_arrays, py::arg("mount"), py::arg("c_m"), py::arg("theta_rad"));
  f.def("lateral_distance", &flow::lateral_distance, py::arg("mount"), py::arg("c_m"));
  f.def("invariant_of_lateral_distance", &flow::invariant_of_lateral_distance, py::arg("mount"), py::arg("d_m"));
  f.def("integrate_flowline", &integrate, py::arg("mount"), py::arg("r0_m"), py::arg("theta0_rad"),
        py::arg("v_m_s"), py::arg("omega_rad_s"), py::arg("duration_s"), py::arg("dt_s"),
        py::arg("r_stop_min_m"), py::arg("r_stop_max_m"), py::arg("theta_stop_rad"));
  f.def("lateral_flowline", [](const SensorMount& mount, double d_m, const PolarGrid& grid) {
          const auto r = flow::lateral_flowline(mount, d_m, grid);
          DoubleArray a(static_cast<py::ssize_t>(r.size()));
          std::copy(r.begin(), r.end(), a.mutable_data());
          return a;
        }, py::arg("mount"), py::arg("d_m"), py::arg("grid"));
}
}  // namespace

void bind_flow(py::module_& m) {
  bind_frames(m);
  bind_flow_kernels(m);
}

}  // namespace afnav::bindings
