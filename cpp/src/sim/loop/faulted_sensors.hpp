#pragma once
// Private to closed_loop.cpp: which frame the policy gets from each sensor under the run's sensor
// faults (sensor_fault.hpp), and where each sensor's render goes.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "afnav/control/error.hpp"
#include "afnav/sim/loop/energyscape_source.hpp"
#include "afnav/sim/loop/sensor_fault.hpp"

namespace afnav::sim::detail {

// Without faults every sensor renders into its image and the policy gets that image.
class FaultedSensors {
 public:
  FaultedSensors(const std::vector<SensorFault>& faults, int n_sensors, std::size_t grid_size, float* const* images,
                 EnergyscapeSource* source)
      : faults_(faults), grid_size_(grid_size), images_(images, images + n_sensors),
        ring_size_(static_cast<std::size_t>(n_sensors), 1), last_render_(static_cast<std::size_t>(n_sensors), -1) {
    bool noise = false;
    for (const SensorFault& f : faults_) {
      const std::size_t j = static_cast<std::size_t>(f.sensor);
      if (f.kind == FaultKind::delay) ring_size_[j] = std::max(ring_size_[j], f.delay_ticks + 1);
      if (f.kind == FaultKind::nan && nan_.empty())
        nan_.assign(grid_size_, std::numeric_limits<float>::quiet_NaN());
      if (f.kind == FaultKind::dead && zeros_.empty()) zeros_.assign(grid_size_, 0.0f);
      noise = noise || f.kind == FaultKind::noise;
    }
    if (noise && (source == nullptr || !source->set_noise_scale(1.0)))
      throw InvalidArgument("run_closed_loop: a noise fault needs an energyscape source that can scale its noise");
    rings_.resize(static_cast<std::size_t>(n_sensors));
    for (int j = 0; j < n_sensors; ++j)  // a delayed sensor renders into a ring of its last frames
      if (ring_size_[static_cast<std::size_t>(j)] > 1)
        rings_[static_cast<std::size_t>(j)].assign(static_cast<std::size_t>(ring_size_[static_cast<std::size_t>(j)]) * grid_size_, 0.0f);
  }

  // The fault of sensor j active at t_s, or null.
  const SensorFault* active(int j, double t_s) const {
    for (const SensorFault& f : faults_)
      if (f.sensor == j && f.active(t_s)) return &f;
    return nullptr;
  }
  // Whether sensor j renders at this tick (a dead, NaN or stale sensor does not).
  static bool renders(const SensorFault* f) {
    return f == nullptr || f->kind == FaultKind::noise || f->kind == FaultKind::delay;
  }
  // Where sensor j's render of `tick` goes (and, for render(), that it was rendered).
  float* target(int j, long tick) {
    const std::size_t q = static_cast<std::size_t>(j);
    if (ring_size_[q] == 1) return images_[q];
    return rings_[q].data() + static_cast<std::size_t>(tick % ring_size_[q]) * grid_size_;
  }
  float* render_target(int j, long tick) {
    last_render_[static_cast<std::size_t>(j)] = tick;
    return target(j, tick);
  }
  // The frame the policy gets from sensor j at `tick` (null: none).
  const float* delivered(int j, long tick, const SensorFault* f) {
    const std::size_t q = static_cast<std::size_t>(j);
    if (f != nullptr && f->kind == FaultKind::dead) return nullptr;
    if (f != nullptr && f->kind == FaultKind::nan) return nan_.data();
    if (f != nullptr && f->kind == FaultKind::delay) return target(j, std::max(0L, tick - f->delay_ticks));
    if (f != nullptr && f->kind == FaultKind::stale)  // the last frame rendered (none: the zeros it starts with)
      return last_render_[q] >= 0 ? target(j, last_render_[q]) : images_[q];
    return target(j, tick);
  }
  // What a recorded frame shows for a missing one.
  const float* zeros() const { return zeros_.data(); }

 private:
  const std::vector<SensorFault>& faults_;
  std::size_t grid_size_;
  std::vector<float*> images_;
  std::vector<int> ring_size_;
  std::vector<long> last_render_;  // the last tick sensor j rendered, -1: none yet
  std::vector<std::vector<float>> rings_;
  std::vector<float> nan_, zeros_;
};
}  // namespace afnav::sim::detail
