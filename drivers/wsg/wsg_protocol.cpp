// WSG framing, checksum, names and payload fields (wsg_protocol.hpp).
#include "drivers/wsg/wsg_protocol.hpp"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstring>

namespace handover::drivers::wsg {
namespace {

// T[i]: the byte i shifted through the CCITT polynomial 0x1021, most significant bit first.
constexpr std::array<std::uint16_t, 256> makeChecksumTable() {
  std::array<std::uint16_t, 256> table{};
  for (unsigned i = 0; i < 256; ++i) {
    unsigned remainder = i << 8;
    for (int bit = 0; bit < 8; ++bit) {
      remainder = (remainder & 0x8000u) ? (remainder << 1) ^ 0x1021u : remainder << 1;
    }
    table[i] = static_cast<std::uint16_t>(remainder & 0xFFFFu);
  }
  return table;
}
constexpr std::array<std::uint16_t, 256> kChecksumTable = makeChecksumTable();
static_assert(kChecksumTable[1] == 0x1021 && kChecksumTable[255] == 0x1EF0);

struct StatusEntry {
  const char* name;
  const char* meaning;
};
constexpr std::array<StatusEntry, kStatusCount> kStatuses{{
    {"E_SUCCESS", "no error"},
    {"E_NOT_AVAILABLE", "device, service or data not available"},
    {"E_NO_SENSOR", "no sensor connected"},
    {"E_NOT_INITIALIZED", "the device is not initialised"},
    {"E_ALREADY_RUNNING", "the service is already running"},
    {"E_FEATURE_NOT_SUPPORTED", "feature not supported"},
    {"E_INCONSISTENT_DATA", "parameters that depend on each other do not match"},
    {"E_TIMEOUT", "timeout on the gripper"},
    {"E_READ_ERROR", "error reading from a device"},
    {"E_WRITE_ERROR", "error writing to a device"},
    {"E_INSUFFICIENT_RESOURCES", "no memory left on the gripper"},
    {"E_CHECKSUM_ERROR", "the gripper received a packet with a wrong checksum"},
    {"E_NO_PARAM_EXPECTED", "the command takes no parameters"},
    {"E_NOT_ENOUGH_PARAMS", "too few parameters"},
    {"E_CMD_UNKNOWN", "unknown command (is the fast-mode script running?)"},
    {"E_CMD_FORMAT_ERROR", "malformed command"},
    {"E_ACCESS_DENIED", "access denied (fast stop active, or another client controls it)"},
    {"E_ALREADY_OPEN", "the interface is already open"},
    {"E_CMD_FAILED", "the command failed"},
    {"E_CMD_ABORTED", "the command was aborted"},
    {"E_INVALID_HANDLE", "invalid handle"},
    {"E_NOT_FOUND", "not found"},
    {"E_NOT_OPEN", "not open"},
    {"E_IO_ERROR", "input/output error"},
    {"E_INVALID_PARAMETER", "invalid parameter"},
    {"E_INDEX_OUT_OF_BOUNDS", "index out of bounds"},
    {"E_CMD_PENDING", "command pending: the final reply follows"},
    {"E_OVERRUN", "data overrun"},
    {"E_RANGE_ERROR", "a value is out of range"},
    {"E_AXIS_BLOCKED", "the axis is blocked"},
    {"E_FILE_EXISTS", "the file exists"},
}};

}  // namespace

const char* commandName(std::uint8_t id) {
  switch (static_cast<CommandId>(id)) {
    case CommandId::Homing:
      return "homing";
    case CommandId::Move:
      return "move";
    case CommandId::Stop:
      return "stop";
    case CommandId::FastStop:
      return "fast stop";
    case CommandId::AcknowledgeFastStop:
      return "acknowledge fast stop";
    case CommandId::Grasp:
      return "grasp";
    case CommandId::Release:
      return "release";
    case CommandId::SetAcceleration:
      return "set acceleration";
    case CommandId::GetAcceleration:
      return "get acceleration";
    case CommandId::SetForceLimit:
      return "set force limit";
    case CommandId::GetForceLimit:
      return "get force limit";
    case CommandId::SystemState:
      return "system state";
    case CommandId::GraspingState:
      return "grasping state";
    case CommandId::OpeningWidth:
      return "opening width";
    case CommandId::FingerSpeed:
      return "finger speed";
    case CommandId::Force:
      return "force";
    case CommandId::FastRead:
      return "fast-mode read";
    case CommandId::FastSetSpeed:
      return "fast-mode set speed";
  }
  return "unknown command";
}

std::string commandText(std::uint8_t id) {
  char text[64];
  std::snprintf(text, sizeof text, "0x%02X (%s)", id, commandName(id));
  return text;
}

std::string statusName(std::uint16_t code) {
  if (code < kStatusCount) return kStatuses[code].name;
  char text[40];
  std::snprintf(text, sizeof text, "unknown status 0x%04X", code);
  return text;
}

const char* statusMeaning(std::uint16_t code) {
  return code < kStatusCount ? kStatuses[code].meaning : "not a status of the command set";
}

std::string systemFaultText(std::uint32_t state) {
  static constexpr std::array<std::pair<std::uint32_t, const char*>, 6> kFaults{{
      {kStateFastStop, "fast stop"},
      {kStateTemperatureFault, "temperature fault"},
      {kStatePowerFault, "power fault"},
      {kStateCurrentFault, "current fault"},
      {kStateFingerFault, "finger fault"},
      {kStateScriptFailure, "script failure"},
  }};
  std::string text;
  for (const auto& [bit, name] : kFaults) {
    if ((state & bit) == 0) continue;
    if (!text.empty()) text += ", ";
    text += name;
  }
  return text;
}

std::uint16_t checksum(std::span<const std::uint8_t> bytes, std::uint16_t initial) {
  std::uint16_t crc = initial;
  for (const std::uint8_t byte : bytes) {
    crc = static_cast<std::uint16_t>(kChecksumTable[(crc ^ byte) & 0xFFu] ^ (crc >> 8));
  }
  return crc;
}

std::vector<std::uint8_t> encodePacket(std::uint8_t id, std::span<const std::uint8_t> payload) {
  std::vector<std::uint8_t> packet;
  packet.reserve(kHeaderLength + payload.size() + kChecksumLength);
  packet.insert(packet.end(), kPreambleLength, kPreambleByte);
  packet.push_back(id);
  appendU16(packet, static_cast<std::uint16_t>(payload.size()));
  packet.insert(packet.end(), payload.begin(), payload.end());
  appendU16(packet, checksum(packet));
  return packet;
}

void PacketReader::feed(std::span<const std::uint8_t> bytes) {
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

void PacketReader::clear() {
  buffer_.clear();
  lastError_.clear();
}

PacketReader::Result PacketReader::next(Packet& packet) {
  // Skip to the first preamble.
  const auto isPreamble = [this](std::size_t at) {
    return at + kPreambleLength <= buffer_.size() &&
           std::all_of(buffer_.begin() + static_cast<std::ptrdiff_t>(at),
                       buffer_.begin() + static_cast<std::ptrdiff_t>(at + kPreambleLength),
                       [](std::uint8_t b) { return b == kPreambleByte; });
  };
  std::size_t start = 0;
  while (start + kPreambleLength <= buffer_.size() && !isPreamble(start)) ++start;
  // In a run of more than three 0xAA the preamble is the last three (no command id is 0xAA).
  while (isPreamble(start) && start + kPreambleLength < buffer_.size() &&
         buffer_[start + kPreambleLength] == kPreambleByte) {
    ++start;
  }
  if (start > 0) {
    skipped_ += start;
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start));
  }
  if (buffer_.size() < kHeaderLength) return Result::NeedMore;
  const std::uint8_t id = buffer_[kPreambleLength];
  const std::uint16_t length = static_cast<std::uint16_t>(buffer_[kPreambleLength + 1] |
                                                          (buffer_[kPreambleLength + 2] << 8));
  if (length > kMaxPayloadLength) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "packet %s announces %u payload bytes (at most %zu accepted): dropped",
                  commandText(id).c_str(), static_cast<unsigned>(length), kMaxPayloadLength);
    lastError_ = text;
    buffer_.erase(buffer_.begin(), buffer_.begin() + 1);  // resynchronise after this preamble
    return Result::LengthError;
  }
  const std::size_t total = kHeaderLength + length + kChecksumLength;
  if (buffer_.size() < total) return Result::NeedMore;
  const std::span<const std::uint8_t> body(buffer_.data(), kHeaderLength + length);
  const std::uint16_t expected = checksum(body);
  const std::uint16_t received = static_cast<std::uint16_t>(
      buffer_[kHeaderLength + length] | (buffer_[kHeaderLength + length + 1] << 8));
  if (expected != received) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "packet %s with %u payload bytes has checksum 0x%04X, expected 0x%04X: dropped",
                  commandText(id).c_str(), static_cast<unsigned>(length), received, expected);
    lastError_ = text;
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(total));
    return Result::ChecksumError;
  }
  packet.id = id;
  packet.payload.assign(buffer_.begin() + kHeaderLength,
                        buffer_.begin() + static_cast<std::ptrdiff_t>(kHeaderLength + length));
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(total));
  return Result::Packet;
}

void appendU8(std::vector<std::uint8_t>& out, std::uint8_t value) {
  out.push_back(value);
}

void appendU16(std::vector<std::uint8_t>& out, std::uint16_t value) {
  out.push_back(static_cast<std::uint8_t>(value & 0xFFu));
  out.push_back(static_cast<std::uint8_t>(value >> 8));
}

void appendU32(std::vector<std::uint8_t>& out, std::uint32_t value) {
  for (int shift = 0; shift < 32; shift += 8) {
    out.push_back(static_cast<std::uint8_t>((value >> shift) & 0xFFu));
  }
}

void appendFloat(std::vector<std::uint8_t>& out, float value) {
  appendU32(out, std::bit_cast<std::uint32_t>(value));
}

bool readU8(std::span<const std::uint8_t> in, std::size_t offset, std::uint8_t& value) {
  if (offset + 1 > in.size()) return false;
  value = in[offset];
  return true;
}

bool readU16(std::span<const std::uint8_t> in, std::size_t offset, std::uint16_t& value) {
  if (offset + 2 > in.size()) return false;
  value = static_cast<std::uint16_t>(in[offset] | (in[offset + 1] << 8));
  return true;
}

bool readU32(std::span<const std::uint8_t> in, std::size_t offset, std::uint32_t& value) {
  if (offset + 4 > in.size()) return false;
  std::uint32_t result = 0;
  for (int i = 3; i >= 0; --i) result = (result << 8) | in[offset + static_cast<std::size_t>(i)];
  value = result;
  return true;
}

bool readFloat(std::span<const std::uint8_t> in, std::size_t offset, float& value) {
  std::uint32_t bits = 0;
  if (!readU32(in, offset, bits)) return false;
  value = std::bit_cast<float>(bits);
  return true;
}

}  // namespace handover::drivers::wsg
