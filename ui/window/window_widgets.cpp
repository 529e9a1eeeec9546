// The docks, combo box entries and labels the window's workflows share (window_widgets.hpp).
#include "ui/window/window_widgets.hpp"

#include <QComboBox>
#include <QDockWidget>
#include <QMainWindow>
#include <QStandardItemModel>

namespace handover::ui {

QDockWidget* addPanelDock(QMainWindow& window, QWidget* widget, const QString& title,
                          const QString& name, Qt::DockWidgetArea area, bool closable) {
  auto* dock = new QDockWidget(title, &window);
  dock->setObjectName(name);
  dock->setWidget(widget);
  QDockWidget::DockWidgetFeatures features =
      QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable;
  if (closable) features |= QDockWidget::DockWidgetClosable;
  dock->setFeatures(features);
  window.addDockWidget(area, dock);
  return dock;
}

void setComboItemEnabled(QComboBox* box, int index, bool enabled, const QString& tip) {
  auto* model = qobject_cast<QStandardItemModel*>(box->model());
  if (model == nullptr) return;
  QStandardItem* item = model->item(index);
  item->setEnabled(enabled);
  item->setToolTip(tip);
}

QString taskLabel(const std::string& task) {
  if (task == "h2r+r2h") return QStringLiteral("H2R then R2H");
  if (task == "h2r") return QStringLiteral("H2R (human gives)");
  if (task == "r2h") return QStringLiteral("R2H (robot gives)");
  if (task == "r2r") return QStringLiteral("R2R (robot to robot)");
  return QString::fromStdString(task);
}

QString machineRoleLabel(app::MachineKind machine) {
  switch (machine) {
    case app::MachineKind::H2R:
      return QStringLiteral("receives from the human (H2R)");
    case app::MachineKind::R2H:
      return QStringLiteral("gives to the human (R2H)");
    case app::MachineKind::R2RGiver:
      return QStringLiteral("giver (R2R)");
    case app::MachineKind::R2RReceiver:
      return QStringLiteral("receiver (R2R)");
    case app::MachineKind::None:
      break;
  }
  return {};
}

}  // namespace handover::ui
