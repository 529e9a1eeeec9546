// Test support: run one of the application's commands (runHeadless, runReplayCommand) with its
// output streams captured.
#pragma once

#include <QString>
#include <QStringList>
#include <ostream>
#include <sstream>
#include <string>

namespace handover::app::testing {

struct CommandOutcome {
  int status = -1;
  std::string out;
  std::string err;
};

// `command(arguments, resources, out, err)` → exit status.
template <typename Command>
CommandOutcome runCommand(Command command, const QStringList& arguments, const QString& resources) {
  std::ostringstream out;
  std::ostringstream err;
  CommandOutcome o;
  o.status = command(arguments, resources, out, err);
  o.out = out.str();
  o.err = err.str();
  return o;
}

}  // namespace handover::app::testing
