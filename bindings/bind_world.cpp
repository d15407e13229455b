#include "bind.hpp"

namespace afnav::bindings {
void bind_world(pybind11::module_& /*m*/) {}
}  // namespace afnav::bindings
