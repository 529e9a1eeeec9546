// The one command-line parser of handover-studio's commands (window, --headless, --hardware,
// --replay, --study, --merge, --figure, --demo), on QCommandLineParser: a command declares its
// options once in a CommandSpec; parsing, the usage errors and its --help come from that table.
#pragma once

#include <QByteArray>
#include <QCommandLineParser>
#include <QSaveFile>
#include <QString>
#include <QStringList>
#include <iosfwd>
#include <memory>
#include <vector>

namespace handover::app {

// A usage error: a ConfigError (exit status 2) with the message.
[[noreturn]] void usageError(const QString& message);

// One option of a command, as --help shows it.
struct CommandOption {
  QString name;         // without the dashes, e.g. "scenario"
  QString valueName;    // e.g. "FILE"; empty for a flag
  QString description;  // one paragraph; --help wraps it
};

// A command: its option table and the text around it in --help.
struct CommandSpec {
  QString mode;          // the option that selects the command ("--headless"); empty: the window
  QStringList synopsis;  // the usage lines after "handover-studio "
  QString summary;       // a paragraph between the usage and the options (may be empty)
  std::vector<CommandOption> options;
  int maxPositionals = 0;  // positional arguments taken; -1: any number
  QString footer;          // after the options, verbatim (exit statuses)
};

// What a command line says, read by the option table it was parsed with. A value that does not
// parse as asked is a usage error naming the option, the value and what is allowed.
class ParsedCommand {
 public:
  bool isSet(const QString& name) const;
  // The option's value (the last one given), or `fallback` when it is not given.
  QString text(const QString& name, const QString& fallback = {}) const;
  // Every value of a repeatable option, in the order given.
  QStringList texts(const QString& name) const;
  long long integer(const QString& name, long long fallback, long long min, long long max) const;
  double number(const QString& name, double fallback, double min, double max) const;
  const QStringList& positionals() const { return positionals_; }

 private:
  friend ParsedCommand parseCommand(const CommandSpec& spec, const QStringList& arguments);
  std::shared_ptr<QCommandLineParser> parser_;
  QStringList positionals_;
};

// Parses `arguments` (without the program's name) by `spec`. Usage errors: an option the
// command does not have, a missing or empty value, a positional argument it does not take.
ParsedCommand parseCommand(const CommandSpec& spec, const QStringList& arguments);
// --help or -h among the arguments.
bool asksForHelp(const QStringList& arguments);
// The command's --help, generated from its spec.
void printCommandHelp(const CommandSpec& spec, std::ostream& out);

// An output file written atomically (a temporary file renamed by commitOutputFile: a report is
// complete or absent, an existing one left alone on error). Opening checks that it can be
// written; a usage error naming the option, the path and the reason when it cannot.
std::unique_ptr<QSaveFile> openOutputFile(const QString& path, const QString& option);
// Writes all of `bytes` and renames the file into place; false with a message on err naming the
// option, the path and the reason.
bool commitOutputFile(QSaveFile& file, const QByteArray& bytes, const QString& option,
                      std::ostream& err);

}  // namespace handover::app
