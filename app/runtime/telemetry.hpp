// One tick of the worker as a fixed-size record (DESIGN.md step 5): every signal the controller
// saw, estimated and commanded, the loop's timing and, with a simulated source, the ground truth.
// The worker pushes it into an SpscRing; the recorder and the GUI drain it. The column table names
// every signal with its unit for CSV headers and plots.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace handover::app {

// "No value": the NaN that telemetry, metrics and reports use for a figure that does not exist.
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

constexpr int kMaxRobots = 2;

// One robot's signals of a tick: its fields, their meaning and their columns are the table
// app/runtime/robot_telemetry_fields.def.
struct RobotTelemetry {
#define HANDOVER_TELEMETRY_INIT(...) __VA_ARGS__
#define HANDOVER_FIELD(type, member, dims, init, doc) \
  type member dims = {HANDOVER_TELEMETRY_INIT init};
#define HANDOVER_COLUMN(name, unit, field, source)
#define HANDOVER_TASK_COLUMN(name, unit, field)
#include "app/runtime/robot_telemetry_fields.def"
#undef HANDOVER_FIELD
#undef HANDOVER_COLUMN
#undef HANDOVER_TASK_COLUMN
#undef HANDOVER_TELEMETRY_INIT
};

struct TelemetryRecord {
  std::uint64_t tick = 0;
  double time = 0.0;                   // s, source clock
  std::uint32_t parameterVersion = 0;  // the snapshot this tick ran with
  double period = 0.0;                 // s, measured since the previous tick
  double execution = 0.0;              // s, time spent in the tick
  bool overrun = false;
  std::uint8_t robotCount = 1;
  RobotTelemetry robots[kMaxRobots];
  // World truth (simulation only).
  double objectPosition[2] = {};  // m, plane
  double objectAngle = 0.0;       // rad
  bool dropped = false;
  double giverHandForce = 0.0;       // N
  double receiverHandForce = 0.0;    // N
  double giverHandSupport = 0.0;     // N, upward force of the giver's hand on the object
  double receiverHandSupport = 0.0;  // N, upward force of the receiver's hand
  std::uint8_t giverPhase = 0;       // drivers::sim::HumanGiver::Phase
  std::uint8_t receiverPhase = 0;    // drivers::sim::HumanReceiver::Phase
  double objectWeight = 0.0;         // N (truth: m·g)
};

struct TelemetryColumn {
  std::string name;  // CSV header, e.g. "r0.grip_force"
  std::string unit;  // "N", "rad/s", "1" …
  double (*read)(const TelemetryRecord&, int robot) = nullptr;
  int robot = -1;  // −1: a whole-record column
  // Stores a value read back from a recording (integers and flags converted from the double).
  void (*write)(TelemetryRecord&, int robot, double value) = nullptr;
};

// Every column of a recording with `robotCount` robots, in a fixed order.
std::vector<TelemetryColumn> telemetryColumns(int robotCount);

}  // namespace handover::app
