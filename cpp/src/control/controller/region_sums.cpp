#include "control/controller/region_sums.hpp"

#include <algorithm>
#include <cstring>

namespace afnav {

void RegionSums::add(const RegionSums& o) {
  peak = std::max(peak, o.peak);
  sum += o.sum;
  signed_sum += o.signed_sum;
  signed_inv_r2 += o.signed_inv_r2;
  cells += o.cells;
  sanitised += o.sanitised;
  remembered += o.remembered;
}

double RegionSums::steering_ratio_per_m2() const {
  // sum > 0 whenever a layer is active (its peak cell exceeds a positive threshold); a zero or
  // denormal sum means nothing was seen: no steering.
  return sum > 1e-30 ? signed_inv_r2 / sum : 0.0;
}

namespace {
#if defined(__GNUC__) || defined(__clang__)
// Four lanes with GCC/Clang vector extensions (SSE2 on x86-64, NEON on AArch64).
typedef float v4f __attribute__((vector_size(16)));
typedef int v4i __attribute__((vector_size(16)));
#else
// Sum, max and count of sanitised cells of one contiguous run.
struct RunTotals {
  float sum = 0.f;
  float peak = 0.f;
  std::uint32_t sanitised = 0;
};

inline void add_cell(float raw, float cap, float floor, RunTotals& t) {
  t.sanitised += (raw >= 0.f && raw <= cap) ? 0u : 1u;
  const float v = above_floor(sanitise_amplitude(raw, cap), floor);
  t.sum += v;
  t.peak = v > t.peak ? v : t.peak;
}

inline RunTotals sum_run(const float* e, int n, float cap, float floor) {
  RunTotals t;
  for (int k = 0; k < n; ++k) add_cell(e[k], cap, floor, t);
  return t;
}
#endif
}  // namespace

#if defined(__GNUC__) || defined(__clang__)
// Vector accumulators carried across runs (sum, signed, signed / r^2, peak, valid count): a run
// costs its cells plus a broadcast of its weights, not a horizontal reduction. They are flushed to
// double every kFlushRuns runs, which bounds the float rounding of the sums.
RegionSums scan_region(const RunMask& mask, const float* energyscape, float cap, const float* row_floor) {
  constexpr std::size_t kFlushRuns = 32;
  const v4f zero = {0.f, 0.f, 0.f, 0.f};
  const v4f capv = {cap, cap, cap, cap};
  const v4i izero = {0, 0, 0, 0};
  v4f sum = zero, sgn = zero, sgn_r2 = zero, peak = zero;
  v4i ok = izero;  // -1 per valid cell read by the vector loop
  double d_sum = 0.0, d_sgn = 0.0, d_sgn_r2 = 0.0;
  float s_peak = 0.f;
  std::uint32_t vector_cells = 0, vector_valid = 0, scalar_sanitised = 0;
  auto flush = [&]() {
    for (int l = 0; l < 4; ++l) {
      d_sum += sum[l];
      d_sgn += sgn[l];
      d_sgn_r2 += sgn_r2[l];
      s_peak = peak[l] > s_peak ? peak[l] : s_peak;
      vector_valid += static_cast<std::uint32_t>(-ok[l]);
    }
    sum = sgn = sgn_r2 = zero;
    ok = izero;
  };
  const std::size_t n_runs = mask.runs.size();
  for (std::size_t q = 0; q < n_runs; ++q) {
    const MaskRun& run = mask.runs[q];
    const float* e = energyscape + run.start;
    const float floor = row_floor[run.row];
    const v4f floorv = {floor, floor, floor, floor};
    const float ws = static_cast<float>(run.sign), wr = run.sign * run.inv_r2_per_m2;
    const v4f vws = {ws, ws, ws, ws}, vwr = {wr, wr, wr, wr};
    const int n = run.length;
    int k = 0;
    for (; k + 4 <= n; k += 4) {
      v4f x;
      std::memcpy(&x, e + k, sizeof x);
      const v4i ge = x >= zero;                           // false for NaN and negatives
      ok += ge & (x <= capv);
      v4f v = (v4f)((v4i)x & ge);                         // NaN, negative -> 0
      const v4i le = v <= capv;
      v = (v4f)(((v4i)v & le) | ((v4i)capv & ~le));      // above the cap, +inf -> cap
      v -= floorv;                                        // the clutter floor
      v = (v4f)((v4i)v & (v > zero));
      sum += v;
      sgn += v * vws;
      sgn_r2 += v * vwr;
      const v4i gt = v > peak;
      peak = (v4f)(((v4i)v & gt) | ((v4i)peak & ~gt));
    }
    vector_cells += static_cast<std::uint32_t>(k);
    for (; k < n; ++k) {  // the last 0..3 cells of the run
      const float raw = e[k];
      scalar_sanitised += (raw >= 0.f && raw <= cap) ? 0u : 1u;
      const float v = above_floor(sanitise_amplitude(raw, cap), floor);
      d_sum += v;
      d_sgn += ws * v;
      d_sgn_r2 += static_cast<double>(wr) * v;
      s_peak = v > s_peak ? v : s_peak;
    }
    if ((q + 1) % kFlushRuns == 0) flush();
  }
  flush();
  RegionSums out;
  out.peak = s_peak;
  out.sum = d_sum;
  out.signed_sum = d_sgn;
  out.signed_inv_r2 = d_sgn_r2;
  out.cells = static_cast<std::uint32_t>(mask.cells);
  out.sanitised = scalar_sanitised + (vector_cells - vector_valid);
  return out;
}
#else
RegionSums scan_region(const RunMask& mask, const float* energyscape, float cap, const float* row_floor) {
  RegionSums out;
  double sum = 0.0, signed_sum = 0.0, signed_inv_r2 = 0.0;
  float peak = 0.f;
  std::uint32_t sanitised = 0;
  for (const MaskRun& run : mask.runs) {
    const RunTotals t = sum_run(energyscape + run.start, run.length, cap, row_floor[run.row]);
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
#endif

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
