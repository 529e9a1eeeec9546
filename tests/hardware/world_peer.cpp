// world-peer: one robot's stand-in devices — a WSG gripper on loopback (wsg_peer_core.hpp) and two
// SUNTouch fingertips on pseudo-terminals — whose answers come from the simulated world, run in
// real time: the fast-mode finger speed the host sends moves the simulated gripper, the width and
// force it reports are the simulated gripper's (the speed the commanded one), and each fingertip's
// taxel frame is the
// world's true load on that fingertip turned into taxel counts through the inverse of the finger's
// linear calibration (the minimum-norm taxel voltages that the calibration maps to that wrench).
// The world is the scenario's R2H part from the robot already holding the object; it starts once
// both fingertips have been polled long enough for the host to take their bias (with no load), so
// that the person's timeline begins when the host's task does.
//
//   world-peer --resources DIR --scenario FILE --calibrations LEFT.cal RIGHT.cal
//              [--initial-grip N] [--seed S]
//
// It prints "world-peer listening on 127.0.0.1:PORT device /dev/pts/A /dev/pts/B" when ready and
// serves until it is ended.
#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <QDir>
#include <atomic>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "app/config/object_database.hpp"
#include "app/config/scenario_file.hpp"
#include "drivers/sim/sim_world.hpp"
#include "pseudo_terminal.hpp"
#include "wsg_peer_core.hpp"

namespace {

using Taxels = Eigen::Matrix<double, 25, 1>;
using Wrench6 = Eigen::Matrix<double, 6, 1>;

constexpr double kVoltsPerCount = 3.3 / 4096.0;  // the sensor's 12-bit scale (notes)
constexpr int kRestCounts = 2000;                // every taxel at rest
constexpr long kBiasPolls = 130;                 // the host discards 10 and averages 100

[[noreturn]] void fail(const std::string& problem) {
  std::fprintf(stderr, "world-peer: %s\n", problem.c_str());
  std::exit(2);
}

// The linear calibration's rows (fx fy fz tx ty tz: 25 coefficients and an offset each), read on
// our own from the file's "row" lines; inverted as the minimum-norm taxel voltages.
struct InverseCalibration {
  Eigen::Matrix<double, 25, 6> pseudoInverse;
  Wrench6 offsets;

  static InverseCalibration load(const std::string& path) {
    std::ifstream file(path);
    if (!file) fail(path + ": cannot open");
    Eigen::Matrix<double, 6, 25> rows = Eigen::Matrix<double, 6, 25>::Zero();
    Wrench6 offsets = Wrench6::Zero();
    const char* names[6] = {"fx", "fy", "fz", "tx", "ty", "tz"};
    int found = 0;
    for (std::string line; std::getline(file, line);) {
      std::istringstream words(line);
      std::string keyword, name;
      words >> keyword >> name;
      if (keyword != "row") continue;
      int r = 0;
      while (r < 6 && name != names[r]) ++r;
      if (r == 6) fail(path + ": unknown row " + name);
      for (int k = 0; k < 25; ++k) words >> rows(r, k);
      words >> offsets[r];
      if (!words) fail(path + ": row " + name + " wants 26 numbers");
      ++found;
    }
    if (found != 6) fail(path + ": a linear calibration with six rows is needed");
    InverseCalibration inverse;
    inverse.pseudoInverse = rows.completeOrthogonalDecomposition().pseudoInverse();
    inverse.offsets = offsets;
    return inverse;
  }
};

// What the world and the devices exchange (the world thread writes the state, the WSG and the
// fingertips read it; the WSG writes the finger speed).
struct Shared {
  std::mutex mutex;
  double widthMm = 0.0, forceN = 0.0;
  double commandedSpeedMmPerS = 0.0;
  std::array<Wrench6, 2> wrench{Wrench6::Zero(), Wrench6::Zero()};
  std::array<std::atomic<long>, 2> polls{};
  std::atomic<bool> worldStarted{false};
};

class WorldWsgPeer final : public wsg_peer::Peer {
 public:
  WorldWsgPeer(wsg_peer::Options options, Shared& shared)
      : Peer(std::move(options)), shared_(shared) {
    axis_.referenced = true;
  }
  double force() const override {
    std::lock_guard lock(shared_.mutex);
    return shared_.forceN;
  }
  void step(double) override {
    if (axis_.speedMode && wsg_peer::now() - axis_.lastSpeedCommand > 0.2) {
      axis_.speed = 0.0;  // the script's watchdog
      axis_.speedMode = false;
    }
    std::lock_guard lock(shared_.mutex);
    shared_.commandedSpeedMmPerS = axis_.speedMode ? axis_.speed : 0.0;
    axis_.width = shared_.widthMm;
    axis_.blocked = false;
  }

 private:
  Shared& shared_;
};

// One fingertip: answers each poll 'a' with the frame of the world's load on it.
void serveFingertip(int master, int finger, const InverseCalibration& inverse, Shared& shared) {
  while (true) {
    std::uint8_t incoming[64];
    const long n = peer_terminal::readSome(master, incoming, sizeof incoming);
    for (long k = 0; k < n; ++k) {
      if (incoming[k] != 'a') continue;
      shared.polls[static_cast<std::size_t>(finger)].fetch_add(1);
      Wrench6 wrench;
      {
        std::lock_guard lock(shared.mutex);
        wrench = shared.wrench[static_cast<std::size_t>(finger)];
      }
      Taxels volts = Taxels::Zero();
      if (shared.worldStarted.load()) volts = inverse.pseudoInverse * (wrench - inverse.offsets);
      std::uint8_t frame[50];
      for (int taxel = 0; taxel < 25; ++taxel) {
        const long counts =
            std::clamp<long>(kRestCounts + std::lround(volts[taxel] / kVoltsPerCount), 0, 4095);
        frame[2 * taxel] = static_cast<std::uint8_t>(counts & 0xFF);
        frame[2 * taxel + 1] = static_cast<std::uint8_t>(counts >> 8);
      }
      if (::write(master, frame, sizeof frame) < 0) return;
    }
  }
}

Wrench6 asVector(const handover::core::Wrench& w) {
  Wrench6 v;
  v << w.force.x(), w.force.y(), w.force.z(), w.torque.x(), w.torque.y(), w.torque.z();
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  std::string resources, scenarioFile, calibrations[2];
  double initialGrip = 6.0;
  long seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) fail("missing value after " + flag);
      return argv[++i];
    };
    if (flag == "--resources") {
      resources = value();
    } else if (flag == "--scenario") {
      scenarioFile = value();
    } else if (flag == "--calibrations") {
      calibrations[0] = value();
      calibrations[1] = value();
    } else if (flag == "--initial-grip") {
      initialGrip = std::atof(value().c_str());
    } else if (flag == "--seed") {
      seed = std::atol(value().c_str());
    } else {
      fail("unknown option " + flag + " (see tests/hardware/world_peer.cpp)");
    }
  }
  if (resources.empty() || scenarioFile.empty() || calibrations[1].empty()) {
    fail("--resources, --scenario and --calibrations are needed");
  }
  namespace sim = handover::drivers::sim;
  sim::ScenarioSpec spec;
  try {
    const QDir folder(QString::fromStdString(resources));
    const auto objects =
        handover::app::ObjectDatabase::load(folder.filePath(QStringLiteral("objects.json")));
    spec = handover::app::loadScenario(
        folder.filePath(QStringLiteral("scenarios/") + QString::fromStdString(scenarioFile)),
        objects);
  } catch (const std::exception& error) {
    fail(error.what());
  }
  // The R2H part from the robot already holding the object (as the tests' simulated runs).
  spec.task = sim::TaskKind::R2H;
  spec.giver.enabled = false;
  spec.robots.resize(1);
  spec.robots[0].startsHolding = true;
  spec.robots[0].initialGrip = initialGrip;
  spec.robots[0].startOffset.setZero();
  spec.seed = static_cast<std::uint32_t>(seed);
  const std::array<InverseCalibration, 2> inverse{InverseCalibration::load(calibrations[0]),
                                                  InverseCalibration::load(calibrations[1])};

  Shared shared;
  std::array<int, 2> terminals{peer_terminal::openRaw("world-peer"),
                               peer_terminal::openRaw("world-peer")};
  wsg_peer::Options options;
  WorldWsgPeer gripper(options, shared);
  const std::uint16_t port = gripper.listen();
  // ptsname() answers in one static buffer: one terminal at a time.
  const std::string device0 = ::ptsname(terminals[0]);
  const std::string device1 = ::ptsname(terminals[1]);
  std::printf("world-peer listening on 127.0.0.1:%u device %s %s\n", port, device0.c_str(),
              device1.c_str());
  std::fflush(stdout);
  std::thread wsg([&] { gripper.serveForever(); });
  std::thread left([&] { serveFingertip(terminals[0], 0, inverse[0], shared); });
  std::thread right([&] { serveFingertip(terminals[1], 1, inverse[1], shared); });

  sim::SimWorld world(spec);
  const auto publish = [&] {
    const handover::drivers::GripperState state = world.gripper(0).state();
    std::lock_guard lock(shared.mutex);
    shared.widthMm = state.width * 1000.0;
    shared.forceN = state.measuredForce;
    for (std::size_t k = 0; k < 2; ++k) {
      shared.wrench[k] = asVector(world.truth().robots[0].fingertipWrench[k]);
    }
  };
  publish();
  // The host takes the bias with nothing on the fingertips; the world waits for it.
  while (shared.polls[0].load() < kBiasPolls || shared.polls[1].load() < kBiasPolls) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  shared.worldStarted.store(true);
  const auto start = std::chrono::steady_clock::now();
  constexpr double kPeriod = 0.002;  // s, the world advanced in 2 ms steps
  while (true) {
    const double due =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    while (world.time() + kPeriod <= due) {
      handover::drivers::GripperCommand command;
      {
        std::lock_guard lock(shared.mutex);
        command.kind = handover::drivers::GripperCommand::Kind::Velocity;
        command.fingerVelocity = shared.commandedSpeedMmPerS / 1000.0;
      }
      world.gripper(0).command(command);
      world.step(kPeriod);
    }
    publish();
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
}
