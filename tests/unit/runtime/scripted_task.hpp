// A test double for the worker loop: records every context, command and adopted parameter
// snapshot in fixed arrays (it never allocates), can spin on chosen ticks to miss deadlines, emit
// one event per tick, and finish after a given number of ticks.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "app/runtime/tick_task.hpp"

namespace handover::app::testing {

constexpr std::size_t kParameterWords = sizeof(core::ControlParameters) / sizeof(double);
static_assert(sizeof(core::ControlParameters) % sizeof(double) == 0);

// Every field derived from the version: a snapshot is consistent when all of them agree.
inline core::ControlParameters parametersForVersion(std::uint32_t version) {
  double words[kParameterWords];
  for (std::size_t i = 0; i < kParameterWords; ++i)
    words[i] = static_cast<double>(version) * 1000.0 + static_cast<double>(i);
  core::ControlParameters parameters;
  std::memcpy(&parameters, words, sizeof parameters);
  return parameters;
}

inline bool consistentWithVersion(const core::ControlParameters& parameters,
                                  std::uint32_t version) {
  double words[kParameterWords];
  std::memcpy(words, &parameters, sizeof parameters);
  for (std::size_t i = 0; i < kParameterWords; ++i)
    if (words[i] != static_cast<double>(version) * 1000.0 + static_cast<double>(i)) return false;
  return true;
}

class ScriptedTask : public TickTask {
 public:
  static constexpr std::size_t kLog = 20000;

  // --- script ---
  std::uint64_t finishAfter = 0;  // ticks; 0: never
  std::uint64_t spinFrom = 0;     // ticks [spinFrom, spinTo) spin for spinSeconds
  std::uint64_t spinTo = 0;
  double spinSeconds = 0.0;
  bool emitEachTick = false;
  bool checkParameters = false;  // adopt(): fields consistent with the version

  // --- what happened ---
  std::uint64_t ticks = 0;
  std::array<TickContext, kLog> contexts{};
  std::array<std::uint32_t, kLog> recordVersions{};
  std::size_t commandCount = 0;
  std::array<WorkerCommand::Kind, kLog> commands{};
  std::array<std::uint64_t, kLog> commandTicks{};  // ticks run before the command arrived
  std::size_t adoptCount = 0;
  std::atomic<std::size_t> adoptions{0};  // adoptCount, readable while the worker runs
  std::uint32_t lastVersion = 0;
  std::uint64_t firstAdoptTick = ~0ull;
  std::uint64_t tornSnapshots = 0;
  std::uint64_t versionRegressions = 0;
  std::uint64_t echoMismatches = 0;  // record.parameterVersion ≠ the last adopted version
  int maxStreak = 0;

  void tick(const TickContext& context, TelemetryRecord& record) noexcept override {
    if (ticks < kLog) {
      contexts[ticks] = context;
      recordVersions[ticks] = record.parameterVersion;
    }
    if (adoptCount > 0 && record.parameterVersion != lastVersion) ++echoMismatches;
    if (context.deadlineMissStreak > maxStreak) maxStreak = context.deadlineMissStreak;
    if (ticks >= spinFrom && ticks < spinTo) spin(spinSeconds);
    record.robots[0].gripForce = static_cast<double>(ticks);
    if (emitEachTick) {
      RuntimeEvent event;
      event.kind = RuntimeEvent::Kind::Transition;
      event.time = static_cast<double>(ticks);
      event.robot = static_cast<std::uint8_t>(ticks % 2);
      publishEvent(event);
    }
    ++ticks;
    time_ += context.period;
  }

  void adopt(const core::ControlParameters& parameters, std::uint32_t version) noexcept override {
    if (checkParameters && !consistentWithVersion(parameters, version)) ++tornSnapshots;
    if (adoptCount > 0 && version <= lastVersion) ++versionRegressions;
    if (adoptCount == 0) firstAdoptTick = ticks;
    ++adoptCount;
    adoptions.store(adoptCount, std::memory_order_relaxed);
    lastVersion = version;
  }

  void command(const WorkerCommand& command) noexcept override {
    if (commandCount < kLog) {
      commands[commandCount] = command.kind;
      commandTicks[commandCount] = ticks;
    }
    ++commandCount;
  }

  bool finished() const noexcept override { return finishAfter != 0 && ticks >= finishAfter; }
  double time() const noexcept override { return time_; }

 private:
  static void spin(double seconds) noexcept {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
    }
  }
  double time_ = 0.0;
};

}  // namespace handover::app::testing
