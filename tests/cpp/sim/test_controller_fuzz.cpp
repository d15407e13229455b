// The randomised controller run of `afnav bench fuzz` (sim/fuzz/controller_fuzz.hpp), short: every
// command finite and within the limits, the reports consistent, hostile frames refused; reproducible.
// Under `make test SANITIZE=1` it runs with AddressSanitizer and UndefinedBehaviorSanitizer.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "afnav/sim/fuzz/controller_fuzz.hpp"

using namespace afnav::sim;

TEST(ControllerFuzz, AShortRunIsCleanAndSawHostileFrames) {
  const ControllerFuzzStats s = fuzz_controller(3, 6000, 150);
  EXPECT_EQ(s.ticks, 6000);
  EXPECT_EQ(s.bad_commands, 0) << s.first_bad;
  EXPECT_GE(s.configs, 40);
  EXPECT_LT(s.configs_rejected, s.configs);
  EXPECT_GT(s.invalid_frames, s.frames / 10);  // about a third of the frames carry a NaN or inf
  EXPECT_GT(s.missing_frames, 0);
  EXPECT_GT(s.stale_sensors, 0);
  EXPECT_GT(s.blind_ticks, 0);
  const ControllerFuzzStats again = fuzz_controller(3, 6000, 150);
  EXPECT_EQ(again.invalid_frames, s.invalid_frames);
  EXPECT_EQ(again.configs_rejected, s.configs_rejected);
}

TEST(ControllerFuzz, BytesSeedAShortCase) {
  for (std::uint8_t b = 0; b < 20; ++b) {
    const std::vector<std::uint8_t> data(b, b);
    const ControllerFuzzStats s = fuzz_controller_bytes(data.data(), data.size());
    EXPECT_EQ(s.ticks, 20);
    EXPECT_EQ(s.bad_commands, 0) << s.first_bad;
  }
}
