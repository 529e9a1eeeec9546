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
#include "app/cli/command_line.hpp"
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

// The window's options; its --help is the program's, so its usage lists every command.
const handover::app::CommandSpec& windowCommand() {
  static const handover::app::CommandSpec spec{
      QString(),
      {QStringLiteral("[--scenario FILE] [--speed S] [--start]   (the window, simulated world)"),
       QStringLiteral("--profile PROFILE [--start]   (the window on a hardware rig)"),
       QStringLiteral("RECORDING.csv   (the window on a recorded run)"),
       QStringLiteral("--headless --scenario FILE [options]   (a run or a batch, no window)"),
       QStringLiteral("--hardware PROFILE [options]   (the controller on real devices, headless)"),
       QStringLiteral("--replay RECORDING.csv [--set key=value ...]   (what if, on a recording)"),
       QStringLiteral("--study FILE [--shard I/N] [--jobs N] [--report F]   (a parameter study)"),
       QStringLiteral("--merge OUT.json SHARD.json...   (a study's shards in one report)"),
       QStringLiteral("--figure KIND --recording F.csv --out F.png   (a paper-style figure)"),
       QStringLiteral("--demo [--resources DIR] [--set key=value ...]   (the core's grip forces)")},
      QStringLiteral("Each command has its own --help, e.g. handover-studio --headless --help. "
                     "The window's options:"),
      {{QStringLiteral("scenario"), QStringLiteral("FILE"),
        QStringLiteral("the window opens on this scenario (a file, or the name of a shipped "
                       "one, e.g. r2r_object_C.json)")},
       {QStringLiteral("speed"), QStringLiteral("S"),
        QStringLiteral("realtime, 2, 5 or max (as fast as possible)")},
       {QStringLiteral("profile"), QStringLiteral("FILE"),
        QStringLiteral("the window opens on this hardware profile (Source: Hardware profile); "
                       "Start connects its devices, then runs")},
       {QStringLiteral("start"), QString(),
        QStringLiteral("start the run as soon as the window is open")}},
      1,
      QString()};
  return spec;
}

const handover::app::CommandSpec& demoCommand() {
  static const handover::app::CommandSpec spec{
      QStringLiteral("--demo"),
      {QStringLiteral("--demo [--resources DIR] [--set key=value ...]")},
      QStringLiteral("Prints the grip force the control core computes for each Table 1 object "
                     "under a few loads."),
      {{QStringLiteral("demo"), QString(), QStringLiteral("print the core's demonstration")},
       {QStringLiteral("resources"), QStringLiteral("DIR"),
        QStringLiteral("folder with parameters.json and objects.json (default: ") +
            QString::fromUtf8(handover::app::buildResourceDir()) + QStringLiteral(")")},
       {QStringLiteral("set"), QStringLiteral("key=value"),
        QStringLiteral("override a parameter of resources/parameters.json (repeatable)")}},
      0,
      QString()};
  return spec;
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
std::optional<WindowArguments> parseWindowArguments(const QStringList& arguments) {
  try {
    const handover::app::ParsedCommand command =
        handover::app::parseCommand(windowCommand(), arguments);
    WindowArguments parsed;
    parsed.start = command.isSet(QStringLiteral("start"));
    parsed.scenario = command.text(QStringLiteral("scenario"));
    parsed.profile = command.text(QStringLiteral("profile"));
    if (!command.positionals().isEmpty()) {
      const QString& recording = command.positionals().front();
      if (!recording.endsWith(QStringLiteral(".csv"))) {
        handover::app::usageError(
            QStringLiteral("unknown argument \"") + recording +
            QStringLiteral("\"; a recording to open ends in .csv; try --help"));
      }
      parsed.recording = recording;
    }
    if (command.isSet(QStringLiteral("speed"))) {
      const QString v = command.text(QStringLiteral("speed"));
      using handover::app::RunSpeed;
      if (v == QStringLiteral("realtime")) {
        parsed.speed = RunSpeed::RealTime;
      } else if (v == QStringLiteral("2")) {
        parsed.speed = RunSpeed::Double;
      } else if (v == QStringLiteral("5")) {
        parsed.speed = RunSpeed::Quintuple;
      } else if (v == QStringLiteral("max")) {
        parsed.speed = RunSpeed::AsFastAsPossible;
      } else {
        handover::app::usageError(
            QStringLiteral("--speed \"") + v +
            QStringLiteral("\" is not allowed; allowed realtime, 2, 5 or max"));
      }
    }
    return parsed;
  } catch (const std::exception& error) {
    std::cerr << "handover-studio: " << error.what() << "\n";
    return std::nullopt;
  }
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
      // Found as the headless command finds it: a file as given, else one of
      // resources/scenarios/. The chooser's own are chosen in it; a file elsewhere (also one in a
      // folder below, e.g. robustness/A_mu_minus15.json) is opened as a file.
      const QDir scenarios(QDir(resources).filePath(QStringLiteral("scenarios")));
      const QFileInfo found(handover::app::resolveScenario(arguments.scenario, resources));
      bool ok = false;
      if (found.exists() && found.absolutePath() == scenarios.absolutePath()) {
        ok = window.selectShippedScenario(found.fileName());
      } else if (found.exists()) {
        ok = window.openScenarioFile(found.filePath());
      }
      if (!ok) {
        const QString reason = window.bannerText().isEmpty()
                                   ? QStringLiteral("\"") + arguments.scenario +
                                         QStringLiteral("\" is neither a file nor a scenario of ") +
                                         scenarios.path()
                                   : window.bannerText();
        std::cerr << "handover-studio: --scenario: " << reason.toStdString() << "\n";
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
    QStringList list;
    for (const std::string& a : arguments) list << QString::fromLocal8Bit(a.c_str());
    const std::optional<WindowArguments> window = parseWindowArguments(list);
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
  if (handover::app::asksForHelp(list)) {
    handover::app::printCommandHelp(
        list.contains(QStringLiteral("--demo")) ? demoCommand() : windowCommand(), std::cout);
    return 0;
  }
  std::vector<std::string> assignments;
  try {
    const handover::app::ParsedCommand command =
        handover::app::parseCommand(demoCommand(), list.mid(1));
    resources = command.text(QStringLiteral("resources"), resources);
    for (const QString& assignment : command.texts(QStringLiteral("set"))) {
      assignments.push_back(assignment.toStdString());
    }
  } catch (const std::exception& error) {
    std::cerr << "handover-studio: " << error.what() << "\n";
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
