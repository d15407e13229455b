#pragma once
// Which cells of one energyscape the array's azimuth sidelobes can explain (the echo memory's ghost
// test; docs/controller.md "Echo memory", "Sidelobe ghosts").
//
// An echo at azimuth u0 = sin(theta0) shows, in every other column u at its range, the array's
// point-spread function at du = u - u0: up to ~0.13 of its peak for an echo near boresight and
// ~0.4-0.47 for one near +-60..80 deg (where du reaches past 1), and spread over about +-3 cm of
// range (the aperture's near-field delays), wider than the echo's own +-1 cm. A column's first
// cell above T_OA is then often that sidelobe, not an echo: a ring of phantom points at the
// strong echo's range. With the array's sidelobe envelope G(du) (the largest |PSF| over range
// offsets at that du, relative to the main lobe's peak, 0 inside the main lobe), a cell (i, k) is
// a possible ghost when
//     E[i, k] <= margin x max over strong cells (i', k') with |i' - i| <= window of G(u_k - u_k') E[i', k'].
// The envelope is a property of the sonar (the microphone layout and the call), handed in as
// data: ErtisSimulator::sidelobe_envelope() computes it for the simulated eRTIS.
#include <cstdint>
#include <vector>

#include "afnav/control/polar_grid.hpp"
#include "control/controller/sparse_mask.hpp"

namespace afnav {

class SidelobeFilter {
 public:
  SidelobeFilter() = default;
  // envelope[j] = G(du) at du = (j - (n - 1) / 2) x du_step, n odd; empty: the filter is off.
  // window_m: the range a strong echo's sidelobes spread over, each side [m]; margin >= 1.
  SidelobeFilter(const std::vector<float>& envelope, double du_step, const PolarGrid& grid, double window_m,
                 double margin);

  bool enabled() const { return !envelope_.empty() && margin_ > 0.f; }
  // The main lobe's half width in du: the smallest |du| at which the envelope has a sidelobe (G > 0)
  // on either side. Only when enabled().
  double main_lobe_du() const;
  // Reads the strong cells of `mask` in `energyscape` (sanitised: NaN and negatives as 0, above
  // cap as cap): those at least min_ghost / (margin x max G), the only ones whose sidelobes can
  // reach min_ghost. Call once per energyscape before bound().
  void begin(const RunMask& mask, const float* energyscape, float cap, float min_ghost);
  // margin x the largest sidelobe the strong cells put into cell (row, azimuth): a cell at most
  // this high may be a ghost. 0 when nothing strong is near its range.
  float bound(int row, int azimuth);

 private:
  std::vector<float> envelope_;
  double du_step_ = 0.0;        // the envelope's step in du
  float du_inv_ = 0.f;
  int half_ = 0;                // envelope index of du = 0
  float margin_ = 0.f;
  float g_max_ = 0.f;           // largest value of the envelope
  int band_rows_ = 1;           // range rows per band (= the window)
  int n_bands_ = 0;
  int n_az_ = 0;
  std::vector<float> u_;        // sin(azimuth) per column
  std::vector<float> band_max_;  // [band][azimuth]: largest strong cell (0: none)
  std::vector<float> bound_;     // [band][azimuth]: the cached bound (< 0: not yet computed)
  std::vector<std::uint32_t> band_sources_;  // per band: the columns with a strong cell, band after band
  std::vector<std::uint32_t> band_offsets_;  // [n_bands + 1] into band_sources_
  int band_lo_ = 0, band_hi_ = -1;           // bands touched by begin() (cleared on the next)
};

}  // namespace afnav
