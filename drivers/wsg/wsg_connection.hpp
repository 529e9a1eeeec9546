// One TCP link to a WSG gripper: connect with a timeout, send a command, wait for its reply
// (through E_CMD_PENDING), keep the automatic-update packets the gripper streams, and turn every
// way it can go wrong into a WsgError with a message. Used from a driver thread, never from the
// worker's tick (it blocks up to its timeouts).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "drivers/wsg/wsg_protocol.hpp"

namespace handover::drivers::wsg {

struct WsgError {
  enum class Kind : std::uint8_t {
    None,
    ConnectFailed,    // no connection (refused, unreachable, timeout while connecting)
    Disconnected,     // the peer closed the link or a socket error broke it
    Timeout,          // no (final) reply within the timeout
    Checksum,         // a reply arrived with a wrong checksum
    UnexpectedReply,  // a packet with another id than the command's (and not an update stream)
    Status,           // the gripper answered with an error status (status holds it)
    Malformed,        // a reply too short for its command
    NotSent,          // refused on the host: not connected, non-finite or out-of-limit value
  };
  Kind kind = Kind::None;
  std::uint16_t status = 0;  // the WSG status code for Kind::Status
  std::string message;

  bool ok() const { return kind == Kind::None; }
};
const char* errorKindName(WsgError::Kind kind);

struct WsgReply {
  std::uint8_t id = 0;
  std::uint16_t status = 0;
  std::vector<std::uint8_t> data;  // the payload after the status
};

struct WsgConnectionOptions {
  std::string host = "192.168.1.20";  // the WSG's factory address
  std::uint16_t port = kDefaultPort;
  double connectTimeout = 1.0;   // s
  double replyTimeout = 0.5;     // s, for the first reply to a command
  double pendingTimeout = 20.0;  // s, for the final reply after E_CMD_PENDING (homing, grasp)
};

class WsgConnection {
 public:
  explicit WsgConnection(WsgConnectionOptions options);
  ~WsgConnection();
  WsgConnection(const WsgConnection&) = delete;
  WsgConnection& operator=(const WsgConnection&) = delete;

  const WsgConnectionOptions& options() const { return options_; }
  std::string address() const;  // "host:port"

  bool connect(WsgError& error);
  void close();
  bool isConnected() const { return socket_ >= 0; }

  // Sends the command and waits for its final reply with status E_SUCCESS. Any other status,
  // a timeout, a broken link, a bad checksum or an unexpected id is an error; a broken link
  // closes the connection (connect() again). timeout < 0: the options' reply timeout.
  bool request(std::uint8_t id, std::span<const std::uint8_t> payload, WsgReply& reply,
               WsgError& error, double timeout = -1.0);

  // The gripper streams packets of these ids after an automatic-update request (0x40–0x45):
  // they are kept as the newest value of that id instead of counting as unexpected.
  void expectUpdates(std::uint8_t id, bool expected);
  // The newest streamed payload (after the status) for that id; false when none arrived.
  bool latestUpdate(std::uint8_t id, std::vector<std::uint8_t>& data) const;
  // Reads whatever arrived without sending anything (update streams), waiting up to `timeout`.
  bool poll(double timeout, WsgError& error);

  std::uint64_t checksumErrors() const { return checksumErrors_; }
  std::uint64_t bytesSkipped() const { return reader_.skippedBytes(); }

 private:
  // Waits for the next packet or error, up to the deadline (steady clock seconds).
  enum class Wait : std::uint8_t { Packet, Timeout, Failed };
  Wait readPacket(double deadline, Packet& packet, WsgError& error);
  bool sendAll(std::span<const std::uint8_t> bytes, WsgError& error);
  void fail(WsgError& error, WsgError::Kind kind, std::string message);

  WsgConnectionOptions options_;
  int socket_ = -1;
  PacketReader reader_;
  std::array<bool, 256> updateIds_{};
  std::array<std::vector<std::uint8_t>, 256> updates_{};
  std::array<bool, 256> haveUpdate_{};
  std::uint64_t checksumErrors_ = 0;
};

}  // namespace handover::drivers::wsg
