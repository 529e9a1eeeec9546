// The WSG commands the project uses, typed (SI units in, the protocol's mm, mm/s and N on the
// wire), with the host-side limits of the hardware profile: a non-finite value or one outside the
// limits is refused with a message and never sent. Blocking, for driver threads and set-up code.
#pragma once

#include <cstdint>
#include <string>

#include "drivers/wsg/wsg_connection.hpp"

namespace handover::drivers::wsg {

// What the profile allows this gripper (WSG-50: 0.110 m, 0.42 m/s, 80 N; a WSG-32 less).
struct WsgLimits {
  double maxWidth = 0.110;       // m
  double maxSpeed = 0.420;       // m/s, finger opening rate
  double maxForce = 80.0;        // N, grasping force
  double maxAcceleration = 5.0;  // m/s²
};

// One fast-mode read (our script's 0xB0 / 0xB2 reply).
struct WsgFastState {
  std::uint32_t systemState = 0;  // SystemStateFlag bits
  double width = 0.0;             // m
  double speed = 0.0;             // m/s
  double force = 0.0;             // N, the gripper's own grasping-force estimate
};

enum class HomingDirection : std::uint8_t { Default = 0, Positive = 1, Negative = 2 };

// Automatic updates of the 0x40–0x45 queries: a reply every `period` (or only on change).
struct AutoUpdate {
  bool enabled = false;
  bool onlyOnChange = false;
  std::uint16_t periodMs = 0;
};

class WsgClient {
 public:
  WsgClient(WsgConnectionOptions options, WsgLimits limits);

  WsgConnection& connection() { return connection_; }
  const WsgLimits& limits() const { return limits_; }

  bool connect(WsgError& error) { return connection_.connect(error); }

  bool homing(HomingDirection direction, WsgError& error);
  // Pre-position the fingers to `width` at `speed` (stopOnBlock: stop when something is hit).
  bool move(double width, double speed, bool stopOnBlock, WsgError& error);
  bool stop(WsgError& error);
  bool fastStop(WsgError& error);
  bool acknowledgeFastStop(WsgError& error);
  bool grasp(double width, double speed, WsgError& error);
  bool release(double openWidth, double speed, WsgError& error);
  bool setAcceleration(double acceleration, WsgError& error);
  bool acceleration(double& acceleration, WsgError& error);
  bool setForceLimit(double force, WsgError& error);
  bool forceLimit(double& force, WsgError& error);
  bool systemState(std::uint32_t& state, WsgError& error, AutoUpdate update = {});
  bool graspingState(std::uint8_t& state, WsgError& error);
  bool openingWidth(double& width, WsgError& error, AutoUpdate update = {});
  bool fingerSpeed(double& speed, WsgError& error, AutoUpdate update = {});
  bool force(double& force, WsgError& error, AutoUpdate update = {});
  // The newest streamed value of an automatic update (m, m/s or N); false when none arrived.
  bool latestOpeningWidth(double& width) const;
  bool latestFingerSpeed(double& speed) const;
  bool latestForce(double& force) const;

  // Fast mode (our gripper-side script): one read, or a finger speed (+ opens) and the read.
  bool fastRead(WsgFastState& state, WsgError& error);
  bool fastSetSpeed(double fingerSpeed, WsgFastState& state, WsgError& error);

 private:
  bool checkRange(const char* what, double value, double low, double high, const char* unit,
                  WsgError& error) const;
  bool simple(CommandId id, const std::vector<std::uint8_t>& payload, WsgError& error);
  bool queryFloat(CommandId id, const std::vector<std::uint8_t>& payload, double scale,
                  double& value, WsgError& error);
  bool queryFloat(CommandId id, double scale, double& value, AutoUpdate update, WsgError& error);
  bool latestFloat(CommandId id, double scale, double& value) const;
  bool parseFast(const WsgReply& reply, WsgFastState& state, WsgError& error) const;

  WsgConnection connection_;
  WsgLimits limits_;
  WsgReply reply_;
};

}  // namespace handover::drivers::wsg
