// Typed WSG commands and the host-side limits (wsg_client.hpp). Units on the wire: mm, mm/s, N.
#include "drivers/wsg/wsg_client.hpp"

#include <cmath>
#include <cstdio>

namespace handover::drivers::wsg {
namespace {

constexpr double kMillimetresPerMetre = 1000.0;

std::uint8_t updateFlags(AutoUpdate update) {
  return static_cast<std::uint8_t>((update.enabled ? 0x01 : 0x00) |
                                   (update.onlyOnChange ? 0x02 : 0x00));
}

}  // namespace

WsgClient::WsgClient(WsgConnectionOptions options, WsgLimits limits)
    : connection_(std::move(options)), limits_(limits) {}

bool WsgClient::checkRange(const char* what, double value, double low, double high,
                           const char* unit, WsgError& error) const {
  if (std::isfinite(value) && value >= low && value <= high) return true;
  char text[200];
  std::snprintf(text, sizeof text, "%s %g %s not sent: allowed %g to %g %s (hardware profile)",
                what, value, unit, low, high, unit);
  error.kind = WsgError::Kind::NotSent;
  error.status = 0;
  error.message = "WSG at " + connection_.address() + ": " + text;
  return false;
}

bool WsgClient::simple(CommandId id, const std::vector<std::uint8_t>& payload, WsgError& error) {
  return connection_.request(static_cast<std::uint8_t>(id), payload, reply_, error);
}

bool WsgClient::homing(HomingDirection direction, WsgError& error) {
  std::vector<std::uint8_t> payload;
  appendU8(payload, static_cast<std::uint8_t>(direction));
  return simple(CommandId::Homing, payload, error);
}

bool WsgClient::move(double width, double speed, bool stopOnBlock, WsgError& error) {
  if (!checkRange("move width", width, 0.0, limits_.maxWidth, "m", error)) return false;
  if (!checkRange("move speed", speed, 0.0, limits_.maxSpeed, "m/s", error)) return false;
  std::vector<std::uint8_t> payload;
  appendU8(payload, stopOnBlock ? 0x02 : 0x00);  // bit 0 clear: absolute position
  appendFloat(payload, static_cast<float>(width * kMillimetresPerMetre));
  appendFloat(payload, static_cast<float>(speed * kMillimetresPerMetre));
  return simple(CommandId::Move, payload, error);
}

bool WsgClient::stop(WsgError& error) {
  return simple(CommandId::Stop, {}, error);
}

bool WsgClient::fastStop(WsgError& error) {
  return simple(CommandId::FastStop, {}, error);
}

bool WsgClient::acknowledgeFastStop(WsgError& error) {
  return simple(CommandId::AcknowledgeFastStop, {'a', 'c', 'k'}, error);
}

bool WsgClient::grasp(double width, double speed, WsgError& error) {
  if (!checkRange("grasp width", width, 0.0, limits_.maxWidth, "m", error)) return false;
  if (!checkRange("grasp speed", speed, 0.0, limits_.maxSpeed, "m/s", error)) return false;
  std::vector<std::uint8_t> payload;
  appendFloat(payload, static_cast<float>(width * kMillimetresPerMetre));
  appendFloat(payload, static_cast<float>(speed * kMillimetresPerMetre));
  return simple(CommandId::Grasp, payload, error);
}

bool WsgClient::release(double openWidth, double speed, WsgError& error) {
  if (!checkRange("release width", openWidth, 0.0, limits_.maxWidth, "m", error)) return false;
  if (!checkRange("release speed", speed, 0.0, limits_.maxSpeed, "m/s", error)) return false;
  std::vector<std::uint8_t> payload;
  appendFloat(payload, static_cast<float>(openWidth * kMillimetresPerMetre));
  appendFloat(payload, static_cast<float>(speed * kMillimetresPerMetre));
  return simple(CommandId::Release, payload, error);
}

bool WsgClient::setAcceleration(double acceleration, WsgError& error) {
  if (!checkRange("acceleration", acceleration, 0.0, limits_.maxAcceleration, "m/s²", error)) {
    return false;
  }
  std::vector<std::uint8_t> payload;
  appendFloat(payload, static_cast<float>(acceleration * kMillimetresPerMetre));
  return simple(CommandId::SetAcceleration, payload, error);
}

bool WsgClient::acceleration(double& acceleration, WsgError& error) {
  return queryFloat(CommandId::GetAcceleration, {}, kMillimetresPerMetre, acceleration, error);
}

bool WsgClient::setForceLimit(double force, WsgError& error) {
  if (!checkRange("force limit", force, 0.0, limits_.maxForce, "N", error)) return false;
  std::vector<std::uint8_t> payload;
  appendFloat(payload, static_cast<float>(force));
  return simple(CommandId::SetForceLimit, payload, error);
}

bool WsgClient::forceLimit(double& force, WsgError& error) {
  return queryFloat(CommandId::GetForceLimit, {}, 1.0, force, error);
}

bool WsgClient::systemState(std::uint32_t& state, WsgError& error, AutoUpdate update) {
  std::vector<std::uint8_t> payload;
  appendU8(payload, updateFlags(update));
  appendU16(payload, update.periodMs);
  connection_.expectUpdates(static_cast<std::uint8_t>(CommandId::SystemState), update.enabled);
  if (!simple(CommandId::SystemState, payload, error)) return false;
  if (!readU32(reply_.data, 0, state)) {
    error.kind = WsgError::Kind::Malformed;
    error.message = "WSG at " + connection_.address() + ": system state replied without its flags";
    return false;
  }
  return true;
}

bool WsgClient::graspingState(std::uint8_t& state, WsgError& error) {
  std::vector<std::uint8_t> payload;
  appendU8(payload, 0);
  appendU16(payload, 0);
  if (!simple(CommandId::GraspingState, payload, error)) return false;
  if (!readU8(reply_.data, 0, state)) {
    error.kind = WsgError::Kind::Malformed;
    error.message = "WSG at " + connection_.address() + ": grasping state replied without it";
    return false;
  }
  return true;
}

bool WsgClient::queryFloat(CommandId id, const std::vector<std::uint8_t>& payload, double scale,
                           double& value, WsgError& error) {
  if (!simple(id, payload, error)) return false;
  float raw = 0.0F;
  if (!readFloat(reply_.data, 0, raw)) {
    error.kind = WsgError::Kind::Malformed;
    error.message = "WSG at " + connection_.address() + ": " +
                    commandText(static_cast<std::uint8_t>(id)) + " replied without its value";
    return false;
  }
  value = raw / scale;
  return true;
}

bool WsgClient::queryFloat(CommandId id, double scale, double& value, AutoUpdate update,
                           WsgError& error) {
  std::vector<std::uint8_t> payload;
  appendU8(payload, updateFlags(update));
  appendU16(payload, update.periodMs);
  connection_.expectUpdates(static_cast<std::uint8_t>(id), update.enabled);
  return queryFloat(id, payload, scale, value, error);
}

bool WsgClient::openingWidth(double& width, WsgError& error, AutoUpdate update) {
  return queryFloat(CommandId::OpeningWidth, kMillimetresPerMetre, width, update, error);
}

bool WsgClient::fingerSpeed(double& speed, WsgError& error, AutoUpdate update) {
  return queryFloat(CommandId::FingerSpeed, kMillimetresPerMetre, speed, update, error);
}

bool WsgClient::force(double& force, WsgError& error, AutoUpdate update) {
  return queryFloat(CommandId::Force, 1.0, force, update, error);
}

bool WsgClient::latestFloat(CommandId id, double scale, double& value) const {
  std::vector<std::uint8_t> data;
  float raw = 0.0F;
  if (!connection_.latestUpdate(static_cast<std::uint8_t>(id), data) || !readFloat(data, 0, raw)) {
    return false;
  }
  value = raw / scale;
  return true;
}

bool WsgClient::latestOpeningWidth(double& width) const {
  return latestFloat(CommandId::OpeningWidth, kMillimetresPerMetre, width);
}
bool WsgClient::latestFingerSpeed(double& speed) const {
  return latestFloat(CommandId::FingerSpeed, kMillimetresPerMetre, speed);
}
bool WsgClient::latestForce(double& force) const {
  return latestFloat(CommandId::Force, 1.0, force);
}

bool WsgClient::parseFast(const WsgReply& reply, WsgFastState& state, WsgError& error) const {
  std::uint32_t flags = 0;
  float width = 0.0F, speed = 0.0F, force = 0.0F;
  if (!readU32(reply.data, 0, flags) || !readFloat(reply.data, 4, width) ||
      !readFloat(reply.data, 8, speed) || !readFloat(reply.data, 12, force)) {
    error.kind = WsgError::Kind::Malformed;
    error.message = "WSG at " + connection_.address() + ": " + commandText(reply.id) +
                    " replied with " + std::to_string(reply.data.size()) +
                    " data bytes, the fast-mode script sends 16 (state, width, speed, force)";
    return false;
  }
  if (!std::isfinite(width) || !std::isfinite(speed) || !std::isfinite(force)) {
    error.kind = WsgError::Kind::Malformed;
    error.message = "WSG at " + connection_.address() + ": " + commandText(reply.id) +
                    " replied with a non-finite width, speed or force";
    return false;
  }
  state.systemState = flags;
  state.width = width / kMillimetresPerMetre;
  state.speed = speed / kMillimetresPerMetre;
  state.force = force;
  return true;
}

bool WsgClient::fastRead(WsgFastState& state, WsgError& error) {
  if (!simple(CommandId::FastRead, {}, error)) return false;
  return parseFast(reply_, state, error);
}

bool WsgClient::fastSetSpeed(double fingerSpeed, WsgFastState& state, WsgError& error) {
  if (!checkRange("finger speed", fingerSpeed, -limits_.maxSpeed, limits_.maxSpeed, "m/s", error)) {
    return false;
  }
  std::vector<std::uint8_t> payload;
  appendFloat(payload, static_cast<float>(fingerSpeed * kMillimetresPerMetre));
  if (!simple(CommandId::FastSetSpeed, payload, error)) return false;
  return parseFast(reply_, state, error);
}

}  // namespace handover::drivers::wsg
