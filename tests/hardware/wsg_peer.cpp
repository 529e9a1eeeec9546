// wsg-peer: a stand-in WSG gripper on loopback for the driver's tests. It implements the command
// set from the protocol description (docs/protocols.md) on its own — its framing and
// its bit-by-bit checksum share no code with drivers/wsg — plus the two commands of our fast-mode
// script, over a simulated finger axis squeezing a springy object. On request it misbehaves: bad
// checksums, late or missing replies, dropped connections, error statuses, wrong reply ids.
//
//   wsg-peer [--port P] [--object-width MM] [--object-stiffness N_PER_MM]
//            [--bad-checksum-after N] [--delay-ms D] [--delay-after N] [--silent-after N]
//            [--disconnect-after N] [--wrong-id-after N] [--status ID:CODE] [--no-script]
//
// It prints "wsg-peer listening on 127.0.0.1:PORT" once it accepts connections. "after N": the
// first N requests of each connection are answered normally. Command 0xF1 (test only) replies
// the peer's counters: requests, non-finite values received, checksum errors received.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "wsg_peer_core.hpp"

namespace {

using namespace wsg_peer;

[[noreturn]] void usage(const char* problem) {
  std::fprintf(stderr, "wsg-peer: %s (see the comment at the top of tests/hardware/wsg_peer.cpp)\n",
               problem);
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(("missing value after " + flag).c_str());
      return argv[++i];
    };
    if (flag == "--port")
      options.port = std::atoi(value().c_str());
    else if (flag == "--object-width")
      options.objectWidth = std::atof(value().c_str());
    else if (flag == "--object-stiffness")
      options.objectStiffness = std::atof(value().c_str());
    else if (flag == "--bad-checksum-after")
      options.badChecksumAfter = std::atol(value().c_str());
    else if (flag == "--delay-ms")
      options.delaySeconds = std::atof(value().c_str()) / 1000.0;
    else if (flag == "--delay-after")
      options.delayAfter = std::atol(value().c_str());
    else if (flag == "--silent-after")
      options.silentAfter = std::atol(value().c_str());
    else if (flag == "--disconnect-after")
      options.disconnectAfter = std::atol(value().c_str());
    else if (flag == "--wrong-id-after")
      options.wrongIdAfter = std::atol(value().c_str());
    else if (flag == "--no-script")
      options.script = false;
    else if (flag == "--status") {
      const std::string spec = value();
      const auto colon = spec.find(':');
      if (colon == std::string::npos) usage("--status wants ID:CODE, e.g. 0x25:18");
      options.statusFor[static_cast<int>(std::strtol(spec.substr(0, colon).c_str(), nullptr, 0))] =
          static_cast<int>(std::strtol(spec.substr(colon + 1).c_str(), nullptr, 0));
    } else {
      usage(("unknown option " + flag).c_str());
    }
  }
  Peer(options).run();
}
