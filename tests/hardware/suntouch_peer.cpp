// suntouch-peer: a stand-in SUNTouch fingertip on a pseudo-terminal for the driver's tests. It
// answers every poll byte 'a' with a 50-byte frame of 25 12-bit taxel values (little endian), as
// the sensor does, from its own description of the link (docs/protocols.md):
// a resting pattern, then a load pattern added from a given poll on; on request spikes, frames
// written in short pieces, corrupt values and unplugging.
//
//   suntouch-peer [--load-after N] [--spike-every N] [--short-reads] [--corrupt-every N]
//                 [--unplug-after N]
//
// It prints "suntouch-peer device /dev/pts/K" once the terminal exists, then serves until it is
// ended (or unplugs). Taxel i rests at 1000 + 20·i counts; the load adds 40·(i % 5 + 1) counts
// (0.032 to 0.161 V, a step the spike filter must let through after five frames); a spike adds
// 600 counts to taxel 12 for one frame; a corrupt frame has 0xF000 in taxel 0.
#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "pseudo_terminal.hpp"

namespace {

struct Options {
  long loadAfter = -1, spikeEvery = 0, corruptEvery = 0, unplugAfter = -1;
  bool shortReads = false;
};

}  // namespace

int main(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const auto number = [&]() -> long {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "suntouch-peer: missing value after %s\n", flag.c_str());
        std::exit(2);
      }
      return std::atol(argv[++i]);
    };
    if (flag == "--load-after")
      options.loadAfter = number();
    else if (flag == "--spike-every")
      options.spikeEvery = number();
    else if (flag == "--corrupt-every")
      options.corruptEvery = number();
    else if (flag == "--unplug-after")
      options.unplugAfter = number();
    else if (flag == "--short-reads")
      options.shortReads = true;
    else {
      std::fprintf(stderr, "suntouch-peer: unknown option %s\n", flag.c_str());
      return 2;
    }
  }
  const int master = peer_terminal::openRaw("suntouch-peer");
  std::printf("suntouch-peer device %s\n", ::ptsname(master));
  std::fflush(stdout);
  long polls = 0;
  while (true) {
    std::uint8_t incoming[64];
    const long n = peer_terminal::readSome(master, incoming, sizeof incoming);
    for (long k = 0; k < n; ++k) {
      if (incoming[k] != 'a') continue;
      ++polls;
      if (options.unplugAfter >= 0 && polls > options.unplugAfter) {
        ::close(master);  // the cable is out: the driver's side reads a hang-up
        return 0;
      }
      std::uint8_t frame[50];
      for (int taxel = 0; taxel < 25; ++taxel) {
        unsigned value = 1000 + 20 * taxel;
        if (options.loadAfter >= 0 && polls > options.loadAfter) value += 40 * (taxel % 5 + 1);
        if (options.spikeEvery > 0 && polls % options.spikeEvery == 0 && taxel == 12) value += 600;
        if (options.corruptEvery > 0 && polls % options.corruptEvery == 0 && taxel == 0) {
          value = 0xF000;
        }
        frame[2 * taxel] = static_cast<std::uint8_t>(value & 0xFF);
        frame[2 * taxel + 1] = static_cast<std::uint8_t>(value >> 8);
      }
      if (options.shortReads) {
        // Three pieces with pauses: the driver must assemble the frame.
        const int cuts[4] = {0, 7, 31, 50};
        for (int piece = 0; piece < 3; ++piece) {
          if (::write(master, frame + cuts[piece], cuts[piece + 1] - cuts[piece]) < 0) return 0;
          ::usleep(300);
        }
      } else if (::write(master, frame, sizeof frame) < 0) {
        return 0;
      }
    }
  }
}
