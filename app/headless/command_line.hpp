// The command-line pieces the headless and replay commands share: a usage error as a
// ConfigError (exit status 2), and an option's text or integer value with a message naming the
// option and what is allowed.
#pragma once

#include <QString>
#include <QStringList>

namespace handover::app {

[[noreturn]] void usageError(const QString& message);

// The value after arguments[i] (i advances to it); a missing or empty value is a usage error.
QString optionText(const QStringList& arguments, int& i, const QString& option);
// The same as an integer in [min, max].
long long optionInteger(const QStringList& arguments, int& i, const QString& option, long long min,
                        long long max);

}  // namespace handover::app
