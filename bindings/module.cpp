#include <pybind11/pybind11.h>

#include "afnav/sim/dependencies.hpp"
#include "bind.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "afnav C++ core: flow model, regions and masks, sonar simulator, controller, world";
  m.def("dependency_versions", &afnav::sim::dependency_versions,
        "Versions of Box2D, FCL and the FFT library afnav was built with.");
  afnav::bindings::bind_flow(m);
  afnav::bindings::bind_regions(m);
  afnav::bindings::bind_sonar(m);
  afnav::bindings::bind_control(m);
  afnav::bindings::bind_world(m);
}
