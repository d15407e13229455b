#include "afnav/sim/dependencies.hpp"

#include <box2d/box2d.h>
#include <fcl/config.h>
#include <kissfft/kiss_fft.h>

#include <sstream>

namespace afnav::sim {
std::string dependency_versions() {
  std::ostringstream out;
  out << "box2d " << b2_version.major << "." << b2_version.minor << "." << b2_version.revision
      << "; fcl " << FCL_VERSION << "; kissfft (float)";
  return out.str();
}
}  // namespace afnav::sim
