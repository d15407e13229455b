#pragma once
// The fast path: an energyscape straight from reflectors with the array's point-spread function,
// no microphone signals. The PSF is measured from the full chain at construction: a unit
// reflector on boresight at each of a few ranges, synthesised by the echo-domain synthesis and
// beamformed (complex) to steering offsets du = sin(az_steer) - sin(az_reflector) in [-2, 2] and
// to every sample of +-H around its echo. It is kept in baseband (carrier removed), so a reflector
// at any (r, az) is placed by shifting the PSF in time and in u = sin(az) and restoring the
// carrier phase exactly; echoes add coherently. Assumes shift invariance in u (exact in the far
// field for an array in the y-z plane) and uses the nearest measured range for the pulse shape
// (absorption) and near-field focus; levels (spreading, absorption, directivity) are exact.
//
// Speed: the PSF is truncated to where it matters (per steering-offset row, the window of taps
// above FastPathParams::psf_threshold x its peak; rows entirely below it are skipped), so a
// reflector touches only its main lobe and significant sidelobes. Noise: a bank of range tiles
// (noise_block_bins x all azimuths) cut from full-chain noise images; each frame and block mixes
// two tiles with random complex weights of unit total power (fresh, uncorrelated frame to frame,
// the full chain's noise covariance within a block).
#include <complex>
#include <cstdint>
#include <utility>
#include <vector>

#include "afnav/control/polar_grid.hpp"
#include "afnav/sim/sonar/array.hpp"
#include "afnav/sim/sonar/beamformer.hpp"
#include "afnav/sim/sonar/cell_demand.hpp"
#include "afnav/sim/sonar/ertis_params.hpp"
#include "afnav/sim/sonar/huge_pages.hpp"
#include "afnav/sim/sonar/medium.hpp"
#include "afnav/sim/sonar/pulse_table.hpp"
#include "afnav/sim/sonar/reflector.hpp"

namespace afnav::sim {

class NoiseBank;

// m[t] = scale |a[t]| for n interleaved complex values (AVX2 where the CPU has it; the same IEEE
// results either way).
void fast_path_magnitudes(const float* a, float* m, int n, float scale);
// acc[2 c], acc[2 c + 1] = a1 x[col[c]] + a2 y[col[c]] (complex, the fast path's noise mix) for c in
// [c0, c1); x, y: rows of interleaved complex values (AVX2 gathers where the CPU has it, the same
// IEEE results either way).
void fast_path_noise_cells(const std::uint32_t* col, std::uint32_t c0, std::uint32_t c1, const float* x,
                           const float* y, float a1r, float a1i, float a2r, float a2i, float* acc);

// The same two for a range bin's runs of consecutive columns [r0, r1) (CellDemand::bin_runs): the
// noise with contiguous rows instead of gathers, and the magnitudes straight into the image row
// out_row[column] (x, y: the bin's rows of the two tiles; acc: the compact accumulator).
void fast_path_noise_runs(const CellRun* r0, const CellRun* r1, const float* x, const float* y, float a1r, float a1i,
                          float a2r, float a2i, float* acc);
void fast_path_magnitude_runs(const CellRun* r0, const CellRun* r1, const float* acc, float scale, float* out_row);

class FastPath {
 public:
  // noise: if not null, the noise tile bank is made from it through the full chain.
  FastPath(const ErtisParams& params, const PulseTable& pulses, const NoiseBank* noise, double carrier_hz);

  // out[range][azimuth] = scale * |sum of PSFs + noise_std * noise|. With a demand (shape of the
  // grid, checked by the caller) only its cells are accumulated and written, with exactly the
  // values of the full render (the same operations per cell, the same noise draws); the other
  // cells of out are set to 0.
  // clear_outside = false (with a demand): the cells outside it are left as they are.
  void render(const PointReflector* reflectors, std::size_t n, std::uint64_t noise_seed, float noise_std,
              float scale, float* out, const CellDemand* demand = nullptr, bool clear_outside = true);
  std::size_t memory_bytes() const;
  // The measured PSF magnitude at the slice nearest range_m: [du index][sample offset + H].
  int n_du() const { return n_du_; }
  int half_length() const { return half_; }

 private:
  ArrayParams array_;
  MediumParams medium_;
  PolarGrid grid_;
  const PulseTable* pulses_;
  double fs_hz_, carrier_hz_, du_;
  int nearest_slice(double r_m) const;
  // The construction's steps: the PSF measured from the full chain (psf_, its layout, slice
  // ranges and peaks), every row's significant tap window (row_lo_ .. pair_t_hi_), and the noise
  // tiles (tiles_, n_tiles_) from the full chain's noise.
  void measure_psf(const ErtisParams& params, const PulseTable& pulses);
  void find_tap_windows(double psf_threshold);
  void measure_noise_tiles(const ErtisParams& params, const NoiseBank& noise);
  // One echo's share of the image (echo_taps): its PSF slice, the range bins within +-H samples
  // of it (ascending), their taps and carrier phases x level; contiguous: bins one apart with taps
  // D samples apart (one run per column, only phases[0] is set).
  struct EchoTaps {
    static constexpr int kMaxBins = 512;
    int s = 0, nb = 0;
    bool contiguous = true;
    int bins[kMaxBins], jt[kMaxBins], taps[kMaxBins];
    std::complex<float> phases[kMaxBins];
    double frac[kMaxBins];
  };
  // Fills e for the reflector and col_q_ / col_w1_ with every column's PSF rows; false: the echo
  // adds nothing (level 0 or no bin within +-H samples).
  bool echo_taps(const PointReflector& reflector, EchoTaps& e);
  // order_ = the reflectors with r > 0 by arrival time at the array origin.
  void sort_by_arrival(const PointReflector* reflectors, std::size_t n);
  // The next range block's two noise tiles and their complex weights (x noise_std), drawn from state.
  struct NoiseMix {
    const float *s1, *s2;
    float a1r, a1i, a2r, a2i;
  };
  NoiseMix next_noise_mix(std::uint64_t& state, float noise_std) const;
  void render_whole(const PointReflector* reflectors, std::size_t n, std::uint64_t noise_seed, float noise_std,
                    float scale, float* out);
  // render_whole's steps: acc_ = the frame's noise (0 without), + each echo's PSF share (echo_taps'
  // e and col_q_ / col_w1_), then out = scale x |acc_| transposed to [range][azimuth].
  void fill_noise_whole(std::uint64_t noise_seed, float noise_std);
  void add_echo_whole(const EchoTaps& e);
  void magnitudes_whole(float scale, float* out);
  // With a demand (fast_path_cells.cpp): one compact accumulator per demanded cell, in the
  // demand's bin-major order (acc_'s first cell_count() entries); each cell gets the same float
  // operations in the same order as in render_whole.
  void render_cells(const PointReflector* reflectors, std::size_t n, std::uint64_t noise_seed, float noise_std,
                    float scale, float* out, const CellDemand& demand, bool clear_outside);
  // Index of tap (0..2H) of du row q in slice s: [slice][tap phase (tap % D)][du][tap / D], so one
  // echo (whose bins are D samples apart, one phase) reads one compact sub-table that stays in L2.
  std::size_t psf_at(int s, int q, int tap) const {
    return ((static_cast<std::size_t>(s) * dec_ + tap % dec_) * n_du_ + q) * n_sub_ + tap / dec_;
  }
  int half_, n_du_, n_slices_;
  int dec_ = 1, n_sub_ = 1, row_len_ = 1;  // polyphase layout of a PSF row
  double slice_log_r_[6];
  double ref_peak_[6];
  std::vector<std::complex<float>, HugePageAllocator<std::complex<float>>> psf_;     // psf_at(slice, du, tap), passband, normalised
  std::vector<double> bin_samples_;          // n_i (rounded, as the full chain) per range bin
  std::vector<double> u_;                    // sin(azimuth) per grid azimuth
  std::vector<std::complex<float>, HugePageAllocator<std::complex<float>>> acc_;     // [azimuth][range]
  std::vector<float> mag_;                   // [azimuth][range] magnitudes (scratch)
  std::vector<std::pair<double, int>> order_;  // visiting order (sort key, reflector)
  std::vector<std::int16_t> row_lo_, row_hi_;  // [slice][du]: significant tap window (j + H), lo > hi: skip
  std::vector<std::int16_t> pair_t_lo_, pair_t_hi_;  // [slice][tap phase][du]: the same for rows du, du + 1, as sub-table taps
  std::vector<int> col_q_;                     // per azimuth: PSF row of the current echo (scratch)
  std::vector<float> col_w1_;                  // per azimuth: weight of row q + 1 (scratch)
  int block_ = 32, n_tiles_ = 0;
  std::vector<std::complex<float>, HugePageAllocator<std::complex<float>>> tiles_;  // [tile][block_][azimuth] (rows of a noise image), empty without noise
};

}  // namespace afnav::sim
