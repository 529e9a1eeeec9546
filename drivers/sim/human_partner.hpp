// The human partners of the simulated world. The giver (H2R) presents and moves the object,
// trembles, and lets go after feeling the robot's haptic cue with a random reaction time. The
// receiver (R2H) touches, shares part of the weight, may withdraw, and pulls up or out. Both act
// on the plant only through a compliant, friction-limited hand grasp and pushes.
#pragma once

#include <cstdint>

#include "drivers/sim/grasp_plant.hpp"
#include "drivers/sim/scenario_spec.hpp"
#include "drivers/sim/sim_random.hpp"

namespace handover::drivers::sim {

class HumanGiver {
 public:
  enum class Phase : std::uint8_t { Presenting, Sharing, Reacting, Releasing, Gone };

  HumanGiver(const HumanGiverSpec& spec, std::uint64_t seed, int handIndex);
  void start(GraspPlant& plant);
  // `robotGrip` is the robot's true grip force (sum): the giver sees the robot close.
  void update(double t, double h, GraspPlant& plant, double robotGrip);

  Phase phase() const { return phase_; }
  double cueTime() const { return cueTime_; }          // s, when the cue was felt (< 0: not yet)
  double releaseTime() const { return releaseTime_; }  // s, when the hand began to open

 private:
  HumanGiverSpec spec_;
  SimRandom random_;
  int hand_;
  Phase phase_ = Phase::Presenting;
  Vector2 restAnchor_ = Vector2::Zero();
  double restAngle_ = 0.0;
  double weight_ = 0.0;
  double graspSeenAt_ = -1.0;
  double cueTime_ = -1.0;
  double releaseTime_ = -1.0;
  // The hand's impedance when it began to open; it falls with the grip while the hand opens.
  struct Impedance {
    double stiffness = 0.0;            // N/m
    double damping = 0.0;              // N·s/m
    double rotationalStiffness = 0.0;  // N·m/rad
    double rotationalDamping = 0.0;    // N·m·s/rad
  };
  Impedance opening_;
  double reaction_ = 0.25;
  double tremorPhase_ = 0.0;
};

class HumanReceiver {
 public:
  enum class Phase : std::uint8_t { Waiting, Touching, Sharing, Pulling, Holding, Withdrawn };

  HumanReceiver(const HumanReceiverSpec& spec, std::uint64_t seed, int handIndex);
  // The receiver's timeline starts now (the robot presents the object).
  void start(double t);
  bool started() const { return origin_ >= 0.0; }
  void update(double t, double h, GraspPlant& plant, bool robotHolds);

  Phase phase() const { return phase_; }
  double pullTime() const { return pullStartedAt_; }  // s (< 0: not yet)

 private:
  double eventTime(double nominal, int index);

  HumanReceiverSpec spec_;
  SimRandom random_;
  int hand_;
  double origin_ = -1.0;
  Phase phase_ = Phase::Waiting;
  std::vector<double> jitter_;
  double pullStartedAt_ = -1.0;
  double shareFraction_ = 0.0;
  double holdingSince_ = -1.0;
};

}  // namespace handover::drivers::sim
