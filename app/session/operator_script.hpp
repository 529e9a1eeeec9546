// What an operator does to a running task — Hold, Resume, E-stop, Stop and a slider moved — as a
// timed script: written by hand (`--operator "hold@7.5,resume@11,set:fsm.lift_threshold=1.5@9"`)
// or drawn at random from a seed (`--operator-random`), and played into a task at its tick
// boundaries exactly as the window's buttons and sliders reach it (docs/safety.md).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "app/config/parameter_schema.hpp"
#include "app/runtime/tick_task.hpp"
#include "core/params/control_parameters.hpp"

namespace handover::app {

struct OperatorAction {
  enum class Kind : std::uint8_t { Hold, Resume, EmergencyStop, Stop, Set };
  Kind kind = Kind::Hold;
  double time = 0.0;   // s, the task's clock: applied before the first tick at or after it
  std::string key;     // Set: the parameter
  double value = 0.0;  // Set: its new value
};

// "hold", "resume", "estop", "stop", "set".
const char* operatorActionName(OperatorAction::Kind kind);

// The window's buttons as the worker's commands (the window and a script post the same ones).
WorkerCommand operatorCommand(OperatorAction::Kind kind);

// A whole script: the actions in time order and, for each Set, the parameter set it leaves (the
// earlier changes included), checked against the schema when the script was made.
class OperatorScript {
 public:
  OperatorScript() = default;

  // Parses comma-separated items "ACTION@TIME", ACTION one of hold, resume, estop, stop or
  // set:KEY=VALUE (a live parameter of the schema, within its range). Throws ConfigError naming
  // the item and what is allowed (also for a change that breaks ν_s < ν_w or f_n,min < f_n,max
  // given the changes before it).
  static OperatorScript parse(const std::string& text, const ParameterSchema& schema,
                              const core::ControlParameters& base);
  // A random operator drawn from `seed` over [0, duration): holds of 0.05–4 s with their resumes
  // (2–6 of them), sometimes an e-stop or a stop, and 0–3 moves of a threshold slider (ψ_z, ψ_p,
  // ψ_ϑ, ψ_ω, ν_s, ν_w) to within ±25 % of its value, in range and consistent.
  static OperatorScript random(std::uint64_t seed, double duration, const ParameterSchema& schema,
                               const core::ControlParameters& base);

  const std::vector<OperatorAction>& actions() const { return actions_; }
  bool empty() const { return actions_.empty(); }
  // The script in parse()'s syntax (random scripts too, so a run can be repeated by hand).
  std::string text() const;
  // The parameter set after action `index` (a Set), what the task adopts.
  const core::ControlParameters& parametersAfter(std::size_t index) const {
    return snapshots_[index];
  }

 private:
  void add(OperatorAction action, const ParameterSchema& schema, core::ControlParameters& current);

  std::vector<OperatorAction> actions_;
  std::vector<core::ControlParameters> snapshots_;  // per action (the set in force after it)
};

// Plays a script into one task: before each tick, every action due by the task's time, in order.
// Commands go to TickTask::command() (where the worker forwards the window's buttons), parameter
// sets to TickTask::adopt() with a new version (as the worker adopts the window's snapshots),
// each announced to `onEvent` as the worker announces it (RuntimeEvent::ParametersAdopted).
class OperatorScriptPlayer {
 public:
  explicit OperatorScriptPlayer(const OperatorScript* script) : script_(script) {}
  void beforeTick(TickTask& task, const std::function<void(const RuntimeEvent&)>& onEvent);
  std::size_t applied() const { return next_; }

 private:
  const OperatorScript* script_;
  std::size_t next_ = 0;
  std::uint32_t version_ = 0;
};

}  // namespace handover::app
