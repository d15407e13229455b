#pragma once
// One binding file per area; module.cpp calls each bind_<area>.
#include <pybind11/pybind11.h>

namespace afnav::bindings {
void bind_flow(pybind11::module_& m);
void bind_regions(pybind11::module_& m);
void bind_sonar(pybind11::module_& m);
void bind_control(pybind11::module_& m);
void bind_world(pybind11::module_& m);
// Into the world submodule, called by bind_world.
void bind_guidance(pybind11::module_& m);
void bind_loop_params(pybind11::module_& m);
void bind_loop_runs(pybind11::module_& m);
}  // namespace afnav::bindings
