#pragma once
// One binding file per area; module.cpp calls each bind_<area>.
#include <pybind11/pybind11.h>

namespace afnav::bindings {
void bind_flow(pybind11::module_& m);
void bind_regions(pybind11::module_& m);
void bind_sonar(pybind11::module_& m);
void bind_control(pybind11::module_& m);
void bind_world(pybind11::module_& m);
}  // namespace afnav::bindings
