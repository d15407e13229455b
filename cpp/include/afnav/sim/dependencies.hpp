#pragma once
// Versions of the libraries afnav::sim is built on (Box2D, FCL, KissFFT), for reports and bug tickets.
#include <string>

namespace afnav::sim {
std::string dependency_versions();
}
