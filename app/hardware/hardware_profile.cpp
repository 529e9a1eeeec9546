// Loading and validating hardware profiles (hardware_profile.hpp).
#include "app/hardware/hardware_profile.hpp"

#include <QDir>
#include <QFileInfo>
#include <cmath>

#include "app/build_folders.hpp"

namespace handover::app {
namespace {

constexpr double kAny = 1e12;

std::string choice(const JsonFields& fields, const QString& key,
                   std::initializer_list<const char*> allowed) {
  const std::string value = fields.string(key);
  QString list;
  for (const char* option : allowed) {
    if (value == option) return value;
    list += (list.isEmpty() ? QString() : QStringLiteral(", ")) + QLatin1String(option);
  }
  fields.fail(key, QStringLiteral("is \"") + QString::fromStdString(value) +
                       QStringLiteral("\"; this build has: ") + list);
}

}  // namespace

int deviceCount(const HardwareProfile& profile) {
  int count = 0;
  for (const HardwareRobotProfile& robot : profile.robots) {
    count += 3 + (robot.camera.kind != "none" ? 1 : 0);
  }
  return count;
}

HardwareProfile loadHardwareProfile(const QString& path) {
  return parseHardwareProfile(readJsonObjectFile(path), path);
}

HardwareProfile parseHardwareProfile(const QJsonObject& json, const QString& file) {
  const JsonFields f(file, QString(), json);
  f.rejectUnknownKeys({"schema", "version", "name", "description", "task", "duration", "robots"});
  if (f.string(QStringLiteral("schema")) != "handover-studio/hardware-profile") {
    f.fail(QStringLiteral("schema"),
           QStringLiteral("must be \"handover-studio/hardware-profile\""));
  }
  if (f.number(QStringLiteral("version"), 1, 1) != 1) {
    f.fail(QStringLiteral("version"), QStringLiteral("must be 1"));
  }
  HardwareProfile profile;
  profile.file = file;
  profile.name = f.string(QStringLiteral("name"));
  if (f.has(QStringLiteral("description"))) {
    profile.description = f.string(QStringLiteral("description"));
  }
  profile.task = choice(f, QStringLiteral("task"), {"r2h", "h2r", "r2r"});
  profile.duration = f.number(QStringLiteral("duration"), 0.1, 3600.0);
  const QDir folder = QFileInfo(file).absoluteDir();
  const QJsonArray robots = f.array(QStringLiteral("robots"));
  const int wanted = profile.task == "r2r" ? 2 : 1;
  if (robots.size() != wanted) {
    f.fail(QStringLiteral("robots"), QStringLiteral("has ") + QString::number(robots.size()) +
                                         QStringLiteral(" entries; task \"") +
                                         QString::fromStdString(profile.task) +
                                         QStringLiteral("\" needs ") + QString::number(wanted));
  }
  for (int i = 0; i < robots.size(); ++i) {
    const JsonFields r = f.element(robots, QStringLiteral("robots"), i);
    r.rejectUnknownKeys({"robot", "gripper", "fingertips", "camera", "arm", "friction",
                         "object_width", "initial_grip"});
    HardwareRobotProfile robot;
    robot.robot = r.string(QStringLiteral("robot"));

    const JsonFields g = r.child(QStringLiteral("gripper"));
    g.rejectUnknownKeys({"kind", "model", "address", "port", "limits", "force_gain"});
    robot.gripper.kind = choice(g, QStringLiteral("kind"), {"wsg"});
    robot.gripper.model = choice(g, QStringLiteral("model"), {"WSG-50", "WSG-32"});
    robot.gripper.address = g.string(QStringLiteral("address"));
    if (robot.gripper.address.empty()) {
      g.fail(QStringLiteral("address"), QStringLiteral("is empty; give the gripper's host or IP"));
    }
    robot.gripper.port = static_cast<int>(g.optionalNumber(QStringLiteral("port"), 1, 65535, 1000));
    // The device's own range bounds what a profile may allow (WSG-50: 110 mm, 420 mm/s, 80 N).
    const bool wsg32 = robot.gripper.model == "WSG-32";
    const double widthCap = wsg32 ? 0.068 : 0.110;
    const double speedCap = wsg32 ? 0.400 : 0.420;
    const double forceCap = wsg32 ? 50.0 : 80.0;
    const JsonFields limits = g.child(QStringLiteral("limits"));
    limits.rejectUnknownKeys({"max_width", "max_speed", "max_force"});
    robot.gripper.limits.maxWidth = limits.number(QStringLiteral("max_width"), 0.001, widthCap);
    robot.gripper.limits.maxSpeed = limits.number(QStringLiteral("max_speed"), 0.001, speedCap);
    robot.gripper.limits.maxForce = limits.number(QStringLiteral("max_force"), 0.5, forceCap);
    robot.gripper.forceGain =
        g.optionalNumber(QStringLiteral("force_gain"), 1e-6, 0.1, robot.gripper.forceGain);

    const JsonFields t = r.child(QStringLiteral("fingertips"));
    t.rejectUnknownKeys(
        {"kind", "devices", "calibrations", "force_range", "torque_range", "silence_limit"});
    robot.fingertips.silenceLimit =
        t.optionalNumber(QStringLiteral("silence_limit"), 0.002, 1.0,
                         HardwareFingertipsProfile::kDefaultSilenceLimit);
    robot.fingertips.forceRange =
        t.optionalNumber(QStringLiteral("force_range"), 1.0, 10000.0, 0.0);
    robot.fingertips.torqueRange =
        t.optionalNumber(QStringLiteral("torque_range"), 0.01, 100.0, 0.0);
    robot.fingertips.kind = choice(t, QStringLiteral("kind"), {"suntouch"});
    const QJsonArray devices = t.array(QStringLiteral("devices"));
    const QJsonArray calibrations = t.array(QStringLiteral("calibrations"));
    if (devices.size() != 2) {
      t.fail(QStringLiteral("devices"),
             QStringLiteral("needs 2 serial devices (finger 0, finger 1)"));
    }
    if (calibrations.size() != 2) {
      t.fail(QStringLiteral("calibrations"),
             QStringLiteral("needs 2 calibration files (finger 0, finger 1)"));
    }
    for (int k = 0; k < 2; ++k) {
      if (!devices.at(k).isString() || devices.at(k).toString().isEmpty()) {
        t.fail(QStringLiteral("devices"), QStringLiteral("entries must be device paths"));
      }
      if (!calibrations.at(k).isString() || calibrations.at(k).toString().isEmpty()) {
        t.fail(QStringLiteral("calibrations"), QStringLiteral("entries must be file paths"));
      }
      robot.fingertips.devices[static_cast<std::size_t>(k)] =
          devices.at(k).toString().toStdString();
      robot.fingertips.calibrations[static_cast<std::size_t>(k)] =
          QDir::cleanPath(folder.absoluteFilePath(calibrations.at(k).toString())).toStdString();
    }

    const bool needsCamera = profile.task == "h2r" || (profile.task == "r2r" && i == 0);
    if (r.has(QStringLiteral("camera")) && r.object().value(QStringLiteral("camera")).isObject()) {
      const JsonFields c = r.child(QStringLiteral("camera"));
      c.rejectUnknownKeys({"kind", "color_device", "depth_device", "calibration", "frame_rate",
                           "folder", "paced", "target", "stale_after"});
      HardwareCameraProfile& camera = robot.camera;
      camera.kind = choice(c, QStringLiteral("kind"), {"none", "uvc", "folder"});
      const auto path = [&](const char* key) {
        const std::string value = c.string(QString::fromLatin1(key));
        if (value.empty())
          c.fail(QString::fromLatin1(key), QStringLiteral("is empty; give a path"));
        return QDir::cleanPath(folder.absoluteFilePath(QString::fromStdString(value)))
            .toStdString();
      };
      if (camera.kind == "uvc") {
        camera.colorDevice = c.string(QStringLiteral("color_device"));
        if (camera.colorDevice.empty()) {
          c.fail(QStringLiteral("color_device"), QStringLiteral("is empty; give a video node"));
        }
        if (c.has(QStringLiteral("depth_device")))
          camera.depthDevice = c.string(QStringLiteral("depth_device"));
        camera.calibration = path("calibration");
        camera.frameRate = c.optionalNumber(QStringLiteral("frame_rate"), 1.0, 120.0, 30.0);
      } else if (camera.kind == "folder") {
        camera.folder = path("folder");
        camera.paced = c.optionalBoolean(QStringLiteral("paced"), true);
      }
      if (camera.kind != "none") {
        // A path (from the profile's folder), or the name of one of the build's target images
        // (handover_make_object_targets: object_A.hvt, …).
        const std::string target = c.string(QStringLiteral("target"));
        if (target.empty())
          c.fail(QStringLiteral("target"),
                 QStringLiteral("is empty; give the grasp's target image"));
        const QString relative = folder.absoluteFilePath(QString::fromStdString(target));
        const bool bareName = target.find('/') == std::string::npos;
        camera.target = !QFileInfo::exists(relative) && bareName
                            ? QDir(QString::fromUtf8(buildTargetDir()))
                                  .filePath(QString::fromStdString(target))
                                  .toStdString()
                            : QDir::cleanPath(relative).toStdString();
        camera.staleAfter = c.optionalNumber(QStringLiteral("stale_after"), 0.01, 5.0, 0.2);
        if (i != 0 || !needsCamera) {
          c.fail(QStringLiteral("kind"),
                 QStringLiteral("is \"") + QString::fromStdString(camera.kind) +
                     QStringLiteral("\", but only robots[0] servos by camera, and only in \"h2r\" "
                                    "and as the r2r receiver; use \"none\""));
        }
      }
    } else if (r.has(QStringLiteral("camera"))) {
      choice(r, QStringLiteral("camera"), {"none"});  // the short form
    }
    if (needsCamera && robot.camera.kind == "none") {
      r.fail(QStringLiteral("camera"),
             QStringLiteral("is \"none\", but robot ") + QString::number(i) +
                 QStringLiteral(" servos to its grasp by camera in task \"") +
                 QString::fromStdString(profile.task) +
                 QStringLiteral("\": give {\"kind\": \"uvc\", …} or {\"kind\": \"folder\", …} "
                                "with the grasp's target image"));
    }

    const JsonFields a = r.child(QStringLiteral("arm"));
    a.rejectUnknownKeys({"kind", "position", "angle"});
    robot.arm.kind = choice(a, QStringLiteral("kind"), {"simulated"});
    const QJsonArray position = a.array(QStringLiteral("position"));
    if (position.size() != 2)
      a.fail(QStringLiteral("position"), QStringLiteral("needs [x, y] in m"));
    for (int k = 0; k < 2; ++k) {
      robot.arm.position[static_cast<std::size_t>(k)] =
          a.arrayNumber(position, QStringLiteral("position"), k, -10.0, 10.0);
    }
    robot.arm.angle = a.optionalNumber(QStringLiteral("angle"), -7.0, 7.0, 0.0);

    const JsonFields friction = r.child(QStringLiteral("friction"));
    friction.rejectUnknownKeys({"mu", "delta", "viscous_per_area", "sigma1"});
    robot.mu = friction.number(QStringLiteral("mu"), 0.01, 5.0);
    robot.delta = friction.number(QStringLiteral("delta"), 1e-5, 0.05);
    robot.viscousPerArea = friction.number(QStringLiteral("viscous_per_area"), 0.0, kAny);
    robot.sigma1 = friction.optionalNumber(QStringLiteral("sigma1"), 0.0, 10.0, 0.0);
    robot.objectWidth = r.number(QStringLiteral("object_width"), 0.001, widthCap);
    robot.initialGrip =
        r.optionalNumber(QStringLiteral("initial_grip"), 0.0, robot.gripper.limits.maxForce, 0.0);
    profile.robots.push_back(std::move(robot));
  }
  return profile;
}

}  // namespace handover::app
