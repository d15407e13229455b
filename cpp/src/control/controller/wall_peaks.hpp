#pragma once
// Peaks of the fused alignment profile Gamma(d) on each side of the robot (AFF layer).
#include "afnav/control/controller/controller_output.hpp"

namespace afnav {

// d_m: the lateral distances in ascending order, the first half right (< 0), the second left
// (> 0), uniformly spaced on each side; gamma: the fused profile. On each side a peak is an interior
// point of the |d|-ordered profile with gamma greater than its nearer neighbour and not less than
// its farther one; the highest such peak is refined by the vertex of the parabola through it and
// its two neighbours (kept within half a step).
WallPeaks find_wall_peaks(const double* d_m, const double* gamma, int n);

}  // namespace afnav
