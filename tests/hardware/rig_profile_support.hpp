// Test support: a hardware profile (JSON) for one R2H robot whose WSG answers on a loopback port
// and whose fingertips are two serial devices (the stand-in peers' or absent ones), with the
// shipped example calibrations; written to a temporary folder.
#pragma once

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <cstdint>
#include <string>

#include "build_paths.hpp"

namespace handover::testing {

inline QJsonObject profileJson(std::uint16_t port, const std::string& device0,
                               const std::string& device1, double duration = 1.5) {
  const QString calibration =
      QString::fromUtf8(HANDOVER_SOURCE_DIR) + QStringLiteral("/resources/hardware/calibration/");
  return QJsonObject{
      {"schema", "handover-studio/hardware-profile"},
      {"version", 1},
      {"name", "test rig"},
      {"task", "r2h"},
      {"duration", duration},
      {"robots", QJsonArray{QJsonObject{
                     {"robot", "iiwa"},
                     {"gripper", QJsonObject{{"kind", "wsg"},
                                             {"model", "WSG-50"},
                                             {"address", "127.0.0.1"},
                                             {"port", port},
                                             {"limits", QJsonObject{{"max_width", 0.11},
                                                                    {"max_speed", 0.2},
                                                                    {"max_force", 20.0}}}}},
                     {"fingertips",
                      QJsonObject{{"kind", "suntouch"},
                                  {"devices", QJsonArray{QString::fromStdString(device0),
                                                         QString::fromStdString(device1)}},
                                  {"calibrations", QJsonArray{calibration + "example_left.cal",
                                                              calibration + "example_right.cal"}}}},
                     {"arm", QJsonObject{{"kind", "simulated"},
                                         {"position", QJsonArray{0.6, 1.1}},
                                         {"angle", 1.5707963}}},
                     {"friction",
                      QJsonObject{{"mu", 0.85}, {"delta", 0.00183}, {"viscous_per_area", 3.47e8}}},
                     {"object_width", 0.065},
                     {"initial_grip", 5.0}}}}};
}

inline QString writeProfile(const QTemporaryDir& dir, const QJsonObject& json) {
  const QString path = dir.filePath(QStringLiteral("rig.json"));
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return {};
  file.write(QJsonDocument(json).toJson());
  return path;
}

}  // namespace handover::testing
