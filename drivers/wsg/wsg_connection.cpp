// TCP link to a WSG: non-blocking socket, poll() for every timeout (wsg_connection.hpp).
#include "drivers/wsg/wsg_connection.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace handover::drivers::wsg {
namespace {

double steadyNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int remainingMilliseconds(double deadline) {
  const double left = deadline - steadyNow();
  if (left <= 0.0) return 0;
  return static_cast<int>(std::ceil(left * 1000.0));
}

std::string systemError(int code) {
  return std::strerror(code);
}

}  // namespace

const char* errorKindName(WsgError::Kind kind) {
  switch (kind) {
    case WsgError::Kind::None:
      return "none";
    case WsgError::Kind::ConnectFailed:
      return "connect failed";
    case WsgError::Kind::Disconnected:
      return "disconnected";
    case WsgError::Kind::Timeout:
      return "timeout";
    case WsgError::Kind::Checksum:
      return "checksum error";
    case WsgError::Kind::UnexpectedReply:
      return "unexpected reply";
    case WsgError::Kind::Status:
      return "error status";
    case WsgError::Kind::Malformed:
      return "malformed reply";
    case WsgError::Kind::NotSent:
      return "not sent";
  }
  return "unknown";
}

WsgConnection::WsgConnection(WsgConnectionOptions options) : options_(std::move(options)) {}

WsgConnection::~WsgConnection() {
  close();
}

std::string WsgConnection::address() const {
  return options_.host + ":" + std::to_string(options_.port);
}

void WsgConnection::fail(WsgError& error, WsgError::Kind kind, std::string message) {
  error.kind = kind;
  error.status = 0;
  error.message = "WSG at " + address() + ": " + std::move(message);
}

bool WsgConnection::connect(WsgError& error) {
  close();
  error = WsgError{};
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string port = std::to_string(options_.port);
  const int resolved = ::getaddrinfo(options_.host.c_str(), port.c_str(), &hints, &found);
  if (resolved != 0) {
    fail(error, WsgError::Kind::ConnectFailed,
         std::string("cannot resolve the address (") + ::gai_strerror(resolved) + ")");
    return false;
  }
  std::string lastProblem = "no address";
  for (addrinfo* candidate = found; candidate != nullptr; candidate = candidate->ai_next) {
    const int fd =
        ::socket(candidate->ai_family, candidate->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC,
                 candidate->ai_protocol);
    if (fd < 0) {
      lastProblem = systemError(errno);
      continue;
    }
    int result = ::connect(fd, candidate->ai_addr, candidate->ai_addrlen);
    if (result != 0 && errno == EINPROGRESS) {
      pollfd waiting{fd, POLLOUT, 0};
      const int ready = ::poll(&waiting, 1, static_cast<int>(options_.connectTimeout * 1000.0));
      if (ready == 1) {
        int code = 0;
        socklen_t size = sizeof code;
        ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &code, &size);
        result = code == 0 ? 0 : -1;
        if (code != 0) lastProblem = systemError(code);
      } else {
        lastProblem = ready == 0 ? "no answer within the connect timeout" : systemError(errno);
        result = -1;
      }
    } else if (result != 0) {
      lastProblem = systemError(errno);
    }
    if (result == 0) {
      const int noDelay = 1;  // a 50 Hz request/reply loop: no Nagle delay
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &noDelay, sizeof noDelay);
      socket_ = fd;
      break;
    }
    ::close(fd);
  }
  ::freeaddrinfo(found);
  if (socket_ < 0) {
    fail(error, WsgError::Kind::ConnectFailed, "cannot connect (" + lastProblem + ")");
    return false;
  }
  reader_.clear();
  haveUpdate_.fill(false);
  return true;
}

void WsgConnection::close() {
  if (socket_ >= 0) ::close(socket_);
  socket_ = -1;
}

void WsgConnection::expectUpdates(std::uint8_t id, bool expected) {
  updateIds_[id] = expected;
}

bool WsgConnection::latestUpdate(std::uint8_t id, std::vector<std::uint8_t>& data) const {
  if (!haveUpdate_[id]) return false;
  data = updates_[id];
  return true;
}

bool WsgConnection::sendAll(std::span<const std::uint8_t> bytes, WsgError& error) {
  std::size_t sent = 0;
  const double deadline = steadyNow() + options_.replyTimeout;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(socket_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd waiting{socket_, POLLOUT, 0};
      if (::poll(&waiting, 1, remainingMilliseconds(deadline)) == 1) continue;
      fail(error, WsgError::Kind::Timeout, "the link accepts no data (send timeout)");
      close();
      return false;
    }
    if (n < 0 && errno == EINTR) continue;
    fail(error, WsgError::Kind::Disconnected, "send failed (" + systemError(errno) + ")");
    close();
    return false;
  }
  return true;
}

WsgConnection::Wait WsgConnection::readPacket(double deadline, Packet& packet, WsgError& error) {
  std::array<std::uint8_t, 512> chunk{};
  while (true) {
    switch (reader_.next(packet)) {
      case PacketReader::Result::Packet:
        return Wait::Packet;
      case PacketReader::Result::ChecksumError:
        ++checksumErrors_;
        fail(error, WsgError::Kind::Checksum, reader_.lastError());
        return Wait::Failed;
      case PacketReader::Result::LengthError:
        fail(error, WsgError::Kind::Malformed, reader_.lastError());
        return Wait::Failed;
      case PacketReader::Result::NeedMore:
        break;
    }
    pollfd waiting{socket_, POLLIN, 0};
    const int ready = ::poll(&waiting, 1, remainingMilliseconds(deadline));
    if (ready == 0) return Wait::Timeout;
    if (ready < 0) {
      if (errno == EINTR) continue;
      fail(error, WsgError::Kind::Disconnected, "poll failed (" + systemError(errno) + ")");
      close();
      return Wait::Failed;
    }
    const ssize_t n = ::recv(socket_, chunk.data(), chunk.size(), 0);
    if (n > 0) {
      reader_.feed(std::span<const std::uint8_t>(chunk.data(), static_cast<std::size_t>(n)));
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) continue;
    fail(error, WsgError::Kind::Disconnected,
         n == 0 ? "the gripper closed the connection"
                : "receive failed (" + systemError(errno) + ")");
    close();
    return Wait::Failed;
  }
}

bool WsgConnection::request(std::uint8_t id, std::span<const std::uint8_t> payload, WsgReply& reply,
                            WsgError& error, double timeout) {
  error = WsgError{};
  if (!isConnected()) {
    fail(error, WsgError::Kind::NotSent, commandText(id) + " not sent: not connected");
    return false;
  }
  const std::vector<std::uint8_t> packet = encodePacket(id, payload);
  if (!sendAll(packet, error)) return false;
  double waited = timeout >= 0.0 ? timeout : options_.replyTimeout;
  double deadline = steadyNow() + waited;
  Packet received;
  while (true) {
    const Wait wait = readPacket(deadline, received, error);
    if (wait == Wait::Timeout) {
      char text[96];
      std::snprintf(text, sizeof text, " within %.2f s", waited);
      fail(error, WsgError::Kind::Timeout, "no reply to " + commandText(id) + text);
      close();  // a late reply would be taken for the next command's: start a fresh link
      return false;
    }
    if (wait == Wait::Failed) return false;
    std::uint16_t status = 0;
    if (!readU16(received.payload, 0, status)) {
      fail(error, WsgError::Kind::Malformed,
           "reply " + commandText(received.id) + " has no status (" +
               std::to_string(received.payload.size()) + " payload bytes)");
      return false;
    }
    if (received.id != id) {
      if (updateIds_[received.id]) {
        updates_[received.id].assign(received.payload.begin() + 2, received.payload.end());
        haveUpdate_[received.id] = true;
        continue;
      }
      fail(error, WsgError::Kind::UnexpectedReply,
           "reply " + commandText(received.id) + " while waiting for " + commandText(id));
      return false;
    }
    if (status == static_cast<std::uint16_t>(Status::CommandPending)) {
      waited = options_.pendingTimeout;
      deadline = steadyNow() + waited;
      continue;
    }
    reply.id = received.id;
    reply.status = status;
    reply.data.assign(received.payload.begin() + 2, received.payload.end());
    if (status != static_cast<std::uint16_t>(Status::Success)) {
      fail(
          error, WsgError::Kind::Status,
          commandText(id) + " answered " + statusName(status) + " (" + statusMeaning(status) + ")");
      error.status = status;
      return false;
    }
    return true;
  }
}

bool WsgConnection::poll(double timeout, WsgError& error) {
  error = WsgError{};
  if (!isConnected()) {
    fail(error, WsgError::Kind::NotSent, "not connected");
    return false;
  }
  const double deadline = steadyNow() + timeout;
  Packet received;
  while (true) {
    const Wait wait = readPacket(deadline, received, error);
    if (wait == Wait::Timeout) return true;
    if (wait == Wait::Failed) return false;
    std::uint16_t status = 0;
    if (!readU16(received.payload, 0, status) || !updateIds_[received.id]) {
      fail(error, WsgError::Kind::UnexpectedReply,
           "packet " + commandText(received.id) + " arrived unasked");
      return false;
    }
    updates_[received.id].assign(received.payload.begin() + 2, received.payload.end());
    haveUpdate_[received.id] = true;
  }
}

}  // namespace handover::drivers::wsg
