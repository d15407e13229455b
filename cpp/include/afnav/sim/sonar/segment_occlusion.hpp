#pragma once
// Occlusion of a point by many wall segments at once: the lowest segment index i in [0, n) (not
// skip_a, skip_b) with ray_from_origin_hits_before(p, a_i, b_i, t_max), or -1. The segments as
// arrays of a's coordinates and e = b - a, padded with zeros to a multiple of kSegmentLanes
// (a zero segment never blocks). Four segments at a time with AVX2 where the CPU has it: the same
// IEEE operations and comparisons per segment as ray_from_origin_hits_before (NaN included), so
// the same answer.
namespace afnav::sim {

constexpr int kSegmentLanes = 4;

int first_blocking_segment(const double* ax, const double* ay, const double* ex, const double* ey, int n, double px,
                           double py, int skip_a, int skip_b, double t_max);

}  // namespace afnav::sim
