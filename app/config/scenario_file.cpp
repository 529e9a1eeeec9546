// Reading and validating scenario files.
#include "app/config/scenario_file.hpp"

#include <cmath>

namespace handover::app {
namespace {

using drivers::sim::Vector2;
namespace sim = drivers::sim;

constexpr double kLarge = 1e9;

Vector2 vector2(const JsonFields& fields, const QString& key, double min, double max) {
  const QJsonArray array = fields.array(key);
  if (array.size() != 2) {
    fields.fail(key, QStringLiteral("has ") + QString::number(array.size()) +
                         QStringLiteral(" entries; expected 2 (x, y)"));
  }
  return {fields.arrayNumber(array, key, 0, min, max), fields.arrayNumber(array, key, 1, min, max)};
}

Vector2 optionalVector2(const JsonFields& fields, const QString& key, double min, double max,
                        const Vector2& fallback) {
  return fields.has(key) ? vector2(fields, key, min, max) : fallback;
}

// A point on the object (object frame, centre of gravity at the origin): a grasp point, a hand's
// hold, a touch. It must lie within the object's in-plane extent.
Vector2 pointOnObject(const JsonFields& f, const QString& key, const ObjectSpec& object,
                      const Vector2& fallback) {
  const Vector2 point = optionalVector2(f, key, -1.0, 1.0, fallback);
  const Vector2 half(0.5 * object.size[0], 0.5 * object.size[1]);
  if (std::abs(point.x()) > half.x() || std::abs(point.y()) > half.y()) {
    f.fail(key, QStringLiteral("(") + formatNumber(point.x()) + QStringLiteral(", ") +
                    formatNumber(point.y()) +
                    QStringLiteral(") lies outside the object; allowed |x| ≤ ") +
                    formatNumber(half.x()) + QStringLiteral(", |y| ≤ ") + formatNumber(half.y()) +
                    QStringLiteral(" m"));
  }
  return point;
}

void readSensor(const JsonFields& f, sim::FingertipSensorParameters& s) {
  f.rejectUnknownKeys({"rate", "delay", "force_noise", "torque_noise", "force_bias", "torque_bias",
                       "force_resolution", "torque_resolution", "spike_probability",
                       "spike_magnitude", "dropout_probability", "force_range", "torque_range"});
  s.rate = f.optionalNumber(QStringLiteral("rate"), 10.0, 5000.0, s.rate);
  s.delay = f.optionalNumber(QStringLiteral("delay"), 0.0, 0.1, s.delay);
  s.forceNoise = f.optionalNumber(QStringLiteral("force_noise"), 0.0, 5.0, s.forceNoise);
  s.torqueNoise = f.optionalNumber(QStringLiteral("torque_noise"), 0.0, 0.05, s.torqueNoise);
  s.forceBias = f.optionalNumber(QStringLiteral("force_bias"), 0.0, 5.0, s.forceBias);
  s.torqueBias = f.optionalNumber(QStringLiteral("torque_bias"), 0.0, 0.05, s.torqueBias);
  s.forceResolution =
      f.optionalNumber(QStringLiteral("force_resolution"), 0.0, 1.0, s.forceResolution);
  s.torqueResolution =
      f.optionalNumber(QStringLiteral("torque_resolution"), 0.0, 0.01, s.torqueResolution);
  s.spikeProbability =
      f.optionalNumber(QStringLiteral("spike_probability"), 0.0, 0.5, s.spikeProbability);
  s.spikeMagnitude =
      f.optionalNumber(QStringLiteral("spike_magnitude"), 0.0, 100.0, s.spikeMagnitude);
  s.dropoutProbability =
      f.optionalNumber(QStringLiteral("dropout_probability"), 0.0, 0.9, s.dropoutProbability);
  s.forceRange = f.optionalNumber(QStringLiteral("force_range"), 1.0, 10000.0, s.forceRange);
  s.torqueRange = f.optionalNumber(QStringLiteral("torque_range"), 0.01, 100.0, s.torqueRange);
}

// The plant's own friction (docs/method.md §9.2): by default the object database's μ, δ and β_a;
// where the entry has a constant σ1, the plant's β_a is the one for which Eq. 11 gives that σ1 at
// the grip the scenario holds with (pure rotation: σ1 = β_a·π·ρ⁴/2, ρ = δ·(f_n/2)^γ per fingertip).
// A scenario's pad may override each (the world differs from what the controller believes).
double viscousPerAreaForSigma1(const sim::PadProperties& pad, double sigma1, double grip) {
  const double rho = pad.radiusScale * std::pow(0.5 * grip, pad.radiusExponent);
  return sigma1 / (0.5 * M_PI * std::pow(rho, 4.0));
}

void readPlantFriction(const JsonFields& f, sim::RobotSpec& robot) {
  sim::PadProperties& pad = robot.pad;
  pad.friction = robot.belief.mu;
  pad.radiusScale = robot.belief.delta;
  pad.viscousPerArea = robot.belief.viscousPerArea;
  if (!f.has(QStringLiteral("pad"))) {
    if (robot.belief.sigma1 > 0.0) {
      pad.viscousPerArea = viscousPerAreaForSigma1(pad, robot.belief.sigma1, robot.initialGrip);
    }
    return;
  }
  const JsonFields p = f.child(QStringLiteral("pad"));
  pad.friction = p.optionalNumber(QStringLiteral("friction"), 0.01, 3.0, pad.friction);
  pad.radiusScale = p.optionalNumber(QStringLiteral("delta"), 1e-5, 0.1, pad.radiusScale);
  if (p.has(QStringLiteral("viscous_per_area"))) {
    pad.viscousPerArea = p.number(QStringLiteral("viscous_per_area"), 0.0, 1e12);
  } else if (robot.belief.sigma1 > 0.0) {
    pad.viscousPerArea = viscousPerAreaForSigma1(pad, robot.belief.sigma1, robot.initialGrip);
  }
  pad.viscousSaturation =
      p.optionalNumber(QStringLiteral("viscous_saturation"), 0.0, 100.0, pad.viscousSaturation);
}

sim::RobotSpec readRobot(const JsonFields& f, const ObjectSpec& object) {
  f.rejectUnknownKeys({"robot", "grasp_point", "grasp_angle", "start_offset", "starts_holding",
                       "initial_grip", "pad", "gripper", "arm", "sensor"});
  sim::RobotSpec robot;
  robot.robot = f.string(QStringLiteral("robot"));
  const ObjectFriction* friction = object.frictionFor(robot.robot);
  if (friction == nullptr) {
    QString known;
    for (const ObjectFriction& entry : object.friction) {
      known += (known.isEmpty() ? QString() : QStringLiteral(", ")) +
               QString::fromStdString(entry.robot);
    }
    f.fail(QStringLiteral("robot"), QStringLiteral("\"") + QString::fromStdString(robot.robot) +
                                        QStringLiteral("\" has no friction entry for object ") +
                                        QString::fromStdString(object.id) +
                                        QStringLiteral("; allowed: ") + known);
  }
  robot.belief.mu = friction->mu;
  robot.belief.delta = friction->delta;
  robot.belief.viscousPerArea = friction->viscousPerArea;
  robot.belief.sigma1 = friction->sigma1;
  // The pad's stiffness follows its softness, the δ of its fingertip entry (a scenario's pad may
  // set another; its δ override models a contact size the controller does not expect, not a
  // different pad, and leaves the stiffness).
  robot.pad.bristleStiffnessPerArea = sim::thinLayerBristleStiffness(friction->delta);
  const Vector2 defaultGrasp(-object.graspToCog[0], -object.graspToCog[1]);
  robot.graspPoint = pointOnObject(f, QStringLiteral("grasp_point"), object, defaultGrasp);
  robot.graspAngle = f.optionalNumber(QStringLiteral("grasp_angle"), -7.0, 7.0, robot.graspAngle);
  robot.startOffset =
      optionalVector2(f, QStringLiteral("start_offset"), -2.0, 2.0, robot.startOffset);
  robot.startsHolding = f.optionalBoolean(QStringLiteral("starts_holding"), robot.startsHolding);
  robot.initialGrip =
      f.optionalNumber(QStringLiteral("initial_grip"), 0.1, 80.0, robot.initialGrip);
  if (f.has(QStringLiteral("pad"))) {
    const JsonFields pad = f.child(QStringLiteral("pad"));
    pad.rejectUnknownKeys({"stiffness", "pressure_exponent", "radius_exponent",
                           "bristle_stiffness_per_area", "rings", "sectors", "friction", "delta",
                           "viscous_per_area", "viscous_saturation"});
    robot.padStiffness =
        pad.optionalNumber(QStringLiteral("stiffness"), 100.0, 1e6, robot.padStiffness);
    robot.pad.pressureExponent = pad.optionalNumber(QStringLiteral("pressure_exponent"), 1.0,
                                                    1000.0, robot.pad.pressureExponent);
    robot.pad.radiusExponent =
        pad.optionalNumber(QStringLiteral("radius_exponent"), 0.01, 1.0, robot.pad.radiusExponent);
    robot.pad.bristleStiffnessPerArea = pad.optionalNumber(
        QStringLiteral("bristle_stiffness_per_area"), 1e6, 1e13, robot.pad.bristleStiffnessPerArea);
    robot.pad.rings =
        static_cast<int>(pad.optionalNumber(QStringLiteral("rings"), 1, 64, robot.pad.rings));
    robot.pad.sectors =
        static_cast<int>(pad.optionalNumber(QStringLiteral("sectors"), 4, 256, robot.pad.sectors));
  }
  readPlantFriction(f, robot);
  if (f.has(QStringLiteral("gripper"))) {
    const JsonFields g = f.child(QStringLiteral("gripper"));
    g.rejectUnknownKeys({"max_force", "max_width", "max_speed", "command_rate", "force_loop_gain"});
    robot.gripper.maxForce =
        g.optionalNumber(QStringLiteral("max_force"), 1.0, 200.0, robot.gripper.maxForce);
    robot.gripper.maxWidth =
        g.optionalNumber(QStringLiteral("max_width"), 0.01, 0.3, robot.gripper.maxWidth);
    robot.gripper.maxSpeed =
        g.optionalNumber(QStringLiteral("max_speed"), 0.001, 1.0, robot.gripper.maxSpeed);
    robot.gripper.commandRate =
        g.optionalNumber(QStringLiteral("command_rate"), 1.0, 1000.0, robot.gripper.commandRate);
    robot.gripper.forceLoopGain =
        g.optionalNumber(QStringLiteral("force_loop_gain"), 1e-5, 0.1, robot.gripper.forceLoopGain);
  }
  if (f.has(QStringLiteral("arm"))) {
    const JsonFields a = f.child(QStringLiteral("arm"));
    a.rejectUnknownKeys({"compliant", "stiffness", "rotational_stiffness", "damping_ratio",
                         "max_speed", "max_acceleration"});
    sim::ArmCompliance& c = robot.compliance;
    c.enabled = a.optionalBoolean(QStringLiteral("compliant"), c.enabled);
    c.stiffness = a.optionalNumber(QStringLiteral("stiffness"), 100.0, 1e6, c.stiffness);
    c.rotationalStiffness =
        a.optionalNumber(QStringLiteral("rotational_stiffness"), 1.0, 1e4, c.rotationalStiffness);
    c.dampingRatio = a.optionalNumber(QStringLiteral("damping_ratio"), 0.1, 5.0, c.dampingRatio);
    robot.arm.maxLinearSpeed =
        a.optionalNumber(QStringLiteral("max_speed"), 0.01, 3.0, robot.arm.maxLinearSpeed);
    robot.arm.maxLinearAcceleration = a.optionalNumber(QStringLiteral("max_acceleration"), 0.1,
                                                       50.0, robot.arm.maxLinearAcceleration);
  }
  if (f.has(QStringLiteral("sensor"))) readSensor(f.child(QStringLiteral("sensor")), robot.sensor);
  return robot;
}

sim::HumanGiverSpec readGiver(const JsonFields& f, const ObjectSpec& object, double duration) {
  f.rejectUnknownKeys({"hand_point", "grip_force", "stiffness", "tremor_amplitude",
                       "tremor_frequency", "rotation", "move", "share_after_grasp", "cue_threshold",
                       "contact_discount_time", "reaction_time", "release_duration"});
  sim::HumanGiverSpec g;
  g.enabled = true;
  g.handPoint = pointOnObject(f, QStringLiteral("hand_point"), object, g.handPoint);
  g.gripForce = f.optionalNumber(QStringLiteral("grip_force"), 0.5, 100.0, g.gripForce);
  g.stiffness = f.optionalNumber(QStringLiteral("stiffness"), 10.0, 1e4, g.stiffness);
  g.tremorAmplitude =
      f.optionalNumber(QStringLiteral("tremor_amplitude"), 0.0, 0.01, g.tremorAmplitude);
  g.tremorFrequency =
      f.optionalNumber(QStringLiteral("tremor_frequency"), 0.1, 30.0, g.tremorFrequency);
  if (f.has(QStringLiteral("rotation"))) {
    const JsonFields r = f.child(QStringLiteral("rotation"));
    r.rejectUnknownKeys({"time", "angle", "duration"});
    g.rotationTime = r.number(QStringLiteral("time"), 0.0, duration);
    g.rotationAngle = r.number(QStringLiteral("angle"), -3.2, 3.2);
    g.rotationDuration =
        r.optionalNumber(QStringLiteral("duration"), 0.01, 10.0, g.rotationDuration);
  }
  if (f.has(QStringLiteral("move"))) {
    const JsonFields m = f.child(QStringLiteral("move"));
    m.rejectUnknownKeys({"time", "displacement", "duration"});
    g.moveTime = m.number(QStringLiteral("time"), 0.0, duration);
    g.moveDisplacement = vector2(m, QStringLiteral("displacement"), -0.5, 0.5);
    g.moveDuration = m.optionalNumber(QStringLiteral("duration"), 0.01, 10.0, g.moveDuration);
  }
  g.shareAfterGrasp =
      f.optionalNumber(QStringLiteral("share_after_grasp"), 0.0, 1.0, g.shareAfterGrasp);
  g.cueThreshold = f.optionalNumber(QStringLiteral("cue_threshold"), 0.05, 20.0, g.cueThreshold);
  g.contactDiscountTime =
      f.optionalNumber(QStringLiteral("contact_discount_time"), 0.0, 1.0, g.contactDiscountTime);
  if (f.has(QStringLiteral("reaction_time"))) {
    const JsonFields r = f.child(QStringLiteral("reaction_time"));
    r.rejectUnknownKeys({"mean", "deviation"});
    g.reaction.mean = r.number(QStringLiteral("mean"), 0.05, 3.0);
    g.reaction.deviation =
        r.optionalNumber(QStringLiteral("deviation"), 0.0, 1.0, g.reaction.deviation);
  }
  g.releaseDuration =
      f.optionalNumber(QStringLiteral("release_duration"), 0.01, 3.0, g.releaseDuration);
  return g;
}

sim::HumanReceiverSpec readReceiver(const JsonFields& f, const ObjectSpec& object,
                                    double duration) {
  f.rejectUnknownKeys({"hand_point", "grip_force", "stiffness", "touches", "shares", "withdrawals",
                       "pull", "timing_jitter", "load_regulation_time"});
  sim::HumanReceiverSpec r;
  r.enabled = true;
  r.handPoint = pointOnObject(f, QStringLiteral("hand_point"), object, r.handPoint);
  r.gripForce = f.optionalNumber(QStringLiteral("grip_force"), 0.5, 100.0, r.gripForce);
  r.stiffness = f.optionalNumber(QStringLiteral("stiffness"), 10.0, 1e4, r.stiffness);
  r.timingJitter = f.optionalNumber(QStringLiteral("timing_jitter"), 0.0, 5.0, r.timingJitter);
  r.loadRegulationTime =
      f.optionalNumber(QStringLiteral("load_regulation_time"), 0.0, 2.0, r.loadRegulationTime);
  if (f.has(QStringLiteral("touches"))) {
    const QJsonArray touches = f.array(QStringLiteral("touches"));
    for (int i = 0; i < touches.size(); ++i) {
      const JsonFields t = f.element(touches, QStringLiteral("touches"), i);
      t.rejectUnknownKeys({"time", "force", "duration", "point"});
      sim::TouchEvent touch;
      touch.time = t.number(QStringLiteral("time"), 0.0, duration);
      touch.force = vector2(t, QStringLiteral("force"), -20.0, 20.0);
      touch.duration = t.optionalNumber(QStringLiteral("duration"), 0.01, 5.0, touch.duration);
      touch.point = pointOnObject(t, QStringLiteral("point"), object, touch.point);
      r.touches.push_back(touch);
    }
  }
  if (f.has(QStringLiteral("shares"))) {
    const QJsonArray shares = f.array(QStringLiteral("shares"));
    for (int i = 0; i < shares.size(); ++i) {
      const JsonFields s = f.element(shares, QStringLiteral("shares"), i);
      s.rejectUnknownKeys({"time", "fraction", "ramp_time"});
      sim::ShareEvent share;
      share.time = s.number(QStringLiteral("time"), 0.0, duration);
      share.fraction = s.number(QStringLiteral("fraction"), 0.0, 1.0);
      share.rampTime = s.optionalNumber(QStringLiteral("ramp_time"), 0.0, 5.0, share.rampTime);
      r.shares.push_back(share);
    }
  }
  if (f.has(QStringLiteral("withdrawals"))) {
    const QJsonArray withdrawals = f.array(QStringLiteral("withdrawals"));
    for (int i = 0; i < withdrawals.size(); ++i) {
      r.withdrawals.push_back(
          f.arrayNumber(withdrawals, QStringLiteral("withdrawals"), i, 0.0, duration));
    }
  }
  if (f.has(QStringLiteral("pull"))) {
    const JsonFields p = f.child(QStringLiteral("pull"));
    p.rejectUnknownKeys({"time", "direction", "force", "ramp_time", "speed"});
    r.pull.time = p.number(QStringLiteral("time"), 0.0, duration);
    const std::string direction = p.string(QStringLiteral("direction"));
    if (direction != "up" && direction != "out") {
      p.fail(QStringLiteral("direction"),
             QStringLiteral("\"") + QString::fromStdString(direction) +
                 QStringLiteral("\" is not allowed; allowed \"up\" or \"out\""));
    }
    r.pull.upward = direction == "up";
    r.pull.force = p.optionalNumber(QStringLiteral("force"), 0.05, 50.0, r.pull.force);
    r.pull.rampTime = p.optionalNumber(QStringLiteral("ramp_time"), 0.0, 5.0, r.pull.rampTime);
    r.pull.speed = p.optionalNumber(QStringLiteral("speed"), 0.0, 2.0, r.pull.speed);
  }
  return r;
}

}  // namespace

sim::ScenarioSpec loadScenario(const QString& path, const ObjectDatabase& objects) {
  return loadScenario(readJsonObjectFile(path), path, objects);
}

sim::ScenarioSpec loadScenario(const QJsonObject& json, const QString& origin,
                               const ObjectDatabase& objects) {
  const JsonFields root(origin, QString(), json);
  root.rejectUnknownKeys({"schema", "version", "name", "description", "task", "object", "duration",
                          "seed", "plant_step", "object_start", "robots", "human_giver",
                          "human_receiver", "partner_grip_profile"});
  if (root.string(QStringLiteral("schema")) != "handover-studio/scenario") {
    root.fail(QStringLiteral("schema"), QStringLiteral("must be \"handover-studio/scenario\""));
  }
  const int version = static_cast<int>(root.number(QStringLiteral("version"), 1, 1000));
  if (version != kScenarioVersion) {
    root.fail(QStringLiteral("version"), QStringLiteral("value ") + QString::number(version) +
                                             QStringLiteral(" is not supported; allowed ") +
                                             QString::number(kScenarioVersion));
  }
  sim::ScenarioSpec spec;
  spec.version = version;
  spec.name = root.string(QStringLiteral("name"));
  const std::string task = root.string(QStringLiteral("task"));
  if (task == "h2r") {
    spec.task = sim::TaskKind::H2R;
  } else if (task == "r2h") {
    spec.task = sim::TaskKind::R2H;
  } else if (task == "h2r+r2h") {
    spec.task = sim::TaskKind::H2RThenR2H;
  } else if (task == "r2r") {
    spec.task = sim::TaskKind::R2R;
  } else {
    root.fail(QStringLiteral("task"), QStringLiteral("\"") + QString::fromStdString(task) +
                                          QStringLiteral("\" is not allowed; allowed \"h2r\", "
                                                         "\"r2h\", \"h2r+r2h\" or \"r2r\""));
  }
  const std::string objectId = root.string(QStringLiteral("object"));
  const ObjectSpec* object = objects.find(objectId);
  if (object == nullptr) {
    QString known;
    for (const ObjectSpec& o : objects.objects()) {
      known += (known.isEmpty() ? QString() : QStringLiteral(", ")) + QString::fromStdString(o.id);
    }
    root.fail(QStringLiteral("object"),
              QStringLiteral("\"") + QString::fromStdString(objectId) +
                  QStringLiteral("\" is not in the object database; allowed: ") + known);
  }
  spec.object.id = object->id;
  spec.object.shape = object->shape;
  spec.object.mass = object->mass;
  spec.object.width = object->size[2];
  spec.object.extent = Vector2(object->size[0], object->size[1]);
  spec.object.graspToCog = Vector2(object->graspToCog[0], object->graspToCog[1]);
  spec.duration = root.number(QStringLiteral("duration"), 0.1, 3600.0);
  spec.seed = static_cast<std::uint64_t>(root.number(QStringLiteral("seed"), 0.0, 4294967295.0));
  spec.plantStep = root.optionalNumber(QStringLiteral("plant_step"), 1e-5, 0.002, spec.plantStep);
  spec.objectStart =
      optionalVector2(root, QStringLiteral("object_start"), -kLarge, kLarge, spec.objectStart);

  const QJsonArray robots = root.array(QStringLiteral("robots"));
  const int needed = spec.task == sim::TaskKind::R2R ? 2 : 1;
  if (robots.size() != needed) {
    root.fail(QStringLiteral("robots"), QStringLiteral("has ") + QString::number(robots.size()) +
                                            QStringLiteral(" entries; task \"") +
                                            QString::fromStdString(task) +
                                            QStringLiteral("\" needs ") + QString::number(needed));
  }
  for (int i = 0; i < robots.size(); ++i) {
    spec.robots.push_back(readRobot(root.element(robots, QStringLiteral("robots"), i), *object));
  }
  if (root.has(QStringLiteral("human_giver"))) {
    spec.giver = readGiver(root.child(QStringLiteral("human_giver")), *object, spec.duration);
  }
  if (root.has(QStringLiteral("human_receiver"))) {
    spec.receiver =
        readReceiver(root.child(QStringLiteral("human_receiver")), *object, spec.duration);
  }
  const bool needsGiver = spec.task == sim::TaskKind::H2R || spec.task == sim::TaskKind::H2RThenR2H;
  const bool needsReceiver =
      spec.task == sim::TaskKind::R2H || spec.task == sim::TaskKind::H2RThenR2H;
  if (needsGiver && !spec.giver.enabled) {
    root.fail(QStringLiteral("human_giver"), QStringLiteral("missing; task \"") +
                                                 QString::fromStdString(task) +
                                                 QStringLiteral("\" needs a human giver"));
  }
  if (needsReceiver && !spec.receiver.enabled) {
    root.fail(QStringLiteral("human_receiver"), QStringLiteral("missing; task \"") +
                                                    QString::fromStdString(task) +
                                                    QStringLiteral("\" needs a human receiver"));
  }
  if (root.has(QStringLiteral("partner_grip_profile"))) {
    const QJsonArray profile = root.array(QStringLiteral("partner_grip_profile"));
    double last = -1.0;
    for (int i = 0; i < profile.size(); ++i) {
      const QJsonArray point = profile.at(i).toArray();
      const QString key = QStringLiteral("partner_grip_profile[%1]").arg(i);
      if (point.size() != 2) {
        root.fail(key, QStringLiteral("must be [time, force]"));
      }
      sim::GripProfilePoint p;
      p.time = root.arrayNumber(point, key, 0, 0.0, spec.duration);
      p.force = root.arrayNumber(point, key, 1, 0.0, 200.0);
      if (p.time < last) root.fail(key, QStringLiteral("times must not decrease"));
      last = p.time;
      spec.partnerGripProfile.push_back(p);
    }
  }
  return spec;
}

}  // namespace handover::app
