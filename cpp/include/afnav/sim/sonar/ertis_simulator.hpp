#pragma once
// The eRTIS sonar simulator: reflectors (from a Scene, with occlusion, or given) -> 32 microphone
// signals -> energyscape, and the same processing for recorded microphone data.
//
// Energy scale: amplitude units in which an ideal point reflector of strength 1 at 1 m on
// boresight, without noise, gives an energyscape peak of 1.0 after the full chain
// (calibration() is the factor that makes it so). The fast path uses the same scale.
//
// energyscape() does not allocate after construction (for scenes with at most as many segments
// as seen before) and is meant to be called every tick for every sonar.
#include <complex>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "afnav/sim/scene.hpp"
#include "afnav/sim/sonar/beamformer.hpp"
#include "afnav/sim/sonar/cell_demand.hpp"
#include "afnav/sim/sonar/echo_synthesis.hpp"
#include "afnav/sim/sonar/ertis_params.hpp"
#include "afnav/sim/sonar/fast_path.hpp"
#include "afnav/sim/sonar/matched_filter.hpp"
#include "afnav/sim/sonar/mic_synthesis.hpp"
#include "afnav/sim/sonar/pulse_table.hpp"
#include "afnav/sim/sonar/reflector.hpp"
#include "afnav/sim/sonar/scene_reflectors.hpp"

namespace afnav::sim {

enum class SonarMode : std::uint8_t {
  full_chain = 0,  // matched-filtered channels synthesised echo by echo, delay-and-sum, envelope
  fast_path = 1,   // reflectors placed with the array's measured point-spread function
};

class ErtisSimulator {
 public:
  // Validates params (throws InvalidArgument naming the field) and builds every table.
  explicit ErtisSimulator(const ErtisParams& params);

  const ErtisParams& params() const { return params_; }
  const PolarGrid& grid() const { return params_.processing.grid; }
  int n_mics() const { return static_cast<int>(params_.array.mic_positions_m.rows()); }
  int recording_samples() const { return mic_.n_samples(); }  // samples per channel of mic_signals()
  const std::vector<float>& call() const { return call_; }     // the emitted call, at fs
  // Factor from raw |sum over microphones| to the energy scale (see the header comment).
  double calibration() const { return calibration_; }
  // Power centroid of the matched-filter spectrum |C(f)|^2 [Hz]: the beamformer's carrier.
  double carrier_hz() const { return carrier_hz_; }
  std::size_t memory_bytes() const;  // tables and buffers held
  // Per-microphone magnitude (channel units) that the left-out samples of a truncated echo pulse
  // stay within in the full chain (ProcessingParams::pulse_tail_noise_fraction); 0 without noise.
  float pulse_tail_threshold() const;
  // The array's azimuth sidelobe envelope, for the echo memory's ghost test
  // (EchoMemoryParams::sidelobe_envelope): G[j] at du = (j - (n - 1) / 2) x du_step, n = 2 round(2 /
  // du_step) + 1, the largest ratio, over full-chain images of one noise-free point reflector
  // at the ranges 0.6 m .. max_range_m and azimuths -85 .. 85 deg (every 5 deg), of a column's
  // largest cell within window_m of the echo's range to the echo's peak, binned by du = u(column)
  // - u(reflector), u = sin(azimuth); 0 over the main lobe (du = 0 out to the first minimum each
  // side) and where no reflector reached. ~100 renders: build it once per sonar.
  std::vector<float> sidelobe_envelope(double max_range_m = 1.2, double du_step = 0.01, double window_m = 0.045);

  // The noise of the energyscapes that follow: params().noise_std x factor (>= 0; 1 = as built; no
  // effect on a simulator built with noise_std = 0). Used by the closed loop's "noise" sensor fault.
  void set_noise_scale(double factor);
  double noise_scale() const { return noise_scale_; }

  // Reflectors of a scene seen from a sensor pose (world position and boresight heading), in
  // the sensor frame; valid until the next call that takes a Scene.
  const std::vector<PointReflector>& reflectors(const Scene& scene_world, const Pose2D& sensor_pose_world);
  std::size_t dropped_reflectors() const { return extractor_.dropped(); }

  // Energyscape [range][azimuth] (grid().size() floats, row-major) of a scene from a pose.
  // demand: if given, only its cells are computed (both modes), with exactly the values of the full
  // render, and every other cell is set to 0 (cell_demand.hpp; throws InvalidArgument if its shape
  // is not the grid's).
  // clear_outside = false (with a demand): the cells outside it are left as they are, for a caller
  // that reads only the demanded cells (the closed loop) and need not clear the whole image.
  void energyscape(const Scene& scene_world, const Pose2D& sensor_pose_world, std::uint64_t noise_seed, float* out,
                   SonarMode mode = SonarMode::full_chain, const CellDemand* demand = nullptr,
                   bool clear_outside = true);
  // Same, from reflectors given in the sensor frame.
  void energyscape(const PointReflector* reflectors, std::size_t n, std::uint64_t noise_seed, float* out,
                   SonarMode mode = SonarMode::full_chain, const CellDemand* demand = nullptr,
                   bool clear_outside = true);

  // Time-domain microphone signals out[m * recording_samples() + t] (n_mics() channels).
  void mic_signals(const Scene& scene_world, const Pose2D& sensor_pose_world, std::uint64_t noise_seed, float* out);
  void mic_signals(const PointReflector* reflectors, std::size_t n, std::uint64_t noise_seed, float* out);

  // Processes a recording recording[m * samples + t] (channels must equal n_mics(), sampled at
  // call.fs_hz, t = 0 at emission) into an energyscape on grid(). Throws InvalidArgument on a
  // wrong channel count or too few samples.
  void process(const float* recording, int channels, int samples, float* out);
  // Same, beamformed to any directions (azimuth, elevation) [rad]: out[range * n_dirs + dir].
  void process_directions(const float* recording, int channels, int samples,
                          const std::vector<Eigen::Vector2d>& azimuth_elevation_rad, float* out);

 private:
  void check_recording(int channels, int samples) const;
  MatchedFilter& matched_filter(int samples, int window_end);

  ErtisParams params_;
  std::vector<float> call_;
  double carrier_hz_;
  PulseTable pulses_;
  Beamformer beamformer_;
  PolyphasePulses poly_pulses_;  // pulses_ split for beamformer_'s polyphase channels (per-tick synthesis)
  std::unique_ptr<NoiseBank> noise_;
  std::vector<std::pair<double, std::uint32_t>> by_arrival_;  // scratch of the per-tick synthesis:
  std::vector<PointReflector> sorted_;                         // the reflectors by arrival time
  SceneReflectors extractor_;
  MicSynthesizer mic_;
  double calibration_ = 1.0;
  double noise_scale_ = 1.0;  // set_noise_scale()
  std::unique_ptr<FastPath> fast_;
  std::unique_ptr<MatchedFilter> matched_;
};

// Unit steering vector of (azimuth from boresight, + left; elevation, + up) [rad].
Eigen::Vector3d steering_vector(double azimuth_rad, double elevation_rad);

}  // namespace afnav::sim
