#include "afnav/sim/sonar/polyphase_pulses.hpp"

#include <algorithm>
#include <cmath>

#include "afnav/control/error.hpp"

namespace afnav::sim {

PolyphasePulses::PolyphasePulses(const PulseTable& pulses, int decimation)
    : dec_(decimation), length_(pulses.length()) {
  if (decimation < 1) fail_argument("PolyphasePulses", "decimation", decimation, "must be >= 1");
  stride_ = ((length_ + dec_ - 1) / dec_ + 3) / 4 * 4;
  table_.assign(static_cast<std::size_t>(pulses.count()) * dec_ * stride_, {0.0f, 0.0f});
  for (int e = 0; e < pulses.count(); ++e) {
    const std::complex<float>* p = pulses.pulse(e);
    for (int l = 0; l < length_; ++l) table_[(static_cast<std::size_t>(e) * dec_ + l % dec_) * stride_ + l / dec_] = p[l];
  }
  // Kept windows centred on the pulse's centre (sample H = length / 2, element H / D of a sub-pulse).
  const int nv = vectors();
  const double centre = 0.5 * length_ / dec_;
  begin_.assign(static_cast<std::size_t>(nv) + 1, 0);
  for (int v = 1; v <= nv; ++v)
    begin_[v] = std::clamp(static_cast<int>(std::lround(centre - 2.0 * v)), 0, stride_ - 4 * v);
  tail_.assign(static_cast<std::size_t>(pulses.count()) * (nv + 1), 0.0f);
  for (int e = 0; e < pulses.count(); ++e)
    for (int v = 1; v <= nv; ++v) {
      float worst = 0.0f;
      for (int j = 0; j < dec_; ++j)
        for (int t = 0; t < stride_; ++t)
          if (t < begin_[v] || t >= begin_[v] + 4 * v) worst = std::max(worst, std::abs(sub(e, j)[t]));
      tail_[static_cast<std::size_t>(e) * (nv + 1) + v] = worst;
    }
  tails_descend_ = true;
  for (int e = 0; e < pulses.count(); ++e)
    for (int v = 2; v <= nv; ++v)
      if (tail(e, v) > tail(e, v - 1)) tails_descend_ = false;
}

}  // namespace afnav::sim
