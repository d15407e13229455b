#include "afnav/control/controller/row_floor.hpp"

#include <algorithm>

#include "afnav/control/controller/region_sums.hpp"

namespace afnav {

void row_clutter_floors(const float* energyscape, int n_rows, int n_azimuths, float cap, float clutter_floor,
                        float row_fraction, float* floor_out) {
  for (int i = 0; i < n_rows; ++i) {
    const float* row = energyscape + static_cast<std::size_t>(i) * n_azimuths;
    // Four independent maxima so the compiler can keep them in one vector register.
    float m[4] = {0.f, 0.f, 0.f, 0.f};
    int k = 0;
    for (; k + 4 <= n_azimuths; k += 4)
      for (int l = 0; l < 4; ++l) {
        const float v = sanitise_amplitude(row[k + l], cap);
        m[l] = v > m[l] ? v : m[l];
      }
    for (; k < n_azimuths; ++k) {
      const float v = sanitise_amplitude(row[k], cap);
      m[0] = v > m[0] ? v : m[0];
    }
    const float peak = std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
    floor_out[i] = std::max(clutter_floor, row_fraction * peak);
  }
}

}  // namespace afnav
