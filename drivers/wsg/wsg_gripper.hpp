// The WSG behind the gripper port: a driver thread runs the paper's fast mode — 50 Hz exchanges
// with our gripper-side script (resources/hardware/wsg_fast_mode.lua), each one a finger speed out
// and the width, speed and force back — and closes the host-side force loop that turns the
// controller's grip-force reference into that finger speed. The worker's tick only writes the
// newest command and reads the newest state (triple buffers): it never waits on the network.
// Faults are values: a broken link, a timeout, an error status or a gripper fault flag show in
// the state's status and in lastError(); the driver then commands zero finger speed (hold the
// width, never open) and reconnects; the script stops the fingers on its own when the host falls
// silent.
#pragma once

#include <atomic>
#include <mutex>
#include <string>
#include <thread>

#include "core/vision/triple_buffer.hpp"
#include "drivers/ports/gripper_port.hpp"
#include "drivers/wsg/wsg_client.hpp"

namespace handover::drivers::wsg {

struct WsgGripperOptions {
  WsgConnectionOptions connection;
  WsgLimits limits;
  double loopRate = 50.0;          // Hz, the script's exchange rate (the paper's 50 Hz)
  double replyTimeout = 0.1;       // s, per exchange (5 periods)
  double forceGain = 1.5e-3;       // m/s per N: closing speed per newton of grip-force error
  double approachSpeed = 0.02;     // m/s, closing speed while the fingers feel no force
  double contactForce = 0.5;       // N, below this the fingers have not touched
  double openSpeed = 0.1;          // m/s, for GripperCommand::Open
  double reconnectInterval = 0.5;  // s between connection attempts
};

// The host-side force loop and the command kinds, as one pure function of the newest command and
// the newest read (m/s, + opens). A non-finite reference or velocity gives 0 (hold), flagged.
struct FingerSpeedDecision {
  double speed = 0.0;
  bool refusedNonFinite = false;
};
FingerSpeedDecision fingerSpeedFor(const GripperCommand& command, const WsgFastState& state,
                                   const WsgGripperOptions& options);

class WsgGripper final : public GripperPort {
 public:
  explicit WsgGripper(WsgGripperOptions options);
  ~WsgGripper() override;
  WsgGripper(const WsgGripper&) = delete;
  WsgGripper& operator=(const WsgGripper&) = delete;

  void start();
  // Commands zero speed (when connected) and ends the driver thread.
  void stop();

  // GripperPort, from the worker's tick: wait-free, no allocation.
  void command(const GripperCommand& command) override;
  GripperState state() const override;

  // Not for the tick (takes a lock): the newest problem in words, "" when none so far.
  std::string lastError() const;
  std::uint64_t exchanges() const { return exchanges_.load(std::memory_order_relaxed); }
  std::uint64_t errors() const { return errors_.load(std::memory_order_relaxed); }
  std::uint64_t connections() const { return connections_.load(std::memory_order_relaxed); }
  std::uint64_t refusedCommands() const { return refused_.load(std::memory_order_relaxed); }

 private:
  void run();
  void noteError(const std::string& message);  // counted, and kept for lastError()
  // An exchange that failed: the last state again with this status and the error's code.
  void report(const WsgError& error, DeviceStatus status);
  void publish(const WsgFastState& read, DeviceStatus status, std::uint32_t faultCode);

  WsgGripperOptions options_;
  WsgClient client_;
  core::TripleBuffer<GripperCommand> commands_;
  mutable core::TripleBuffer<GripperState> states_;
  GripperState lastState_;  // driver thread's copy of what it published
  std::thread thread_;
  std::atomic<bool> running_{false};
  mutable std::mutex errorMutex_;
  std::string lastError_;
  std::atomic<std::uint64_t> exchanges_{0}, errors_{0}, connections_{0}, refused_{0};
};

}  // namespace handover::drivers::wsg
