// What the window's toolbars and docks share: the dock a panel goes in, a combo box entry that
// can be turned off with a reason, and the names the choosers and titles give tasks and roles.
#pragma once

#include <QString>
#include <Qt>
#include <string>

#include "app/runtime/machine_kind.hpp"

class QComboBox;
class QDockWidget;
class QMainWindow;
class QWidget;

namespace handover::ui {

// A movable, floatable dock (closable unless told) of `window` holding `widget`.
QDockWidget* addPanelDock(QMainWindow& window, QWidget* widget, const QString& title,
                          const QString& name, Qt::DockWidgetArea area, bool closable = true);

// Turns entry `index` of `box` on or off; `tip` says why (shown on the entry).
void setComboItemEnabled(QComboBox* box, int index, bool enabled, const QString& tip);

// "H2R then R2H" for "h2r+r2h": a task as the task chooser and the titles name it.
QString taskLabel(const std::string& task);

// "receives from the human (H2R)": what a robot running `machine` does, for the plots' titles.
QString machineRoleLabel(app::MachineKind machine);

}  // namespace handover::ui
