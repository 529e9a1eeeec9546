// Compare: choose a second run (a recording, or the last live run) to overlay on the plots,
// the transition both runs are aligned at, and the list of their parameter differences.
#pragma once

#include <QStringList>
#include <QWidget>
#include <vector>

#include "ui/model/parameter_set.hpp"

class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace handover::ui {

class ComparePanel : public QWidget {
  Q_OBJECT

 public:
  explicit ComparePanel(QWidget* parent = nullptr);

  void setLastRunAvailable(bool available, const QString& why);
  // The transitions both runs have; `current` is selected (empty: the first).
  void setAlignments(const QStringList& keys, const QString& current);
  QString alignment() const;
  void setStatus(const QString& text);
  QString statusText() const;
  void setDifferences(const std::vector<ParameterDifference>& differences);
  QTableWidget* differences() const { return differences_; }
  QComboBox* alignmentBox() const { return align_; }

 signals:
  void openRecordingRequested();
  void lastRunRequested();
  void alignmentChosen(const QString& key);
  void clearRequested();

 private:
  QPushButton* lastRun_ = nullptr;
  QComboBox* align_ = nullptr;
  QLabel* status_ = nullptr;
  QTableWidget* differences_ = nullptr;
};

}  // namespace handover::ui
