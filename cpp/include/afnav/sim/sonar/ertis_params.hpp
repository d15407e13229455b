#pragma once
// Everything an ErtisSimulator is built from, with eRTIS defaults (see docs/sonar.md for sources).
#include "afnav/control/polar_grid.hpp"
#include "afnav/sim/sonar/array.hpp"
#include "afnav/sim/sonar/beamformer.hpp"
#include "afnav/sim/sonar/call.hpp"
#include "afnav/sim/sonar/medium.hpp"
#include "afnav/sim/sonar/scene_reflectors.hpp"

namespace afnav::sim {

struct ProcessingParams {
  PolarGrid grid;                        // energyscape grid (default 1181 x 181, 0.5..5 m, -90..90 deg)
  // Echo-domain synthesis (full chain): each echo's matched-filter pulse is kept over
  // +-pulse_half_length_samples (192 at 450 kHz keeps its range sidelobes down to about -40 dB).
  int pulse_half_length_samples = 192;
  // Per echo (per tick, with noise), the pulse is cut to the part around its centre outside of
  // which every left-out sample, summed coherently over the microphones, stays below
  // pulse_tail_noise_fraction x the image's noise RMS (so it changes no cell by more than that:
  // 0.1 = 20 dB below the noise floor). Weak echoes get short pulses; 0 keeps every pulse whole;
  // without noise pulses are always whole.
  double pulse_tail_noise_fraction = 0.1;
  int fractional_delay_steps = 16;       // sub-sample delay resolution of the pulse table (1/16 sample)
  double pulse_table_path_step_m = 0.2;  // two-way path spacing of the absorption table [m]
  int range_block_bins = 96;             // cache block of the beamformer [range bins]
  // Steering delays of the delay-and-sum (beamformer.hpp): linear_baseband (the default: also
  // interpolates the envelope; about twice the delay-and-sum cost), carrier_phase (whole-sample
  // envelope delay, exact carrier phase; holds 2 degrees out to +-80 degrees), or whole_sample as
  // on the eRTIS hardware (off by more near endfire; docs/sonar.md has the measured figures).
  Steering steering = Steering::linear_baseband;
  // With linear_baseband: grid azimuths within this angle of boresight use one tap (carrier_phase)
  // where the beam is narrow (half the delay-and-sum work there); 0 = two taps everywhere.
  double single_tap_max_abs_azimuth_rad = 1.0471976;  // 60 deg
  std::size_t max_reflectors = 4096;     // most reflectors per energyscape; more are dropped
  void validate() const;
};

struct FastPathParams {
  double du = 0.01;                      // PSF table step in u = sin(azimuth) (0.005 and 0.02 give the same agreement)
  int half_length_samples = 64;          // PSF range extent, +- samples at fs (64 = +-2.4 cm)
  // Ranges [m] at which the PSF is measured (near-field focusing and absorption change with range);
  // each reflector uses the nearest one (in log range).
  double psf_ranges_m[6] = {0.5, 0.75, 1.2, 2.0, 3.2, 5.0};
  // The PSF is truncated to where it matters: taps and steering offsets whose magnitude is below
  // psf_threshold x the PSF's peak are skipped (1e-3 = -60 dB).
  double psf_threshold = 1e-3;
  // Noise: each block of noise_block_bins range bins (all azimuths) mixes two tiles drawn from a
  // bank cut from noise_images full-chain noise images, with random complex weights of unit total
  // power, so every frame gets a fresh field with the full chain's noise statistics.
  int noise_images = 2;
  int noise_block_bins = 32;
  void validate() const;
};

struct ErtisParams {
  ArrayParams array;
  CallParams call;
  MediumParams medium;
  ReflectorModelParams reflectors;
  ProcessingParams processing;
  FastPathParams fast_path;
  // Standard deviation of white noise on every microphone sample, in the amplitude units of the
  // echoes (a strength-1 reflector at 1 m on boresight gives an echo of peak amplitude about 1).
  double noise_std = 0.01;
  // Throws InvalidArgument naming the part, field and value (e.g. "CallParams: fs_hz = ...").
  void validate() const;
};

}  // namespace afnav::sim
