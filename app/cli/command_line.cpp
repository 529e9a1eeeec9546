// The commands' parser, usage errors, --help and output files (see command_line.hpp).
#include "app/cli/command_line.hpp"

#include <cmath>
#include <ostream>

#include "app/config/json_fields.hpp"

namespace handover::app {

namespace {

constexpr int kHelpWidth = 80;          // --help lines wrap before this column
constexpr int kDescriptionColumn = 22;  // where an option's description starts

QString dashed(const QString& name) {
  return QStringLiteral("--") + name;
}

// Where the command line stops to refer to itself in messages: "--headless" or the window.
QString forCommand(const CommandSpec& spec) {
  return spec.mode.isEmpty() ? QStringLiteral("; try --help")
                             : QStringLiteral(" for ") + spec.mode + QStringLiteral("; try ") +
                                   spec.mode + QStringLiteral(" --help");
}

// The argument as typed that QCommandLineParser reported as the unknown option `name`.
QString typedArgument(const QStringList& arguments, const QString& name) {
  for (const QString& a : arguments) {
    if (a == dashed(name) || a == QStringLiteral("-") + name ||
        a.startsWith(dashed(name) + QLatin1Char('='))) {
      return a;
    }
  }
  return dashed(name);
}

const CommandOption* findOption(const CommandSpec& spec, const QString& name) {
  for (const CommandOption& option : spec.options) {
    if (option.name == name) return &option;
  }
  return nullptr;
}

// `text` as lines of at most `width` characters, broken between words.
QStringList wrapWords(const QString& text, int width) {
  QStringList lines;
  QString line;
  for (const QString& word : text.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
    if (!line.isEmpty() && line.size() + 1 + word.size() > width) {
      lines << line;
      line.clear();
    }
    line += (line.isEmpty() ? QString() : QStringLiteral(" ")) + word;
  }
  if (!line.isEmpty()) lines << line;
  return lines;
}

}  // namespace

void usageError(const QString& message) {
  throw ConfigError(message.toStdString());
}

bool ParsedCommand::isSet(const QString& name) const {
  return parser_->isSet(name);
}

QString ParsedCommand::text(const QString& name, const QString& fallback) const {
  const QStringList values = parser_->values(name);
  return values.isEmpty() ? fallback : values.back();
}

QStringList ParsedCommand::texts(const QString& name) const {
  return parser_->values(name);
}

long long ParsedCommand::integer(const QString& name, long long fallback, long long min,
                                 long long max) const {
  if (!isSet(name)) return fallback;
  const QString value = text(name);
  bool ok = false;
  const long long parsed = value.toLongLong(&ok);
  if (!ok || parsed < min || parsed > max) {
    usageError(dashed(name) + QStringLiteral(": \"") + value +
               QStringLiteral("\" is not an integer in [") + QString::number(min) +
               QStringLiteral(", ") + QString::number(max) + QStringLiteral("]"));
  }
  return parsed;
}

double ParsedCommand::number(const QString& name, double fallback, double min, double max) const {
  if (!isSet(name)) return fallback;
  const QString value = text(name);
  bool ok = false;
  const double parsed = value.toDouble(&ok);
  if (!ok || !std::isfinite(parsed) || parsed < min || parsed > max) {
    usageError(dashed(name) + QStringLiteral(": \"") + value +
               QStringLiteral("\" is not a number in [") + QString::number(min) +
               QStringLiteral(", ") + QString::number(max) + QStringLiteral("]"));
  }
  return parsed;
}

ParsedCommand parseCommand(const CommandSpec& spec, const QStringList& arguments) {
  ParsedCommand parsed;
  parsed.parser_ = std::make_shared<QCommandLineParser>();
  QCommandLineParser& parser = *parsed.parser_;
  parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
  for (const CommandOption& option : spec.options) {
    parser.addOption(QCommandLineOption(option.name, option.description, option.valueName));
  }
  if (!parser.parse(QStringList{QStringLiteral("handover-studio")} + arguments)) {
    const QStringList unknown = parser.unknownOptionNames();
    if (!unknown.isEmpty()) {
      usageError(QStringLiteral("unknown argument \"") + typedArgument(arguments, unknown.front()) +
                 QStringLiteral("\"") + forCommand(spec));
    }
    // The other refusal is a value option at the end of the line.
    const QString last = arguments.isEmpty() ? QString() : arguments.back();
    const CommandOption* option =
        last.startsWith(QLatin1Char('-'))
            ? findOption(spec, last.mid(last.startsWith(QStringLiteral("--")) ? 2 : 1))
            : nullptr;
    if (option != nullptr)
      usageError(dashed(option->name) + QStringLiteral(": a value is missing"));
    usageError(parser.errorText() + forCommand(spec));
  }
  for (const CommandOption& option : spec.options) {
    if (option.valueName.isEmpty()) continue;
    for (const QString& value : parser.values(option.name)) {
      if (value.isEmpty()) usageError(dashed(option.name) + QStringLiteral(": a value is missing"));
    }
  }
  parsed.positionals_ = parser.positionalArguments();
  if (spec.maxPositionals >= 0 && parsed.positionals_.size() > spec.maxPositionals) {
    usageError(QStringLiteral("unknown argument \"") + parsed.positionals_[spec.maxPositionals] +
               QStringLiteral("\"") + forCommand(spec));
  }
  return parsed;
}

bool asksForHelp(const QStringList& arguments) {
  return arguments.contains(QStringLiteral("--help")) || arguments.contains(QStringLiteral("-h"));
}

void printCommandHelp(const CommandSpec& spec, std::ostream& out) {
  // A synopsis line that starts with blanks continues the one before it.
  for (int i = 0; i < spec.synopsis.size(); ++i) {
    const QString& line = spec.synopsis[i];
    const bool continued = line.startsWith(QLatin1Char(' '));
    out << (i == 0 ? "usage: " : "       ")
        << (continued ? QString(16, QLatin1Char(' ')) + line.trimmed()
                      : QStringLiteral("handover-studio ") + line)
               .toStdString()
        << "\n";
  }
  if (!spec.summary.isEmpty()) {
    out << "\n";
    for (const QString& line : wrapWords(spec.summary, kHelpWidth - 1)) {
      out << line.toStdString() << "\n";
    }
  }
  out << "\n";
  const std::vector<CommandOption> withHelp = [&] {
    std::vector<CommandOption> all = spec.options;
    all.push_back({QStringLiteral("help"), QString(), QStringLiteral("this text")});
    return all;
  }();
  for (const CommandOption& option : withHelp) {
    QString head = QStringLiteral("  ") + dashed(option.name);
    if (!option.valueName.isEmpty()) head += QLatin1Char(' ') + option.valueName;
    const QStringList lines = wrapWords(option.description, kHelpWidth - 1 - kDescriptionColumn);
    const QString indent(kDescriptionColumn, QLatin1Char(' '));
    if (head.size() + 1 > kDescriptionColumn) {
      out << head.toStdString() << "\n";
      head = indent;
    } else {
      head = head.leftJustified(kDescriptionColumn);
    }
    for (int i = 0; i < lines.size(); ++i) {
      out << (i == 0 ? head : indent).toStdString() << lines[i].toStdString() << "\n";
    }
    if (lines.isEmpty()) out << head.trimmed().toStdString() << "\n";
  }
  if (!spec.footer.isEmpty()) out << "\n" << spec.footer.toStdString();
}

std::unique_ptr<QSaveFile> openOutputFile(const QString& path, const QString& option) {
  auto file = std::make_unique<QSaveFile>(path);
  if (!file->open(QIODevice::WriteOnly)) {
    usageError(option + QStringLiteral(": cannot write \"") + path + QStringLiteral("\": ") +
               file->errorString());
  }
  return file;
}

bool commitOutputFile(QSaveFile& file, const QByteArray& bytes, const QString& option,
                      std::ostream& err) {
  if (file.write(bytes) != bytes.size() || !file.commit()) {
    err << "handover-studio: " << option.toStdString() << ": cannot write \""
        << file.fileName().toStdString() << "\": " << file.errorString().toStdString() << "\n";
    return false;
  }
  return true;
}

}  // namespace handover::app
