#pragma once
// Errors of afnav::control. Validation throws afnav::InvalidArgument (a std::invalid_argument, which
// pybind11 turns into Python's ValueError); the per-tick path never throws.
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace afnav {

class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

namespace detail {
template <typename T>
std::string to_text(const T& value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}
}  // namespace detail

// Throws InvalidArgument("<where>: <name> = <value> <what>").
template <typename T>
[[noreturn]] void fail_argument(const std::string& where, const std::string& name, const T& value,
                                const std::string& what) {
  throw InvalidArgument(where + ": " + name + " = " + detail::to_text(value) + " " + what);
}

inline void require_finite(const std::string& where, const std::string& name, double value) {
  if (!std::isfinite(value)) fail_argument(where, name, value, "must be finite");
}

inline void require_positive(const std::string& where, const std::string& name, double value) {
  require_finite(where, name, value);
  if (!(value > 0.0)) fail_argument(where, name, value, "must be > 0");
}

inline void require_non_negative(const std::string& where, const std::string& name, double value) {
  require_finite(where, name, value);
  if (!(value >= 0.0)) fail_argument(where, name, value, "must be >= 0");
}

}  // namespace afnav
