#include "bind.hpp"

namespace afnav::bindings {
void bind_sonar(pybind11::module_& /*m*/) {}
}  // namespace afnav::bindings
