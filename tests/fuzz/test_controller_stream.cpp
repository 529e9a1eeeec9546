// The stream fuzz of the controller, briefly (tests/fuzz/controller_stream_fuzz.hpp; the figures
// of 10⁶ streams come from controller-stream-fuzz): corrupted samples never make the controller
// allocate, open the gripper, make a transition or lower the grip.
#include <gtest/gtest.h>

#include "controller_stream_fuzz.hpp"

namespace handover::testing {
namespace {

TEST(ControllerStreamFuzz, CorruptedStreamsNeverLoseTheObject) {
  // The first ticks build nothing in the tick either: the controller was made before.
  const StreamFuzzResult result = fuzzControllerStreams(1, 300, 400);
  EXPECT_EQ(result.runs, 300u);
  EXPECT_EQ(result.violations, 0u) << result.firstViolation;
  EXPECT_EQ(result.allocations, 0u);
  // The streams did what they are for: corruptions came, samples were rejected, holds held.
  EXPECT_GT(result.corruptedTicks, result.ticks / 10);
  EXPECT_GT(result.rejectedSamples, 1000u);
  EXPECT_GT(result.holdTicks, result.ticks / 20);
}

}  // namespace
}  // namespace handover::testing
