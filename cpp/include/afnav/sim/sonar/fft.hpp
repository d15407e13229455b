#pragma once
// KissFFT (BSD-3) plans with RAII, and FFT sizes it handles fast (factors 2, 3, 5).
#include <complex>
#include <memory>

struct kiss_fftr_state;
struct kiss_fft_state;

namespace afnav::sim {

// Smallest even n >= min_size whose prime factors are 2, 3 and 5.
int next_fft_size(int min_size);

// Real forward transform of n (even) samples -> n / 2 + 1 bins, unnormalised.
class RealFft {
 public:
  explicit RealFft(int n);
  void forward(const float* in, std::complex<float>* out) const;
  int size() const { return n_; }

 private:
  int n_;
  std::unique_ptr<kiss_fftr_state, void (*)(void*)> cfg_;
};

// Real inverse transform of n / 2 + 1 bins -> n samples, unnormalised.
class RealInverseFft {
 public:
  explicit RealInverseFft(int n);
  void inverse(const std::complex<float>* in, float* out) const;
  int size() const { return n_; }

 private:
  int n_;
  std::unique_ptr<kiss_fftr_state, void (*)(void*)> cfg_;
};

// Complex transform of n samples, unnormalised; inverse = true gives exp(+i ...).
class ComplexFft {
 public:
  ComplexFft(int n, bool inverse);
  void transform(const std::complex<float>* in, std::complex<float>* out) const;
  int size() const { return n_; }

 private:
  int n_;
  std::unique_ptr<kiss_fft_state, void (*)(void*)> cfg_;
};

}  // namespace afnav::sim
