// The SUNTouch's USB serial line (termios): raw 8N1 at 1 Mbaud, no blocking reads, the kernel's
// low-latency flag where the driver has one; poll with the byte 'a', read the 50-byte frame that
// comes back in whatever pieces, with a deadline. Driver threads only.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "drivers/suntouch/taxel_frame.hpp"

namespace handover::drivers::suntouch {

class SerialLink {
 public:
  enum class Read : std::uint8_t { Frame, Timeout, Disconnected };

  SerialLink() = default;
  ~SerialLink();
  SerialLink(const SerialLink&) = delete;
  SerialLink& operator=(const SerialLink&) = delete;

  // Opens and configures the device; false with a message naming it.
  bool open(const std::string& path, std::string& error);
  void close();
  bool isOpen() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }
  // Whether the low-latency flag could be set (USB serial adapters; not a pseudo-terminal).
  bool lowLatency() const { return lowLatency_; }

  // Sends the poll byte and reads one frame, waiting at most `timeout` seconds.
  Read pollFrame(std::array<std::uint8_t, kFrameBytes>& frame, double timeout, std::string& error);

 private:
  int fd_ = -1;
  std::string path_;
  bool lowLatency_ = false;
};

}  // namespace handover::drivers::suntouch
