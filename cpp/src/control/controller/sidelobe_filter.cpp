#include "control/controller/sidelobe_filter.hpp"

#include <algorithm>
#include <cmath>

#include "control/controller/region_sums.hpp"

namespace afnav {

SidelobeFilter::SidelobeFilter(const std::vector<float>& envelope, double du_step, const PolarGrid& grid,
                               double window_m, double margin)
    : envelope_(envelope),
      du_step_(du_step),
      du_inv_(static_cast<float>(1.0 / du_step)),
      half_(static_cast<int>(envelope.size() / 2)),
      margin_(static_cast<float>(margin)) {
  for (float g : envelope_) g_max_ = std::max(g_max_, g);
  if (!(g_max_ > 0.f)) envelope_.clear();  // no sidelobe anywhere: nothing is a ghost
  band_rows_ = std::max(1, static_cast<int>(std::lround(window_m / grid.range_step_m())));
  n_bands_ = (grid.n_ranges + band_rows_ - 1) / band_rows_;
  n_az_ = grid.n_azimuths;
  u_.resize(static_cast<std::size_t>(n_az_));
  for (int k = 0; k < n_az_; ++k) u_[static_cast<std::size_t>(k)] = static_cast<float>(std::sin(grid.azimuth_rad(k)));
  band_max_.assign(static_cast<std::size_t>(n_bands_) * n_az_, 0.f);
  bound_.assign(band_max_.size(), -1.f);
  band_offsets_.assign(static_cast<std::size_t>(n_bands_) + 1, 0u);
  band_sources_.reserve(band_max_.size());
}

void SidelobeFilter::begin(const RunMask& mask, const float* energyscape, float cap, float min_ghost) {
  if (!enabled()) return;
  // Undo the last call's bands (and the bounds cached next to them).
  for (int b = std::max(0, band_lo_ - 1); b <= std::min(n_bands_ - 1, band_hi_ + 1); ++b) {
    const std::size_t o = static_cast<std::size_t>(b) * n_az_;
    std::fill(band_max_.begin() + o, band_max_.begin() + o + n_az_, 0.f);
    std::fill(bound_.begin() + o, bound_.begin() + o + n_az_, -1.f);
  }
  band_lo_ = n_bands_;
  band_hi_ = -1;
  const float strong = min_ghost / (margin_ * g_max_);
  for (const MaskRun& run : mask.runs) {
    const int b = static_cast<int>(run.row) / band_rows_;
    const int az0 = static_cast<int>(run.start - run.row * static_cast<std::uint32_t>(n_az_));
    const float* e = energyscape + run.start;
    float* m = band_max_.data() + static_cast<std::size_t>(b) * n_az_ + az0;
    bool any = false;
    for (int c = 0; c < run.length; ++c) {
      const float v = sanitise_amplitude(e[c], cap);
      if (v >= strong && v > m[c]) {
        m[c] = v;
        any = true;
      }
    }
    if (any) {
      band_lo_ = std::min(band_lo_, b);
      band_hi_ = std::max(band_hi_, b);
    }
  }
  // The columns holding a strong cell, band by band (bands outside [lo, hi] hold none).
  band_sources_.clear();
  std::fill(band_offsets_.begin(), band_offsets_.end(), 0u);
  for (int b = 0; b < n_bands_; ++b) {
    band_offsets_[static_cast<std::size_t>(b)] = static_cast<std::uint32_t>(band_sources_.size());
    if (b >= band_lo_ && b <= band_hi_) {
      const float* m = band_max_.data() + static_cast<std::size_t>(b) * n_az_;
      for (int k = 0; k < n_az_; ++k)
        if (m[k] > 0.f) band_sources_.push_back(static_cast<std::uint32_t>(k));
    }
  }
  band_offsets_[static_cast<std::size_t>(n_bands_)] = static_cast<std::uint32_t>(band_sources_.size());
}

double SidelobeFilter::main_lobe_du() const {
  int lobe = half_;
  for (int j = 1; j <= half_; ++j)
    if (envelope_[static_cast<std::size_t>(half_ + j)] > 0.f || envelope_[static_cast<std::size_t>(half_ - j)] > 0.f) {
      lobe = j;
      break;
    }
  return lobe * du_step_;
}

float SidelobeFilter::bound(int row, int azimuth) {
  if (!enabled()) return 0.f;
  const int b = row / band_rows_;
  if (b < band_lo_ - 1 || b > band_hi_ + 1 || b < 0 || b >= n_bands_ || azimuth < 0 || azimuth >= n_az_) return 0.f;
  float& cached = bound_[static_cast<std::size_t>(b) * n_az_ + azimuth];
  if (cached >= 0.f) return cached;
  const float u = u_[static_cast<std::size_t>(azimuth)];
  const int n_env = static_cast<int>(envelope_.size());
  auto g_of = [&](int k) {  // G(u - u_k), 0 beyond the envelope
    const int j = static_cast<int>(std::lround((u - u_[static_cast<std::size_t>(k)]) * du_inv_)) + half_;
    return j >= 0 && j < n_env ? envelope_[static_cast<std::size_t>(j)] : 0.f;
  };
  float best = 0.f;
  for (int bb = std::max(b - 1, band_lo_); bb <= std::min(b + 1, band_hi_); ++bb) {
    const float* m = band_max_.data() + static_cast<std::size_t>(bb) * n_az_;
    for (std::uint32_t s = band_offsets_[static_cast<std::size_t>(bb)]; s < band_offsets_[static_cast<std::size_t>(bb) + 1]; ++s) {
      const int k = static_cast<int>(band_sources_[s]);
      best = std::max(best, g_of(k) * m[k]);
    }
  }
  cached = margin_ * best;
  return cached;
}

}  // namespace afnav
