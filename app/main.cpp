// Entry point of Handover Studio. Until the GUI lands: with no arguments it runs the H2R-then-R2H
// handover of object A on the simulated world and prints its summary; --headless runs any
// scenario or batch (app/headless/headless_runner.hpp); --replay re-runs a recording with other
// parameters (app/headless/replay_command.hpp); --demo prints the core demonstration.
#include <QCoreApplication>
#include <QDir>
#include <QString>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "config/object_database.hpp"
#include "config/parameter_schema.hpp"
#include "core_demo.hpp"
#include "headless/headless_runner.hpp"
#include "headless/replay_command.hpp"

#ifndef HANDOVER_RESOURCE_DIR
#error "HANDOVER_RESOURCE_DIR must be defined by the build"
#endif

namespace {

void printUsage() {
  std::cout << "usage: handover-studio                 (the H2R+R2H handover of object A,\n"
               "                                        simulated, with its summary)\n"
               "       handover-studio --headless --scenario FILE [options]"
               " (see --headless --help)\n"
               "       handover-studio --replay RECORDING.csv [--set key=value ...]"
               " (see --replay --help)\n"
               "       handover-studio --demo [--resources DIR] [--set key=value ...]\n"
               "\n"
               "  --demo            print the grip force the control core computes for each\n"
               "                    Table 1 object under a few loads\n"
               "  --resources DIR   folder with parameters.json and objects.json\n"
               "                    (default: " HANDOVER_RESOURCE_DIR
               ")\n"
               "  --set key=value   override a parameter of resources/parameters.json\n"
               "  --help            this text\n";
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication application(argc, argv);
  QString resources = QStringLiteral(HANDOVER_RESOURCE_DIR);
  std::vector<std::string> assignments;
  const QStringList arguments = QCoreApplication::arguments();
  if (arguments.size() == 1) {
    // The main job until the GUI lands: one handover on the simulated world.
    std::cout << "Handover Studio: H2R then R2H with object A on the simulated world "
                 "(scripts/run --help for more)\n";
    return handover::app::runHeadless({QStringLiteral("--headless"), QStringLiteral("--scenario"),
                                       QStringLiteral("h2r_r2h_object_A.json")},
                                      QStringLiteral(HANDOVER_RESOURCE_DIR), std::cout, std::cerr);
  }
  if (arguments.contains(QStringLiteral("--headless"))) {
    return handover::app::runHeadless(arguments.mid(1), QStringLiteral(HANDOVER_RESOURCE_DIR),
                                      std::cout, std::cerr);
  }
  if (arguments.contains(QStringLiteral("--replay"))) {
    return handover::app::runReplayCommand(arguments.mid(1), QStringLiteral(HANDOVER_RESOURCE_DIR),
                                           std::cout, std::cerr);
  }
  for (int i = 1; i < arguments.size(); ++i) {
    const QString& argument = arguments[i];
    if (argument == QStringLiteral("--help") || argument == QStringLiteral("-h")) {
      printUsage();
      return 0;
    }
    if (argument == QStringLiteral("--demo")) continue;
    if ((argument == QStringLiteral("--resources") || argument == QStringLiteral("--set")) &&
        i + 1 < arguments.size()) {
      if (argument == QStringLiteral("--resources")) {
        resources = arguments[++i];
      } else {
        assignments.push_back(arguments[++i].toStdString());
      }
      continue;
    }
    std::cerr << "handover-studio: unknown or incomplete argument \"" << argument.toStdString()
              << "\"; try --help\n";
    return 2;
  }
  try {
    const QDir folder(resources);
    const auto schema =
        handover::app::ParameterSchema::load(folder.filePath(QStringLiteral("parameters.json")));
    const auto objects =
        handover::app::ObjectDatabase::load(folder.filePath(QStringLiteral("objects.json")));
    handover::core::ControlParameters parameters = schema.defaults();
    schema.applyAssignments(parameters, assignments, QStringLiteral("--set"));
    handover::app::printCoreDemo(std::cout, objects, parameters);
  } catch (const std::exception& error) {
    std::cerr << "handover-studio: " << error.what() << "\n";
    return 2;
  }
  return 0;
}
