// Control-region primitives, Region and ternary masks.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "afnav/control/regions.hpp"
#include "afnav/control/ternary_mask.hpp"
#include "bind.hpp"

namespace py = pybind11;

namespace afnav::bindings {
namespace {
template <typename T>
T validated(T shape) {
  shape.validate();
  return shape;
}

template <typename T>
bool contains_xy(const T& shape, double x_m, double y_m) {
  return shape.contains(Eigen::Vector2d(x_m, y_m));
}
}  // namespace

void bind_regions(py::module_& m) {
  py::class_<Disc>(m, "Disc", "Disc in the robot frame [m] (default centre: the robot's centre).")
      .def(py::init([](double radius_m, double cx, double cy) { return validated(Disc{radius_m, cx, cy}); }),
           py::arg("radius_m"), py::arg("center_x_m") = 0.0, py::arg("center_y_m") = 0.0)
      .def_readonly("radius_m", &Disc::radius_m)
      .def_readonly("center_x_m", &Disc::center_x_m)
      .def_readonly("center_y_m", &Disc::center_y_m)
      .def("contains", &contains_xy<Disc>, py::arg("x_m"), py::arg("y_m"));
  py::class_<Rectangle>(m, "Rectangle", "Rectangle between the lateral lines y_min..y_max, from x_min to x_max [m].")
      .def(py::init([](double x0, double x1, double y0, double y1) { return validated(Rectangle{x0, x1, y0, y1}); }),
           py::arg("x_min_m"), py::arg("x_max_m"), py::arg("y_min_m"), py::arg("y_max_m"))
      .def_readonly("x_min_m", &Rectangle::x_min_m)
      .def_readonly("x_max_m", &Rectangle::x_max_m)
      .def_readonly("y_min_m", &Rectangle::y_min_m)
      .def_readonly("y_max_m", &Rectangle::y_max_m)
      .def("contains", &contains_xy<Rectangle>, py::arg("x_m"), py::arg("y_m"));
  py::class_<Trapezoid>(m, "Trapezoid", "Trapezoid symmetric about y = center_y, from x_near to x_far [m].")
      .def(py::init([](double xn, double xf, double hn, double hf, double cy) {
             return validated(Trapezoid{xn, xf, hn, hf, cy});
           }),
           py::arg("x_near_m"), py::arg("x_far_m"), py::arg("half_width_near_m"), py::arg("half_width_far_m"),
           py::arg("center_y_m") = 0.0)
      .def_readonly("x_near_m", &Trapezoid::x_near_m)
      .def_readonly("x_far_m", &Trapezoid::x_far_m)
      .def_readonly("half_width_near_m", &Trapezoid::half_width_near_m)
      .def_readonly("half_width_far_m", &Trapezoid::half_width_far_m)
      .def_readonly("center_y_m", &Trapezoid::center_y_m)
      .def("contains", &contains_xy<Trapezoid>, py::arg("x_m"), py::arg("y_m"));
  py::class_<Sector>(m, "Sector", "Angular sector from the robot's centre: bearing [rad] and distance [m] bounds.")
      .def(py::init([](double a0, double a1, double r0, double r1) { return validated(Sector{a0, a1, r0, r1}); }),
           py::arg("angle_min_rad"), py::arg("angle_max_rad"), py::arg("r_min_m") = 0.0, py::arg("r_max_m"))
      .def_readonly("angle_min_rad", &Sector::angle_min_rad)
      .def_readonly("angle_max_rad", &Sector::angle_max_rad)
      .def_readonly("r_min_m", &Sector::r_min_m)
      .def_readonly("r_max_m", &Sector::r_max_m)
      .def("contains", &contains_xy<Sector>, py::arg("x_m"), py::arg("y_m"));
  py::class_<LateralLine>(m, "LateralLine", "The lateral line y = d [m] with a width [m], between x_min and x_max.")
      .def(py::init([](double d, double w, double x0, double x1) { return validated(LateralLine{d, w, x0, x1}); }),
           py::arg("d_m"), py::arg("width_m") = 0.0, py::arg("x_min_m") = -INFINITY, py::arg("x_max_m") = INFINITY)
      .def_readonly("d_m", &LateralLine::d_m)
      .def_readonly("width_m", &LateralLine::width_m)
      .def_readonly("x_min_m", &LateralLine::x_min_m)
      .def_readonly("x_max_m", &LateralLine::x_max_m)
      .def("contains", &contains_xy<LateralLine>, py::arg("x_m"), py::arg("y_m"));

  py::class_<Region>(m, "Region", "Points in any `include` primitive and in no `exclude` primitive.")
      .def(py::init([](std::vector<Primitive> include, std::vector<Primitive> exclude) {
             Region r{std::move(include), std::move(exclude)};
             r.validate();
             return r;
           }),
           py::arg("include"), py::arg("exclude") = std::vector<Primitive>{})
      .def_readonly("include", &Region::include)
      .def_readonly("exclude", &Region::exclude)
      .def("contains", &contains_xy<Region>, py::arg("x_m"), py::arg("y_m"));

  m.def("_ternary_mask", [](const Region& region, const SensorMount& mount, const PolarGrid& grid) {
          TernaryMask mask = ternary_mask(region, mount, grid);
          py::array_t<std::int8_t> out({grid.n_ranges, grid.n_azimuths});
          std::copy(mask.values.begin(), mask.values.end(), out.mutable_data());
          return out;
        }, py::arg("region"), py::arg("mount"), py::arg("grid"));
}

}  // namespace afnav::bindings
