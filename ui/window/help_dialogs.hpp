// The Help menu's dialogs: the keyboard shortcuts of the window's actions, and About.
#pragma once

#include <QList>

class QAction;
class QWidget;

namespace handover::ui {

// A table of each action's shortcut and what it does, and how the plots are driven when paused.
void showShortcutsDialog(QWidget* parent, const QList<QAction*>& listed);
// The version, the paper the method comes from, and the Qt and QCustomPlot versions.
void showAboutDialog(QWidget* parent);

}  // namespace handover::ui
