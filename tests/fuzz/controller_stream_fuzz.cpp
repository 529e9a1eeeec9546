// The controller stream fuzz: fake ports, the plausible stream, the corruptions and the checks.
#include "controller_stream_fuzz.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "allocation_counter.hpp"
#include "app/control/robot_controller.hpp"

namespace handover::testing {
namespace {

using app::HoldReason;
using app::MachineKind;
using drivers::DeviceStatus;

class Random {
 public:
  explicit Random(std::uint64_t seed)
      : state_(seed * 0x9E3779B97F4A7C15ull + 0x2545F4914F6CDD1Dull) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53;
  }
  int integer(int lo, int hi) {
    return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }

 private:
  std::uint64_t state_;
};

struct Sensors final : drivers::FingertipSensorPort {
  drivers::FingertipSample sample;
  drivers::FingertipSample latest() const override { return sample; }
};
struct Gripper final : drivers::GripperPort {
  drivers::GripperState now;
  drivers::GripperCommand last;
  void command(const drivers::GripperCommand& command) override { last = command; }
  drivers::GripperState state() const override { return now; }
};
struct Arm final : drivers::ArmPort {
  drivers::ArmState now;
  drivers::ArmCommand last;
  void command(const drivers::ArmCommand& command) override { last = command; }
  drivers::ArmState state() const override { return now; }
};

enum class Corruption : int {
  None,
  NaN,
  PlusInfinity,
  MinusInfinity,
  PlusHuge,
  MinusHuge,
  Denormal,
  SignFlip,
  Stuck,
  Dropout,
  ClockBack,
  GripperWidth,
  ArmPosition,
  ArmRotation,
  Count
};

// A corruption whose samples are not what a device can report (the others — sign flips, stuck
// values, dropouts, denormals — are data the controller lives with).
bool impossible(Corruption c) {
  switch (c) {
    case Corruption::NaN:
    case Corruption::PlusInfinity:
    case Corruption::MinusInfinity:
    case Corruption::PlusHuge:
    case Corruption::MinusHuge:
    case Corruption::ClockBack:
    case Corruption::GripperWidth:
    case Corruption::ArmPosition:
    case Corruption::ArmRotation:
      return true;
    default:
      return false;
  }
}

double corruptValue(Corruption c, double value, Random& random) {
  switch (c) {
    case Corruption::NaN:
      return std::numeric_limits<double>::quiet_NaN();
    case Corruption::PlusInfinity:
      return std::numeric_limits<double>::infinity();
    case Corruption::MinusInfinity:
      return -std::numeric_limits<double>::infinity();
    case Corruption::PlusHuge:
      return random.chance(0.5) ? 1e300 : 1e6;
    case Corruption::MinusHuge:
      return random.chance(0.5) ? -1e300 : -3e3;
    case Corruption::Denormal:
      return 4.9e-324;
    case Corruption::SignFlip:
      return -value;
    default:
      return value;
  }
}

struct Run {
  explicit Run(std::uint64_t seed) : random(seed) {}
  Random random;
  Sensors sensors;
  Gripper gripper;
  Arm arm;
  std::unique_ptr<app::RobotController> controller;
  // The plausible stream's state.
  double normal = 0.0, tangential = 0.0, torsion = 0.0;
  Eigen::Vector3d position{0.4, 1.0, 0.9};
  double time = 0.0;
  std::uint32_t sequence = 0;
  // The corruption in progress.
  Corruption corruption = Corruption::None;
  int corruptionTicks = 0;
  int corruptedFinger = 0, corruptedAxis = 0;
  bool corruptTorque = false;
  drivers::FingertipSample stuck;
};

}  // namespace

StreamFuzzResult fuzzControllerStreams(std::uint64_t firstSeed, std::uint64_t runs, int ticks) {
  StreamFuzzResult result;
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  const auto violation = [&](std::uint64_t seed, int tick, const char* what, double value) {
    ++result.violations;
    if (result.firstViolation.empty()) {
      char text[200];
      std::snprintf(text, sizeof text, "seed %llu, tick %d: %s (%g)",
                    static_cast<unsigned long long>(seed), tick, what, value);
      result.firstViolation = text;
    }
  };
  for (std::uint64_t r = 0; r < runs; ++r) {
    const std::uint64_t seed = firstSeed + r;
    Run run(seed);
    Random& random = run.random;
    static constexpr MachineKind kMachines[] = {MachineKind::H2R, MachineKind::R2H,
                                                MachineKind::R2RGiver, MachineKind::R2RReceiver,
                                                MachineKind::None};
    app::RobotControllerConfig config;
    config.machine = kMachines[seed % 5];
    config.gripperMaxForce = 20.0;
    config.sampleLimits = drivers::sampleLimitsForGripper(80.0);
    const bool startsHolding =
        config.machine == MachineKind::R2H || config.machine == MachineKind::R2RGiver;
    config.initialGrip = startsHolding ? random.uniform(2.0, 8.0) : 0.0;
    core::ControlParameters parameters;
    parameters.noiseMargin = random.chance(0.5) ? 0.0 : 3.0;
    run.controller = std::make_unique<app::RobotController>(0, curves, parameters, config,
                                                            run.sensors, run.gripper, run.arm);
    run.normal = startsHolding ? random.uniform(1.0, 4.0) : 0.0;
    run.gripper.now.width = 0.05;

    double heldReference = -1.0;
    double lastGoodStamp = -std::numeric_limits<double>::infinity();
    for (int tick = 0; tick < ticks; ++tick) {
      run.time += 0.002;
      // The plausible stream: a load that wanders, an arm that drifts.
      run.normal = std::clamp(run.normal + random.uniform(-0.3, 0.3), 0.0, 10.0);
      run.tangential = std::clamp(run.tangential + random.uniform(-0.1, 0.1), -3.0, 3.0);
      run.torsion = std::clamp(run.torsion + random.uniform(-0.002, 0.002), -0.02, 0.02);
      run.position += Eigen::Vector3d(random.uniform(-1e-4, 1e-4), random.uniform(-1e-4, 1e-4),
                                      random.uniform(-1e-4, 1e-4));
      drivers::FingertipSample sample;
      sample.sequence = ++run.sequence;
      sample.stamp = run.time;
      for (int f = 0; f < 2; ++f) {
        sample.fingers[f].force = Eigen::Vector3d(random.uniform(-0.05, 0.05),
                                                  run.tangential + random.uniform(-0.05, 0.05),
                                                  run.normal + random.uniform(-0.1, 0.1));
        sample.fingers[f].torque = Eigen::Vector3d(0.0, 0.0, run.torsion);
      }
      drivers::GripperState gripper;
      gripper.width = 0.05;
      gripper.measuredForce = 2.0 * run.normal;
      gripper.stamp = run.time;
      drivers::ArmState arm;
      arm.pose.translation() = run.position;
      arm.stamp = run.time;
      arm.completedMotionId = run.arm.last.kind == drivers::ArmCommand::Kind::RelativeMotion
                                  ? run.arm.last.motionId
                                  : run.arm.now.completedMotionId;

      // A new corruption now and then, for 1–50 ticks.
      if (run.corruptionTicks == 0 && random.chance(0.03)) {
        run.corruption =
            static_cast<Corruption>(random.integer(1, static_cast<int>(Corruption::Count) - 1));
        run.corruptionTicks = random.integer(1, 50);
        run.corruptedFinger = random.integer(0, 1);
        run.corruptedAxis = random.integer(0, 2);
        run.corruptTorque = random.chance(0.3);
        run.stuck = run.sensors.sample;
      }
      const Corruption c = run.corruptionTicks > 0 ? run.corruption : Corruption::None;
      if (run.corruptionTicks > 0) --run.corruptionTicks;
      switch (c) {
        case Corruption::None:
          break;
        case Corruption::Stuck:
          sample.fingers = run.stuck.fingers;
          break;
        case Corruption::Dropout:
          sample = run.sensors.sample;  // the same sequence: nothing new
          break;
        case Corruption::ClockBack:
          sample.stamp = run.time - 1.0;
          break;
        case Corruption::GripperWidth:
          gripper.width = random.chance(0.5) ? std::numeric_limits<double>::quiet_NaN() : 7.0;
          break;
        case Corruption::ArmPosition:
          arm.pose.translation()[run.corruptedAxis] =
              random.chance(0.5) ? std::numeric_limits<double>::infinity() : 40.0;
          break;
        case Corruption::ArmRotation:
          arm.pose.linear() *= 3.0;
          break;
        default: {
          Eigen::Vector3d& v = run.corruptTorque ? sample.fingers[run.corruptedFinger].torque
                                                 : sample.fingers[run.corruptedFinger].force;
          v[run.corruptedAxis] = corruptValue(c, v[run.corruptedAxis], random);
          break;
        }
      }
      run.sensors.sample = sample;
      run.gripper.now = gripper;
      run.arm.now = arm;

      app::ControllerTickInputs inputs;
      inputs.time = run.time;
      inputs.servoAvailable = random.chance(0.9);
      inputs.servoTrajectoryEnded = tick > 100;
      inputs.servoErrorNorm = random.uniform(0.0, 0.004);
      inputs.operatorHold = random.chance(0.002);
      app::RobotTelemetry out;
      app::ControllerEvents events;
      const double before = run.controller->gripController().forceReference();
      const long allocationsBefore = allocationCountOnThisThread();
      run.controller->step(inputs, out, events);
      result.allocations +=
          static_cast<std::uint64_t>(allocationCountOnThisThread() - allocationsBefore);

      ++result.ticks;
      const bool corrupted = c != Corruption::None;
      if (corrupted) ++result.corruptedTicks;
      if (out.rejectedSample != 0) ++result.rejectedSamples;
      const HoldReason hold = run.controller->holdReason();
      if (hold != HoldReason::None) ++result.holdTicks;
      if (!std::isfinite(out.gripReference) || out.gripReference < 0.0 ||
          out.gripReference > config.gripperMaxForce + 1e-9) {
        violation(seed, tick, "grip reference not finite or out of range", out.gripReference);
      }
      // A clock put back is impossible only against a stamp the controller has taken (before
      // any, it is just a clock with an offset).
      const bool clockWentBack = sample.stamp < lastGoodStamp;
      if (c == Corruption::None) lastGoodStamp = sample.stamp;
      if (impossible(c) && (c != Corruption::ClockBack || clockWentBack)) {
        // (An open gripper that holds nothing — H2R Init — is not opened.)
        if (run.gripper.last.kind == drivers::GripperCommand::Kind::Open && before > 0.0) {
          violation(seed, tick, "opened the gripper on a corrupted sample", 0.0);
        }
        for (int k = 0; k < events.count; ++k) {
          if (events.events[k].kind == app::RuntimeEvent::Kind::Transition) {
            violation(seed, tick, "a transition on a corrupted sample", 0.0);
          }
        }
        if (out.gripReference < before - 1e-9) {
          violation(seed, tick, "lowered the grip on a corrupted sample",
                    before - out.gripReference);
        }
      }
      if (hold != HoldReason::None) {
        if (heldReference < 0.0) heldReference = before;
        if (out.gripReference < heldReference - 1e-9) {
          violation(seed, tick, "lowered the grip in a hold", heldReference - out.gripReference);
        }
        if (run.gripper.last.kind == drivers::GripperCommand::Kind::Open && heldReference > 0.0) {
          violation(seed, tick, "opened the gripper in a hold", 0.0);
        }
      } else {
        heldReference = -1.0;
      }
    }
    ++result.runs;
  }
  return result;
}

}  // namespace handover::testing
