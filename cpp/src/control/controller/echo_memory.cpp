#include "afnav/control/controller/echo_memory.hpp"

#include <algorithm>
#include <cmath>

namespace afnav {

EchoMemory::EchoMemory(const EchoMemoryParams& params, bool measure_closing)
    : params_(params), measure_closing_(measure_closing || params.edge_approach_measured) {
  echoes_.reserve(static_cast<std::size_t>(std::max(params_.capacity, 0)));
}

void EchoMemory::predict(double v_m_s, double omega_rad_s, double dt_s) {
  if (echoes_.empty()) return;
  const double dtheta = omega_rad_s * dt_s;
  // Displacement of the robot over dt, in the frame it started from (exact for constant v, omega).
  Eigen::Vector2d t;
  if (std::abs(omega_rad_s) < 1e-9) {
    t = {v_m_s * dt_s, 0.0};
  } else {
    const double radius = v_m_s / omega_rad_s;
    t = {radius * std::sin(dtheta), radius * (1.0 - std::cos(dtheta))};
  }
  const double c = std::cos(dtheta), s = std::sin(dtheta);
  const double max_d2 = params_.max_distance_m * params_.max_distance_m;
  const float dt = static_cast<float>(dt_s);
  const float horizon = static_cast<float>(params_.horizon_s);
  const float near_horizon =
      static_cast<float>(std::max({params_.horizon_s, params_.near_horizon_s, params_.guard_near_horizon_s}));
  const float confirmed_horizon = std::max(near_horizon, static_cast<float>(params_.confirmed_horizon_s));
  const bool confirming = params_.confirmed_horizon_s > 0.0;  // anchors and motion only matter then
  const double near_r2 = params_.near_radius_m * params_.near_radius_m;
  if (confirming) motion_m_ += std::abs(v_m_s) * dt_s + 0.5 * std::abs(dtheta);
  auto keep = echoes_.begin();
  for (RememberedEcho& e : echoes_) {
    const Eigen::Vector2d q = e.position_m - t;
    e.position_m = {c * q.x() + s * q.y(), -s * q.x() + c * q.y()};  // R(-dtheta) q
    e.look = Eigen::Vector2d(c * e.look.x() + s * e.look.y(), -s * e.look.x() + c * e.look.y());
    if (confirming) {
      const Eigen::Vector2d qa = e.anchor_m - t;
      e.anchor_m = {c * qa.x() + s * qa.y(), -s * qa.x() + c * qa.y()};
    }
    e.age_s += dt;
    const double r2 = e.position_m.squaredNorm();
    const float limit = r2 <= near_r2 ? (e.confirmed ? confirmed_horizon : near_horizon) : horizon;
    if (r2 <= max_d2 && e.age_s <= limit) *keep++ = e;
  }
  echoes_.erase(keep, echoes_.end());
}

void EchoMemory::forget_observable(const std::vector<SensorMount>& layout, const bool* used, const PolarGrid& grid) {
  for (std::size_t j = 0; j < layout.size(); ++j)
    if (used[j]) forget_observable_by(layout[j], grid, nullptr);
}

void EchoMemory::measure_closing(const SensorMount& mount, const PolarGrid& grid, const int* first_row) {
  const double dt = params_.tick_period_s;
  const Eigen::Vector2d at = mount.position_m();
  auto from_this_sensor = [&](const RememberedEcho& e) {
    return e.seen_range_m > 0.f && (e.sensor_m - at).squaredNorm() < 1e-12;
  };
  auto column = [&](const RememberedEcho& e, double* r_m) {
    const Eigen::Vector2d q = mount.to_sensor(e.position_m);
    *r_m = q.norm();
    return grid.nearest_azimuth_index(std::atan2(q.y(), q.x()));
  };
  columns_.assign(static_cast<std::size_t>(grid.n_azimuths), ColumnMatch{});
  // Last tick's echoes of this sensor (turned and moved with the robot since: where a fixed
  // reflector is now), the nearest per column, against this tick's first echo in that column.
  for (const RememberedEcho& e : echoes_) {
    if (!(e.age_s > 0.f && e.age_s <= 1.5 * dt) || !from_this_sensor(e)) continue;
    double r = 0.0;
    const int k = column(e, &r);
    if (k < 0 || first_row[k] < 0) continue;
    ColumnMatch& m = columns_[static_cast<std::size_t>(k)];
    if (m.range_m >= 0.f && m.range_m <= r) continue;
    m = {static_cast<float>(r - grid.range_m(first_row[k])), e.closing_m_s, e.closing_ticks, static_cast<float>(r)};
  }
  for (RememberedEcho& e : echoes_) {
    if (e.age_s > 0.f || !from_this_sensor(e)) continue;
    double r = 0.0;
    const int k = column(e, &r);
    if (k < 0) continue;
    const ColumnMatch& m = columns_[static_cast<std::size_t>(k)];
    const bool closing = m.range_m >= 0.f && m.drop_m >= 0.03f && m.drop_m <= 0.15f;
    if (!closing) continue;
    const float measured = static_cast<float>(m.drop_m / dt);
    e.closing_ticks = m.closing_ticks + 1;
    e.closing_m_s = m.closing_ticks > 0 ? 0.5f * (measured + m.closing_m_s) : measured;
  }
}

void EchoMemory::forget_observable_by(const SensorMount& mount, const PolarGrid& grid, const int* first_row) {
  if (echoes_.empty()) return;
  if (measure_closing_ && first_row != nullptr) measure_closing(mount, grid, first_row);
  const double r_lo = grid.r_min_m + params_.visible_margin_m, r_hi = grid.r_max_m;
  const double r_band = r_lo + params_.edge_band_m;  // below it: the blind range's edge band
  const double r2_lo = r_lo * r_lo, r2_hi = r_hi * r_hi, r2_band = r_band * r_band;
  const double az_lo = grid.az_min_rad + params_.visible_margin_rad;
  const double az_hi = grid.az_max_rad - params_.visible_margin_rad;
  // A field of view narrower than pi is the set of directions counter-clockwise of az_lo and
  // clockwise of az_hi: two cross products instead of an atan2 per echo.
  const bool narrow = az_hi - az_lo < M_PI;
  const Eigen::Vector2d lo(std::cos(az_lo), std::sin(az_lo)), hi(std::cos(az_hi), std::sin(az_hi));
  // In the band, the live image speaks for an echo's place only if it shows an echo in its column
  // (+-1 bin) no farther than the remembered range + the tolerance; else its reflector may have
  // gone into the blind range, where no echo shows it.
  auto column_shows_echo = [&](const Eigen::Vector2d& q, double r_m) {
    if (first_row == nullptr) return false;
    const int k = grid.nearest_azimuth_index(std::atan2(q.y(), q.x()));
    if (k < 0) return false;
    for (int c = std::max(k - 1, 0); c <= std::min(k + 1, grid.n_azimuths - 1); ++c)
      if (first_row[c] >= 0 && grid.range_m(first_row[c]) <= r_m + params_.edge_tolerance_m) return true;
    return false;
  };
  // With edge_approach_m_s > 0, an echo the band keeps moves towards the sensor (once per tick).
  const double approach_m = params_.edge_approach_m_s * params_.tick_period_s;
  // Moves an echo the band kept towards the sensor, once per tick: at edge_approach_m_s, or at its
  // measured closing speed (edge_approach_measured) down to edge_approach_stop_m from the centre.
  const bool measured = params_.edge_approach_measured;
  auto approach = [&](RememberedEcho& e, const Eigen::Vector2d& q, double r) {
    const double step_m =
        measured ? (e.closing_ticks >= 2 ? e.closing_m_s * params_.tick_period_s : 0.0) : approach_m;
    if (!(step_m > 0.0) || e.approached_at_age_s == e.age_s) return;
    const Eigen::Vector2d moved = mount.to_robot(std::max(r - step_m, 0.0), std::atan2(q.y(), q.x()));
    if (!measured || moved.norm() >= params_.edge_approach_stop_m) {
      e.position_m = moved;
      e.walked = measured;
    }
    e.approached_at_age_s = e.age_s;
  };
  auto observable = [&](RememberedEcho& e) {
    if (e.age_s <= 0.f) return false;  // seen this tick
    const Eigen::Vector2d q = mount.to_sensor(e.position_m);
    const double r2 = q.squaredNorm();
    // With measured closing speeds a kept echo goes on inside the blind range, moved by its own sensor.
    if (r2 < r2_lo && measured && e.band_kept && (e.sensor_m - mount.position_m()).squaredNorm() < 1e-12)
      approach(e, q, std::sqrt(r2));
    if (r2 < r2_lo || r2 > r2_hi) return false;
    const bool in_view =
        narrow ? (lo.x() * q.y() - lo.y() * q.x() >= 0.0 && q.x() * hi.y() - q.y() * hi.x() >= 0.0)
               : [&] { const double az = std::atan2(q.y(), q.x()); return az >= az_lo && az <= az_hi; }();
    if (!in_view) return false;
    if (r2 >= r2_band) return true;
    const double r = std::sqrt(r2);
    if (column_shows_echo(q, r)) return true;
    if (first_row != nullptr) e.band_kept = true;  // an image, and its column was empty
    approach(e, q, r);
    return false;
  };
  auto keep = echoes_.begin();
  for (RememberedEcho& e : echoes_)
    if (!observable(e)) *keep++ = e;
  echoes_.erase(keep, echoes_.end());
}

void EchoMemory::add(const Eigen::Vector2d& position_m, float amplitude, float seen_range_m,
                     const Eigen::Vector2d& sensor_m, bool weak) {
  if (params_.capacity <= 0) return;
  RememberedEcho e;
  e.weak = weak;
  e.position_m = position_m;
  e.amplitude = amplitude;
  e.seen_range_m = seen_range_m;
  e.sensor_m = sensor_m;
  if (seen_range_m > 0.f) {
    const Eigen::Vector2d d = position_m - sensor_m;
    if (d.norm() > 1e-9) e.look = d / d.norm();
  }
  e.anchor_m = position_m;
  e.anchor_motion_m = motion_m_;
  if (params_.confirmed_horizon_s > 0.0) {
    // The oldest chain heard at this place: an older echo whose reflector was first heard here.
    const double r2 = params_.confirm_radius_m * params_.confirm_radius_m;
    for (const RememberedEcho& old : echoes_) {
      if (!(old.age_s > 0.f) || (old.anchor_m - position_m).squaredNorm() > r2) continue;
      if (old.anchor_motion_m < e.anchor_motion_m) {
        e.anchor_m = old.anchor_m;
        e.anchor_motion_m = old.anchor_motion_m;
      }
      e.confirmed = e.confirmed || old.confirmed;
    }
    e.confirmed = e.confirmed || motion_m_ - e.anchor_motion_m >= params_.confirm_motion_m;
  }
  if (echoes_.size() < static_cast<std::size_t>(params_.capacity)) {
    echoes_.push_back(e);
    return;
  }
  auto oldest = std::max_element(echoes_.begin(), echoes_.end(),
                                 [](const RememberedEcho& a, const RememberedEcho& b) { return a.age_s < b.age_s; });
  *oldest = e;
}

double EchoMemory::approach_gain(const RememberedEcho& e) const {
  const double n = params_.approach_gain_exponent;
  if (n <= 0.0 || !(e.seen_range_m > 0.f)) return 1.0;
  const double range_now_m = std::max((e.position_m - e.sensor_m).norm(), 0.05);
  return std::min(std::pow(static_cast<double>(e.seen_range_m) / range_now_m, n), params_.approach_gain_max);
}

bool EchoMemory::guard_only(const RememberedEcho& e) const {
  return e.weak || (e.walked && params_.edge_approach_guard_only) ||
         e.age_s > static_cast<float>(std::max({params_.horizon_s, params_.near_horizon_s,
                                                e.confirmed ? params_.confirmed_horizon_s : 0.0}));
}

void EchoMemory::add_to(const Region& region, RegionSums& sums) const {
  for (const RememberedEcho& e : echoes_) {
    if (e.age_s <= 0.f || guard_only(e) || !region.contains(e.position_m)) continue;  // age 0: in this tick's image
    const double a = e.amplitude * approach_gain(e);
    const double r = std::max(e.position_m.norm(), 0.1);
    const int side = side_of(e.position_m);
    sums.peak = std::max(sums.peak, a);
    sums.sum += a;
    sums.signed_sum += side * a;
    sums.signed_inv_r2 += side * a / (r * r);
    ++sums.remembered;
  }
}

void remember_region_echoes(const RunMask& mask, const float* energyscape, float cap, const float* row_floor,
                            float threshold, const SensorMount& mount, const PolarGrid& grid, int* first_row,
                            float* first_amplitude, EchoMemory& memory, float row_fraction, float* row_peak,
                            int peak_rows, SidelobeFilter* ghosts, float weak_threshold, int* weak_row,
                            double weak_separation_m, int* raw_first_row) {
  const int n_az = grid.n_azimuths;
  const bool weak = weak_row != nullptr && weak_threshold > 0.f && weak_threshold < threshold;
  const float lowest = weak ? weak_threshold : threshold;
  if (ghosts != nullptr && !ghosts->enabled()) ghosts = nullptr;
  if (ghosts != nullptr && !mask.runs.empty()) {
    // The lowest level a recorded cell can have: no strong cell below it can matter.
    float min_floor = row_floor[mask.runs.front().row];
    for (const MaskRun& run : mask.runs) min_floor = std::min(min_floor, row_floor[run.row]);
    ghosts->begin(mask, energyscape, cap, min_floor + lowest);
  }
  std::fill(first_row, first_row + n_az, -1);
  if (weak) std::fill(weak_row, weak_row + n_az, -1);
  if (raw_first_row != nullptr) std::fill(raw_first_row, raw_first_row + n_az, -1);
  int last_first_row = -1;  // the farthest row in which some column had its first hit
  const bool ghosts_out = row_fraction > 0.f && row_peak != nullptr;
  if (ghosts_out) {  // the largest amplitude of the mask's cells per row, then over rows +-2
    const int n_r = grid.n_ranges;
    std::fill(row_peak, row_peak + n_r, 0.f);
    for (const MaskRun& run : mask.runs) {
      const float* e = energyscape + run.start;
      float peak = row_peak[run.row];
      for (int c = 0; c < run.length; ++c) peak = std::max(peak, sanitise_amplitude(e[c], cap));
      row_peak[run.row] = peak;
    }
    float window[5] = {0.f, 0.f, 0.f, 0.f, 0.f};  // rows i-2 .. i+2 (in place: keep the originals)
    for (int i = 0; i < std::min(2, n_r); ++i) window[3 + i] = row_peak[i];
    for (int i = 0; i < n_r; ++i) {
      for (int k = 0; k < 4; ++k) window[k] = window[k + 1];
      window[4] = i + 2 < n_r ? row_peak[i + 2] : 0.f;
      row_peak[i] = *std::max_element(window, window + 5);
    }
  }
  for (const MaskRun& run : mask.runs) {  // ascending rows: the first hit of a column is its nearest
    // A cell counts when its raw value exceeds floor + threshold (NaN and negatives never do; the
    // cap applies to the amplitude kept). Most cells do not: skip four at a time.
    const float level =
        std::max(row_floor[run.row] + threshold, ghosts_out ? row_fraction * row_peak[run.row] : 0.f);
    const float* e = energyscape + run.start;
    const int az0 = static_cast<int>(run.start - run.row * static_cast<std::uint32_t>(n_az));
    const int row = static_cast<int>(run.row);
    if (weak) {  // the weak echoes: each column's first cell above floor + weak_threshold, no ghost
      const float weak_level = row_floor[run.row] + weak_threshold;
      for (int k = 0; k < run.length; ++k) {
        const int az = az0 + k;
        if (!(e[k] > weak_level) || weak_row[az] >= 0) continue;
        if (ghosts != nullptr && !(e[k] > ghosts->bound(row, az))) continue;
        weak_row[az] = row;
      }
    }
    int c = 0;
    for (; c + 4 <= run.length; c += 4)
      if (e[c] > level || e[c + 1] > level || e[c + 2] > level || e[c + 3] > level) break;
    if (peak_rows > 0 && last_first_row >= 0 && row - last_first_row <= peak_rows) {
      // Some column's echo began within the last peak_rows rows: its amplitude is the largest of
      // its cells up to peak_rows beyond its first (the echo's peak, not its rising edge).
      for (int k = 0; k < run.length; ++k) {
        const int az = az0 + k;
        if (first_row[az] >= 0 && first_row[az] < row && row - first_row[az] <= peak_rows)
          first_amplitude[az] =
              std::max(first_amplitude[az], above_floor(sanitise_amplitude(e[k], cap), row_floor[run.row]));
      }
    }
    for (; c < run.length; ++c) {
      const int az = az0 + c;
      if (!(e[c] > level)) continue;
      if (raw_first_row != nullptr && raw_first_row[az] < 0) raw_first_row[az] = row;
      if (first_row[az] >= 0) continue;
      if (ghosts != nullptr && !(e[c] > ghosts->bound(row, az))) continue;  // a sidelobe: look further
      first_row[az] = row;
      last_first_row = row;
      first_amplitude[az] = above_floor(sanitise_amplitude(e[c], cap), row_floor[run.row]);
    }
  }
  for (int az = 0; az < n_az; ++az)
    if (first_row[az] >= 0)
      memory.add(mount.to_robot(grid.range_m(first_row[az]), grid.azimuth_rad(az)), first_amplitude[az],
                 static_cast<float>(grid.range_m(first_row[az])), mount.position_m());
  if (!weak) return;
  for (int az = 0; az < n_az; ++az) {
    const int i = weak_row[az];
    if (i < 0 || (first_row[az] >= 0 && grid.range_m(first_row[az]) - grid.range_m(i) <= weak_separation_m)) continue;
    const float r_m = static_cast<float>(grid.range_m(i));
    memory.add(mount.to_robot(r_m, grid.azimuth_rad(az)),
               above_floor(sanitise_amplitude(energyscape[grid.index(i, az)], cap), row_floor[i]), r_m,
               mount.position_m(), true);
  }
}

}  // namespace afnav
