#pragma once
// Private to the fast path (fast_path.cpp): its two kernels besides those fast_path.hpp declares,
// each with an AVX2 build picked at run time and the same IEEE operations as the baseline
// (fast_path_kernels.cpp).

namespace afnav::sim {

// d[b] += c0 x[b] + c1 y[b] for n complex values (interleaved re, im).
void fast_path_two_row_axpy(float* d, const float* x, const float* y, float c0r, float c0i, float c1r, float c1i,
                            int n);
// For n azimuths, x = (u[k] - u_k) / du + offset: PSF row q[k] = floor(x) and weight w1[k] = x - q.
void fast_path_column_rows(const double* u, double u_k, double du, double offset, int* q, float* w1, int n);

}  // namespace afnav::sim
