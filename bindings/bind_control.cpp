#include "bind.hpp"

namespace afnav::bindings {
void bind_control(pybind11::module_& /*m*/) {}
}  // namespace afnav::bindings
