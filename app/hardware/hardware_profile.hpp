// A hardware profile (resources/hardware/*.json): the rig's robots — which WSG at which address
// with which limits, which SUNTouch fingertips on which serial devices with which calibration
// files, the camera, the arm interface — and the Table 1 friction each robot's controller
// believes. Loaded and validated like a scenario: a ConfigError names the file, the key, the
// value found and what is allowed.
#pragma once

#include <QString>
#include <array>
#include <string>
#include <vector>

#include "app/config/json_fields.hpp"
#include "drivers/wsg/wsg_client.hpp"

namespace handover::app {

struct HardwareGripperProfile {
  std::string kind = "wsg";  // the one implemented: the Weiss WSG-50 / WSG-32 (drivers/wsg)
  std::string model = "WSG-50";
  std::string address;
  int port = 1000;
  drivers::wsg::WsgLimits limits;
  double forceGain = 1.5e-3;  // m/s per N, the host force loop (drivers/wsg/wsg_gripper.hpp)
};

struct HardwareFingertipsProfile {
  std::string kind = "suntouch";            // SUNTouch over USB serial (drivers/suntouch)
  std::array<std::string, 2> devices;       // serial device per finger
  std::array<std::string, 2> calibrations;  // calibration file per finger (absolute)
  // The sensors' range (0: 2.5 times the gripper's force limit, and that at a 2 cm lever): a
  // sample beyond is a fault (drivers/ports/sample_check.hpp).
  double forceRange = 0.0;   // N
  double torqueRange = 0.0;  // N·m
  // s without a new sample after which the fingertips count as silent, a fault that holds the
  // object (a real rig's sensor rate decides it; an emulated one on a loaded machine needs more).
  double silenceLimit = kDefaultSilenceLimit;
  static constexpr double kDefaultSilenceLimit = 0.01;
};

struct HardwareCameraProfile {
  // "none"; "uvc": a V4L2 camera (drivers/camera/uvc_rgbd_camera.hpp); "folder": recorded
  // frames played back as the camera (drivers/camera/frame_folder.hpp).
  std::string kind = "none";
  std::string colorDevice, depthDevice;  // uvc: video nodes (depth "" → no depth)
  std::string calibration;               // uvc: rgbd_calibration.hpp file (absolute)
  double frameRate = 30.0;               // uvc: Hz asked of the streams
  std::string folder;                    // folder: the recorded frames (absolute)
  bool paced = true;                     // folder: at their recorded times
  std::string target;       // the grasp's target image (.hvt, absolute): what the servo goes to
  double staleAfter = 0.2;  // s: an output older than this is not used (the arm stops)
};

struct HardwareArmProfile {
  // "simulated": a simulated arm at a start pose in the handover plane (the rig has no arm
  // driver; the rig tests use one).
  std::string kind = "simulated";
  std::array<double, 2> position{};  // m, in the handover plane (x right, y up)
  double angle = 0.0;                // rad, the grasp frame's angle in that plane
};

struct HardwareRobotProfile {
  std::string robot;  // "iiwa", "sia5f": the name the telemetry and the sidecar carry
  HardwareGripperProfile gripper;
  HardwareFingertipsProfile fingertips;
  HardwareCameraProfile camera;  // the eye-in-hand camera of a robot that servos (robots[0])
  HardwareArmProfile arm;
  // Table 1 for this robot's fingertips on the object (what its controller believes).
  // sigma1: σ1 at c̃ = 0 (N·m·s/rad, × (1 + 2c̃²), docs/method.md §9.1); 0: Eq. 11 with β_a
  double mu = 0.85, delta = 1.83e-3, viscousPerArea = 3.47e8, sigma1 = 0.0;
  double objectWidth = 0.05;  // m, the finger offset until the gripper reports its opening
  double initialGrip = 0.0;   // N, the grip reference when the robot starts holding
};

struct HardwareProfile {
  QString file;
  std::string name;
  std::string description;
  std::string task;        // "r2h", "h2r", "r2r" (robots[0] needs a camera in h2r and as the r2r
                           // receiver)
  double duration = 60.0;  // s
  std::vector<HardwareRobotProfile> robots;
};

// The devices a rig of this profile connects: per robot a gripper, two fingertips and its camera.
int deviceCount(const HardwareProfile& profile);

// Throws ConfigError. Relative calibration paths are taken from the profile's folder.
HardwareProfile loadHardwareProfile(const QString& path);
HardwareProfile parseHardwareProfile(const QJsonObject& json, const QString& file);

}  // namespace handover::app
