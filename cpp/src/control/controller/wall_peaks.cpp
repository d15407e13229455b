#include "control/controller/wall_peaks.hpp"

#include <algorithm>
#include <cmath>

namespace afnav {
namespace {
// One side: position q of the profile ordered by |d| maps to index at(q) of the arrays.
template <typename At>
WallPeak side_peak(const double* d_m, const double* gamma, int m, At at) {
  WallPeak best;
  for (int q = 1; q + 1 < m; ++q) {
    const double g = gamma[at(q)], nearer = gamma[at(q - 1)], farther = gamma[at(q + 1)];
    if (!(g > nearer && g >= farther)) continue;
    if (best.found && !(g > best.gamma)) continue;
    best.found = true;
    best.index = at(q);
    best.gamma = g;
    // Parabola through the peak and its neighbours (uniform spacing): vertex offset in steps.
    const double denom = nearer - 2.0 * g + farther;  // < 0 for a strict peak
    double offset = denom < 0.0 ? 0.5 * (nearer - farther) / denom : 0.0;
    offset = std::clamp(offset, -0.5, 0.5);
    const double step = std::abs(d_m[at(q + 1)]) - std::abs(d_m[at(q)]);
    const double magnitude = std::abs(d_m[at(q)]) + offset * step;
    best.d_m = d_m[at(q)] < 0.0 ? -magnitude : magnitude;
  }
  return best;
}
}  // namespace

WallPeaks find_wall_peaks(const double* d_m, const double* gamma, int n) {
  WallPeaks peaks;
  const int m = n / 2;
  if (m < 3) return peaks;
  peaks.right = side_peak(d_m, gamma, m, [m](int q) { return m - 1 - q; });
  peaks.left = side_peak(d_m, gamma, m, [m](int q) { return m + q; });
  return peaks;
}

}  // namespace afnav
