// The contract between the worker loop and what it runs each tick (the task controller with its
// devices, a replay, a test double): one tick, the parameter snapshot adopted at a tick boundary,
// the operator's commands, and the events (transitions, safe holds) the tick produces.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "app/runtime/telemetry.hpp"
#include "core/estimation/sensor_noise.hpp"
#include "core/fsm/fsm_types.hpp"
#include "core/params/control_parameters.hpp"
#include "drivers/ports/sample_check.hpp"

namespace handover::app {

// Why the task holds the object safely: the arm stops and the state machines freeze. Holds that
// leave the fingertips trusted keep slip avoidance on (the grip rises with the load and never
// falls below the held reference); holds that make the estimate untrustworthy freeze the grip
// reference (docs/safety.md). Values are recorded: new ones go at the end.
enum class HoldReason : std::uint8_t {
  None,
  Operator,        // the operator pressed Hold
  EmergencyStop,   // e-stop: nothing resumes until Stop
  SensorSilent,    // no fresh fingertip sample for more than the staleness limit
  DeviceFault,     // the gripper or the arm reported a fault or disconnection
  DeadlineMisses,  // the loop missed too many deadlines in a row
  NonFiniteInput,  // a sample or estimate was NaN/∞ for too long
  ForceNoise,  // docs/method.md §6 live: the measured force noise hides a force a guard must see
  FingertipFault,     // the fingertip sensor reported a fault or disconnection
  ImplausibleSample,  // a device reported a value no such device can produce
};
const char* holdReasonName(HoldReason reason);
// The reason of that name (holdReasonName), or none.
std::optional<HoldReason> holdReasonFromName(std::string_view name);
// True for the holds that leave the fingertip estimate trusted (operator, e-stop, gripper or arm
// fault, deadline misses): slip avoidance stays on through them.
bool holdTrustsFingertips(HoldReason reason);
// What the hold does with the grip, for the log: "grip kept, slip avoidance on" or
// "grip frozen: <why the estimate is not trusted>".
const char* holdGripRule(HoldReason reason);

// Which force the measured noise hides in a ForceNoise hold (core/estimation/sensor_noise).
using core::NoiseRefusal;

struct RuntimeEvent {
  enum class Kind : std::uint8_t {
    Transition,
    HoldEntered,
    HoldCleared,
    ParametersAdopted,
    Finished,
    StateOverdue,  // a state waiting on the robot's own action lasted far beyond its expected
                   // time with the object in contact (transition: machine, from = to = the
                   // state, guard "state overdue", values: time in the state and the guard's)
  };
  Kind kind = Kind::Transition;
  double time = 0.0;  // s
  std::uint8_t robot = 0;
  core::fsm::TransitionEvent transition;  // Kind::Transition, Kind::StateOverdue
  HoldReason reason = HoldReason::None;   // Kind::HoldEntered
  drivers::SampleFault sampleFault;       // Kind::HoldEntered for ImplausibleSample: what came
  std::uint32_t parameterVersion = 0;     // Kind::ParametersAdopted
};

struct WorkerCommand {
  enum class Kind : std::uint8_t { Start, Stop, Hold, Resume, EmergencyStop };
  Kind kind = Kind::Start;
};

// What the operator's commands leave a task in (Start/Stop, Hold/Resume, the e-stop that only
// Stop ends): one rule for every task.
struct OperatorState {
  bool stopped = false;
  bool hold = false;
  bool emergencyStop = false;
  void apply(const WorkerCommand& command) noexcept {
    switch (command.kind) {
      case WorkerCommand::Kind::Start:
        stopped = false;
        break;
      case WorkerCommand::Kind::Stop:
        stopped = true;
        break;
      case WorkerCommand::Kind::Hold:
        hold = true;
        break;
      case WorkerCommand::Kind::Resume:
        if (!emergencyStop) hold = false;
        break;
      case WorkerCommand::Kind::EmergencyStop:
        emergencyStop = true;
        break;
    }
  }
};

struct TickContext {
  std::uint64_t tick = 0;
  double period = 0.002;          // s, the nominal loop period
  double measuredPeriod = 0.002;  // s, since the previous tick
  int deadlineMissStreak = 0;     // consecutive ticks that started late
  int deadlineMissLimit = 5;      // the worker's watchdog limit: a streak this long → safe hold
};

// Implementations must not allocate, lock, block, throw or do I/O in tick(), adopt() or
// command(). Events go to the sink the worker provides.
class TickTask;

// The one tick of every loop — the real-time worker, its lockstep mode and the lockstep loop of
// the headless runner, the tests and the benchmarks: the record's header as the loop knows it
// (tick, the task's time, the parameter version, the measured period, late or not), then the
// task's tick, which fills the rest. The same context and task give the same record.
void runTaskTick(TickTask& task, const TickContext& context, std::uint32_t parameterVersion,
                 bool overrun, TelemetryRecord& record) noexcept;
class TickTask {
 public:
  virtual ~TickTask() = default;
  virtual void tick(const TickContext& context, TelemetryRecord& record) noexcept = 0;
  virtual void adopt(const core::ControlParameters& parameters, std::uint32_t version) noexcept = 0;
  virtual void command(const WorkerCommand& command) noexcept = 0;
  virtual bool finished() const noexcept = 0;
  virtual double time() const noexcept = 0;  // s, the task's clock (the source's)
  // Lockstep only: the non-realtime work a lockstep driver (the headless runner, a test, the
  // worker in LoopMode::Lockstep) runs on its own thread between two ticks, e.g. the simulated
  // camera's frame (SimHandoverTask). May allocate; never called by the real-time loop.
  virtual void betweenTicks() noexcept {}

  // Where tick() puts its events (a ring the worker owns); set once before the first tick.
  using EventSink = bool (*)(void* context, const RuntimeEvent& event);
  void setEventSink(EventSink sink, void* context) {
    sink_ = sink;
    sinkContext_ = context;
  }

 protected:
  void publishEvent(const RuntimeEvent& event) noexcept {
    if (sink_ != nullptr) sink_(sinkContext_, event);
  }

 private:
  EventSink sink_ = nullptr;
  void* sinkContext_ = nullptr;
};

}  // namespace handover::app
