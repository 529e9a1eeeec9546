// The what-if list of an opened recording: which parameters the replay tried, whether it is
// re-running, and every compared transition (moved, appeared, disappeared or the same) with its
// recorded and replayed time and the shift.
#pragma once

#include <QWidget>

#include "ui/model/recording_session.hpp"

class QLabel;
class QTableWidget;

namespace handover::ui {

class WhatIfPanel : public QWidget {
  Q_OBJECT

 public:
  explicit WhatIfPanel(QWidget* parent = nullptr);

  void showIdle(const QString& text);  // no recording, or no change tried yet
  void showRunning(const QString& description);
  void showResult(const WhatIfResult& result);
  QString summaryText() const;
  QTableWidget* table() const { return table_; }

 signals:
  void transitionActivated(double time);

 private:
  QLabel* summary_ = nullptr;
  QTableWidget* table_ = nullptr;
};

}  // namespace handover::ui
