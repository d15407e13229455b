#pragma once
// The per-tick kernels that read the precomputed masks into RegionSums (controller_output.hpp) and
// the flow lines' Gamma. Cells are sanitised as they are read: NaN and negative -> 0, above the cap
// (and +inf) -> the cap; every such cell read is counted.
#include <cstdint>

#include "afnav/control/controller/controller_output.hpp"
#include "control/controller/sparse_mask.hpp"

namespace afnav {

// Every cell read above this (and +inf) counts as this [amplitude]: 250x a unit reflector at 0.5 m,
// far above any echo, and float sums of a whole image stay finite.
inline constexpr float kEnergyCap = 1000.f;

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
