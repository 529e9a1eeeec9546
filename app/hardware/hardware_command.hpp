// handover-studio [--headless] --hardware PROFILE: the controller on a hardware rig, headless —
// the profile validated, every device started and checked by name before the task starts (exit 2
// naming the ones that did not answer), then the task in real time on the worker, its transitions
// printed as they happen, optionally recorded (CSV + sidecar, as a simulated run).
#pragma once

#include <QString>
#include <QStringList>
#include <ostream>

namespace handover::app {

int runHardwareCommand(const QStringList& arguments, const QString& defaultResources,
                       std::ostream& out, std::ostream& err);

}  // namespace handover::app
