#pragma once
// Peaks of the fused alignment profile Gamma(d) on each side of the robot (AFF layer).
namespace afnav {

struct WallPeak {
  bool found = false;
  int index = -1;        // index into the lateral distances of the grid peak
  double d_m = 0.0;      // refined lateral distance, signed (+ left) [m]
  double gamma = 0.0;    // Gamma at the grid peak [amplitude sqrt(m)]
};

struct WallPeaks {
  WallPeak left, right;
};

// d_m: the lateral distances in ascending order, the first half right (< 0), the second left
// (> 0), uniformly spaced on each side; gamma: the fused profile. On each side a peak is an interior
// point of the |d|-ordered profile with gamma greater than its nearer neighbour and not less than
// its farther one; the highest such peak is refined by the vertex of the parabola through it and
// its two neighbours (kept within half a step).
WallPeaks find_wall_peaks(const double* d_m, const double* gamma, int n);

}  // namespace afnav
