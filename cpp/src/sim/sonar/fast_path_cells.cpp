// The fast path with a demand: only the demanded cells, each with one compact accumulator in the
// demand's bin-major order (CellDemand::bin_cells_begin), so an echo walks the demanded cells of
// its ~13 range bins straight through instead of visiting columns and their intervals. Every cell
// gets the float operations of FastPath::render_whole in the same order (noise, then the echoes by
// arrival time, then the magnitude), so its value is the whole render's, bit for bit.
#include <algorithm>
#include <cmath>

#include "afnav/sim/sonar/fast_path.hpp"

namespace afnav::sim {

void FastPath::render_cells(const PointReflector* reflectors, std::size_t n, std::uint64_t seed, float noise_std,
                            float scale, float* out, const CellDemand& demand, bool clear_outside) {
  const int nr = grid_.n_ranges, na = grid_.n_azimuths;
  const std::uint32_t* column = demand.bin_cell_columns();
  const std::uint32_t n_cells = demand.bin_cells_begin(nr);
  const CellRun* runs = demand.bin_runs();
  float* acc = reinterpret_cast<float*>(acc_.data());  // [cell][re, im], n_cells <= the grid's size
  if (noise_std > 0.0f && n_tiles_ > 0) {
    // Block by block (the tiles and weights drawn for every block, in order, as in the whole
    // render), then the block's range bins: each bin's cells from the two tiles' row of that bin.
    std::uint64_t state = seed ^ 0x51ED270B27F0A5A5ull;
    for (int i0 = 0; i0 < nr; i0 += block_) {
      const int len = std::min(block_, nr - i0);
      const NoiseMix mix = next_noise_mix(state, noise_std);
      for (int ii = 0; ii < len; ++ii)  // the bin's runs of consecutive columns: contiguous tile rows
        fast_path_noise_runs(runs + demand.bin_runs_begin(i0 + ii), runs + demand.bin_runs_begin(i0 + ii + 1),
                             mix.s1 + 2 * static_cast<std::size_t>(ii) * na, mix.s2 + 2 * static_cast<std::size_t>(ii) * na,
                             mix.a1r, mix.a1i, mix.a2r, mix.a2i, acc);
    }
  } else {
    std::fill(acc, acc + 2 * static_cast<std::size_t>(n_cells), 0.0f);
  }
  sort_by_arrival(reflectors, n);
  EchoTaps e;
  const int* q_of = col_q_.data();
  const float* w1_of = col_w1_.data();
  for (const auto& visit : order_) {
    if (!echo_taps(reflectors[static_cast<std::size_t>(visit.second)], e)) continue;
    const int nb = e.nb, s = e.s;
    if (e.contiguous) {
      // Bin b of the echo reads tap taps0 + b of its phase's sub-table in rows q, q + 1; the cell
      // takes it when that tap lies in the rows' significant window [t_lo, t_hi].
      const float cr = e.phases[0].real(), ci = e.phases[0].imag();
      const int ph = e.jt[0] % dec_, taps0 = e.jt[0] / dec_;
      const float* sub = reinterpret_cast<const float*>(psf_.data() + psf_at(s, 0, ph));
      const std::int16_t* t_lo = pair_t_lo_.data() + (static_cast<std::size_t>(s) * dec_ + ph) * n_du_;
      const std::int16_t* t_hi = pair_t_hi_.data() + (static_cast<std::size_t>(s) * dec_ + ph) * n_du_;
      for (int b = 0; b < nb; ++b) {
        const int tap = taps0 + b;
        const std::uint32_t c1 = demand.bin_cells_begin(e.bins[0] + b + 1);
        for (std::uint32_t c = demand.bin_cells_begin(e.bins[0] + b); c < c1; ++c) {
          const std::uint32_t k = column[c];
          const int q = q_of[k];
          if (q < 0 || q + 1 >= n_du_ || tap < t_lo[q] || tap > t_hi[q]) continue;
          const float w1 = w1_of[k], w0 = 1.0f - w1;
          const float c0r = w0 * cr, c0i = w0 * ci, c1r = w1 * cr, c1i = w1 * ci;
          const float* x = sub + 2 * (static_cast<std::size_t>(q) * n_sub_ + tap);
          const float* y = x + 2 * n_sub_;
          const float xr = x[0], xi = x[1], yr = y[0], yi = y[1];
          acc[2 * c] += c0r * xr - c0i * xi + c1r * yr - c1i * yi;
          acc[2 * c + 1] += c0r * xi + c0i * xr + c1r * yi + c1i * yr;
        }
      }
      continue;
    }
    // General case (bin steps not all D samples): per bin its own tap and carrier phase.
    const float* phases = reinterpret_cast<const float*>(e.phases);
    for (int b = 0; b < nb; ++b) {
      const int j = e.jt[b];
      const float pr = phases[2 * b], pi = phases[2 * b + 1];
      const std::uint32_t c1 = demand.bin_cells_begin(e.bins[b] + 1);
      for (std::uint32_t c = demand.bin_cells_begin(e.bins[b]); c < c1; ++c) {
        const std::uint32_t k = column[c];
        const int q = q_of[k];
        if (q < 0 || q + 1 >= n_du_) continue;
        const std::size_t rw = static_cast<std::size_t>(s) * n_du_ + q;
        const int lo = std::min(row_lo_[rw], row_lo_[rw + 1]), hi = std::max(row_hi_[rw], row_hi_[rw + 1]);
        if (j < lo || j > hi) continue;  // also when both rows are below the threshold (lo > hi)
        const float w1 = w1_of[k], w0 = 1.0f - w1;
        const std::complex<float> p0 = psf_[psf_at(s, q, j)], p1 = psf_[psf_at(s, q + 1, j)];
        const float wr = w0 * p0.real() + w1 * p1.real(), wi = w0 * p0.imag() + w1 * p1.imag();
        acc[2 * c] += pr * wr - pi * wi;
        acc[2 * c + 1] += pr * wi + pi * wr;
      }
    }
  }
  // The same magnitudes as the whole render's (the same arithmetic), run by run into out.
  if (clear_outside) std::fill(out, out + static_cast<std::size_t>(nr) * na, 0.0f);
  for (int i = 0; i < nr; ++i)
    fast_path_magnitude_runs(runs + demand.bin_runs_begin(i), runs + demand.bin_runs_begin(i + 1), acc, scale,
                             out + static_cast<std::size_t>(i) * na);
}

}  // namespace afnav::sim
