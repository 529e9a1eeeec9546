// termios set-up and the poll/read exchange of the SUNTouch link (serial_link.hpp).
#include "drivers/suntouch/serial_link.hpp"

#include <fcntl.h>
#include <linux/serial.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>

namespace handover::drivers::suntouch {
namespace {

double monotonicSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

SerialLink::~SerialLink() {
  close();
}

void SerialLink::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool SerialLink::open(const std::string& path, std::string& error) {
  close();
  path_ = path;
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    error = "fingertip sensor " + path + ": cannot open (" + std::strerror(errno) + ")";
    return false;
  }
  termios settings{};
  if (::tcgetattr(fd, &settings) != 0) {
    error = "fingertip sensor " + path + ": not a serial device (" + std::strerror(errno) + ")";
    ::close(fd);
    return false;
  }
  ::cfmakeraw(&settings);  // 8 data bits, no parity, no echo, no line editing
  settings.c_cflag |= CLOCAL | CREAD;
  settings.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS);
  settings.c_cc[VMIN] = 0;  // reads never block: poll() waits
  settings.c_cc[VTIME] = 0;
  ::cfsetispeed(&settings, B1000000);
  ::cfsetospeed(&settings, B1000000);
  if (::tcsetattr(fd, TCSANOW, &settings) != 0) {
    error =
        "fingertip sensor " + path + ": cannot set 1 Mbaud raw mode (" + std::strerror(errno) + ")";
    ::close(fd);
    return false;
  }
  // Low latency: USB serial adapters otherwise hold bytes for up to 16 ms.
  serial_struct serial{};
  lowLatency_ = ::ioctl(fd, TIOCGSERIAL, &serial) == 0 &&
                (serial.flags |= ASYNC_LOW_LATENCY, ::ioctl(fd, TIOCSSERIAL, &serial) == 0);
  ::tcflush(fd, TCIOFLUSH);
  fd_ = fd;
  return true;
}

SerialLink::Read SerialLink::pollFrame(std::array<std::uint8_t, kFrameBytes>& frame, double timeout,
                                       std::string& error) {
  if (fd_ < 0) {
    error = "fingertip sensor " + path_ + ": not open";
    return Read::Disconnected;
  }
  ::tcflush(fd_, TCIFLUSH);  // a late answer to an earlier poll must not shift this frame
  const std::uint8_t poll = kPollByte;
  if (::write(fd_, &poll, 1) != 1) {
    error = "fingertip sensor " + path_ + ": write failed (" + std::strerror(errno) + ")";
    close();
    return Read::Disconnected;
  }
  const double deadline = monotonicSeconds() + timeout;
  std::size_t received = 0;
  while (received < kFrameBytes) {
    const double left = deadline - monotonicSeconds();
    if (left <= 0.0) {
      error = "fingertip sensor " + path_ + ": " + std::to_string(received) + " of " +
              std::to_string(kFrameBytes) + " bytes within the timeout";
      return Read::Timeout;
    }
    pollfd waiting{fd_, POLLIN, 0};
    const int ready = ::poll(&waiting, 1, static_cast<int>(std::ceil(left * 1000.0)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0 || (waiting.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0) {
      error = "fingertip sensor " + path_ + ": the device went away (unplugged?)";
      close();
      return Read::Disconnected;
    }
    if (ready == 0) continue;
    const ssize_t n = ::read(fd_, frame.data() + received, kFrameBytes - received);
    if (n > 0) {
      received += static_cast<std::size_t>(n);
    } else if (n < 0 && errno != EAGAIN && errno != EINTR) {
      error = "fingertip sensor " + path_ + ": read failed (" + std::strerror(errno) + ")";
      close();
      return Read::Disconnected;
    }
  }
  return Read::Frame;
}

}  // namespace handover::drivers::suntouch
