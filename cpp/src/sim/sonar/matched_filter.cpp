#include "afnav/sim/sonar/matched_filter.hpp"

#include <algorithm>

namespace afnav::sim {

MatchedFilter::MatchedFilter(const std::vector<float>& call_samples, int n_samples, int window_end)
    : n_samples_(n_samples),
      n_fft_(next_fft_size(std::max(n_samples, window_end) + static_cast<int>(call_samples.size()) + 256)),
      rfft_(n_fft_),
      ifft_(n_fft_, true) {
  x_.assign(static_cast<std::size_t>(n_fft_), 0.0f);
  std::copy(call_samples.begin(), call_samples.end(), x_.begin());
  call_conj_.resize(static_cast<std::size_t>(n_fft_ / 2 + 1));
  rfft_.forward(x_.data(), call_conj_.data());
  const float norm = 2.0f / static_cast<float>(n_fft_);
  for (auto& c : call_conj_) c = norm * std::conj(c);
  spec_.resize(call_conj_.size());
  full_.assign(static_cast<std::size_t>(n_fft_), {0.0f, 0.0f});
  z_.resize(static_cast<std::size_t>(n_fft_));
}

void MatchedFilter::apply(const float* recording, Beamformer& bf) {
  const int n_lo = bf.window_start(), len = bf.window_length();
  for (int m = 0; m < bf.n_mics(); ++m) {
    std::copy(recording + static_cast<std::ptrdiff_t>(m) * n_samples_,
              recording + static_cast<std::ptrdiff_t>(m + 1) * n_samples_, x_.begin());
    std::fill(x_.begin() + n_samples_, x_.end(), 0.0f);
    rfft_.forward(x_.data(), spec_.data());
    for (int k = 1; k < n_fft_ / 2; ++k) full_[k] = spec_[k] * call_conj_[k];
    ifft_.transform(full_.data(), z_.data());
    std::complex<float>* dst = bf.channel(m);
    for (int j = 0; j < len; ++j) {
      const int n = n_lo + j;
      dst[j] = (n >= 0 && n < n_fft_) ? z_[n] : std::complex<float>(0.0f, 0.0f);
    }
  }
}

}  // namespace afnav::sim
