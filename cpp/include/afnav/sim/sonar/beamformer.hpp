#pragma once
// Far-field delay-and-sum beamforming with whole-sample delays (as on the eRTIS), envelope and
// range decimation, on analytic (complex) matched-filtered channels at the sampling rate.
//
// Output (range i, direction d) = scale * | sum_m z_m[n_i + k_md] |, with n_i = round(2 r_i fs / c)
// and k_md = round(-fs (p_m + e) . v_d / c) for microphone p_m, emitter e and direction v_d. The
// envelope is the magnitude of the analytic signal sampled at the bin's own time (no extra
// smoothing); decimation is the choice of those samples.
//
// Speed: the channels are stored as D polyphase components (D = samples per range bin), so every
// (direction, microphone) pair adds a contiguous run of complex samples; ranges are processed in
// cache-sized blocks and the 32-microphone sum of 8 bins stays in registers. All tables are built
// at construction; run() does not allocate.
#include <complex>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "afnav/sim/sonar/array.hpp"

namespace afnav::sim {

class Beamformer {
 public:
  // ranges_m: output ranges (ascending); directions: steering vectors in the sensor frame (unit
  // vectors for real directions; any vector works, e.g. (0, u, 0) with |u| > 1 for a PSF table).
  Beamformer(const ArrayParams& array, double speed_of_sound_m_s, double fs_hz,
             const std::vector<double>& ranges_m, const std::vector<Eigen::Vector3d>& directions,
             int range_block_bins);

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
  std::size_t memory_bytes() const;

 private:
  template <bool Complex>
  void run_impl(float scale, float* out_mag, std::complex<float>* out_cpx);
  void to_polyphase();

  struct Run {
    int i_first, count;
  };
  int n_mics_, n_dirs_, n_ranges_;
  int decimation_ = 1, n_lo_ = 0, length_ = 0, poly_length_ = 0;
  std::vector<Run> runs_;
  std::vector<std::int32_t> offsets_;       // [run][direction][mic], complex-sample offsets into poly_
  std::vector<std::complex<float>> lin_;    // [mic][window]
  std::vector<std::complex<float>> poly_;   // [mic][phase][poly_length]
  std::vector<std::complex<float>> beam_;   // one run's beam (scratch)
};

}  // namespace afnav::sim
