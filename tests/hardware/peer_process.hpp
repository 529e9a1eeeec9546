// Test support: starts a stand-in device program (wsg-peer, suntouch-peer) as a child process,
// reads where to reach it from its first line (a loopback port, a terminal's path), and ends it
// (SIGTERM, then SIGKILL) when destroyed.
#pragma once

#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

extern char** environ;

namespace handover::testing {

class PeerProcess {
 public:
  // Starts `program` with `arguments`; waits (at most `safetySeconds`, a net for a hung start)
  // for its first line: "… listening on 127.0.0.1:PORT" or "… device /dev/pts/N".
  PeerProcess(const std::string& program, const std::vector<std::string>& arguments,
              double safetySeconds = 20.0) {
    int out[2];
    if (::pipe(out) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    std::vector<std::string> words{program};
    words.insert(words.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& word : words) argv.push_back(word.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ) != 0) {
      pid_ = -1;
    }
    posix_spawn_file_actions_destroy(&actions);
    ::close(out[1]);
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(safetySeconds);
    std::string line;
    while (pid_ > 0 && line.find('\n') == std::string::npos &&
           std::chrono::steady_clock::now() < deadline) {
      pollfd waiting{out[0], POLLIN, 0};
      if (::poll(&waiting, 1, 100) <= 0) continue;
      char chunk[128];
      const ssize_t n = ::read(out[0], chunk, sizeof chunk);
      if (n <= 0) break;
      line.append(chunk, static_cast<std::size_t>(n));
    }
    ::close(out[0]);
    const std::string marker = "127.0.0.1:";
    const auto at = line.find(marker);
    if (at != std::string::npos) port_ = std::stoi(line.substr(at + marker.size()));
    const std::string deviceMarker = " device ";
    const auto device = line.find(deviceMarker);
    if (device != std::string::npos) {
      device_ = line.substr(device + deviceMarker.size());
      device_.erase(device_.find_last_not_of("\r\n") + 1);
    }
  }
  ~PeerProcess() { terminate(); }
  PeerProcess(const PeerProcess&) = delete;
  PeerProcess& operator=(const PeerProcess&) = delete;

  // 0 when the peer did not start.
  std::uint16_t port() const { return static_cast<std::uint16_t>(port_); }
  // The terminal a serial peer serves, "" when it did not start.
  const std::string& device() const { return device_; }

  void terminate() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    int status = 0;
    for (int i = 0; i < 100; ++i) {
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return;
      }
      ::usleep(20000);
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
  int port_ = 0;
  std::string device_;
};

// Polls `condition` every 5 ms until it holds or `safetySeconds` pass (a net for a broken build,
// not a timing assertion): the result is what the caller asserts.
template <typename Condition>
bool eventually(Condition condition, double safetySeconds = 20.0) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(safetySeconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    ::usleep(5000);
  }
  return condition();
}

}  // namespace handover::testing
