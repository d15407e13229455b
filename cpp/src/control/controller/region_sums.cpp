#include "afnav/control/controller/region_sums.hpp"

#include <algorithm>

namespace afnav {

void RegionSums::add(const RegionSums& o) {
  peak = std::max(peak, o.peak);
  sum += o.sum;
  signed_sum += o.signed_sum;
  signed_inv_r2 += o.signed_inv_r2;
  cells += o.cells;
  sanitised += o.sanitised;
}

double RegionSums::steering_ratio_per_m2() const {
  // sum > 0 whenever a layer is active (its peak cell exceeds a positive threshold); a zero or
  // denormal sum means nothing was seen: no steering.
  return sum > 1e-30 ? signed_inv_r2 / sum : 0.0;
}

namespace {
// Sum, max and count of sanitised cells of one contiguous run. Eight independent lanes let the
// compiler keep the reductions in SIMD registers without reassociating the float sums itself.
struct RunTotals {
  float sum = 0.f;
  float peak = 0.f;
  std::uint32_t sanitised = 0;
};

inline RunTotals sum_run(const float* e, int n, float cap) {
  constexpr int kLanes = 8;
  float s[kLanes] = {0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f};
  float m[kLanes] = {0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f};
  std::uint32_t bad[kLanes] = {0, 0, 0, 0, 0, 0, 0, 0};
  int k = 0;
  for (; k + kLanes <= n; k += kLanes) {
    for (int l = 0; l < kLanes; ++l) {
      const float raw = e[k + l];
      bad[l] += !(raw >= 0.f && raw <= cap);
      const float v = sanitise_amplitude(raw, cap);
      s[l] += v;
      m[l] = v > m[l] ? v : m[l];
    }
  }
  for (; k < n; ++k) {
    const float raw = e[k];
    bad[0] += !(raw >= 0.f && raw <= cap);
    const float v = sanitise_amplitude(raw, cap);
    s[0] += v;
    m[0] = v > m[0] ? v : m[0];
  }
  RunTotals t;
  for (int l = 0; l < kLanes; ++l) {
    t.sum += s[l];
    t.peak = m[l] > t.peak ? m[l] : t.peak;
    t.sanitised += bad[l];
  }
  return t;
}
}  // namespace

RegionSums scan_region(const RunMask& mask, const float* energyscape, float cap) {
  RegionSums out;
  double sum = 0.0, signed_sum = 0.0, signed_inv_r2 = 0.0;
  float peak = 0.f;
  std::uint32_t sanitised = 0;
  for (const MaskRun& run : mask.runs) {
    const RunTotals t = sum_run(energyscape + run.start, run.length, cap);
    const double s = t.sum;
    sum += s;
    signed_sum += run.sign * s;
    signed_inv_r2 += run.sign * s * run.inv_r2_per_m2;
    peak = t.peak > peak ? t.peak : peak;
    sanitised += t.sanitised;
  }
  out.peak = peak;
  out.sum = sum;
  out.signed_sum = signed_sum;
  out.signed_inv_r2 = signed_inv_r2;
  out.cells = static_cast<std::uint32_t>(mask.cells);
  out.sanitised = sanitised;
  return out;
}

void scan_flow_lines(const LineMasks& lines, const float* energyscape, float cap, double* gamma_out,
                     bool* visible_out, std::uint32_t* sanitised) {
  const int n = lines.lines();
  const std::uint32_t* cell = lines.cell.data();
  const float* w = lines.sqrt_r.data();
  std::uint32_t bad = 0;
  for (int line = 0; line < n; ++line) {
    const std::uint32_t b = lines.begin[static_cast<std::size_t>(line)];
    const std::uint32_t e = lines.begin[static_cast<std::size_t>(line) + 1];
    float acc[4] = {0.f, 0.f, 0.f, 0.f};
    std::uint32_t q = b;
    for (; q + 4 <= e; q += 4) {
      for (int l = 0; l < 4; ++l) {
        const float raw = energyscape[cell[q + l]];
        bad += !(raw >= 0.f && raw <= cap);
        acc[l] += sanitise_amplitude(raw, cap) * w[q + l];
      }
    }
    for (; q < e; ++q) {
      const float raw = energyscape[cell[q]];
      bad += !(raw >= 0.f && raw <= cap);
      acc[0] += sanitise_amplitude(raw, cap) * w[q];
    }
    const std::uint32_t count = e - b;
    visible_out[line] = count > 0;
    gamma_out[line] = count > 0 ? (static_cast<double>(acc[0]) + acc[1] + acc[2] + acc[3]) / count : 0.0;
  }
  *sanitised += bad;
}

}  // namespace afnav
