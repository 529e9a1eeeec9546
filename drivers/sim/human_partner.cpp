// Behaviour of the simulated human giver and receiver.
#include "drivers/sim/human_partner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace handover::drivers::sim {
namespace {

// Smooth 0 → 1 over [start, start + duration] (cosine profile).
double smoothStep(double t, double start, double duration) {
  if (start < 0.0 || t <= start) return 0.0;
  if (duration <= 0.0 || t >= start + duration) return 1.0;
  return 0.5 - 0.5 * std::cos(std::numbers::pi * (t - start) / duration);
}

double ramp(double t, double start, double duration) {
  if (t <= start) return 0.0;
  if (duration <= 0.0 || t >= start + duration) return 1.0;
  return (t - start) / duration;
}

}  // namespace

HumanGiver::HumanGiver(const HumanGiverSpec& spec, std::uint64_t seed, int handIndex)
    : spec_(spec), random_(seed, 101), hand_(handIndex) {
  tremorPhase_ = random_.uniform(0.0, 2.0 * std::numbers::pi);
  reaction_ = std::max(0.08, random_.gaussian(spec.reaction.mean, spec.reaction.deviation));
}

void HumanGiver::start(GraspPlant& plant) {
  HandGrasp& hand = plant.hand(hand_);
  hand.active = true;
  hand.objectPoint = spec_.handPoint;
  hand.anchor = plant.toWorld(spec_.handPoint);
  hand.anchorVelocity.setZero();
  hand.anchorAngle = plant.objectPose().angle;
  hand.stiffness = spec_.stiffness;
  hand.gripForce = spec_.gripForce;
  hand.friction = spec_.friction;
  weight_ = plant.object().mass * kGravity;
  hand.feedforward = Vector2(0.0, weight_);  // the giver carries the whole weight
  restAnchor_ = hand.anchor;
  restAngle_ = hand.anchorAngle;
  phase_ = Phase::Presenting;
}

void HumanGiver::update(double t, double h, GraspPlant& plant, double robotGrip) {
  HandGrasp& hand = plant.hand(hand_);
  if (phase_ == Phase::Gone) return;
  // Where the hand wants the object: the presentation pose, the scripted turn and move, tremor.
  const double omega = 2.0 * std::numbers::pi * spec_.tremorFrequency;
  const Vector2 tremor(spec_.tremorAmplitude * std::sin(omega * t + tremorPhase_),
                       spec_.tremorAmplitude * std::sin(1.3 * omega * t + 2.0 * tremorPhase_));
  const Vector2 anchor =
      restAnchor_ + smoothStep(t, spec_.moveTime, spec_.moveDuration) * spec_.moveDisplacement +
      tremor;
  hand.anchorVelocity = (anchor - hand.anchor) / h;
  hand.anchor = anchor;
  // The turn while the robot approaches goes out to rotationAngle and back over its duration.
  const double turn =
      (spec_.rotationTime >= 0.0 && t > spec_.rotationTime &&
       t < spec_.rotationTime + spec_.rotationDuration)
          ? std::sin(std::numbers::pi * (t - spec_.rotationTime) / spec_.rotationDuration)
          : 0.0;
  hand.anchorAngle = restAngle_ + turn * turn * spec_.rotationAngle;

  switch (phase_) {
    case Phase::Presenting:
      if (robotGrip > 0.5) {  // the giver sees the robot close its fingers on the object
        graspSeenAt_ = t;
        phase_ = Phase::Sharing;
      }
      break;
    case Phase::Sharing: {
      const double share = 1.0 - (1.0 - spec_.shareAfterGrasp) * ramp(t, graspSeenAt_, 0.3);
      hand.feedforward = Vector2(0.0, share * weight_);
      // The cue: a force or twist in the hand that the giver did not make (the robot moving
      // back); a torque counts as the force that makes it at a fingertip 5 cm away. What it
      // feels within contactDiscountTime of seeing the fingers close it puts down to the
      // contact itself (the "mild collision" that starts a transfer, Mason & MacKenzie 2005;
      // 0.1 s is about the 60–90 ms latency of people's grip responses to a load change, Cole &
      // Abbs 1988).
      const Vector2 unexpected = hand.force - hand.feedforward;
      const double felt =
          unexpected.norm() +
          std::abs(hand.torque -
                   cross2(rotation2(plant.objectPose().angle) * hand.objectPoint, hand.force)) /
              0.05;
      if (t > graspSeenAt_ + spec_.contactDiscountTime && felt > spec_.cueThreshold) {
        cueTime_ = t;
        phase_ = Phase::Reacting;
      }
      break;
    }
    case Phase::Reacting:
      if (t >= cueTime_ + reaction_) {
        releaseTime_ = t;
        opening_ = {hand.stiffness, hand.damping, hand.rotationalStiffness, hand.rotationalDamping};
        phase_ = Phase::Releasing;
      }
      break;
    case Phase::Releasing: {
      const double left = 1.0 - ramp(t, releaseTime_, spec_.releaseDuration);
      hand.gripForce = left * spec_.gripForce;
      hand.feedforward = left * Vector2(0.0, spec_.shareAfterGrasp * weight_);
      // A hand's stiffness is its muscles' and grows linearly with its grip, through the origin
      // (Höppner et al. 2013 PLoS ONE 8:e80889; Van Doren 1998 Motor Control 2:352; the arm's
      // endpoint stiffness with the grasp force, Takagi et al. 2020 Sci Rep,
      // doi:10.1038/s41598-019-57267-0): as the fingers open the hand lets go of its spring and
      // damping too, so it does not keep pulling the object back towards its rest pose with a force
      // its opening grip can no longer hold.
      hand.stiffness = left * opening_.stiffness;
      hand.damping = left * opening_.damping;
      hand.rotationalStiffness = left * opening_.rotationalStiffness;
      hand.rotationalDamping = left * opening_.rotationalDamping;
      if (left <= 0.0) {
        hand.active = false;
        phase_ = Phase::Gone;
      }
      break;
    }
    case Phase::Gone:
      break;
  }
}

HumanReceiver::HumanReceiver(const HumanReceiverSpec& spec, std::uint64_t seed, int handIndex)
    : spec_(spec), random_(seed, 202), hand_(handIndex) {
  const std::size_t events = spec.touches.size() + spec.shares.size() + spec.withdrawals.size() + 1;
  for (std::size_t i = 0; i < events; ++i)
    jitter_.push_back(random_.gaussian(0.0, spec.timingJitter));
}

void HumanReceiver::start(double t) {
  origin_ = t;
  phase_ = Phase::Waiting;
}

double HumanReceiver::eventTime(double nominal, int index) {
  return origin_ + std::max(0.0, nominal + jitter_[static_cast<std::size_t>(index)]);
}

void HumanReceiver::update(double t, double h, GraspPlant& plant, bool robotHolds) {
  if (!started()) return;
  HandGrasp& hand = plant.hand(hand_);
  const double weight = plant.object().mass * kGravity;

  // Touches: short pushes on the object without grasping it (disturbances in Wait).
  ExternalPush& push = plant.push();
  push.force.setZero();
  int index = 0;
  for (const TouchEvent& touch : spec_.touches) {
    const double start = eventTime(touch.time, index++);
    if (t >= start && t < start + touch.duration) {
      const double shape = std::sin(std::numbers::pi * (t - start) / touch.duration);
      push.force += shape * touch.force;
      push.objectPoint = touch.point;
      if (phase_ == Phase::Waiting) phase_ = Phase::Touching;
    }
  }
  if (phase_ == Phase::Touching && push.force.squaredNorm() == 0.0) phase_ = Phase::Waiting;

  // The latest of the share / withdraw / pull events decides what the hand does now.
  double latest = -1.0;
  int kind = -1;  // 0 share, 1 withdraw, 2 pull
  double fraction = 0.0;
  double rampTime = 0.3;
  for (const ShareEvent& share : spec_.shares) {
    const double at = eventTime(share.time, index++);
    if (at <= t && at > latest) {
      latest = at;
      kind = 0;
      fraction = share.fraction;
      rampTime = share.rampTime;
    }
  }
  for (const double withdrawal : spec_.withdrawals) {
    const double at = eventTime(withdrawal, index++);
    if (at <= t && at > latest) {
      latest = at;
      kind = 1;
    }
  }
  double pullAt = -1.0;
  if (spec_.pull.time >= 0.0) {
    pullAt = eventTime(spec_.pull.time, index);
    if (pullAt <= t && pullAt > latest) {
      latest = pullAt;
      kind = 2;
    }
  }

  auto grasp = [&]() {
    if (hand.active) return;
    hand.active = true;
    hand.objectPoint = spec_.handPoint;
    hand.anchor = plant.toWorld(spec_.handPoint);
    hand.anchorVelocity.setZero();
    hand.anchorAngle = plant.objectPose().angle;
    hand.stiffness = spec_.stiffness;
    hand.gripForce = spec_.gripForce;
    hand.friction = spec_.friction;
    hand.feedforward.setZero();
  };

  bool carrying = false;  // the hand means to carry hand.feedforward.y() of the held object
  if (kind == 0) {
    grasp();
    shareFraction_ = fraction;
    hand.feedforward = Vector2(0.0, fraction * weight * ramp(t, latest, rampTime));
    phase_ = Phase::Sharing;
    carrying = true;
  } else if (kind == 1 && hand.active) {
    const double left = 1.0 - ramp(t, latest, 0.2);
    hand.feedforward *= left;
    hand.gripForce = left * spec_.gripForce;
    if (left <= 0.0) {
      hand.active = false;
      phase_ = Phase::Withdrawn;
    }
  } else if (kind == 2) {
    grasp();
    if (pullStartedAt_ < 0.0) pullStartedAt_ = t;
    const Vector2 direction = spec_.pull.upward ? Vector2(0.0, 1.0) : Vector2(1.0, 0.0);
    if (robotHolds && phase_ != Phase::Holding) {
      // Taking the object: the receiver first comes to carry all of its weight (over the first
      // half of the ramp time), then pulls (over the ramp time after that).
      const double half = 0.5 * spec_.pull.rampTime;
      const double carried = shareFraction_ + (1.0 - shareFraction_) * ramp(t, latest, half);
      const double pulled = ramp(t, latest + half, spec_.pull.rampTime);
      hand.feedforward = Vector2(0.0, carried * weight) + spec_.pull.force * pulled * direction;
      phase_ = Phase::Pulling;
      carrying = true;
    } else {
      // The robot let go: the receiver takes the whole weight and carries the object away.
      if (phase_ != Phase::Holding) {
        phase_ = Phase::Holding;
        holdingSince_ = t;
      }
      const Vector2 target(0.0, weight);
      hand.feedforward += std::min(1.0, h / 0.1) * (target - hand.feedforward);
      // Carry the object away for a second, then keep it there.
      hand.anchorVelocity = (t - holdingSince_ < 1.0) ? Vector2(spec_.pull.speed * direction)
                                                      : Vector2(Vector2::Zero());
      hand.anchor += h * hand.anchorVelocity;
    }
  }

  // Load regulation while the robot still holds the object: the hand's spring about the point
  // where it took hold works against the robot's arm (the object rises as the hand lifts), so on
  // its own the hand would carry less than it means to. A person feels the load in the hand and
  // lifts until it is the intended one; the hand's equilibrium point moves with the shortfall of
  // the upward force of the last step (first order, time constant loadRegulationTime).
  if (carrying && spec_.loadRegulationTime > 0.0 && hand.stiffness > 0.0) {
    const double shortfall = hand.feedforward.y() - hand.force.y();
    hand.anchor.y() += h * shortfall / (hand.stiffness * spec_.loadRegulationTime);
  }
}

}  // namespace handover::drivers::sim
