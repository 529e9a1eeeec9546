// ComparePanel: the buttons, the alignment chooser and the parameter-difference table.
#include "ui/panels/compare_panel.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace handover::ui {

ComparePanel::ComparePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  auto* row = new QHBoxLayout;
  auto* open = new QPushButton(QStringLiteral("Overlay a recording…"), this);
  open->setObjectName(QStringLiteral("compareOpen"));
  open->setToolTip(QStringLiteral("Draw a second recording's signals on the same axes"));
  lastRun_ = new QPushButton(QStringLiteral("Overlay the last live run"), this);
  lastRun_->setObjectName(QStringLiteral("compareLastRun"));
  align_ = new QComboBox(this);
  align_->setObjectName(QStringLiteral("compareAlign"));
  align_->setMinimumContentsLength(22);
  align_->setToolTip(
      QStringLiteral("The transition both runs are aligned at (its first "
                     "occurrence in each)"));
  auto* clear = new QPushButton(QStringLiteral("Clear"), this);
  clear->setObjectName(QStringLiteral("compareClear"));
  clear->setToolTip(QStringLiteral("Remove the overlay"));
  row->addWidget(open);
  row->addWidget(lastRun_);
  row->addWidget(new QLabel(QStringLiteral("aligned at"), this));
  row->addWidget(align_, 1);
  row->addWidget(clear);
  status_ = new QLabel(QStringLiteral("No overlay."), this);
  status_->setObjectName(QStringLiteral("compareStatus"));
  status_->setWordWrap(true);
  differences_ = new QTableWidget(0, 3, this);
  differences_->setObjectName(QStringLiteral("compareDifferences"));
  differences_->setHorizontalHeaderLabels(
      {QStringLiteral("parameter"), QStringLiteral("this run"), QStringLiteral("overlay")});
  differences_->horizontalHeader()->setStretchLastSection(true);
  differences_->verticalHeader()->setVisible(false);
  differences_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  layout->addLayout(row);
  layout->addWidget(status_);
  layout->addWidget(differences_, 1);
  connect(open, &QPushButton::clicked, this, &ComparePanel::openRecordingRequested);
  connect(lastRun_, &QPushButton::clicked, this, &ComparePanel::lastRunRequested);
  connect(clear, &QPushButton::clicked, this, &ComparePanel::clearRequested);
  connect(align_, qOverload<int>(&QComboBox::activated), this,
          [this](int) { emit alignmentChosen(align_->currentText()); });
  setLastRunAvailable(false, QStringLiteral("no live run has finished yet"));
}

void ComparePanel::setLastRunAvailable(bool available, const QString& why) {
  lastRun_->setEnabled(available);
  lastRun_->setToolTip(available ? QStringLiteral("Draw the last live run on the same axes")
                                 : QStringLiteral("Not available: %1").arg(why));
}

void ComparePanel::setAlignments(const QStringList& keys, const QString& current) {
  align_->clear();
  align_->addItems(keys);
  const int index = keys.indexOf(current);
  align_->setCurrentIndex(index >= 0 ? index : 0);
}

QString ComparePanel::alignment() const {
  return align_->currentText();
}

void ComparePanel::setStatus(const QString& text) {
  status_->setText(text);
}

QString ComparePanel::statusText() const {
  return status_->text();
}

void ComparePanel::setDifferences(const std::vector<ParameterDifference>& differences) {
  differences_->setRowCount(static_cast<int>(differences.size()));
  int row = 0;
  for (const ParameterDifference& d : differences) {
    differences_->setItem(row, 0, new QTableWidgetItem(QString::fromStdString(d.key)));
    differences_->setItem(row, 1, new QTableWidgetItem(QString::number(d.before, 'g', 6)));
    differences_->setItem(row, 2, new QTableWidgetItem(QString::number(d.after, 'g', 6)));
    ++row;
  }
  differences_->resizeColumnsToContents();
}

}  // namespace handover::ui
