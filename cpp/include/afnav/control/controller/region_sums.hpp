#pragma once
// The sums a region layer needs from the masked energyscapes, and the per-tick kernels that read the
// precomputed masks. Cells are sanitised as they are read: NaN and negative -> 0, above the cap
// (and +inf) -> the cap; every such cell read is counted.
#include <cstdint>

#include "afnav/control/controller/sparse_mask.hpp"

namespace afnav {

struct RegionSums {
  double peak = 0.0;           // largest cell amplitude E |M| (activation: peak > T)
  double sum = 0.0;            // sum E |M| (unsigned mask)
  double signed_sum = 0.0;     // sum E M (+ left)
  double signed_inv_r2 = 0.0;  // sum E M / r^2 [1/m^2] (steering numerator)
  std::uint32_t cells = 0;     // mask cells read
  std::uint32_t sanitised = 0; // of those, NaN, negative, or above the cap
  std::uint32_t remembered = 0;  // echoes from the echo memory counted in (echo_memory.hpp)

  void add(const RegionSums& other);  // fusion over sensors (the paper's sum over j; max for peak)
  // sum(E M / r^2) / sum(E |M|) [1/m^2], in [-max 1/r^2, max 1/r^2]; 0 when the region is empty.
  double steering_ratio_per_m2() const;
};

inline float sanitise_amplitude(float e, float cap) { return e >= 0.f ? (e <= cap ? e : cap) : 0.f; }
// The part of a (sanitised) amplitude above the clutter floor.
inline float above_floor(float e, float floor) { return e > floor ? e - floor : 0.f; }

// Reads the energyscape (row-major [range, azimuth], the mask's grid) under a run mask. Every
// sanitised cell counts with its amplitude above its range row's clutter floor row_floor[row]
// (point-spread sidelobes and noise; ControllerParams::clutter_floor), so peak > T means a cell above floor + T.
// row_floor has at least mask.rows_spanned() entries.
RegionSums scan_region(const RunMask& mask, const float* energyscape, float cap, const float* row_floor);

// Gamma_j(d) = sum(E sqrt(r)) / |F_{d,j}| for every line (0 for an empty line) into gamma_out[line];
// visible_out[line] = whether the line has cells. Adds the sanitised reads to *sanitised.
void scan_flow_lines(const LineMasks& lines, const float* energyscape, float cap, double* gamma_out,
                     bool* visible_out, std::uint32_t* sanitised);

}  // namespace afnav
