// The stand-in fingertips' side of a pseudo-terminal (suntouch_peer.cpp, world_peer.cpp): open one
// in raw mode, and wait for the poll bytes the driver writes on the other side.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace peer_terminal {

// A new pseudo-terminal's master side, raw (so that the frame's bytes pass unchanged whatever the
// driver sets); `program` names the peer in the message when there is none (exit 2).
inline int openRaw(const char* program) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) {
    std::fprintf(stderr, "%s: no pseudo-terminal: %s\n", program, std::strerror(errno));
    std::exit(2);
  }
  termios settings{};
  ::tcgetattr(master, &settings);
  ::cfmakeraw(&settings);
  ::tcsetattr(master, TCSANOW, &settings);
  return master;
}

// Up to `size` bytes the driver wrote (a second at most); 0 when none came or the driver's side
// is not open yet (EIO, then a millisecond's pause).
inline long readSome(int master, std::uint8_t* buffer, std::size_t size) {
  pollfd waiting{master, POLLIN, 0};
  if (::poll(&waiting, 1, 1000) <= 0) return 0;
  const ssize_t n = ::read(master, buffer, size);
  if (n <= 0) {
    ::usleep(1000);
    return 0;
  }
  return static_cast<long>(n);
}

}  // namespace peer_terminal
