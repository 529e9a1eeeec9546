// Usage errors and option values of the commands (see command_line.hpp).
#include "app/headless/command_line.hpp"

#include <ostream>

#include "app/config/json_fields.hpp"

namespace handover::app {

void usageError(const QString& message) {
  throw ConfigError(message.toStdString());
}

QString optionText(const QStringList& arguments, int& i, const QString& option) {
  if (i + 1 >= arguments.size() || arguments[i + 1].isEmpty()) {
    usageError(option + QStringLiteral(": a value is missing"));
  }
  return arguments[++i];
}

long long optionInteger(const QStringList& arguments, int& i, const QString& option, long long min,
                        long long max) {
  const QString text = optionText(arguments, i, option);
  bool ok = false;
  const long long value = text.toLongLong(&ok);
  if (!ok || value < min || value > max) {
    usageError(option + QStringLiteral(": \"") + text +
               QStringLiteral("\" is not an integer in [") + QString::number(min) +
               QStringLiteral(", ") + QString::number(max) + QStringLiteral("]"));
  }
  return value;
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
