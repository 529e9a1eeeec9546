// The Weiss WSG-50 / WSG-32 binary protocol (command-set reference;
// docs/protocols.md): packet framing, the CRC-16, command ids, status codes with
// their names, and the little-endian payload fields. Pure functions and a streaming packet reader;
// no sockets (wsg_connection.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace handover::drivers::wsg {

inline constexpr std::uint8_t kPreambleByte = 0xAA;
inline constexpr std::size_t kPreambleLength = 3;
inline constexpr std::size_t kHeaderLength = kPreambleLength + 1 + 2;  // preamble, id, length
inline constexpr std::size_t kChecksumLength = 2;
// Longest payload we accept from a peer; the replies of the commands we send are a few bytes.
inline constexpr std::size_t kMaxPayloadLength = 1024;
inline constexpr std::uint16_t kDefaultPort = 1000;

// Command ids of the command set we use, and the two of our gripper-side fast-mode script
// (resources/hardware/wsg_fast_mode.lua).
enum class CommandId : std::uint8_t {
  Homing = 0x20,
  Move = 0x21,  // pre-position the fingers
  Stop = 0x22,
  FastStop = 0x23,
  AcknowledgeFastStop = 0x24,
  Grasp = 0x25,
  Release = 0x26,
  SetAcceleration = 0x30,
  GetAcceleration = 0x31,
  SetForceLimit = 0x32,
  GetForceLimit = 0x33,
  SystemState = 0x40,
  GraspingState = 0x41,
  OpeningWidth = 0x43,
  FingerSpeed = 0x44,
  Force = 0x45,
  FastRead = 0xB0,      // ours: reply status, system state, width, speed, force
  FastSetSpeed = 0xB2,  // ours: finger speed (float mm/s, + opens), reply as FastRead
};
const char* commandName(std::uint8_t id);

// Status codes, in the order of the command-set reference (a reply's first two bytes).
enum class Status : std::uint16_t {
  Success = 0,
  NotAvailable,
  NoSensor,
  NotInitialized,
  AlreadyRunning,
  FeatureNotSupported,
  InconsistentData,
  Timeout,
  ReadError,
  WriteError,
  InsufficientResources,
  ChecksumError,
  NoParamExpected,
  NotEnoughParams,
  CommandUnknown,
  CommandFormatError,
  AccessDenied,
  AlreadyOpen,
  CommandFailed,
  CommandAborted,
  InvalidHandle,
  NotFound,
  NotOpen,
  IoError,
  InvalidParameter,
  IndexOutOfBounds,
  CommandPending,
  Overrun,
  RangeError,
  AxisBlocked,
  FileExists,
};
inline constexpr std::uint16_t kStatusCount = 31;
// "E_CMD_PENDING"; "unknown status 0x0042" past the table.
std::string statusName(std::uint16_t code);
// What the status means, for messages ("command pending: the final reply follows").
const char* statusMeaning(std::uint16_t code);

// Bits of the system state (command 0x40, and our fast read).
enum SystemStateFlag : std::uint32_t {
  kStateReferenced = 1u << 0,
  kStateMoving = 1u << 1,
  kStateBlockedMinus = 1u << 2,
  kStateBlockedPlus = 1u << 3,
  kStateAxisStopped = 1u << 6,
  kStateTargetReached = 1u << 7,
  kStateFastStop = 1u << 12,
  kStateTemperatureWarning = 1u << 13,
  kStateTemperatureFault = 1u << 14,
  kStatePowerFault = 1u << 15,
  kStateCurrentFault = 1u << 16,
  kStateFingerFault = 1u << 17,
  kStateCommandFailure = 1u << 18,
  kStateScriptRunning = 1u << 19,
  kStateScriptFailure = 1u << 20,
};
// The fault bits among them: any of these set means the gripper cannot be trusted to act.
inline constexpr std::uint32_t kStateFaultMask = kStateFastStop | kStateTemperatureFault |
                                                 kStatePowerFault | kStateCurrentFault |
                                                 kStateFingerFault | kStateScriptFailure;
// "fast stop, power fault" for the set fault bits; "" when none.
std::string systemFaultText(std::uint32_t state);

// CRC-16 of the WSG: the CCITT polynomial 0x1021 table, updated as
// crc = T[(crc ^ byte) & 0xFF] ^ (crc >> 8), initial value 0xFFFF, over preamble, id, length and
// payload; sent little endian. Over a whole packet including its checksum it is 0.
std::uint16_t checksum(std::span<const std::uint8_t> bytes, std::uint16_t initial = 0xFFFF);

// A whole packet: preamble, id, payload length, payload, checksum.
std::vector<std::uint8_t> encodePacket(std::uint8_t id, std::span<const std::uint8_t> payload);

struct Packet {
  std::uint8_t id = 0;
  std::vector<std::uint8_t> payload;
};

// Reassembles packets from a byte stream (TCP gives arbitrary pieces). Bytes before a preamble
// are skipped (counted); a checksum mismatch or an over-long length drops that packet and is
// reported, and the reader resynchronises on the next preamble.
class PacketReader {
 public:
  enum class Result : std::uint8_t { NeedMore, Packet, ChecksumError, LengthError };

  void feed(std::span<const std::uint8_t> bytes);
  // The next complete packet (Packet), or an error for a dropped one, or NeedMore.
  Result next(Packet& packet);
  // What the last error was, in words (ids, lengths, the two checksums).
  const std::string& lastError() const { return lastError_; }
  std::size_t skippedBytes() const { return skipped_; }
  void clear();

 private:
  std::vector<std::uint8_t> buffer_;
  std::size_t skipped_ = 0;
  std::string lastError_;
};

// Little-endian payload fields.
void appendU8(std::vector<std::uint8_t>& out, std::uint8_t value);
void appendU16(std::vector<std::uint8_t>& out, std::uint16_t value);
void appendU32(std::vector<std::uint8_t>& out, std::uint32_t value);
void appendFloat(std::vector<std::uint8_t>& out, float value);
// Read at `offset`; false when the payload is too short (the value is left untouched).
bool readU8(std::span<const std::uint8_t> in, std::size_t offset, std::uint8_t& value);
bool readU16(std::span<const std::uint8_t> in, std::size_t offset, std::uint16_t& value);
bool readU32(std::span<const std::uint8_t> in, std::size_t offset, std::uint32_t& value);
bool readFloat(std::span<const std::uint8_t> in, std::size_t offset, float& value);

// "0x25 (grasp)" for messages.
std::string commandText(std::uint8_t id);

}  // namespace handover::drivers::wsg
