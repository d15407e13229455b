#pragma once
// Walking a byte mark per cell in ascending order: the linear alternative to sorting a list of
// cell indices and removing repeats (cells_read, CellDemand). Eight unmarked bytes are skipped at
// once, so the marks must be readable 8 bytes past n (padding, or whatever follows in the buffer).
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace afnav {

// Calls f(i) for every i in [0, n) with marks[i] != 0, in ascending order.
template <typename F>
inline void for_each_marked(const unsigned char* marks, std::size_t n, F&& f) {
  for (std::size_t i = 0; i < n;) {
    std::uint64_t eight;
    std::memcpy(&eight, marks + i, sizeof eight);
    if (eight == 0) {
      i += 8;
      continue;
    }
    if (marks[i]) f(i);
    ++i;
  }
}

}  // namespace afnav
