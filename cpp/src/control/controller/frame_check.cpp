#include "control/controller/frame_check.hpp"

#include <cstring>

namespace afnav {

CellRuns CellRuns::from_sorted(const std::vector<std::uint32_t>& cells) {
  CellRuns r;
  r.cells = cells.size();
  for (std::size_t i = 0; i < cells.size();) {
    std::size_t k = i + 1;
    while (k < cells.size() && cells[k] == cells[k - 1] + 1) ++k;
    r.start.push_back(cells[i]);
    r.length.push_back(static_cast<std::uint32_t>(k - i));
    i = k;
  }
  return r;
}

namespace {
// On the IEEE-754 bits: exponent all ones = NaN or +-inf; otherwise the sign bit set and not -0 =
// negative.
constexpr std::uint32_t kExponent = 0x7f800000u, kSign = 0x80000000u;
}  // namespace

#if defined(__GNUC__) || defined(__clang__)
FrameCheck check_frame(const CellRuns& runs, const float* energyscape) {
  typedef std::uint32_t v4u __attribute__((vector_size(16)));
  const v4u exp = {kExponent, kExponent, kExponent, kExponent}, sign = {kSign, kSign, kSign, kSign};
  v4u bad = {0, 0, 0, 0}, neg = {0, 0, 0, 0};  // -1 (all ones) per hit, so subtracting counts up
  std::uint32_t s_bad = 0, s_neg = 0;
  const std::size_t n_runs = runs.start.size();
  for (std::size_t q = 0; q < n_runs; ++q) {
    const float* e = energyscape + runs.start[q];
    const std::uint32_t n = runs.length[q];
    std::uint32_t k = 0;
    for (; k + 4 <= n; k += 4) {
      v4u b;
      std::memcpy(&b, e + k, sizeof b);
      const v4u nf = (v4u)((b & exp) == exp);
      bad -= nf;
      neg -= (v4u)(b > sign) & ~nf;
    }
    for (; k < n; ++k) {
      std::uint32_t b;
      std::memcpy(&b, e + k, sizeof b);
      const bool nf = (b & kExponent) == kExponent;
      s_bad += nf;
      s_neg += b > kSign && !nf;
    }
  }
  FrameCheck out;
  out.non_finite = s_bad + bad[0] + bad[1] + bad[2] + bad[3];
  out.negative = s_neg + neg[0] + neg[1] + neg[2] + neg[3];
  return out;
}
#else
FrameCheck check_frame(const CellRuns& runs, const float* energyscape) {
  FrameCheck out;
  for (std::size_t q = 0; q < runs.start.size(); ++q) {
    const float* e = energyscape + runs.start[q];
    for (std::uint32_t k = 0; k < runs.length[q]; ++k) {
      std::uint32_t b;
      std::memcpy(&b, e + k, sizeof b);
      const bool nf = (b & kExponent) == kExponent;
      out.non_finite += nf;
      out.negative += b > kSign && !nf;
    }
  }
  return out;
}
#endif

}  // namespace afnav
