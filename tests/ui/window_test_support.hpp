// Shared by the window's Qt Tests: a main window on the shipped resources with its own settings
// file and recording folder (a temporary folder), clicks on toolbar actions as a user makes them,
// and reading the log and the store.
#pragma once

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <memory>

#include "build_paths.hpp"
#include "ui/main_window.hpp"
#include "ui/model/event_log.hpp"

namespace handover::ui::testing {

// Generous safety nets: the conditions are on content; these only end a test that hangs.
constexpr int kRunTimeoutMs = 600000;
constexpr int kShortTimeoutMs = 120000;

struct WindowFixture {
  QTemporaryDir folder;
  std::unique_ptr<MainWindow> window;

  MainWindowOptions options() const {
    MainWindowOptions o;
    o.resources = QString::fromUtf8(HANDOVER_RESOURCE_DIR);
    o.targetDirectory = QString::fromUtf8(HANDOVER_TARGET_DIR);
    o.settingsFile = QDir(folder.path()).filePath(QStringLiteral("settings.ini"));
    o.recordFolder = QDir(folder.path()).filePath(QStringLiteral("recordings"));
    return o;
  }
  MainWindow& open() {
    window = std::make_unique<MainWindow>(options());
    window->resize(1600, 1000);
    window->show();
    return *window;
  }
  QString recordings() const { return QDir(folder.path()).filePath(QStringLiteral("recordings")); }
};

// The toolbar button of an action, clicked with the mouse.
inline void clickToolbar(MainWindow& window, const QString& actionName) {
  QAction* action = window.action(actionName);
  QVERIFY2(action != nullptr, qPrintable(actionName));
  for (QToolBar* bar : window.findChildren<QToolBar*>()) {
    QWidget* button = bar->widgetForAction(action);
    for (QToolButton* tool : bar->findChildren<QToolButton*>()) {
      if (button == nullptr && tool->defaultAction() == action) button = tool;  // E-STOP's own
    }
    if (button != nullptr) {
      QVERIFY2(button->isEnabled(), qPrintable(actionName + QStringLiteral(" is disabled")));
      QTest::mouseClick(button, Qt::LeftButton);
      return;
    }
  }
  QFAIL(qPrintable(actionName + QStringLiteral(" is not on the toolbar")));
}

// Picks an entry of a toolbar combo box as a user does (index, then the activated signal).
inline void chooseInCombo(MainWindow& window, const QString& comboName, int index) {
  auto* box = window.findChild<QComboBox*>(comboName);
  QVERIFY2(box != nullptr, qPrintable(comboName));
  box->setCurrentIndex(index);
  emit box->activated(index);
}

inline bool logHas(const EventLog& log, const QString& machine, const QString& from,
                   const QString& to) {
  for (const LogEntry& e : log.entries()) {
    if (e.kind == LogEntry::Kind::Transition && e.machine == machine && e.from == from &&
        e.to == to) {
      return true;
    }
  }
  return false;
}

inline QStringList transitions(const EventLog& log) {
  QStringList out;
  for (const LogEntry& e : log.entries()) {
    if (e.kind == LogEntry::Kind::Transition) out << e.summary();
  }
  return out;
}

}  // namespace handover::ui::testing
