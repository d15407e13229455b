#include "afnav/sim/sonar/ertis_params.hpp"

#include <string>

#include "afnav/control/error.hpp"

namespace afnav::sim {

void MediumParams::validate() const {
  const char* where = "MediumParams";
  require_positive(where, "speed_of_sound_m_s", speed_of_sound_m_s);
  require_non_negative(where, "absorption_db_per_m_per_khz", absorption_db_per_m_per_khz);
  require_finite(where, "absorption_offset_db_per_m", absorption_offset_db_per_m);
}

void ProcessingParams::validate() const {
  const char* where = "ProcessingParams";
  try {
    grid.validate();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(std::string("ProcessingParams.grid: ") + e.what());
  }
  if (grid.az_min_rad < -M_PI / 2 - 1e-9 || grid.az_max_rad > M_PI / 2 + 1e-9)
    fail_argument(where, "grid.az_min_rad/az_max_rad", grid.az_min_rad,
                  "azimuths must lie in [-pi/2, pi/2] (the array sees the half-space in front)");
  if (grid.r_min_m <= 0.0) fail_argument(where, "grid.r_min_m", grid.r_min_m, "must be > 0");
  if (pulse_half_length_samples < 8) fail_argument(where, "pulse_half_length_samples", pulse_half_length_samples, "must be >= 8");
  if (!(pulse_tail_noise_fraction >= 0.0 && pulse_tail_noise_fraction <= 1.0))
    fail_argument(where, "pulse_tail_noise_fraction", pulse_tail_noise_fraction, "must be in [0, 1]");
  if (!(single_tap_max_abs_azimuth_rad >= 0.0 && single_tap_max_abs_azimuth_rad <= M_PI / 2))
    fail_argument(where, "single_tap_max_abs_azimuth_rad", single_tap_max_abs_azimuth_rad, "must be in [0, pi/2]");
  if (fractional_delay_steps < 1) fail_argument(where, "fractional_delay_steps", fractional_delay_steps, "must be >= 1");
  require_positive(where, "pulse_table_path_step_m", pulse_table_path_step_m);
  if (range_block_bins < 8) fail_argument(where, "range_block_bins", range_block_bins, "must be >= 8");
  if (max_reflectors < 1) fail_argument(where, "max_reflectors", max_reflectors, "must be >= 1");
}

void FastPathParams::validate() const {
  const char* where = "FastPathParams";
  require_positive(where, "du", du);
  if (du > 0.05) fail_argument(where, "du", du, "must be <= 0.05");
  if (half_length_samples < 8) fail_argument(where, "half_length_samples", half_length_samples, "must be >= 8");
  if (!(psf_threshold >= 0.0 && psf_threshold < 1.0)) fail_argument(where, "psf_threshold", psf_threshold, "must be in [0, 1)");
  if (noise_images < 1 || noise_images > 16) fail_argument(where, "noise_images", noise_images, "must be in 1..16");
  if (noise_block_bins < 4) fail_argument(where, "noise_block_bins", noise_block_bins, "must be >= 4");
  for (int i = 0; i < 6; ++i) {
    require_positive(where, "psf_ranges_m[" + std::to_string(i) + "]", psf_ranges_m[i]);
    if (i > 0 && !(psf_ranges_m[i] > psf_ranges_m[i - 1]))
      fail_argument(where, "psf_ranges_m[" + std::to_string(i) + "]", psf_ranges_m[i], "must increase");
  }
}

void ErtisParams::validate() const {
  array.validate();
  call.validate();
  medium.validate();
  reflectors.validate();
  processing.validate();
  fast_path.validate();
  require_non_negative("ErtisParams", "noise_std", noise_std);
}

}  // namespace afnav::sim
