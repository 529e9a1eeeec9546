// The replay command: read a recording, apply --set to its parameters, replay, print the
// comparison of transitions and optionally write it as JSON.
#include "app/headless/replay_command.hpp"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>
#include <QSaveFile>
#include <cmath>
#include <exception>
#include <memory>

#include "app/cli/command_line.hpp"
#include "app/config/json_fields.hpp"
#include "app/config/parameter_schema.hpp"
#include "app/recording/recording_reader.hpp"
#include "app/recording/replay.hpp"

namespace handover::app {

namespace {

QJsonValue timeOrNull(double seconds) {
  return std::isfinite(seconds) ? QJsonValue(seconds) : QJsonValue(QJsonValue::Null);
}

QJsonObject replayReportJson(const QString& recordingPath, const core::ControlParameters& recorded,
                             const core::ControlParameters& replayed, const ReplayResult& result) {
  QJsonArray changes;
  for (const core::ParameterBinding& binding : core::parameterBindings()) {
    const double before = recorded.*binding.member;
    const double after = replayed.*binding.member;
    if (before == after) continue;
    changes.append(QJsonObject{
        {QStringLiteral("key"),
         QString::fromUtf8(binding.key.data(), static_cast<qsizetype>(binding.key.size()))},
        {QStringLiteral("recorded"), before},
        {QStringLiteral("replayed"), after}});
  }
  QJsonArray transitions;
  for (const TransitionComparison& c : result.comparison) {
    transitions.append(
        QJsonObject{{QStringLiteral("status"), QString::fromUtf8(comparisonStatusName(c.status))},
                    {QStringLiteral("robot"), c.robot},
                    {QStringLiteral("machine"), QString::fromStdString(c.machine)},
                    {QStringLiteral("from"), QString::fromStdString(c.from)},
                    {QStringLiteral("to"), QString::fromStdString(c.to)},
                    {QStringLiteral("occurrence"), c.occurrence},
                    {QStringLiteral("guard"), QString::fromStdString(c.guard)},
                    {QStringLiteral("recorded_time"), timeOrNull(c.recordedTime)},
                    {QStringLiteral("replayed_time"), timeOrNull(c.replayedTime)},
                    {QStringLiteral("shift"), timeOrNull(c.shift)}});
  }
  QJsonArray notes;
  for (const std::string& note : result.notes) notes.append(QString::fromStdString(note));
  return QJsonObject{{QStringLiteral("schema"), QStringLiteral("handover-studio/replay-report")},
                     {QStringLiteral("version"), 1},
                     {QStringLiteral("recording"), recordingPath},
                     {QStringLiteral("parameter_changes"), changes},
                     {QStringLiteral("moved"), result.moved},
                     {QStringLiteral("appeared"), result.appeared},
                     {QStringLiteral("disappeared"), result.disappeared},
                     {QStringLiteral("transitions"), transitions},
                     {QStringLiteral("notes"), notes}};
}

// The command's options (--help is generated from them).
const CommandSpec& replayCommand() {
  static const CommandSpec spec{
      QStringLiteral("--replay"),
      {QStringLiteral("--replay RECORDING.csv [--set key=value ...] [--report FILE]"),
       QStringLiteral("    [--resources DIR]")},
      QStringLiteral("Feeds the recorded sensor signals through the estimators and state machines "
                     "with the recording's parameters, changed by --set, and lists every "
                     "transition: same, moved (with the shift in seconds), appeared or "
                     "disappeared. The arm is open loop (its recorded motions), so a changed "
                     "parameter is judged on the recorded world."),
      {{QStringLiteral("replay"), QStringLiteral("RECORDING.csv"),
        QStringLiteral("the recording (its JSON sidecar beside it)")},
       {QStringLiteral("set"), QStringLiteral("key=value"),
        QStringLiteral("change a parameter (keys and ranges: resources/parameters.json; motion.* "
                       "keys change the state machines' arm motions); repeatable")},
       {QStringLiteral("report"), QStringLiteral("FILE"),
        QStringLiteral("also write the comparison as JSON (written whole or not at all)")},
       {QStringLiteral("resources"), QStringLiteral("DIR"),
        QStringLiteral("folder with parameters.json")}},
      0,
      QStringLiteral(
          "exit status: 0 when the replay ran, 2 for a bad argument, parameter or recording\n")};
  return spec;
}

}  // namespace

ReplayCommandOptions parseReplayArguments(const QStringList& arguments,
                                          const QString& defaultResources) {
  const ParsedCommand command = parseCommand(replayCommand(), arguments);
  ReplayCommandOptions options;
  options.resources = command.text(QStringLiteral("resources"), defaultResources);
  options.recordingPath = command.text(QStringLiteral("replay"));
  for (const QString& assignment : command.texts(QStringLiteral("set"))) {
    options.assignments.push_back(assignment.toStdString());
  }
  options.reportPath = command.text(QStringLiteral("report"));
  if (options.recordingPath.isEmpty()) {
    usageError(QStringLiteral("--replay needs a recording (the .csv file)"));
  }
  return options;
}

void printReplayUsage(std::ostream& out) {
  printCommandHelp(replayCommand(), out);
}

int runReplayCommand(const QStringList& arguments, const QString& defaultResources,
                     std::ostream& out, std::ostream& err) {
  if (asksForHelp(arguments)) {
    printReplayUsage(out);
    return 0;
  }
  try {
    const ReplayCommandOptions options = parseReplayArguments(arguments, defaultResources);
    const ParameterSchema schema =
        ParameterSchema::load(QDir(options.resources).filePath(QStringLiteral("parameters.json")));
    std::unique_ptr<QSaveFile> report;
    if (!options.reportPath.isEmpty()) {
      report = openOutputFile(options.reportPath, QStringLiteral("--report"));
    }
    const Recording recording = readRecording(options.recordingPath);
    ReplayOptions replay = recordedReplayOptions(recording);
    schema.applyAssignments(replay.parameters, options.assignments, QStringLiteral("--set"));
    const ReplayResult result = replayRecording(recording, replay);
    out << formatReplayReport(result);
    if (report) {
      const QJsonObject json = replayReportJson(options.recordingPath, recording.parameters(),
                                                replay.parameters, result);
      if (!commitOutputFile(*report, QJsonDocument(json).toJson(QJsonDocument::Indented),
                            QStringLiteral("--report"), err)) {
        return 2;
      }
    }
  } catch (const std::exception& error) {
    err << "handover-studio: " << error.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace handover::app
