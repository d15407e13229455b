#pragma once
// Delay-and-sum of single, isolated cells (one range bin of one direction each), several cells per
// pass. The demand-driven full chain (Beamformer::run_demand) meets mostly such cells: the
// layered controller's flow lines cross each azimuth column in one range bin, so ~93 % of its
// spans are one bin long, and the range-chunked kernel (4 bins per vector) spends a whole
// vector pass on each.
//
// Each cell k sums n_runs terms w_j z_j: z_j the complex channel sample z[k] + 2 off[k][j] (floats,
// interleaved re/im), w_j = wr + i wi given as wdup[k] + 4 j = {wr, wr, wi, wi}. The result per
// cell is {a_re, a_im, b_re, b_im} with a = sum over j of wr z_j and b = sum of wi z_j, each float
// an fma chain over j = 0 .. n_runs - 1 from 0 (one rounding per term): exactly the sums of the
// range-chunked kernel for that bin, so the beam a + i b (re = a_re - b_im, im = a_im + b_re) is
// bit-identical. In the AVX2 build two cells share one 8-float vector (four lanes each).
#include <cstdint>

namespace afnav::sim {

struct BeamCell {
  const float* z;            // the bin's first complex sample of run 0's row block (float pairs)
  const std::int32_t* off;   // n_runs complex-sample offsets from z
  const float* wdup;         // n_runs x {wr, wr, wi, wi}
};

constexpr int kBeamCellBatch = 4;  // cells per pass

// sums[4 k .. 4 k + 3] = {a_re, a_im, b_re, b_im} of cells[k], k < count (1 .. kBeamCellBatch).
void sum_beam_cells(const BeamCell* cells, int count, int n_runs, float* sums);

}  // namespace afnav::sim
