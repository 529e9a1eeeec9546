// The WSG gripper port: fast-mode driver thread and host-side force loop (wsg_gripper.hpp).
#include "drivers/wsg/wsg_gripper.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace handover::drivers::wsg {
namespace {

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

FingerSpeedDecision fingerSpeedFor(const GripperCommand& command, const WsgFastState& state,
                                   const WsgGripperOptions& options) {
  FingerSpeedDecision decision;
  const WsgLimits& limits = options.limits;
  double speed = 0.0;
  switch (command.kind) {
    case GripperCommand::Kind::Force: {
      if (!std::isfinite(command.forceReference)) {
        decision.refusedNonFinite = true;
        break;
      }
      const double reference = std::clamp(command.forceReference, 0.0, limits.maxForce);
      if (state.force < options.contactForce && reference > options.contactForce) {
        speed = -options.approachSpeed;  // not touching yet: close at the approach speed
      } else {
        speed = -options.forceGain * (reference - state.force);  // more force: close (−)
      }
      break;
    }
    case GripperCommand::Kind::Velocity:
      if (!std::isfinite(command.fingerVelocity)) {
        decision.refusedNonFinite = true;
        break;
      }
      speed = command.fingerVelocity;
      break;
    case GripperCommand::Kind::Open:
      speed = state.width < limits.maxWidth - 1e-3 ? options.openSpeed : 0.0;
      break;
    case GripperCommand::Kind::Stop:
      break;
  }
  speed = std::clamp(speed, -limits.maxSpeed, limits.maxSpeed);
  if ((speed < 0.0 && state.width <= 0.0) || (speed > 0.0 && state.width >= limits.maxWidth)) {
    speed = 0.0;  // at a width limit
  }
  decision.speed = speed;
  return decision;
}

WsgGripper::WsgGripper(WsgGripperOptions options)
    : options_(options),
      client_(
          [&] {
            WsgConnectionOptions connection = options.connection;
            connection.replyTimeout = options.replyTimeout;
            return connection;
          }(),
          options.limits) {
  GripperState initial;
  initial.status = DeviceStatus::Disconnected;
  initial.maxForce = options_.limits.maxForce;
  initial.maxWidth = options_.limits.maxWidth;
  lastState_ = initial;
  states_.publish(initial);
  commands_.publish(GripperCommand{});  // Stop until the controller says otherwise
}

WsgGripper::~WsgGripper() {
  stop();
}

void WsgGripper::start() {
  if (running_.exchange(true)) return;
  thread_ = std::thread([this] { run(); });
}

void WsgGripper::stop() {
  if (!running_.exchange(false)) return;
  if (thread_.joinable()) thread_.join();
}

void WsgGripper::command(const GripperCommand& command) {
  commands_.publish(command);
}

GripperState WsgGripper::state() const {
  return states_.readLatest();
}

std::string WsgGripper::lastError() const {
  const std::lock_guard<std::mutex> lock(errorMutex_);
  return lastError_;
}

void WsgGripper::noteError(const std::string& message) {
  errors_.fetch_add(1, std::memory_order_relaxed);
  const std::lock_guard<std::mutex> lock(errorMutex_);
  lastError_ = message;
}

void WsgGripper::report(const WsgError& error, DeviceStatus status) {
  noteError(error.message);
  GripperState state = lastState_;
  state.status = status;
  state.faultCode = error.status;
  lastState_ = state;
  states_.publish(state);
}

void WsgGripper::publish(const WsgFastState& read, DeviceStatus status, std::uint32_t faultCode) {
  GripperState state;
  state.stamp = steadySeconds();
  state.width = read.width;
  state.speed = read.speed;
  state.measuredForce = read.force;
  state.maxForce = options_.limits.maxForce;
  state.maxWidth = options_.limits.maxWidth;
  state.status = status;
  state.faultCode = faultCode;
  lastState_ = state;
  states_.publish(state);
}

void WsgGripper::run() {
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / std::max(options_.loopRate, 1.0)));
  auto next = Clock::now();
  double nextConnectAttempt = 0.0;
  WsgFastState read;
  bool haveRead = false;
  while (running_.load(std::memory_order_relaxed)) {
    next += period;
    WsgError error;
    if (!client_.connection().isConnected()) {
      if (steadySeconds() >= nextConnectAttempt) {
        nextConnectAttempt = steadySeconds() + options_.reconnectInterval;
        if (client_.connect(error)) {
          connections_.fetch_add(1, std::memory_order_relaxed);
          haveRead = client_.fastRead(read, error);
          if (!haveRead) report(error, DeviceStatus::Fault);
        } else {
          report(error, DeviceStatus::Disconnected);
        }
      }
    } else {
      GripperCommand wanted = commands_.readLatest();
      if (!haveRead) wanted = GripperCommand{};  // nothing measured yet: hold
      FingerSpeedDecision decision = fingerSpeedFor(wanted, read, options_);
      if (decision.refusedNonFinite) refused_.fetch_add(1, std::memory_order_relaxed);
      if ((read.systemState & kStateFaultMask) != 0) decision.speed = 0.0;
      WsgFastState fresh;
      if (client_.fastSetSpeed(decision.speed, fresh, error)) {
        read = fresh;
        haveRead = true;
        exchanges_.fetch_add(1, std::memory_order_relaxed);
        const std::uint32_t faults = read.systemState & kStateFaultMask;
        if (faults != 0) {
          noteError("WSG at " + client_.connection().address() +
                    " reports a fault: " + systemFaultText(read.systemState) +
                    " (fingers held; acknowledge on the gripper)");
          publish(read, DeviceStatus::Fault, faults);
        } else {
          publish(read, DeviceStatus::Ok, 0);
        }
      } else {
        const bool linkDown = !client_.connection().isConnected();
        report(error, linkDown ? DeviceStatus::Disconnected : DeviceStatus::Fault);
        if (!linkDown && error.kind != WsgError::Kind::Status) {
          client_.connection().close();  // out of step with the gripper: a fresh link
        }
        if (!linkDown && error.kind == WsgError::Kind::Status) {
          WsgError ignored;
          WsgFastState held;
          client_.fastSetSpeed(0.0, held, ignored);  // hold the width
        }
        nextConnectAttempt = steadySeconds() + options_.reconnectInterval;
      }
    }
    std::this_thread::sleep_until(next);
    if (Clock::now() > next + 5 * period) next = Clock::now();  // fell behind: do not burst
  }
  if (client_.connection().isConnected()) {
    WsgError ignored;
    WsgFastState held;
    client_.fastSetSpeed(0.0, held, ignored);
    client_.connection().close();
  }
}

}  // namespace handover::drivers::wsg
