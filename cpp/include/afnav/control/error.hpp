#pragma once
// Errors of afnav::control. Validation throws afnav::InvalidArgument (a std::invalid_argument, which
// pybind11 turns into Python's ValueError); the per-tick path never throws.
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace afnav {

class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

namespace detail {
// Floating values in the shortest form that reads back to the same value (0.15, not
// 0.14999999999999999), so a message shows the number as the user wrote it: fixed notation for
// magnitudes in [1e-5, 1e16) (100000, not 1e+05), the shortest of both otherwise (1e-12).
template <typename T>
std::string to_text(const T& value) {
  if constexpr (std::is_floating_point_v<T>) {
    char text[400];  // fixed notation of a double below 1e16 with up to 17 digits after the zeros
    const T magnitude = std::abs(value);
    const bool fixed = value == T(0) || (magnitude >= T(1e-5) && magnitude < T(1e16));
    const std::to_chars_result r = fixed ? std::to_chars(text, text + sizeof(text), value, std::chars_format::fixed)
                                         : std::to_chars(text, text + sizeof(text), value);
    return std::string(text, r.ptr);
  } else {
    std::ostringstream out;
    out << value;
    return out.str();
  }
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
