#include "afnav/sim/sonar/echo_synthesis.hpp"

#include <algorithm>
#include <random>

#include "afnav/sim/sonar/echo_model.hpp"
#include "afnav/sim/sonar/fft.hpp"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define AFNAV_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define AFNAV_CLONES
#endif

namespace afnav::sim {
namespace {
AFNAV_CLONES void axpy(float a, const float* x, float* y, int n) {
  for (int t = 0; t < n; ++t) y[t] += a * x[t];
}
}  // namespace

void add_echoes(const ArrayParams& array, const MediumParams& medium, double fs_hz, const PulseTable& pulses,
                const PointReflector* reflectors, std::size_t n, Beamformer& bf) {
  const int n_lo = bf.window_start(), len = bf.window_length(), plen = pulses.length();
  const double samples_per_m = fs_hz / medium.speed_of_sound_m_s;
  for (std::size_t r = 0; r < n; ++r) {
    const EchoSource src = echo_source(array, reflectors[r]);  // the emitter half, once per reflector
    for (int m = 0; m < bf.n_mics(); ++m) {
      const EchoPath e = echo_path(array, m, reflectors[r], src);
      if (e.amplitude == 0.0) continue;
      const PulseTable::Entry p = pulses.entry(e.path_m, e.path_m * samples_per_m);
      const float a = static_cast<float>(e.amplitude) * p.level;
      const int first = p.n_first - n_lo;  // channel index of pulse[0]
      const int l0 = std::max(0, -first), l1 = std::min(plen, len - first);
      if (l0 >= l1) continue;
      float* dst = reinterpret_cast<float*>(bf.channel(m) + first + l0);
      const float* src = reinterpret_cast<const float*>(p.pulse + l0);
      axpy(a, src, dst, 2 * (l1 - l0));
    }
  }
}

NoiseBank::NoiseBank(const std::vector<float>& call_samples, int n_channels, int min_length)
    : n_channels_(n_channels) {
  const int n_call = static_cast<int>(call_samples.size());
  length_ = next_fft_size(std::max(min_length, 2 * n_call));
  RealFft rfft(length_);
  ComplexFft ifft(length_, true);
  std::vector<float> buf(static_cast<std::size_t>(length_), 0.0f);
  std::copy(call_samples.begin(), call_samples.end(), buf.begin());
  std::vector<std::complex<float>> c(static_cast<std::size_t>(length_ / 2 + 1)), x(c.size());
  rfft.forward(buf.data(), c.data());
  std::mt19937_64 gen(0x5EED5EEDull);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  bank_.resize(static_cast<std::size_t>(n_channels_) * length_);
  std::vector<std::complex<float>> spec(static_cast<std::size_t>(length_));
  for (int ch = 0; ch < n_channels_; ++ch) {
    for (float& v : buf) v = normal(gen);
    rfft.forward(buf.data(), x.data());
    std::fill(spec.begin(), spec.end(), std::complex<float>(0.0f, 0.0f));
    const float norm = 2.0f / static_cast<float>(length_);
    for (int k = 1; k < length_ / 2; ++k) spec[k] = norm * x[k] * std::conj(c[k]);
    ifft.transform(spec.data(), bank_.data() + static_cast<std::ptrdiff_t>(ch) * length_);
  }
}

namespace {
// dst[j] (+)= sigma * bank[(pos + j) % length] for j < len, with the bank channel and pos of
// microphone m drawn from state exactly as add() always did.
template <bool Add>
void noise_into(const std::vector<std::complex<float>>& bank, int n_channels, int length, std::uint64_t seed,
                float sigma, Beamformer& bf) {
  std::uint64_t state = seed ^ 0xA0761D6478BD642Full;
  const int shift = static_cast<int>(splitmix64(state) % static_cast<std::uint64_t>(n_channels));
  const int len = bf.window_length();
  for (int m = 0; m < bf.n_mics(); ++m) {
    const std::complex<float>* src = bank.data() + static_cast<std::ptrdiff_t>((m + shift) % n_channels) * length;
    int pos = static_cast<int>(splitmix64(state) % static_cast<std::uint64_t>(length));
    std::complex<float>* dst = bf.channel(m);
    for (int j = 0; j < len;) {
      const int run = std::min(len - j, length - pos);
      if constexpr (Add) {
        for (int t = 0; t < run; ++t) dst[j + t] += sigma * src[pos + t];
      } else {
        for (int t = 0; t < run; ++t) dst[j + t] = sigma * src[pos + t];
      }
      j += run;
      pos = 0;
    }
  }
}
}  // namespace

void NoiseBank::add(std::uint64_t seed, float sigma, Beamformer& bf) const {
  noise_into<true>(bank_, n_channels_, length_, seed, sigma, bf);
}

void NoiseBank::set(std::uint64_t seed, float sigma, Beamformer& bf) const {
  noise_into<false>(bank_, n_channels_, length_, seed, sigma, bf);
}

}  // namespace afnav::sim
