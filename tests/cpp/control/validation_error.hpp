#pragma once
// The message a params struct's validate() throws, for tests that check it names the field.
#include <string>

#include "afnav/control/error.hpp"

namespace afnav::test {

// The message of p.validate(), "" when it passes.
template <typename Params>
std::string validation_error(const Params& p) {
  try {
    p.validate();
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "";
}

}  // namespace afnav::test
