// The contract between the worker loop and what it runs each tick (the task controller with its
// devices, a replay, a test double): one tick, the parameter snapshot adopted at a tick boundary,
// the operator's commands, and the events (transitions, safe holds) the tick produces.
#pragma once

#include <cstdint>

#include "estimation/sensor_noise.hpp"
#include "fsm/fsm_types.hpp"
#include "params/control_parameters.hpp"
#include "runtime/telemetry.hpp"

namespace handover::app {

// Why the task holds the object safely (grip kept, arm stopped).
enum class HoldReason : std::uint8_t {
  None,
  Operator,        // the operator pressed Hold
  EmergencyStop,   // e-stop: grip kept, arm stopped, nothing resumes until Stop
  SensorSilent,    // no fresh fingertip sample for more than the staleness limit
  DeviceFault,     // a device reported a fault or disconnection
  DeadlineMisses,  // the loop missed too many deadlines in a row
  NonFiniteInput,  // a sample or estimate was NaN/∞ for too long
  ForceNoise,      // SPEC §6 live: the measured force noise hides a force a guard must see
};
const char* holdReasonName(HoldReason reason);

// Which force the measured noise hides in a ForceNoise hold (core/estimation/sensor_noise).
using core::NoiseRefusal;

struct RuntimeEvent {
  enum class Kind : std::uint8_t {
    Transition,
    HoldEntered,
    HoldCleared,
    ParametersAdopted,
    Finished
  };
  Kind kind = Kind::Transition;
  double time = 0.0;  // s
  std::uint8_t robot = 0;
  core::fsm::TransitionEvent transition;  // Kind::Transition
  HoldReason reason = HoldReason::None;   // Kind::HoldEntered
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
