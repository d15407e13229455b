#pragma once
// Far-field delay-and-sum beamforming with fractional steering delays, envelope and range
// decimation, on analytic (complex) matched-filtered channels at the sampling rate.
//
// Output (range i, direction d) = scale * | sum_m z_m(n_i + tau_md) |, with n_i = round(2 r_i fs / c)
// and tau_md = -fs (p_m + e) . v_d / c [samples] for microphone p_m, emitter e and direction v_d.
// Writing z = b exp(i w0 t) (w0 = 2 pi carrier / fs, b the slowly varying baseband envelope):
//  - Steering::carrier_phase (default): k = round(tau), z(n + tau) ~ exp(i w0 (tau - k)) z[n + k]:
//    the envelope is delayed by whole samples (error <= 0.5 sample) and
//    the carrier phase is exact; one complex weight per (direction, microphone).
//  - Steering::linear_baseband: k = floor(tau), f = tau - k,
//    z(n + tau) ~ (1 - f) exp(i w0 f) z[n + k] + f exp(-i w0 (1 - f)) z[n + k + 1]
//    (baseband interpolated linearly, carrier exact; two taps, about twice the cost).
//  - Steering::whole_sample: k = round(tau), weight 1, as on the eRTIS hardware. The envelope is the magnitude of the analytic signal sampled at the bin's own
// time (no extra smoothing); decimation is the choice of those samples.
//
// Speed: the channels are stored as D polyphase components (D = samples per range bin), so every
// (direction, microphone, tap) adds a contiguous run of complex samples times a complex weight;
// ranges are processed in cache-sized blocks and the 32-microphone sum of 16 bins stays in
// registers. All tables are built at construction; run() does not allocate.
#include <complex>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "afnav/sim/sonar/array.hpp"
#include "afnav/sim/sonar/beam_cells.hpp"
#include "afnav/sim/sonar/cell_demand.hpp"

namespace afnav::sim {

enum class Steering : std::uint8_t { whole_sample = 0, carrier_phase = 1, linear_baseband = 2 };

class Beamformer {
 public:
  // ranges_m: output ranges (ascending); directions: steering vectors in the sensor frame (unit
  // vectors for real directions; any vector works, e.g. (0, u, 0) with |u| > 1 for a PSF table).
  // carrier_hz: centre of the signal band, about which the baseband is interpolated (the power
  // centroid of the matched-filter spectrum, see ErtisSimulator); steering: see above.
  Beamformer(const ArrayParams& array, double speed_of_sound_m_s, double fs_hz,
             const std::vector<double>& ranges_m, const std::vector<Eigen::Vector3d>& directions,
             int range_block_bins, double carrier_hz, Steering steering = Steering::carrier_phase,
             double single_tap_max_abs_azimuth_rad = 0.0);
  // single_tap_max_abs_azimuth_rad (linear_baseband only): directions in front (x > 0) within
  // this azimuth of boresight take one tap (carrier_phase: whole-sample envelope, exact carrier
  // phase), where the beam is narrow; the flat beams beyond keep the interpolated envelope.
  // 0: two taps everywhere.
  int taps(int direction) const { return taps_[static_cast<std::size_t>(direction)]; }

  int n_mics() const { return n_mics_; }
  int n_ranges() const { return n_ranges_; }
  int n_directions() const { return n_dirs_; }
  // Linear channel buffers: sample index window_start() + j is element j, j < window_length().
  int window_start() const { return n_lo_; }
  int window_length() const { return length_; }
  std::complex<float>* channel(int m) { return lin_.data() + static_cast<std::ptrdiff_t>(m) * length_; }
  void clear_channels();

  // out[i * n_directions() + d] = scale * |beam|. Reads the linear channels.
  void run(float scale, float* out);
  // Same, complex beam values (no magnitude).
  void run_complex(std::complex<float>* out);
  // Same as run(), but delay-and-sum and envelope only at the cells of `demand` (ranges x
  // directions; its spans are computed, its cells written, every other cell of out set to 0). The
  // demanded cells get exactly run()'s values (the same operations per cell). Throws
  // InvalidArgument if the demand's shape is not n_ranges() x n_directions().
  void run(float scale, float* out, const CellDemand& demand);

  // The polyphase channels the delay-and-sum reads: window sample g (< window_length()) of
  // microphone m is element g / decimation() of poly_row(m, g % decimation()); the rows are
  // zero-padded beyond and writers must keep that padding 0. A writer that fills them directly
  // (the per-tick synthesis) calls run_polyphase(), which skips the copy from the linear channels.
  int decimation() const { return decimation_; }
  std::complex<float>* poly_row(int m, int phase) {
    return poly_.data() + (static_cast<std::ptrdiff_t>(m) * decimation_ + phase) * poly_length_;
  }
  void clear_polyphase();
  // run() (demand null) or run(scale, out, demand) on the polyphase channels as they are.
  // clear_outside = false (with a demand): the cells outside it are left as they are (a caller
  // that reads only the demanded cells skips clearing the whole image).
  void run_polyphase(float scale, float* out, const CellDemand* demand = nullptr, bool clear_outside = true);
  std::size_t memory_bytes() const;

 private:
  template <bool Complex>
  void run_impl(float scale, float* out_mag, std::complex<float>* out_cpx);
  void run_demand(float scale, float* out, const CellDemand& demand, bool clear_outside = true);
  void to_polyphase();
  // The construction's steps: every (direction, mic)'s whole-sample delay k (returned, with its
  // range k_min..k_max over the taps) and complex tap weights (weights_, taps_); weights_dup_ from
  // weights_; the runs of bins n (sample indices) and their offsets into poly_.
  std::vector<int> steer(const ArrayParams& array, double c, double fs, const std::vector<Eigen::Vector3d>& directions,
                         double carrier_hz, Steering steering, double single_tap_max_abs_azimuth_rad, int& k_min,
                         int& k_max);
  void duplicate_weights();
  void cut_runs(const std::vector<int>& n, const std::vector<int>& k, int range_block_bins);

  struct Run {
    int i_first, count;
  };
  int n_mics_, n_dirs_, n_ranges_, n_taps_;
  int decimation_ = 1, n_lo_ = 0, length_ = 0, poly_length_ = 0;
  std::vector<Run> runs_;
  std::vector<std::int32_t> offsets_;       // [run][direction][mic][tap < n_taps_], complex-sample offsets into poly_
  std::vector<float> weights_;              // [direction][mic][tap < n_taps_][re, im] (one-tap directions: [mic][re, im] first)
  std::vector<float> weights_dup_;          // weights_ as {wr, wr, wi, wi} per (direction, run): sum_beam_cells()
  std::vector<int> taps_;                   // [direction]: taps used (n_taps_, or 1 near boresight)
  std::vector<std::complex<float>> lin_;    // [mic][window]
  std::vector<std::complex<float>> poly_;   // [mic][phase][poly_length]
  std::vector<std::complex<float>> beam_;   // one run's beam (scratch): [real-weight part | imaginary-weight part]
  std::vector<std::uint32_t> span_cursor_;  // per direction: first span of the demand not yet finished (scratch)
  // run_demand()'s one-bin spans waiting for a pass of sum_beam_cells(), by tap count (scratch).
  struct PendingCells {
    BeamCell cells[kBeamCellBatch];
    std::size_t out_index[kBeamCellBatch];
    int count = 0;
  };
  PendingCells pending_[2];
  void flush_cells(PendingCells& p, int n_runs, float scale, float* out);
};

}  // namespace afnav::sim
