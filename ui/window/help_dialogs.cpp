// The keyboard shortcuts and About dialogs (help_dialogs.hpp).
#include "ui/window/help_dialogs.hpp"

#include <qcustomplot.h>
#include <QAction>
#include <QDialog>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include "app/recording/recording_format.hpp"

namespace handover::ui {

void showShortcutsDialog(QWidget* parent, const QList<QAction*>& listed) {
  auto* dialog = new QDialog(parent);
  dialog->setObjectName(QStringLiteral("shortcutsDialog"));
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowTitle(QStringLiteral("Keyboard shortcuts"));
  auto* layout = new QVBoxLayout(dialog);
  auto* table = new QTableWidget(static_cast<int>(listed.size()), 2, dialog);
  table->setHorizontalHeaderLabels({QStringLiteral("key"), QStringLiteral("action")});
  for (int i = 0; i < listed.size(); ++i) {
    table->setItem(i, 0,
                   new QTableWidgetItem(listed[i]->shortcut().toString(QKeySequence::NativeText)));
    table->setItem(i, 1, new QTableWidgetItem(listed[i]->statusTip()));
  }
  table->horizontalHeader()->setStretchLastSection(true);
  table->verticalHeader()->setVisible(false);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->resizeColumnToContents(0);
  layout->addWidget(table);
  layout->addWidget(new QLabel(QStringLiteral("Plots, when paused: drag to pan, wheel to zoom, "
                                              "click to place the cursor."),
                               dialog));
  dialog->resize(640, 360);
  dialog->show();
}

void showAboutDialog(QWidget* parent) {
  QMessageBox::about(
      parent, QStringLiteral("About Handover Studio"),
      QStringLiteral("<h3>Handover Studio %1</h3>"
                     "<p>Human-to-robot, robot-to-human and robot-to-robot handovers with "
                     "visual servoing and grip-force control from fingertip sensing.</p>"
                     "<p>Implements the method of: M. Costanzo, G. De Maria, C. Natale, "
                     "<i>Handover Control for Human-Robot and Robot-Robot Collaboration</i>, "
                     "Frontiers in Robotics and AI 8:672995, 2021.</p>"
                     "<p>Qt %2 · QCustomPlot %3</p>")
          .arg(QString::fromLatin1(app::softwareVersion()), QString::fromLatin1(qVersion()),
               QString::fromLatin1(QCUSTOMPLOT_VERSION_STR)));
}

}  // namespace handover::ui
