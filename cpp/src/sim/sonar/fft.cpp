#include "afnav/sim/sonar/fft.hpp"

#include <algorithm>
#include <cstdlib>
#include <new>

#include <kissfft/kiss_fft.h>
#include <kissfft/kiss_fftr.h>

#include "afnav/control/error.hpp"

namespace afnav::sim {

static_assert(sizeof(kiss_fft_cpx) == sizeof(std::complex<float>), "kiss_fft_cpx must be two floats");

int next_fft_size(int min_size) {
  for (int n = std::max(2, min_size);; ++n) {
    if (n % 2) continue;
    int m = n;
    for (int p : {2, 3, 5})
      while (m % p == 0) m /= p;
    if (m == 1) return n;
  }
}

RealFft::RealFft(int n) : n_(n), cfg_(nullptr, &std::free) {
  if (n < 2 || n % 2) fail_argument("RealFft", "n", n, "must be even and >= 2");
  cfg_.reset(kiss_fftr_alloc(n, 0, nullptr, nullptr));
  if (!cfg_) throw std::bad_alloc();
}

void RealFft::forward(const float* in, std::complex<float>* out) const {
  kiss_fftr(cfg_.get(), in, reinterpret_cast<kiss_fft_cpx*>(out));
}

RealInverseFft::RealInverseFft(int n) : n_(n), cfg_(nullptr, &std::free) {
  if (n < 2 || n % 2) fail_argument("RealInverseFft", "n", n, "must be even and >= 2");
  cfg_.reset(kiss_fftr_alloc(n, 1, nullptr, nullptr));
  if (!cfg_) throw std::bad_alloc();
}

void RealInverseFft::inverse(const std::complex<float>* in, float* out) const {
  kiss_fftri(cfg_.get(), reinterpret_cast<const kiss_fft_cpx*>(in), out);
}

ComplexFft::ComplexFft(int n, bool inverse) : n_(n), cfg_(nullptr, &std::free) {
  if (n < 1) fail_argument("ComplexFft", "n", n, "must be >= 1");
  cfg_.reset(kiss_fft_alloc(n, inverse ? 1 : 0, nullptr, nullptr));
  if (!cfg_) throw std::bad_alloc();
}

void ComplexFft::transform(const std::complex<float>* in, std::complex<float>* out) const {
  kiss_fft(cfg_.get(), reinterpret_cast<const kiss_fft_cpx*>(in), reinterpret_cast<kiss_fft_cpx*>(out));
}

}  // namespace afnav::sim
