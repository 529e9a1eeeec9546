// The command-line pieces the headless, replay and study commands share: a usage error as a
// ConfigError (exit status 2), an option's text or integer value with a message naming the
// option and what is allowed, and the output files they write atomically.
#pragma once

#include <QByteArray>
#include <QSaveFile>
#include <QString>
#include <QStringList>
#include <iosfwd>
#include <memory>

namespace handover::app {

[[noreturn]] void usageError(const QString& message);

// The value after arguments[i] (i advances to it); a missing or empty value is a usage error.
QString optionText(const QStringList& arguments, int& i, const QString& option);
// The same as an integer in [min, max].
long long optionInteger(const QStringList& arguments, int& i, const QString& option, long long min,
                        long long max);

// An output file written atomically (a temporary file renamed by commitOutputFile: a report is
// complete or absent, an existing one left alone on error). Opening checks that it can be
// written; a usage error naming the option, the path and the reason when it cannot.
std::unique_ptr<QSaveFile> openOutputFile(const QString& path, const QString& option);
// Writes all of `bytes` and renames the file into place; false with a message on err naming the
// option, the path and the reason.
bool commitOutputFile(QSaveFile& file, const QByteArray& bytes, const QString& option,
                      std::ostream& err);

}  // namespace handover::app
