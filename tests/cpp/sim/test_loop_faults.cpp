// Sensor faults in the closed loop (sensor_fault.hpp): what the policy gets from each sensor at
// every tick, against frames computed here from the run's seed (a source that writes a number made
// from each render's noise seed, derive_seed(seed, tick, sensor), so every frame names its tick).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "afnav/control/error.hpp"
#include "afnav/sim/loop/closed_loop.hpp"
#include "afnav/sim/loop/seeding.hpp"

using namespace afnav::sim;

namespace {
constexpr std::uint64_t kSeed = 7;
constexpr float kMissing = -1.0f;  // what the recording policy notes for a nullptr frame

float frame_value(long tick, int sensor) {
  return static_cast<float>(derive_seed(kSeed, static_cast<std::uint64_t>(tick), static_cast<std::uint64_t>(sensor)) %
                            1000003u);
}

// Every cell = frame_value of the render's noise seed; notes the noise scale of each render.
class SeedSource : public EnergyscapeSource {
 public:
  explicit SeedSource(bool scales = true) : scales_(scales) {}
  afnav::PolarGrid grid() const override {
    afnav::PolarGrid g;
    g.n_ranges = 6;
    g.n_azimuths = 5;
    return g;
  }
  void render(const Scene&, const Pose2D&, std::uint64_t seed, float* out) override {
    for (std::size_t i = 0; i < grid().size(); ++i) out[i] = static_cast<float>(seed % 1000003u);
    scales.push_back(scale);
  }
  bool set_noise_scale(double factor) override {
    if (!scales_) return false;
    scale = factor;
    return true;
  }
  double scale = 1.0;
  std::vector<double> scales;  // per render, in order

 private:
  bool scales_;
};

// Notes the first cell of every frame it gets (kMissing for nullptr), and drives slowly ahead.
class RecordingPolicy : public CommandPolicy {
 public:
  PolicyCommand step(const float* const* images, int n, double, double) override {
    std::vector<float> tick;
    for (int j = 0; j < n; ++j) {
      const float* e = images[j];
      tick.push_back(e == nullptr ? kMissing : e[0]);
      if (e != nullptr)  // a frame is one frame: every cell the same
        for (int q = 1; q < 30; ++q) EXPECT_TRUE(e[q] == e[0] || (std::isnan(e[q]) && std::isnan(e[0])));
    }
    seen.push_back(tick);
    return PolicyCommand{0.05, 0.0, 0};
  }
  std::vector<std::vector<float>> seen;  // [tick][sensor]
};

LoopSetup setup_with(std::vector<SensorFault> faults) {
  LoopSetup s;
  s.start_zone = StartZone{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  s.waypoints_m = {{50.0, 0.0}};
  s.sensors = {afnav::SensorMount(0.0, 0.0, 0.1), afnav::SensorMount(M_PI / 2, 0.0, 0.1)};
  s.loop.timeout_s = 3.0;  // 30 ticks
  s.faults = std::move(faults);
  return s;
}

SensorFault fault(FaultKind kind, double from_s, double to_s = std::numeric_limits<double>::infinity()) {
  SensorFault f;
  f.sensor = 1;
  f.kind = kind;
  f.from_s = from_s;
  f.to_s = to_s;
  return f;
}

// Runs the setup; returns what the policy got, checking sensor 0 (never faulted) on every tick.
std::vector<std::vector<float>> frames_seen(const LoopSetup& s, SeedSource& source) {
  RecordingPolicy policy;
  const RunResult r = run_closed_loop(s, kSeed, &source, policy);
  EXPECT_EQ(policy.seen.size(), 30u);
  for (std::size_t t = 0; t < policy.seen.size(); ++t) EXPECT_EQ(policy.seen[t][0], frame_value(long(t), 0)) << t;
  return policy.seen;
}
}  // namespace

TEST(LoopFaults, DeadNanStaleAndDelayedFramesTickByTick) {
  // Active for the ticks that start at 1.0 .. 1.9 s (10 .. 19).
  const double from = 0.95, to = 1.95;
  for (FaultKind kind : {FaultKind::dead, FaultKind::nan, FaultKind::stale, FaultKind::delay}) {
    SensorFault f = fault(kind, from, to);
    f.delay_ticks = 3;
    SeedSource source;
    const auto seen = frames_seen(setup_with({f}), source);
    for (long t = 0; t < 30; ++t) {
      const float got = seen[static_cast<std::size_t>(t)][1];
      const bool on = t >= 10 && t <= 19;
      const std::string what = std::string(to_string(kind)) + " tick " + std::to_string(t);
      if (!on) {
        EXPECT_EQ(got, frame_value(t, 1)) << what;
      } else if (kind == FaultKind::dead) {
        EXPECT_EQ(got, kMissing) << what;
      } else if (kind == FaultKind::nan) {
        EXPECT_TRUE(std::isnan(got)) << what;
      } else if (kind == FaultKind::stale) {
        EXPECT_EQ(got, frame_value(9, 1)) << what;
      } else {
        EXPECT_EQ(got, frame_value(t - 3, 1)) << what;
      }
    }
    // Dead, NaN and stale sensors render nothing while the fault lasts.
    const std::size_t renders = kind == FaultKind::delay ? 60u : 50u;
    EXPECT_EQ(source.scales.size(), renders) << to_string(kind);
  }
}

TEST(LoopFaults, FromTheStartStaleIsZerosAndDelayRepeatsTheFirstFrame) {
  SensorFault stale = fault(FaultKind::stale, 0.0);
  SeedSource a;
  for (const auto& tick : frames_seen(setup_with({stale}), a)) EXPECT_EQ(tick[1], 0.0f);
  SensorFault delay = fault(FaultKind::delay, 0.0);
  delay.delay_ticks = 4;
  SeedSource b;
  const auto seen = frames_seen(setup_with({delay}), b);
  for (long t = 0; t < 30; ++t) EXPECT_EQ(seen[static_cast<std::size_t>(t)][1], frame_value(std::max(0L, t - 4), 1)) << t;
}

TEST(LoopFaults, NoiseScalesOnlyTheFaultedSensorsRendersAndIsRestored) {
  SensorFault f = fault(FaultKind::noise, 0.95, 1.95);
  f.factor = 2.5;
  SeedSource source;
  const auto seen = frames_seen(setup_with({f}), source);
  ASSERT_EQ(source.scales.size(), 60u);
  for (long t = 0; t < 30; ++t) {
    EXPECT_EQ(seen[static_cast<std::size_t>(t)][1], frame_value(t, 1));
    EXPECT_EQ(source.scales[static_cast<std::size_t>(2 * t)], 1.0) << t;  // sensor 0
    EXPECT_EQ(source.scales[static_cast<std::size_t>(2 * t + 1)], t >= 10 && t <= 19 ? 2.5 : 1.0) << t;
  }
  EXPECT_EQ(source.scale, 1.0);
  SeedSource cannot(false);
  RecordingPolicy policy;
  EXPECT_THROW(run_closed_loop(setup_with({f}), kSeed, &cannot, policy), afnav::InvalidArgument);
}

TEST(LoopFaults, TwoFaultsOfOneSensorInTurnAndRecordedFramesShowWhatWasDelivered) {
  SensorFault dead = fault(FaultKind::dead, 0.45, 0.95);  // ticks 5..9
  SensorFault stale = fault(FaultKind::stale, 1.45);      // ticks 15..
  LoopSetup s = setup_with({dead, stale});
  s.loop.record_every_ticks = 1;
  s.loop.record_range_pool = 1;
  SeedSource source;
  RecordingPolicy policy;
  const RunResult r = run_closed_loop(s, kSeed, &source, policy);
  ASSERT_EQ(r.frame_ticks.size(), 30u);
  for (long t = 0; t < 30; ++t) {
    const float expect = t >= 5 && t <= 9 ? kMissing : t >= 15 ? frame_value(14, 1) : frame_value(t, 1);
    EXPECT_EQ(policy.seen[static_cast<std::size_t>(t)][1], expect) << t;
    const float recorded = r.frames[(static_cast<std::size_t>(t) * 2 + 1) * 30];  // sensor 1's first cell
    EXPECT_EQ(recorded, expect == kMissing ? 0.0f : expect) << t;
  }
}

TEST(LoopFaults, InvalidFaultsAreRejectedNamingTheField) {
  auto message = [](const std::vector<SensorFault>& faults) {
    SeedSource source;
    RecordingPolicy policy;
    try {
      run_closed_loop(setup_with(faults), kSeed, &source, policy);
    } catch (const afnav::InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SensorFault f = fault(FaultKind::dead, 1.0);
  f.sensor = 2;
  EXPECT_NE(message({f}).find("faults[0].sensor = 2 must be < the number of sensors (2)"), std::string::npos)
      << message({f});
  f.sensor = -1;
  EXPECT_NE(message({f}).find("sensor = -1"), std::string::npos);
  f = fault(FaultKind::dead, 1.0, 1.0);
  EXPECT_NE(message({f}).find("to_s = 1"), std::string::npos) << message({f});
  f = fault(FaultKind::dead, -0.5);
  EXPECT_NE(message({f}).find("from_s = -0.5"), std::string::npos);
  f = fault(FaultKind::delay, 0.0);
  f.delay_ticks = 0;
  EXPECT_NE(message({f}).find("delay_ticks = 0"), std::string::npos);
  f.delay_ticks = SensorFault::kMaxDelayTicks + 1;
  EXPECT_NE(message({f}).find("delay_ticks = 101"), std::string::npos);
  f = fault(FaultKind::noise, 0.0);
  f.factor = -1.0;
  EXPECT_NE(message({f}).find("factor = -1"), std::string::npos);
  const SensorFault a = fault(FaultKind::dead, 1.0, 2.0), b = fault(FaultKind::nan, 1.5);
  EXPECT_NE(message({a, b}).find("faults[1].from_s = 1.5 overlaps faults[0]"), std::string::npos) << message({a, b});
  const SensorFault c = fault(FaultKind::nan, 2.0);  // touching is fine
  EXPECT_EQ(message({a, c}), "no error");
  EXPECT_EQ(fault_kind_from_string("delay"), FaultKind::delay);
  EXPECT_THROW(fault_kind_from_string("broken"), afnav::InvalidArgument);
}
