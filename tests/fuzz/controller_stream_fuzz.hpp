// A seeded stream fuzz of one robot's controller (docs/safety.md): whole runs of fingertip,
// gripper and arm samples through fake ports, each a plausible stream with corruptions injected at
// random — NaN, ±∞, ±1e300, denormals, sign flips, stuck values, dropouts, time going back, a
// gripper width or an arm pose no device reports. Every tick checks that the controller neither
// allocates, nor commands a non-finite or out-of-range grip, nor opens the gripper or makes a
// transition while a corrupted sample is in, nor lowers the grip during a hold.
#pragma once

#include <cstdint>
#include <string>

namespace handover::testing {

struct StreamFuzzResult {
  std::uint64_t runs = 0;
  std::uint64_t ticks = 0;
  std::uint64_t corruptedTicks = 0;   // ticks whose samples carried a corruption
  std::uint64_t rejectedSamples = 0;  // samples the port checks rejected
  std::uint64_t holdTicks = 0;        // ticks in a safe hold
  std::uint64_t allocations = 0;      // operator new calls inside RobotController::step
  std::uint64_t violations = 0;
  std::string firstViolation;  // "seed S, tick T: what" (empty: none)
};

// Runs seeds firstSeed … firstSeed + runs − 1, each a stream of `ticks` ticks (2 ms).
StreamFuzzResult fuzzControllerStreams(std::uint64_t firstSeed, std::uint64_t runs, int ticks);

}  // namespace handover::testing
