// Entry point of Handover Studio. With no mode option it opens the operator window on the
// simulated world (ui/main_window.hpp); --headless runs any scenario or batch
// (app/headless/headless_runner.hpp); --replay re-runs a recording with other parameters
// (app/headless/replay_command.hpp); --demo prints the core demonstration.
#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QString>
#include <QTimer>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include "app/build_folders.hpp"
#include "app/config/object_database.hpp"
#include "app/config/parameter_schema.hpp"
#include "app/core_demo.hpp"
#include "app/hardware/hardware_command.hpp"
#include "app/headless/headless_runner.hpp"
#include "app/headless/replay_command.hpp"
#include "app/study/study_command.hpp"
#include "ui/figures/figures.hpp"
#include "ui/main_window.hpp"

namespace {

constexpr const char* kNoDisplay =
    "handover-studio: no display to open the window on (DISPLAY and WAYLAND_DISPLAY are not "
    "set, or the display cannot be reached); run without the window with --headless, e.g. "
    "handover-studio --headless --scenario h2r_r2h_object_A.json\n";

void printUsage() {
  std::cout << "usage: handover-studio [--scenario FILE] [--speed S] [--start]\n"
               "                                       (the operator window, simulated world)\n"
               "       handover-studio --profile PROFILE [--start]\n"
               "                                       (the window on a hardware rig)\n"
               "       handover-studio RECORDING.csv   (the window on a recorded run)\n"
               "       handover-studio --headless --scenario FILE [options]"
               " (see --headless --help)\n"
               "       handover-studio --hardware PROFILE [options]   (the controller on real"
               " devices, headless; see --hardware --help)\n"
               "       handover-studio --replay RECORDING.csv [--set key=value ...]"
               " (see --replay --help)\n"
               "       handover-studio --study FILE [--shard I/N] [--jobs N] [--report F]"
               " (see --study --help)\n"
               "       handover-studio --merge OUT.json SHARD.json... (see --study --help)\n"
               "       handover-studio --figure KIND --recording F.csv --out F.png"
               " (see --figure --help)\n"
               "       handover-studio --demo [--resources DIR] [--set key=value ...]\n"
               "\n"
               "  --scenario FILE   the window opens on this scenario (a file, or the name of\n"
               "                    a shipped one, e.g. r2r_object_C.json)\n"
               "  --speed S         realtime, 2, 5 or max (as fast as possible)\n"
               "  --profile FILE    the window opens on this hardware profile (Source: Hardware\n"
               "                    profile); Start connects its devices, then runs\n"
               "  --start           start the run as soon as the window is open\n"
               "  --demo            print the grip force the control core computes for each\n"
               "                    Table 1 object under a few loads\n"
               "  --resources DIR   folder with parameters.json, objects.json and scenarios/\n"
               "                    (default: "
            << handover::app::buildResourceDir()
            << ")\n"
               "  --set key=value   override a parameter of resources/parameters.json\n"
               "  --help            this text\n";
}

// Where the resources are: beside an installed binary (<prefix>/share/handover-studio), else
// the source tree's (the build).
QString installedShare(const char* argv0) {
  const QFileInfo executable(QString::fromLocal8Bit(argv0));
  const QDir share(executable.absoluteDir().filePath(QStringLiteral("../share/handover-studio")));
  return share.exists(QStringLiteral("parameters.json")) ? share.absolutePath() : QString();
}

// A window needs a display; offscreen and other non-display platforms are fine.
bool displayAvailable() {
  const QByteArray platform = qgetenv("QT_QPA_PLATFORM");
  if (!platform.isEmpty() && !platform.startsWith("xcb") && !platform.startsWith("wayland")) {
    return true;
  }
  return !qEnvironmentVariableIsEmpty("DISPLAY") || !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
}

// Qt ends a process whose platform plugin cannot connect with qFatal (an abort): say it in one
// line instead, with status 2. What Qt says while it starts is kept until it has started (then
// printed), so that the refusal is the only line.
QStringList& startupMessages() {
  static QStringList messages;
  return messages;
}

void startupMessageHandler(QtMsgType type, const QMessageLogContext& context,
                           const QString& message) {
  if (type == QtFatalMsg) {
    std::fputs(kNoDisplay, stderr);
    std::_Exit(2);
  }
  const QByteArray category(context.category != nullptr ? context.category : "");
  if (category.startsWith("qt.qpa")) return;  // the platform plugin's own complaints
  startupMessages() << message;
}

struct WindowArguments {
  QString scenario;
  QString recording;  // a .csv to open
  QString profile;    // a hardware profile to open
  std::optional<handover::app::RunSpeed> speed;
  bool start = false;
};

// The window's own options; nullopt (after a message) for anything else.
std::optional<WindowArguments> parseWindowArguments(const std::vector<std::string>& arguments) {
  WindowArguments parsed;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& a = arguments[i];
    const bool hasValue = i + 1 < arguments.size();
    if (a == "--start") {
      parsed.start = true;
    } else if (a.size() > 4 && a.compare(a.size() - 4, 4, ".csv") == 0 && a[0] != '-' &&
               parsed.recording.isEmpty()) {
      parsed.recording = QString::fromStdString(a);
    } else if (a == "--scenario" && hasValue) {
      parsed.scenario = QString::fromStdString(arguments[++i]);
    } else if (a == "--profile" && hasValue) {
      parsed.profile = QString::fromStdString(arguments[++i]);
    } else if (a == "--speed" && hasValue) {
      const std::string& v = arguments[++i];
      using handover::app::RunSpeed;
      if (v == "realtime") {
        parsed.speed = RunSpeed::RealTime;
      } else if (v == "2") {
        parsed.speed = RunSpeed::Double;
      } else if (v == "5") {
        parsed.speed = RunSpeed::Quintuple;
      } else if (v == "max") {
        parsed.speed = RunSpeed::AsFastAsPossible;
      } else {
        std::cerr << "handover-studio: --speed \"" << v
                  << "\" is not allowed; allowed realtime, 2, 5 or max\n";
        return std::nullopt;
      }
    } else {
      std::cerr << "handover-studio: unknown or incomplete argument \"" << a << "\"; try --help\n";
      return std::nullopt;
    }
  }
  return parsed;
}

int runWindow(int argc, char** argv, const QString& resources, const QString& targets,
              const WindowArguments& arguments) {
  if (!displayAvailable()) {
    std::fputs(kNoDisplay, stderr);
    return 2;
  }
  qInstallMessageHandler(startupMessageHandler);
  QApplication application(argc, argv);
  qInstallMessageHandler(nullptr);
  for (const QString& message : startupMessages()) {
    std::fprintf(stderr, "%s\n", message.toLocal8Bit().constData());
  }
  QApplication::setApplicationName(QStringLiteral("Handover Studio"));
  QApplication::setOrganizationName(QStringLiteral("Handover Studio"));
  QApplication::setApplicationVersion(QStringLiteral(HANDOVER_VERSION));
  QApplication::setDesktopFileName(QStringLiteral("handover-studio"));
  handover::ui::MainWindowOptions options;
  options.resources = resources;
  options.targetDirectory = targets;
  // Real-time runs ask for SCHED_FIFO and locked memory, so that redrawing never delays a tick;
  // where that is not permitted the worker runs as a normal thread and Loop health says so.
  options.realtimePriority = true;
  try {
    handover::ui::MainWindow window(options);
    window.resize(1600, 1000);
    if (!arguments.scenario.isEmpty()) {
      const QString shipped =
          QDir(resources).filePath(QStringLiteral("scenarios/") + arguments.scenario);
      const bool ok = QFileInfo::exists(arguments.scenario)
                          ? window.openScenarioFile(arguments.scenario)
                          : window.selectShippedScenario(QFileInfo(shipped).fileName());
      if (!ok) {
        std::cerr << "handover-studio: --scenario: " << window.bannerText().toStdString() << "\n";
        return 2;
      }
    }
    if (arguments.speed) window.setSpeed(*arguments.speed);
    if (!arguments.profile.isEmpty() && !window.openHardwareProfile(arguments.profile)) {
      std::cerr << "handover-studio: --profile: " << window.bannerText().toStdString() << "\n";
      return 2;
    }
    window.show();
    // A recording the reader refuses leaves the window on the simulated world, with the message.
    if (!arguments.recording.isEmpty()) window.openRecording(arguments.recording);
    if (arguments.start) QTimer::singleShot(0, &window, [&window] { window.startRun(); });
    return application.exec();
  } catch (const std::exception& error) {
    std::cerr << "handover-studio: " << error.what() << "\n";
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const QString share = installedShare(argv[0]);
  QString resources =
      share.isEmpty() ? QString::fromUtf8(handover::app::buildResourceDir()) : share;
  const QString targets = share.isEmpty() ? QString::fromUtf8(handover::app::buildTargetDir())
                                          : share + QStringLiteral("/targets");
  std::vector<std::string> arguments(argv + 1, argv + argc);
  const auto has = [&](const char* option) {
    for (const std::string& a : arguments) {
      if (a == option) return true;
    }
    return false;
  };
  if (has("--figure")) {
    // Figures are drawn offscreen: no display needed, none used.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication application(argc, argv);
    return handover::ui::runFigureCommand(QApplication::arguments().mid(1), std::cout, std::cerr);
  }
  if (!has("--headless") && !has("--hardware") && !has("--replay") && !has("--study") &&
      !has("--merge") && !has("--demo") && !has("--help") && !has("-h")) {
    const std::optional<WindowArguments> window = parseWindowArguments(arguments);
    if (!window) return 2;
    return runWindow(argc, argv, resources, targets, *window);
  }

  QCoreApplication application(argc, argv);
  const QStringList list = QCoreApplication::arguments();
  if (list.contains(QStringLiteral("--hardware"))) {
    return handover::app::runHardwareCommand(list.mid(1), resources, std::cout, std::cerr);
  }
  if (list.contains(QStringLiteral("--headless"))) {
    return handover::app::runHeadless(list.mid(1), resources, std::cout, std::cerr);
  }
  if (list.contains(QStringLiteral("--study"))) {
    return handover::app::runStudyCommand(list.mid(1), resources, std::cout, std::cerr,
                                          ::isatty(STDERR_FILENO) == 1);
  }
  if (list.contains(QStringLiteral("--merge"))) {
    return handover::app::runMergeCommand(list.mid(1), std::cout, std::cerr);
  }
  if (list.contains(QStringLiteral("--replay"))) {
    return handover::app::runReplayCommand(list.mid(1), resources, std::cout, std::cerr);
  }
  std::vector<std::string> assignments;
  for (int i = 1; i < list.size(); ++i) {
    const QString& argument = list[i];
    if (argument == QStringLiteral("--help") || argument == QStringLiteral("-h")) {
      printUsage();
      return 0;
    }
    if (argument == QStringLiteral("--demo")) continue;
    if ((argument == QStringLiteral("--resources") || argument == QStringLiteral("--set")) &&
        i + 1 < list.size()) {
      if (argument == QStringLiteral("--resources")) {
        resources = list[++i];
      } else {
        assignments.push_back(list[++i].toStdString());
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
