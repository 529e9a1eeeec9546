// The cursor readout: every signal of the signal catalogue and each robot's machine state at
// one time — the cursor's when the view is paused, the newest sample while it follows.
#pragma once

#include <QTableWidget>
#include <optional>

#include "ui/model/signal_store.hpp"

namespace handover::ui {

class CursorReadout : public QTableWidget {
  Q_OBJECT

 public:
  explicit CursorReadout(const SignalStore& store, QWidget* parent = nullptr);

  void configure(int robots);
  // Shows the values at `time` (nullopt: the newest).
  void showAt(std::optional<double> time);
  QString valueText(SignalId id, int robot) const;
  QString stateText(int robot) const;
  QString heading() const;

 private:
  const SignalStore& store_;
  int robots_ = 1;
};

}  // namespace handover::ui
