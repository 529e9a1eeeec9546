// The stand-in WSG gripper's protocol side (wsg_peer.cpp, world_peer.cpp): its own framing and
// bit-by-bit checksum (sharing no code with drivers/wsg), the command set and our fast-mode
// script's two commands, the misbehaviours on request, over a finger axis that squeezes a
// springy object — or, in a subclass, whatever step() and force() make of it.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <map>
#include <string>
#include <vector>

namespace wsg_peer {

using Bytes = std::vector<std::uint8_t>;

// The WSG checksum, bit by bit: the table entry of (crc ^ byte) & 0xFF is that byte shifted
// through x^16 + x^12 + x^5 + 1 most significant bit first; then xor with crc >> 8.
inline std::uint16_t peerChecksum(const std::uint8_t* data, std::size_t size) {
  std::uint16_t crc = 0xFFFF;
  for (std::size_t i = 0; i < size; ++i) {
    unsigned entry = static_cast<unsigned>((crc ^ data[i]) & 0xFF) << 8;
    for (int bit = 0; bit < 8; ++bit) entry = (entry & 0x8000) ? (entry << 1) ^ 0x1021 : entry << 1;
    crc = static_cast<std::uint16_t>((entry & 0xFFFF) ^ (crc >> 8));
  }
  return crc;
}

inline double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

inline float floatAt(const Bytes& payload, std::size_t offset) {
  if (offset + 4 > payload.size()) return std::nanf("");
  std::uint32_t bits = 0;
  for (int i = 3; i >= 0; --i) bits = (bits << 8) | payload[offset + static_cast<std::size_t>(i)];
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

inline void putFloat(Bytes& out, float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
}

inline void putU32(Bytes& out, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}

struct Options {
  int port = 0;
  double objectWidth = 50.0;     // mm, 0: nothing between the fingers
  double objectStiffness = 2.0;  // N/mm
  long badChecksumAfter = -1, delayAfter = 0, silentAfter = -1, disconnectAfter = -1,
       wrongIdAfter = -1;
  double delaySeconds = 0.0;
  std::map<int, int> statusFor;  // command id → status code to answer
  bool script = true;
};

// The simulated gripper: one finger axis (width w in mm) and a spring object.
struct Axis {
  double width = 80.0, speed = 0.0;  // mm, mm/s (+ opens)
  double target = 80.0;
  bool positioning = false;  // a move/grasp/release/homing in progress
  double forceLimit = 40.0, acceleration = 200.0;
  bool referenced = false, fastStop = false, blocked = false;
  double lastSpeedCommand = -1.0;  // time of the last fast-mode speed, for the watchdog
  bool speedMode = false;
};

struct Pending {
  std::uint8_t id;
  int kind;  // 0 move/release/homing: target reached; 1 grasp: force reached
};

class Peer {
 public:
  explicit Peer(Options options) : options_(std::move(options)) {}
  virtual ~Peer() = default;

  // The finger axis's grip force (N): the spring object's here; a subclass may take it from
  // elsewhere (world_peer.cpp: the simulated world).
  virtual double force() const {
    if (options_.objectWidth <= 0.0) return 0.0;
    return options_.objectStiffness * std::max(0.0, options_.objectWidth - axis_.width);
  }

  // Advances the finger axis by dt s of wall time (a subclass may move it elsewhere).
  virtual void step(double dt) {
    if (axis_.speedMode && now() - axis_.lastSpeedCommand > 0.2) {
      axis_.speed = 0.0;  // the script's watchdog: the host fell silent, hold the width
      axis_.speedMode = false;
    }
    double speed = axis_.speed;
    if (axis_.positioning) {
      const double left = axis_.target - axis_.width;
      speed = std::copysign(std::min(std::abs(axis_.speed), std::abs(left) / dt), left);
    }
    const bool closingBlocked = speed < 0.0 && force() >= axis_.forceLimit;
    axis_.blocked = closingBlocked;
    if (!closingBlocked && !axis_.fastStop) axis_.width += speed * dt;
    axis_.width = std::clamp(axis_.width, 0.0, 110.0);
  }

  std::uint32_t systemState() const {
    std::uint32_t state = 0;
    if (axis_.referenced) state |= 1u << 0;
    if (std::abs(axis_.speed) > 0.0 && !axis_.blocked) state |= 1u << 1;
    if (axis_.blocked) state |= 1u << 2;
    if (axis_.fastStop) state |= 1u << 12;
    if (options_.script) state |= 1u << 19;
    return state;
  }

  // Binds the listening socket (the options' port; 0: any free one) and returns its port.
  std::uint16_t listen() {
    listener_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    const int yes = 1;
    ::setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = htons(static_cast<std::uint16_t>(options_.port));
    if (::bind(listener_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
        ::listen(listener_, 4) != 0) {
      std::fprintf(stderr, "wsg-peer: cannot listen on port %d: %s\n", options_.port,
                   std::strerror(errno));
      std::exit(2);
    }
    socklen_t size = sizeof address;
    ::getsockname(listener_, reinterpret_cast<sockaddr*>(&address), &size);
    return ntohs(address.sin_port);
  }

  // Serves one connection after the other, for ever.
  [[noreturn]] void serveForever() {
    while (true) {
      const int client = ::accept(listener_, nullptr, nullptr);
      if (client < 0) continue;
      const int noDelay = 1;
      ::setsockopt(client, IPPROTO_TCP, TCP_NODELAY, &noDelay, sizeof noDelay);
      serve(client);
      ::close(client);
    }
  }

  [[noreturn]] void run() {
    const std::uint16_t port = listen();
    std::printf("wsg-peer listening on 127.0.0.1:%d\n", port);
    std::fflush(stdout);
    serveForever();
  }

 protected:
  void serve(int client) {
    Bytes input;
    long requests = 0;
    std::deque<std::pair<double, Bytes>> outgoing;  // due time, packet
    double last = now();
    while (true) {
      const double t = now();
      step(t - last);
      last = t;
      finishPending(outgoing, requests);
      while (!outgoing.empty() && outgoing.front().first <= t) {
        const Bytes& packet = outgoing.front().second;
        if (::send(client, packet.data(), packet.size(), MSG_NOSIGNAL) < 0) return;
        outgoing.pop_front();
      }
      pollfd waiting{client, POLLIN, 0};
      if (::poll(&waiting, 1, 1) <= 0) continue;
      std::uint8_t chunk[512];
      const ssize_t n = ::recv(client, chunk, sizeof chunk, 0);
      if (n <= 0) return;
      input.insert(input.end(), chunk, chunk + n);
      while (true) {
        const auto start = std::search_n(input.begin(), input.end(), 3, std::uint8_t{0xAA});
        input.erase(input.begin(), start);
        if (input.size() < 6) break;
        const std::size_t length = input[4] | (input[5] << 8);
        if (input.size() < 6 + length + 2) break;
        const Bytes packet(input.begin(), input.begin() + static_cast<long>(6 + length + 2));
        input.erase(input.begin(), input.begin() + static_cast<long>(packet.size()));
        if (peerChecksum(packet.data(), packet.size()) != 0) {
          ++checksumErrorsReceived_;
          queue(outgoing, packet[3], 11, {}, requests);  // E_CHECKSUM_ERROR
          continue;
        }
        ++requests;
        ++requestsTotal_;
        if (options_.disconnectAfter >= 0 && requests > options_.disconnectAfter) return;
        if (options_.silentAfter >= 0 && requests > options_.silentAfter) continue;
        handle(packet[3], Bytes(packet.begin() + 6, packet.end() - 2), outgoing, requests);
      }
    }
  }

  void queue(std::deque<std::pair<double, Bytes>>& outgoing, std::uint8_t id, int status,
             const Bytes& data, long requests) {
    Bytes packet{0xAA, 0xAA, 0xAA};
    const bool wrongId = options_.wrongIdAfter >= 0 && requests > options_.wrongIdAfter;
    packet.push_back(static_cast<std::uint8_t>(wrongId ? id + 1 : id));
    const std::size_t length = 2 + data.size();
    packet.push_back(static_cast<std::uint8_t>(length & 0xFF));
    packet.push_back(static_cast<std::uint8_t>(length >> 8));
    packet.push_back(static_cast<std::uint8_t>(status & 0xFF));
    packet.push_back(static_cast<std::uint8_t>(status >> 8));
    packet.insert(packet.end(), data.begin(), data.end());
    std::uint16_t crc = peerChecksum(packet.data(), packet.size());
    if (options_.badChecksumAfter >= 0 && requests > options_.badChecksumAfter) crc ^= 0x5A5A;
    packet.push_back(static_cast<std::uint8_t>(crc & 0xFF));
    packet.push_back(static_cast<std::uint8_t>(crc >> 8));
    const double delay = requests > options_.delayAfter ? options_.delaySeconds : 0.0;
    outgoing.emplace_back(now() + delay, std::move(packet));
  }

  Bytes fastData() const {
    Bytes data;
    putU32(data, systemState());
    putFloat(data, static_cast<float>(axis_.width));
    putFloat(data, static_cast<float>(axis_.blocked ? 0.0 : axis_.speed));
    putFloat(data, static_cast<float>(force()));
    return data;
  }

  void startPositioning(std::uint8_t id, double target, double speed, int kind) {
    axis_.positioning = true;
    axis_.speedMode = false;
    axis_.target = std::clamp(target, 0.0, 110.0);
    axis_.speed = std::abs(speed);
    pending_.push_back({id, kind});
  }

  void finishPending(std::deque<std::pair<double, Bytes>>& outgoing, long requests) {
    for (auto it = pending_.begin(); it != pending_.end();) {
      const bool reached = std::abs(axis_.width - axis_.target) < 1e-3;
      const bool gripped = it->kind == 1 && axis_.blocked;
      if (!reached && !gripped) {
        ++it;
        continue;
      }
      axis_.positioning = false;
      axis_.speed = 0.0;
      int status = 0;
      if (it->kind == 1 && !gripped) status = 18;  // grasp closed on nothing: E_CMD_FAILED
      if (it->id == 0x20) axis_.referenced = true;
      queue(outgoing, it->id, status, {}, requests);
      it = pending_.erase(it);
    }
  }

  void handle(std::uint8_t id, const Bytes& payload, std::deque<std::pair<double, Bytes>>& out,
              long requests) {
    const auto reply = [&](int status, const Bytes& data = {}) {
      queue(out, id, status, data, requests);
    };
    if (const auto it = options_.statusFor.find(id); it != options_.statusFor.end()) {
      reply(it->second);
      return;
    }
    const bool motion = id == 0x20 || id == 0x21 || id == 0x25 || id == 0x26 || id == 0xB2;
    if (motion && axis_.fastStop) {
      reply(16);  // E_ACCESS_DENIED until the fast stop is acknowledged
      return;
    }
    switch (id) {
      case 0x20:
        reply(26);  // E_CMD_PENDING, the final reply when the fingers are open
        startPositioning(id, 110.0, 100.0, 0);
        return;
      case 0x21: {
        const float width = floatAt(payload, 1), speed = floatAt(payload, 5);
        if (payload.size() != 9) return reply(13);  // E_NOT_ENOUGH_PARAMS
        if (!std::isfinite(width) || !std::isfinite(speed)) {
          ++nonFiniteReceived_;
          return reply(24);  // E_INVALID_PARAMETER
        }
        if (width < 0.0F || width > 110.0F || speed <= 0.0F || speed > 420.0F) return reply(28);
        reply(26);
        startPositioning(id, width, speed, 0);
        return;
      }
      case 0x22:
        axis_.speed = 0.0;
        axis_.positioning = false;
        axis_.speedMode = false;
        pending_.clear();
        return reply(0);
      case 0x23:
        axis_.fastStop = true;
        axis_.speed = 0.0;
        axis_.speedMode = false;
        return reply(0);
      case 0x24:
        if (payload != Bytes{'a', 'c', 'k'}) return reply(15);  // E_CMD_FORMAT_ERROR
        axis_.fastStop = false;
        return reply(0);
      case 0x25:
      case 0x26: {
        const float width = floatAt(payload, 0), speed = floatAt(payload, 4);
        if (payload.size() != 8) return reply(13);
        if (!std::isfinite(width) || !std::isfinite(speed)) {
          ++nonFiniteReceived_;
          return reply(24);
        }
        reply(26);
        startPositioning(id, id == 0x25 ? 0.0 : width, speed, id == 0x25 ? 1 : 0);
        return;
      }
      case 0x30:
      case 0x32: {
        const float value = floatAt(payload, 0);
        if (payload.size() != 4) return reply(13);
        if (!std::isfinite(value)) {
          ++nonFiniteReceived_;
          return reply(24);
        }
        if (id == 0x30) {
          if (value < 100.0F || value > 5000.0F) return reply(28);
          axis_.acceleration = value;
        } else {
          if (value < 5.0F || value > 80.0F) return reply(28);
          axis_.forceLimit = value;
        }
        return reply(0);
      }
      case 0x31:
      case 0x33: {
        Bytes data;
        putFloat(data, static_cast<float>(id == 0x31 ? axis_.acceleration : axis_.forceLimit));
        return reply(0, data);
      }
      case 0x40: {
        Bytes data;
        putU32(data, systemState());
        return reply(0, data);
      }
      case 0x41:
        return reply(0, Bytes{static_cast<std::uint8_t>(axis_.blocked ? 4 : 0)});
      case 0x43:
      case 0x44:
      case 0x45: {
        if (payload.size() != 3) return reply(13);
        const double value = id == 0x43 ? axis_.width : id == 0x44 ? axis_.speed : force();
        Bytes data;
        putFloat(data, static_cast<float>(value));
        reply(0, data);
        const bool automatic = (payload[0] & 0x01) != 0;
        const int periodMs = payload[1] | (payload[2] << 8);
        if (automatic && periodMs > 0) {
          // A short stream of updates at the period (enough for a test to see it).
          for (int k = 1; k <= 20; ++k) {
            Bytes update;
            putFloat(update, static_cast<float>(value));
            queue(out, id, 0, update, requests);
            out.back().first = now() + k * periodMs / 1000.0;
          }
        }
        return;
      }
      case 0xB0:
        if (!options_.script) return reply(14);  // E_CMD_UNKNOWN: no script registered it
        return reply(0, fastData());
      case 0xB2: {
        if (!options_.script) return reply(14);
        const float speed = floatAt(payload, 0);
        if (payload.size() != 4) return reply(13);
        if (!std::isfinite(speed)) {
          ++nonFiniteReceived_;
          return reply(24, fastData());
        }
        axis_.positioning = false;
        axis_.speedMode = true;
        axis_.lastSpeedCommand = now();
        axis_.speed = std::clamp(static_cast<double>(speed), -420.0, 420.0);
        return reply(0, fastData());
      }
      case 0xF1: {
        Bytes data;
        putU32(data, static_cast<std::uint32_t>(requestsTotal_));
        putU32(data, static_cast<std::uint32_t>(nonFiniteReceived_));
        putU32(data, static_cast<std::uint32_t>(checksumErrorsReceived_));
        return reply(0, data);
      }
      default:
        return reply(14);  // E_CMD_UNKNOWN
    }
  }

  Options options_;
  int listener_ = -1;
  Axis axis_;
  std::vector<Pending> pending_;
  long requestsTotal_ = 0, nonFiniteReceived_ = 0, checksumErrorsReceived_ = 0;
};

}  // namespace wsg_peer
